#pragma once
/// @file contact_kinematics.hpp
/// Kinematics of the contact points (contacts.hpp for the maths), with the
/// sines and cosines of q from data:
///
///   * contact_jacobians(data, q): the Jacobians of all contacts stacked
///     into data.J_all (row block k = contact k), kept for q like D: the
///     constrained dynamics and the impact map at the same q reuse them;
///   * contact_jacobian(data, q, k): J_k = ∂p_k/∂q (3 x nq), the rows of
///     data.J_all;
///   * contact_position(data, q, k): p_k(q), world axes;
///   * contact_jdot_qd(data, q, q̇, k): J̇_k q̇, the velocity-product term of
///     the contact acceleration J_k q̈ + J̇_k q̇.
///
/// A contact index outside [0, n_contacts) is a programming error:
/// std::out_of_range.

#include <stdexcept>
#include <string>

#include "tripodyn/contacts.hpp"
#include "tripodyn/data.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

namespace detail {
template <GeneratedModel M>
void check_contact_index(int k) {
  if (k < 0 || k >= M::n_contacts)
    throw std::out_of_range("contact index " + std::to_string(k) + " out of range for model " + std::string(M::name));
}
}  // namespace detail

/// The Jacobians of all contacts at q into data.J_all.
template <GeneratedModel M>
const StackedJacobian<M>& contact_jacobians(Data<M>& data, const Vector<M>& q) {
  compute_contact_jacobians(data, q);
  return data.J_all;
}

/// J_k at q (from data.J_all, computed if data does not hold it for q).
template <GeneratedModel M>
ContactJacobian<M> contact_jacobian(Data<M>& data, const Vector<M>& q, int k) {
  detail::check_contact_index<M>(k);
  compute_contact_jacobians(data, q);
  return data.J_all.template middleRows<3>(3 * k);
}

/// p_k(q), world axes.
template <GeneratedModel M>
Vector3 contact_position(Data<M>& data, const Vector<M>& q, int k) {
  detail::check_contact_index<M>(k);
  compute_trig(data, q);
  Vector3 p;
  M::contact_position(k, data.trig, q.data(), data.constants(), p.data());
  return p;
}

/// J̇_k q̇ at (q, q̇), world axes.
template <GeneratedModel M>
Vector3 contact_jdot_qd(Data<M>& data, const Vector<M>& q, const Vector<M>& qd, int k) {
  detail::check_contact_index<M>(k);
  compute_trig(data, q);
  Vector3 a;
  M::contact_jdot_qd(k, data.trig, q.data(), qd.data(), data.constants(), a.data());
  return a;
}

}  // namespace tripodyn
