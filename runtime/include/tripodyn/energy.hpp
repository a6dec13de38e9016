#pragma once
/// @file energy.hpp
/// Kinetic energy K = ½ q̇ᵀ D(q) q̇, potential energy P(q) (gravity, and the
/// springs of models that have them) and their sum, Pinocchio's
/// `computeKineticEnergy` / `computePotentialEnergy` /
/// `computeMechanicalEnergy`. Returned; the sines and cosines of q are
/// data's (recomputed when q changes).

#include "tripodyn/data.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

/// K = ½ q̇ᵀ D(q) q̇.
template <GeneratedModel M>
double kinetic_energy(Data<M>& data, const Vector<M>& q, const Vector<M>& qd) {
  compute_trig(data, q);
  return M::kinetic_energy(data.trig, q.data(), qd.data(), data.constants());
}

/// P(q).
template <GeneratedModel M>
double potential_energy(Data<M>& data, const Vector<M>& q) {
  compute_trig(data, q);
  return M::potential_energy(data.trig, q.data(), data.constants());
}

/// Total mechanical energy K + P at (q, q̇).
template <GeneratedModel M>
double mechanical_energy(Data<M>& data, const Vector<M>& q, const Vector<M>& qd) {
  return kinetic_energy(data, q, qd) + potential_energy(data, q);
}

}  // namespace tripodyn
