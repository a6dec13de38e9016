#pragma once
/// @file contact_schur.hpp
/// The Schur complement of the contact KKT system, shared by constrained
/// dynamics (constrained_dynamics.hpp, for forces) and the impact map
/// (impact.hpp, for impulses):
///
///     A = J_S D^-1 J_Sᵀ   (the operational-space inverse inertia).
///
/// With D = Lᵀ diag(d) L (mass_matrix_factorization.hpp), D^-1 = L^-1
/// diag(1/d) L^-T, so with Z = L^-T J_Sᵀ (one half of a solve per column)
///
///     A = Zᵀ diag(1/d) Z,
///
/// and a solve x = D^-1 (b + J_Sᵀ λ) is the half z = L^-T b, λ from
/// J_S D^-1 b = Zᵀ diag(1/d) z, and the other half L^-1 diag(1/d) (z + Z λ):
/// about as much work for A as 3|S| half solves, none of D^-1 J_Sᵀ itself.
/// Z keeps the support of J_Sᵀ (the contacts' ancestors in the coordinate
/// tree: L^-T sweeps from the leaves towards the root).
///
/// A is factorised by pivoted LDLᵀ (pivoted_ldlt.hpp: diagonal pivoting, which is
/// rank revealing for the positive semi-definite A): a pivot
/// <= relative_rank_tolerance * (largest pivot) means J_S is rank-deficient
/// (two feet at the same point, a foot whose Jacobian has a zero row, a
/// kinematic singularity) and is returned as
/// Status::singular_contact_constraints with the stacked row and contact
/// index of the failing pivot.

#include <array>
#include <cmath>
#include <utility>

#include <Eigen/Core>

#include "tripodyn/contacts.hpp"
#include "tripodyn/mass_matrix_factorization.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/pivoted_ldlt.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

/// Options of constrained_dynamics and the impact map.
struct ConstraintOptions {
  PivotOptions mass{};                   ///< pivot check of D
  double relative_rank_tolerance = 1e-9;  ///< pivot check of A = J D^-1 Jᵀ, relative to its largest pivot
};

/// Result of the Schur-complement factorisation: ok, or
/// singular_contact_constraints with index the contact of the failing pivot.
struct ConstraintInfo : Outcome {
  int row = -1;                  ///< stacked row (3 * position in S + axis) of the failing pivot, -1 if ok
  double min_pivot_ratio = 1.0;  ///< smallest pivot of A over its largest (1 for S empty)
};

/// A = J_S D^-1 J_Sᵀ from the halves of the solve with D, with a rank check:
/// the Schur complement of the KKT matrix of constrained dynamics and impact.
template <GeneratedModel M>
class ContactSchur {
 public:
  /// Z = L^-T Jᵀ, W = diag(1/d) Z, A = Zᵀ W, LDLᵀ of A. `factor` must hold a successful
  /// factorisation of D.
  ConstraintInfo compute(const MassMatrixFactorization<M>& factor, const StackedJacobian<M>& J, ContactSet<M> S,
                         double relative_rank_tolerance) {
    const Eigen::Index n = J.rows();
    Z_ = J.transpose();
    factor.half_solve_in_place(Z_);
    W_ = factor.inverse_pivots().asDiagonal() * Z_;
    A_.resize(n, n);
    for (Eigen::Index j = 0; j < n; ++j)  // A is symmetric: dot products of contiguous columns, the lower half
      for (Eigen::Index i = j; i < n; ++i) A_(i, j) = A_(j, i) = Z_.col(i).dot(W_.col(j));
    info_ = ConstraintInfo{};
    if (n == 0) return info_;
    ldlt_.compute(A_);
    const auto& d = ldlt_.vectorD();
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
      for (int i = 0; i < static_cast<int>(n); ++i)
        std::swap(perm[static_cast<std::size_t>(i)], perm[static_cast<std::size_t>(ldlt_.transposition(i))]);
      info_.status = Status::singular_contact_constraints;
      info_.row = perm[static_cast<std::size_t>(worst)];
      info_.index = S.index(info_.row / 3);
    }
    return info_;
  }

  /// x = A^-1 b (only after a successful compute()).
  template <class Rhs>
  void solve(const Eigen::MatrixBase<Rhs>& b, StackedVector<M>& x) const {
    x.resize(b.rows());
    if (b.rows() == 0) return;
    ldlt_.solve(b, x);
  }

  /// The constrained solve x = D^-1 (b + Jᵀ λ) with J x = c, from z = L^-T b in x
  /// (MassMatrixFactorization::half_solve_in_place): J D^-1 b = Wᵀ z, so λ = A^-1 (c − Wᵀ z), and
  /// x := L^-1 diag(1/d) (z + Z λ). Only after a successful compute() with the same factor.
  template <class Rhs>
  void solve_constrained(const MassMatrixFactorization<M>& factor, const Eigen::MatrixBase<Rhs>& c, Vector<M>& x,
                         StackedVector<M>& lambda) const {
    StackedVector<M> r;
    r.noalias() = c - W_.transpose() * x;
    solve(r, lambda);
    if (lambda.size() > 0) x.noalias() += Z_ * lambda;
    factor.finish_solve_in_place(x);
  }

  /// x += D^-1 Jᵀ λ = L^-1 diag(1/d) Z λ (one half of a solve). Only after a successful compute() with
  /// the same factor.
  template <class Out>
  void add_DinvJt_times(const MassMatrixFactorization<M>& factor, const StackedVector<M>& lambda,
                        const Eigen::MatrixBase<Out>& x_) const {
    if (lambda.size() == 0) return;
    auto& x = const_cast<Eigen::MatrixBase<Out>&>(x_);  // Eigen's idiom for writable expressions
    Vector<M> t;
    t.noalias() = Z_ * lambda;
    factor.finish_solve_in_place(t);
    x += t;
  }

  const StackedJacobianT<M>& half_solved_Jt() const noexcept { return Z_; }  ///< Z = L^-T Jᵀ
  const StackedMatrix<M>& A() const noexcept { return A_; }                   ///< J D^-1 Jᵀ
  const ConstraintInfo& info() const noexcept { return info_; }

 private:
  StackedJacobianT<M> Z_;  // L^-T Jᵀ: nq x 3|S|, the rows of J as contiguous columns, half-solved
  StackedJacobianT<M> W_;  // diag(1/d) Z
  StackedMatrix<M> A_;
  PivotedLdlt<max_contact_rows<M>> ldlt_;
  ConstraintInfo info_{};
};

}  // namespace tripodyn
