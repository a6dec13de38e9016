#pragma once
/// @file nonlinear_effects.hpp
/// The nonlinear effects h(q, q̇) = C(q, q̇) q̇ + g(q) (thesis eq. 2.15),
/// Pinocchio's `nonLinearEffects`, into data.h: τ − h is what D q̈ balances.

#include "tripodyn/data.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

/// h = C q̇ + g into data.h.
template <GeneratedModel M>
const Vector<M>& nonlinear_effects(Data<M>& data, const Vector<M>& q, const Vector<M>& qd) {
  compute_trig(data, q);
  M::nonlinear_effects(data.trig, q.data(), qd.data(), data.constants(), data.h.data());
  return data.h;
}

}  // namespace tripodyn
