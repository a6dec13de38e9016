#pragma once
/// @file constrained_dynamics.hpp
/// Dynamics with a set S of feet pinned to the ground: Lagrange's equations
/// of the first kind (thesis eq. 2.5) for the holonomic constraints
/// φ_k(q) = p_k(q) − p_k(q0) = 0, k ∈ S.
///
/// Maths. With D q̈ + h = τ + J_Sᵀ λ (h = C q̇ + g, λ the contact forces,
/// 3 per foot, world axes, acting on the robot) and the constraint
/// acceleration J_S q̈ + J̇_S q̇ = 0, the KKT system
///
///     [D    J_Sᵀ] [ q̈ ]   [τ − C q̇ − g]
///     [J_S  0   ] [−λ ] = [  −J̇_S q̇   ]
///
/// is solved by its Schur complement (the operational-space inverse
/// inertia), with D factorised by the tree LTDL (sparse_ltdl.hpp):
///
///     q̈₀ = D^-1 (τ − h),   Y = D^-1 J_Sᵀ,   A = J_S Y,
///     A λ = −(J̇_S q̇ + J_S q̈₀),   q̈ = q̈₀ + Y λ.
///
/// A is factorised with Eigen's pivoted LDLᵀ (diagonal pivoting, which is
/// rank revealing for the positive semi-definite A): a pivot
/// <= relative_rank_tolerance * (largest pivot) means J_S is rank-deficient
/// (two feet at the same point, a foot whose Jacobian has a zero row, a
/// kinematic singularity) and is returned as
/// Status::singular_contact_constraints with the stacked row and contact
/// index of the failing pivot, rather than a q̈ and λ that are garbage.
///
/// The Schur complement (ContactSchur) is shared with the impact map
/// (impact.hpp), which solves the same matrix for impulses.

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "tripodyn/contacts.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/sparse_ltdl.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

/// Options of constrained_dynamics and the impact map.
struct ConstraintOptions {
  PivotOptions mass{};                   ///< pivot check of D
  double relative_rank_tolerance = 1e-9;  ///< pivot check of A = J D^-1 Jᵀ, relative to its largest pivot
};

/// Result of the Schur-complement factorisation.
struct ConstraintInfo {
  Status status = Status::ok;
  int row = -1;                  ///< stacked row (3 * position in S + axis) of the failing pivot, -1 if ok
  int contact = -1;              ///< contact index of that row, -1 if ok
  double min_pivot_ratio = 1.0;  ///< smallest pivot of A over its largest (1 for S empty)
  constexpr bool ok() const noexcept { return status == Status::ok; }
};

/// A = J_S D^-1 J_Sᵀ and Y = D^-1 J_Sᵀ, with a rank check: the Schur
/// complement of the KKT matrix of constrained dynamics and impact.
template <GeneratedModel M>
class ContactSchur {
 public:
  /// Y = D^-1 Jᵀ, A = J Y, LDLᵀ of A. `factor` must hold a successful
  /// factorisation of D.
  ConstraintInfo compute(const MassMatrixFactorization<M>& factor, const StackedJacobian<M>& J, ContactSet<M> S,
                         double relative_rank_tolerance) {
    const Eigen::Index n = J.rows();
    Y_ = J.transpose();
    factor.solve_in_place(Y_);
    A_.noalias() = J * Y_;
    info_ = ConstraintInfo{};
    if (n == 0) return info_;
    ldlt_.compute(A_);
    const auto d = ldlt_.vectorD();
    double dmax = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) dmax = std::fmax(dmax, std::abs(d(i)));
    int worst = -1;
    info_.min_pivot_ratio = dmax > 0.0 ? 1.0 : 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double r = dmax > 0.0 ? d(i) / dmax : 0.0;
      if (!(r >= info_.min_pivot_ratio)) {
        info_.min_pivot_ratio = r;
        worst = static_cast<int>(i);
      }
    }
    if (!(dmax > 0.0) || !(info_.min_pivot_ratio > relative_rank_tolerance)) {
      if (worst < 0) worst = static_cast<int>(n - 1);
      // Pivot i of P^T L D L^T P = A belongs to row perm[i] of A.
      std::array<int, max_contact_rows<M>> perm{};
      for (Eigen::Index i = 0; i < n; ++i) perm[static_cast<std::size_t>(i)] = static_cast<int>(i);
      const auto& tr = ldlt_.transpositionsP();
      for (Eigen::Index i = 0; i < n; ++i)
        std::swap(perm[static_cast<std::size_t>(i)], perm[static_cast<std::size_t>(tr.coeff(i))]);
      info_.status = Status::singular_contact_constraints;
      info_.row = perm[static_cast<std::size_t>(worst)];
      info_.contact = S.index(info_.row / 3);
    }
    return info_;
  }

  /// x = A^-1 b (only after a successful compute()).
  template <class Rhs>
  void solve(const Eigen::MatrixBase<Rhs>& b, StackedVector<M>& x) const {
    x.resize(b.rows());
    if (b.rows() == 0) return;
    x = ldlt_.solve(b);
  }

  const StackedJacobianT<M>& DinvJt() const noexcept { return Y_; }  ///< Y = D^-1 Jᵀ
  const StackedMatrix<M>& A() const noexcept { return A_; }          ///< J D^-1 Jᵀ
  const ConstraintInfo& info() const noexcept { return info_; }

 private:
  StackedJacobianT<M> Y_;
  StackedMatrix<M> A_;
  Eigen::LDLT<StackedMatrix<M>> ldlt_;
  ConstraintInfo info_{};
};

/// Workspace and results of constrained_dynamics.
template <GeneratedModel M>
struct ConstrainedDynamicsData {
  typename M::Trig trig{};
  Matrix<M> D = Matrix<M>::Zero();  ///< mass matrix
  Vector<M> h = Vector<M>::Zero();  ///< C q̇ + g
  MassMatrixFactorization<M> factor;
  StackedJacobian<M> J;        ///< J_S (3|S| x nq)
  StackedVector<M> Jdot_qd;    ///< J̇_S q̇
  ContactSchur<M> schur;       ///< J_S D^-1 J_Sᵀ
  StackedVector<M> rhs;        ///< −(J̇_S q̇ + J_S q̈₀)
  ContactSet<M> contacts{};    ///< S
  Vector<M> qdd = Vector<M>::Zero();  ///< result q̈
  StackedVector<M> lambda;     ///< result λ: forces on the feet, 3 per foot of S in index order, world axes

  /// Force on contact k (world axes); zero if k is not in S.
  Vector3 force(int k) const {
    const int r = contacts.rank(k);
    return r < 0 ? Vector3::Zero() : Vector3(lambda.template segment<3>(3 * r));
  }
};

/// Result of constrained_dynamics.
struct ConstrainedDynamicsResult {
  Status status = Status::ok;
  FactorizationInfo mass{};         ///< factorisation of D
  ConstraintInfo constraints{};     ///< factorisation of J D^-1 Jᵀ
  constexpr bool ok() const noexcept { return status == Status::ok; }
};

/// q̈ and the contact forces λ with the feet in S pinned (thesis eq. 2.5):
/// D q̈ + C q̇ + g = τ + J_Sᵀ λ,  J_S q̈ + J̇_S q̇ = 0. Results in data.qdd and
/// data.lambda; on a non-ok status both are NaN.
template <GeneratedModel M>
ConstrainedDynamicsResult constrained_dynamics(const typename M::Constants& k, const Vector<M>& q, const Vector<M>& qd,
                                               const Vector<M>& tau, ContactSet<M> S,
                                               ConstrainedDynamicsData<M>& data, const ConstraintOptions& opt = {}) {
  ConstrainedDynamicsResult res;
  data.contacts = S;
  M::trig(q.data(), data.trig);
  M::mass_matrix(data.trig, q.data(), k, data.D.data());
  M::nonlinear_effects(data.trig, q.data(), qd.data(), k, data.h.data());
  stacked_jacobian<M>(data.trig, q, k, S, data.J);
  stacked_jdot_qd<M>(data.trig, q, qd, k, S, data.Jdot_qd);
  data.lambda.resize(3 * S.size());
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  res.mass = data.factor.factorize(data.D, opt.mass);
  if (!res.mass.ok()) {
    res.status = res.mass.status;
    data.qdd.setConstant(nan);
    data.lambda.setConstant(nan);
    return res;
  }
  res.constraints = data.schur.compute(data.factor, data.J, S, opt.relative_rank_tolerance);
  if (!res.constraints.ok()) {
    res.status = res.constraints.status;
    data.qdd.setConstant(nan);
    data.lambda.setConstant(nan);
    return res;
  }
  data.qdd = tau - data.h;
  data.factor.solve_in_place(data.qdd);  // q̈₀
  data.rhs.noalias() = -(data.Jdot_qd + data.J * data.qdd);
  data.schur.solve(data.rhs, data.lambda);
  data.qdd.noalias() += data.schur.DinvJt() * data.lambda;
  return res;
}

}  // namespace tripodyn
