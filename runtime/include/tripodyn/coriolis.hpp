#pragma once
/// @file coriolis.hpp
/// The Coriolis and centrifugal terms of thesis eq. 2.15: the matrix
/// C(q, q̇) (Christoffel symbols of D, Pinocchio's `computeCoriolisMatrix`)
/// into data.C, and the vector C(q, q̇) q̇ alone into data.Cqd (the emitted
/// M::coriolis_vector: cheaper than forming C).

#include "tripodyn/data.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

/// C(q, q̇) into data.C.
template <GeneratedModel M>
const Matrix<M>& coriolis_matrix(Data<M>& data, const Vector<M>& q, const Vector<M>& qd) {
  compute_trig(data, q);
  M::coriolis_matrix(data.trig, q.data(), qd.data(), data.constants(), data.C.data());
  return data.C;
}

/// C(q, q̇) q̇ into data.Cqd.
template <GeneratedModel M>
const Vector<M>& coriolis_times_velocity(Data<M>& data, const Vector<M>& q, const Vector<M>& qd) {
  compute_trig(data, q);
  M::coriolis_vector(data.trig, q.data(), qd.data(), data.constants(), data.Cqd.data());
  return data.Cqd;
}

}  // namespace tripodyn
