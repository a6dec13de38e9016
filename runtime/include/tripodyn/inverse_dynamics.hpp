#pragma once
/// @file inverse_dynamics.hpp
/// Inverse dynamics (thesis eq. 2.15): τ = D(q) q̈ + C(q, q̇) q̇ + g(q).
///
/// `inverse_dynamics(data, q, q̇, q̈)` is Pinocchio's `rnea(model, data, q,
/// v, a)`: the result goes into data.tau. The sines and cosines of q come
/// from data (compute_trig: recomputed when q changes, reused when it does
/// not), so they are always those of q; the emitted M::inverse_dynamics does
/// the rest, bit for bit as the raw call with the same trig.

#include "tripodyn/data.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

/// τ = D q̈ + C q̇ + g into data.tau.
template <GeneratedModel M>
const Vector<M>& inverse_dynamics(Data<M>& data, const Vector<M>& q, const Vector<M>& qd, const Vector<M>& qdd) {
  compute_trig(data, q);
  M::inverse_dynamics(data.trig, q.data(), qd.data(), qdd.data(), data.constants(), data.tau.data());
  return data.tau;
}

}  // namespace tripodyn
