#pragma once
/// @file model_concept.hpp
/// The compile-time interface every generated model satisfies
/// (see docs/generated-code.md). Runtime algorithms take a model as a
/// template parameter constrained by GeneratedModel: no virtual call and no
/// allocation in the hot path.
///
/// These statics (`M::inverse_dynamics(trig, q, q̇, q̈, k, τ)`, ...) are the
/// low level: raw arrays, and a Trig that the caller must keep in step with
/// q (nothing checks it). The algorithms of tripodyn.hpp
/// (`inverse_dynamics(data, q, q̇, q̈)`, ...) call them with the sines and
/// cosines Data<M> keeps for q, bit for bit the same results.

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

/// A generated model that also emits the derivatives of its dynamics
/// (tripodyn-gen emits them for every bundled model; hand-written test
/// models may not): ∂τ/∂q and ∂τ/∂q̇ of inverse dynamics, ∂g/∂q.
template <class M>
concept DifferentiableModel = GeneratedModel<M> && requires(const typename M::Trig& t, const double* x,
                                                            const typename M::Constants& k, double* out) {
  M::inverse_dynamics_derivatives(t, x, x, x, k, out, out);
  M::gravity_derivative(t, x, k, out);
};

/// A model that emits its own mass-matrix factorisation (tripodyn-gen does,
/// for every model with a mass matrix; hand-written test models may not):
/// M::mass_matrix_factorize(trig, q, k, tolerance, reference, factor) returns
/// -1 or the coordinate of the first singular pivot, M::mass_matrix_solve
/// solves with it, M::mass_matrix_half_solve and M::mass_matrix_finish_solve
/// are the solve's two halves and M::mass_matrix_inverse_pivots the 1 / d_k
/// between them (mass_matrix_factorization.hpp).
template <class M>
concept EmitsMassMatrixFactorization =
    requires(const typename M::Trig& t, const double* x, const typename M::Constants& k, typename M::MassMatrixFactor& f,
             const typename M::MassMatrixFactor& cf, double* out) {
      { M::mass_matrix_factorize(t, x, k, 1.0, x, f) } -> std::same_as<int>;
      M::mass_matrix_solve(cf, out);
      M::mass_matrix_half_solve(cf, out);
      M::mass_matrix_finish_solve(cf, out);
      M::mass_matrix_inverse_pivots(cf, out);
    };

}  // namespace tripodyn
