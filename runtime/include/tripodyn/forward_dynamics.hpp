#pragma once
/// @file forward_dynamics.hpp
/// Forward dynamics of an unconstrained generated model.
///
/// Maths (thesis eq. 2.15, D(q) q̈ + C(q, q̇) q̇ + g(q) = τ):
///
///     q̈ = D(q)^-1 (τ − h(q, q̇)),   h = C q̇ + g = M::nonlinear_effects.
///
/// Steps: the sines and cosines of q once (M::trig), D (M::mass_matrix),
/// h (M::nonlinear_effects), the L^T D L factorisation of D over the
/// coordinate tree (sparse_ltdl.hpp; dense when the model has no
/// topological tree) and one solve. A pivot of D at or below the relative
/// tolerance is returned as Status::singular_mass_matrix with the pivot's
/// coordinate index, and data.qdd is set to NaN.
///
/// Pinocchio style: the model is a type, the scratch and results live in a
/// ForwardDynamicsData; nothing is allocated.

#include <limits>

#include "tripodyn/model_concept.hpp"
#include "tripodyn/sparse_ltdl.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

/// Workspace and results of forward_dynamics.
template <GeneratedModel M>
struct ForwardDynamicsData {
  typename M::Trig trig{};            ///< sin/cos of q
  Matrix<M> D = Matrix<M>::Zero();    ///< mass matrix D(q)
  Vector<M> h = Vector<M>::Zero();    ///< C(q, q̇) q̇ + g(q)
  Vector<M> qdd = Vector<M>::Zero();  ///< result q̈
  MassMatrixFactorization<M> factor;  ///< L^T D L of D
};

/// Status of forward_dynamics: ok, or singular_mass_matrix with the pivot.
using ForwardDynamicsResult = FactorizationInfo;

/// q̈ = D^-1 (τ − C q̇ − g) into data.qdd (thesis eq. 2.15 solved for q̈).
template <GeneratedModel M>
ForwardDynamicsResult forward_dynamics(const typename M::Constants& k, const Vector<M>& q, const Vector<M>& qd,
                                       const Vector<M>& tau, ForwardDynamicsData<M>& data,
                                       const PivotOptions& opt = {}) {
  M::trig(q.data(), data.trig);
  M::mass_matrix(data.trig, q.data(), k, data.D.data());
  M::nonlinear_effects(data.trig, q.data(), qd.data(), k, data.h.data());
  const FactorizationInfo info = data.factor.factorize(data.D, opt);
  if (!info.ok()) {
    data.qdd.setConstant(std::numeric_limits<double>::quiet_NaN());
    return info;
  }
  data.qdd = tau - data.h;
  data.factor.solve_in_place(data.qdd);
  return info;
}

/// Mass matrix and its factorisation only (no h, no solve): the check the
/// integrators run on every accepted state.
template <GeneratedModel M>
FactorizationInfo factorize_mass_matrix(const typename M::Constants& k, const Vector<M>& q, ForwardDynamicsData<M>& data,
                                        const PivotOptions& opt = {}) {
  M::trig(q.data(), data.trig);
  M::mass_matrix(data.trig, q.data(), k, data.D.data());
  return data.factor.factorize(data.D, opt);
}

/// Total mechanical energy K + P at (q, q̇).
template <GeneratedModel M>
double mechanical_energy(const typename M::Constants& k, const Vector<M>& q, const Vector<M>& qd) {
  typename M::Trig t;
  M::trig(q.data(), t);
  return M::kinetic_energy(t, q.data(), qd.data(), k) + M::potential_energy(t, q.data(), k);
}

}  // namespace tripodyn
