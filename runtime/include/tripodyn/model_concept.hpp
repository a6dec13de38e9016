#pragma once
/// @file model_concept.hpp
/// The compile-time interface every generated model satisfies
/// (see docs/generated-code.md). Runtime algorithms take a model as a
/// template parameter constrained by GeneratedModel: no virtual call and no
/// allocation in the hot path.

#include <concepts>

namespace tripodyn {

template <class M>
concept GeneratedModel = requires(const typename M::Trig& t, typename M::Trig& tw, const double* x,
                                  const typename M::Params& p, double* out, int k) {
  { M::nq } -> std::convertible_to<int>;
  { M::n_trig } -> std::convertible_to<int>;
  { M::n_contacts } -> std::convertible_to<int>;
  { M::n_params } -> std::convertible_to<int>;
  { M::name } -> std::convertible_to<const char*>;
  M::coordinate_names;
  M::contact_names;
  M::param_names;
  M::param_members;
  M::parent;
  { M::has_tree_parents } -> std::convertible_to<bool>;
  M::trig(x, tw);
  M::mass_matrix(t, x, p, out);
  M::coriolis_matrix(t, x, x, p, out);
  M::coriolis_vector(t, x, x, p, out);
  M::gravity(t, x, p, out);
  M::nonlinear_effects(t, x, x, p, out);
  M::inverse_dynamics(t, x, x, x, p, out);
  { M::kinetic_energy(t, x, x, p) } -> std::convertible_to<double>;
  { M::potential_energy(t, x, p) } -> std::convertible_to<double>;
  M::contact_position(k, t, x, p, out);
  M::contact_jacobian(k, t, x, p, out);
  M::contact_jdot_qd(k, t, x, x, p, out);
};

}  // namespace tripodyn
