#pragma once
/// @file forward_dynamics.hpp
/// Forward dynamics of an unconstrained generated model.
///
/// Maths (thesis eq. 2.15, D(q) q̈ + C(q, q̇) q̇ + g(q) = τ):
///
///     q̈ = D(q)^-1 (τ − h(q, q̇)),   h = C q̇ + g = M::nonlinear_effects.
///
/// Steps: the sines and cosines of q once (M::trig), the L^T D L
/// factorisation of D over the coordinate tree (mass_matrix_factorization.hpp:
/// the model's M::mass_matrix_factorize, which computes D's lower triangle
/// itself, so data.D is not computed; the generic one of sparse_ltdl.hpp on
/// D for a model without it), h (M::nonlinear_effects) and one solve. A
/// pivot of D at or below the relative tolerance is returned as
/// Status::singular_mass_matrix with the pivot's coordinate index, and
/// data.qdd is set to NaN.
///
/// Pinocchio style: the model is a type, the scratch and results live in a
/// Data<M> (data.hpp); nothing is allocated.

#include <limits>

#include "tripodyn/data.hpp"
#include "tripodyn/mass_matrix_factorization.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

/// Status of forward_dynamics: ok, or singular_mass_matrix with the pivot.
using ForwardDynamicsResult = FactorizationInfo;

/// q̈ = D^-1 (τ − C q̇ − g) into data.qdd (thesis eq. 2.15 solved for q̈).
/// D and its factorisation are reused if data holds them for q.
template <GeneratedModel M>
ForwardDynamicsResult forward_dynamics(Data<M>& data, const Vector<M>& q, const Vector<M>& qd, const Vector<M>& tau,
                                       const PivotOptions& opt = {}) {
  const FactorizationInfo info = factorize_mass_matrix_for_solve(data, q, opt);
  M::nonlinear_effects(data.trig, q.data(), qd.data(), data.constants(), data.h.data());
  if (!info.ok()) {
    data.qdd.setConstant(std::numeric_limits<double>::quiet_NaN());
    return info;
  }
  data.qdd = tau - data.h;
  data.factor.solve_in_place(data.qdd);
  return info;
}

}  // namespace tripodyn
