#pragma once
/// @file model_concept.hpp
/// The compile-time interface every generated model satisfies
/// (see docs/generated-code.md). Runtime algorithms take a model as a
/// template parameter constrained by GeneratedModel: no virtual call and no
/// allocation in the hot path.

#include <concepts>
#include <utility>

namespace tripodyn {

template <class M>
concept GeneratedModel = requires(const typename M::Trig& t, typename M::Trig& tw, const double* x,
                                  const typename M::Constants& k, double* out, int i) {
  { M::nq } -> std::convertible_to<int>;
  { M::n_trig } -> std::convertible_to<int>;
  { M::n_contacts } -> std::convertible_to<int>;
  { M::n_params } -> std::convertible_to<int>;
  { M::name } -> std::convertible_to<const char*>;
  M::coordinate_names;
  M::contact_names;
  M::pinned_contacts;  ///< feet always on the ground that are not contacts (tripod12's root foot)
  M::param_names;
  M::param_members;
  M::parent;
  { M::has_tree_parents } -> std::convertible_to<bool>;
  M::trig(x, tw);
  { M::constants(std::declval<const typename M::Params&>()) } -> std::same_as<typename M::Constants>;
  M::mass_matrix(t, x, k, out);
  M::coriolis_matrix(t, x, x, k, out);
  M::coriolis_vector(t, x, x, k, out);
  M::gravity(t, x, k, out);
  M::nonlinear_effects(t, x, x, k, out);
  M::inverse_dynamics(t, x, x, x, k, out);
  { M::kinetic_energy(t, x, x, k) } -> std::convertible_to<double>;
  { M::potential_energy(t, x, k) } -> std::convertible_to<double>;
  M::contact_position(i, t, x, k, out);
  M::contact_jacobian(i, t, x, k, out);
  M::contact_jdot_qd(i, t, x, x, k, out);
};

}  // namespace tripodyn
