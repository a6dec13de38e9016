#pragma once
/// @file constrained_dynamics_tangent.hpp
/// The linearisation of the constrained dynamics (constrained_dynamics.hpp)
/// and of the impact map (impact.hpp) in q, q̇ and τ: what the variational
/// equations of a hybrid flow need (gait/gait_variational.hpp).
///
/// Constrained dynamics. Differentiating ID(q, q̇, q̈) − J_S(q)ᵀ λ = τ and
/// J_S q̈ + J̇_S q̇ = 0 (ID = D q̈ + C q̇ + g, whose ∂/∂q and ∂/∂q̇ the model
/// emits, derivatives.hpp) gives the KKT system of constrained_dynamics for
/// (δq̈, δλ):
///
///     D δq̈ − J_Sᵀ δλ = δτ − ∂ID/∂q δq − ∂ID/∂q̇ δq̇ + (∂J_S/∂q δq)ᵀ λ
///     J_S δq̈         = −(∂J_S/∂q δq) q̈ − ∂(J̇_S q̇)/∂q δq − 2 J̇_S δq̇
///
/// (J̇ q̇ is quadratic in q̇: its q̇-derivative is 2 J̇), solved with the
/// factorisation of D and the Schur complement the forward evaluation left
/// in data. The generator emits no second derivatives of the contact
/// kinematics: ∂J/∂q_i and ∂(J̇ q̇)/∂q_i are central differences of the
/// emitted J and J̇ q̇ (step 1e-6, error about 1e-10: kinematics alone, no
/// dynamics and no integration).
///
/// Impact map (restitution e, the feet S that take the impulse Λ, v = q̇⁺ − q̇⁻):
/// D v = J_Sᵀ Λ, J_S q̇⁺ = −E J_S q̇⁻ differentiate to
///
///     D δq̇⁺ − J_Sᵀ δΛ = D δq̇⁻ − ∂(D v)/∂q δq + (∂J_S/∂q δq)ᵀ Λ
///     J_S δq̇⁺         = −(∂J_S/∂q δq)(q̇⁺ + E q̇⁻) − E J_S δq̇⁻
///
/// with ∂(D v)/∂q = ∂ID/∂q at (q, 0, v) − ∂g/∂q (both emitted). Nothing
/// allocated (fixed-size workspaces).

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Core>

#include "tripodyn/constrained_dynamics.hpp"
#include "tripodyn/contacts.hpp"
#include "tripodyn/data.hpp"
#include "tripodyn/derivatives.hpp"
#include "tripodyn/impact.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

/// ∂J/∂q_i, ∂(J̇ q̇)/∂q and J̇ of every contact (rows stacked in contact order, 3 per contact).
template <DifferentiableModel M>
struct ContactSecondDerivatives {
  static constexpr int rows = max_contact_rows<M>;
  using Rows = Eigen::Matrix<double, rows, M::nq>;
  std::array<Rows, M::nq> dJ{};      ///< ∂J/∂q_i
  Rows djdot_qd_dq = Rows::Zero();   ///< ∂(J̇ q̇)/∂q
  Rows Jdot = Rows::Zero();          ///< J̇ = Σ_i ∂J/∂q_i q̇_i
};

/// The contact kinematics' second derivatives at (q, q̇) by central differences of the emitted J and J̇ q̇
/// (relative step `step`), evaluated on `work` (its caches are overwritten).
template <DifferentiableModel M>
void contact_second_derivatives(Data<M>& work, const Vector<M>& q, const Vector<M>& qd, ContactSecondDerivatives<M>& out,
                                double step = 1e-6) {
  const ContactSet<M> all = ContactSet<M>::all();
  StackedJacobian<M> Jp, Jm;
  StackedVector<M> ap, am;
  for (int i = 0; i < M::nq; ++i) {
    Vector<M> qp = q, qm = q;
    const double h = step * std::max(1.0, std::abs(q(i)));
    qp(i) += h;
    qm(i) -= h;
    const double width = qp(i) - qm(i);  // the step as represented
    compute_trig(work, qp);
    stacked_jacobian<M>(work.trig, qp, work.constants(), all, Jp);
    stacked_jdot_qd<M>(work.trig, qp, qd, work.constants(), all, ap);
    compute_trig(work, qm);
    stacked_jacobian<M>(work.trig, qm, work.constants(), all, Jm);
    stacked_jdot_qd<M>(work.trig, qm, qd, work.constants(), all, am);
    out.dJ[static_cast<std::size_t>(i)] = (Jp - Jm) / width;
    out.djdot_qd_dq.col(i) = (ap - am) / width;
  }
  out.Jdot.setZero();
  for (int i = 0; i < M::nq; ++i) out.Jdot += out.dJ[static_cast<std::size_t>(i)] * qd(i);
}

/// The rows of contact set S of an all-contacts matrix (3|S| x cols).
template <DifferentiableModel M, class Rows>
StackedJacobian<M> rows_of(const Rows& all, ContactSet<M> S) {
  StackedJacobian<M> out(3 * S.size(), M::nq);
  int b = 0;
  for (int c : S) out.template middleRows<3>(3 * b++) = all.template middleRows<3>(3 * c);
  return out;
}

/// The constrained dynamics linearised at a point: the KKT system's right-hand sides per unit δq, δq̇,
///   D δq̈ − J_Sᵀ δλ = δτ + Rq δq + Rqd δq̇,   J_S δq̈ = Cq δq + Cqd δq̇,
/// solved for given directions by constrained_tangent (with data's factorisations).
template <DifferentiableModel M>
struct ConstrainedLinearization {
  Matrix<M> Rq = Matrix<M>::Zero(), Rqd = Matrix<M>::Zero();
  StackedJacobian<M> Cq, Cqd;
  ContactSecondDerivatives<M> kinematics;
};

/// nq x Cols directions and 3|S| x Cols tangents of λ.
template <GeneratedModel M, int Cols>
using Directions = Eigen::Matrix<double, M::nq, Cols>;
template <GeneratedModel M, int Cols>
using ForceDirections = Eigen::Matrix<double, Eigen::Dynamic, Cols, Eigen::ColMajor, max_contact_rows<M>, Cols>;

namespace detail {

/// The KKT tangent with D^-1 already applied to the dynamics' right-hand side: X0 = D^-1 r_dyn, r_con the
/// constraint rows' right-hand side; X := X0 + D^-1 J_Sᵀ δλ with J_S X = r_con (data: D factorised, the
/// Schur complement of S).
template <GeneratedModel M, int Cols>
void kkt_tangent(const Data<M>& data, Directions<M, Cols>& X, const ForceDirections<M, Cols>& r_con,
                 ForceDirections<M, Cols>& dlambda) {
  const Eigen::Index n = data.J.rows();
  dlambda.resize(n, Cols);
  if (n == 0) return;
  StackedVector<M> b(n), l(n);
  for (int j = 0; j < Cols; ++j) {
    b = r_con.col(j) - data.J * X.col(j);
    data.schur.solve(b, l);
    data.schur.add_DinvJt_times(data.factor, l, X.col(j));
    dlambda.col(j) = l;
  }
}

}  // namespace detail

/// The linearisation at (q, q̇) in mode S, after constrained_dynamics(data, q, q̇, τ, S) returned ok (data holds
/// q̈, λ, D's factorisation, J_S and the Schur complement); work: a workspace for the kinematics.
template <DifferentiableModel M>
void linearize_constrained_dynamics(Data<M>& data, Data<M>& work, const Vector<M>& q, const Vector<M>& qd,
                                    ContactSet<M> S, ConstrainedLinearization<M>& L) {
  const Vector<M> qdd = data.qdd;
  M::inverse_dynamics_derivatives(data.trig, q.data(), qd.data(), qdd.data(), data.constants(), data.dtau_dq.data(),
                                  data.dtau_dqd.data());
  contact_second_derivatives(work, q, qd, L.kinematics);
  const auto& K = L.kinematics;
  const Eigen::Index n = 3 * S.size();
  L.Rq = -data.dtau_dq;
  L.Rqd = -data.dtau_dqd;
  L.Cq.resize(n, M::nq);
  L.Cqd = -2.0 * rows_of<M>(K.Jdot, S);
  const StackedJacobian<M> djdot = rows_of<M>(K.djdot_qd_dq, S);
  for (int i = 0; i < M::nq; ++i) {
    const StackedJacobian<M> dJi = rows_of<M>(K.dJ[static_cast<std::size_t>(i)], S);
    if (n > 0) L.Rq.col(i) += dJi.transpose() * data.lambda;
    L.Cq.col(i) = -(dJi * qdd + djdot.col(i));
  }
}

/// δq̈ and δλ for the directions (δq, δq̇, δτ), from the linearisation L and data's factorisations.
template <DifferentiableModel M, int Cols>
void constrained_tangent(const Data<M>& data, const ConstrainedLinearization<M>& L, const Directions<M, Cols>& dq,
                         const Directions<M, Cols>& dqd, const Directions<M, Cols>& dtau, Directions<M, Cols>& dqdd,
                         ForceDirections<M, Cols>& dlambda) {
  dqdd = dtau + L.Rq * dq + L.Rqd * dqd;
  data.factor.solve_in_place(dqdd);
  const ForceDirections<M, Cols> r_con = L.Cq * dq + L.Cqd * dqd;
  detail::kkt_tangent<M, Cols>(data, dqdd, r_con, dlambda);
}

/// ∂q̇⁺/∂q and ∂q̇⁺/∂q̇⁻ of the impact map.
template <DifferentiableModel M>
struct ImpactLinearization {
  bool ok = false;
  Matrix<M> dqdp_dq = Matrix<M>::Zero(), dqdp_dqdm = Matrix<M>::Zero();
  ContactSecondDerivatives<M> kinematics;
};

/// The impact map's linearisation at (q, q̇⁻) with the feet S taking the impulse, restitution e.
template <DifferentiableModel M>
ImpactLinearization<M> linearize_impact_map(Data<M>& data, Data<M>& work, const Vector<M>& q, const Vector<M>& qd_minus,
                                            ContactSet<M> S, double e, const ConstraintOptions& opt = {}) {
  ImpactLinearization<M> L;
  if (!impact_map(data, q, qd_minus, S, e, opt).ok()) return L;
  const Vector<M> qd_plus = data.qd_plus, v = qd_plus - qd_minus, zero = Vector<M>::Zero();
  const StackedVector<M> Lambda = data.Lambda;
  M::inverse_dynamics_derivatives(data.trig, q.data(), zero.data(), v.data(), data.constants(), data.dtau_dq.data(),
                                  data.dtau_dqd.data());
  gravity_derivative(data, q);
  contact_second_derivatives(work, q, qd_minus, L.kinematics);
  const Eigen::Index n = 3 * S.size();
  StackedVector<M> restitution = StackedVector<M>::Zero(n);  // the diagonal of E
  for (int k = 0; k < S.size(); ++k) restitution(3 * k + 2) = e;
  Matrix<M> Rq = -(data.dtau_dq - data.dg_dq);
  StackedJacobian<M> Cq(n, M::nq), Cqd = -(restitution.asDiagonal() * data.J);
  for (int i = 0; i < M::nq; ++i) {
    const StackedJacobian<M> dJi = rows_of<M>(L.kinematics.dJ[static_cast<std::size_t>(i)], S);
    if (n > 0) Rq.col(i) += dJi.transpose() * Lambda;
    Cq.col(i) = -(dJi * qd_plus + restitution.asDiagonal() * (dJi * qd_minus));
  }
  ForceDirections<M, M::nq> dLambda;
  data.factor.solve_in_place(Rq);
  L.dqdp_dq = Rq;
  detail::kkt_tangent<M, M::nq>(data, L.dqdp_dq, ForceDirections<M, M::nq>(Cq), dLambda);
  L.dqdp_dqdm.setIdentity();
  detail::kkt_tangent<M, M::nq>(data, L.dqdp_dqdm, ForceDirections<M, M::nq>(Cqd), dLambda);
  L.ok = L.dqdp_dq.allFinite() && L.dqdp_dqdm.allFinite();
  return L;
}

}  // namespace tripodyn
