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
/// inertia), with D factorised by the tree LTDL (mass_matrix_factorization.hpp):
///
///     q̈₀ = D^-1 (τ − h),   A = J_S D^-1 J_Sᵀ,
///     A λ = −(J̇_S q̇ + J_S q̈₀),   q̈ = D^-1 (τ − h + J_Sᵀ λ),
///
/// each product with D^-1 taken in halves, D^-1 = L^-1 diag(1/d) L^-T
/// (contact_schur.hpp): z = L^-T (τ − h), Z = L^-T J_Sᵀ, A = Zᵀ diag(1/d) Z,
/// J_S q̈₀ = Zᵀ diag(1/d) z, q̈ = L^-1 diag(1/d) (z + Z λ).
///
/// A is factorised by pivoted LDLᵀ (pivoted_ldlt.hpp: diagonal pivoting, which is
/// rank revealing for the positive semi-definite A): a pivot
/// <= relative_rank_tolerance * (largest pivot) means J_S is rank-deficient
/// (two feet at the same point, a foot whose Jacobian has a zero row, a
/// kinematic singularity) and is returned as
/// Status::singular_contact_constraints with the stacked row and contact
/// index of the failing pivot, rather than a q̈ and λ that are garbage.
///
/// The Schur complement (contact_schur.hpp) is shared with the impact map
/// (impact.hpp), which solves the same matrix for impulses. D's
/// factorisation (the model's own, as in forward dynamics) and the
/// contact Jacobians come from Data<M> (data.hpp) and are reused when data
/// already holds them for q (e.g. after forward_dynamics at the same q).

#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "tripodyn/contact_schur.hpp"
#include "tripodyn/contacts.hpp"
#include "tripodyn/data.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/mass_matrix_factorization.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

/// Result of constrained_dynamics and the impact map: the status and index
/// of whichever factorisation failed, and both factorisations' details.
struct ConstrainedDynamicsResult : Outcome {
  FactorizationInfo mass{};      ///< factorisation of D
  ConstraintInfo constraints{};  ///< factorisation of J D^-1 Jᵀ
};

/// q̈ and the contact forces λ with the feet in S pinned (thesis eq. 2.5):
/// D q̈ + C q̇ + g = τ + J_Sᵀ λ,  J_S q̈ + J̇_S q̇ = 0. Results in data.qdd and
/// data.lambda; on a non-ok status both are NaN.
template <GeneratedModel M>
ConstrainedDynamicsResult constrained_dynamics(Data<M>& data, const Vector<M>& q, const Vector<M>& qd,
                                               const Vector<M>& tau, ContactSet<M> S,
                                               const ConstraintOptions& opt = {}) {
  ConstrainedDynamicsResult res;
  data.contacts = S;
  res.mass = factorize_mass_matrix_for_solve(data, q, opt.mass);  // solves with D: D itself is not needed
  compute_contact_jacobians(data, q);
  const auto& k = data.constants();
  M::nonlinear_effects(data.trig, q.data(), qd.data(), k, data.h.data());
  select_contact_rows<M>(data.J_all, S, data.J);
  stacked_jdot_qd<M>(data.trig, q, qd, k, S, data.Jdot_qd);
  data.lambda.resize(3 * S.size());
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (!res.mass.ok()) {
    static_cast<Outcome&>(res) = res.mass;
    data.qdd.setConstant(nan);
    data.lambda.setConstant(nan);
    return res;
  }
  res.constraints = data.schur.compute(data.factor, data.J, S, opt.relative_rank_tolerance);
  if (!res.constraints.ok()) {
    static_cast<Outcome&>(res) = res.constraints;
    data.qdd.setConstant(nan);
    data.lambda.setConstant(nan);
    return res;
  }
  data.qdd = tau - data.h;
  data.factor.half_solve_in_place(data.qdd);  // L^-T (τ − h)
  data.schur.solve_constrained(data.factor, -data.Jdot_qd, data.qdd, data.lambda);
  return res;
}

/// The change of q̈ and λ that a change Δτ of the generalized forces makes, at the q, q̇ and S of the last
/// successful constrained_dynamics in data: the KKT system is linear in τ, so Δq̈ = D^-1 (Δτ + J_Sᵀ Δλ)
/// with J_S Δq̈ = 0, i.e. A Δλ = −J_S D^-1 Δτ — the factorisations of D and A reused (a controller that
/// needs q̈ as a function of its torques computes them once per q).
template <GeneratedModel M>
void constrained_response(const Data<M>& data, const Vector<M>& dtau, Vector<M>& dqdd, StackedVector<M>& dlambda) {
  dqdd = dtau;
  data.factor.half_solve_in_place(dqdd);
  data.schur.solve_constrained(data.factor, StackedVector<M>::Zero(data.J.rows()), dqdd, dlambda);
}

}  // namespace tripodyn
