#pragma once
// Every output of a generated model at one state, flattened in a fixed
// order (D, D's lower triangle, D^-1 b by the model's factorisation, C, C q̇, g, h, τ, ∂τ/∂q, ∂τ/∂q̇, ∂g/∂q, K, P, then each contact's
// position, Jacobian and J̇ q̇, then every frame's pose), for comparing two builds of the same code.

#include <vector>

namespace tripodyn::test {

template <class M>
std::vector<double> all_outputs(const double* q, const double* qd, const double* qdd) {
  constexpr int n = M::nq;
  typename M::Trig t;
  M::trig(q, t);
  const typename M::Constants k = M::constants(typename M::Params{});
  std::vector<double> out;
  auto add = [&out](int size, auto&& fill) {
    std::vector<double> part(static_cast<std::size_t>(size));
    fill(part.data());
    out.insert(out.end(), part.begin(), part.end());
  };
  add(n * n, [&](double* o) { M::mass_matrix(t, q, k, o); });
  add(n * n, [&](double* o) { M::mass_matrix_lower(t, q, k, o); });  // zeros above the diagonal (not written)
  add(n, [&](double* o) {  // D^-1 (1, 2, ..., nq)
    typename M::MassMatrixFactor f;
    M::mass_matrix_factorize(t, q, k, 1e-12, nullptr, f);
    for (int i = 0; i < n; ++i) o[i] = 1.0 + i;
    M::mass_matrix_solve(f, o);
  });
  add(n * n, [&](double* o) { M::coriolis_matrix(t, q, qd, k, o); });
  add(n, [&](double* o) { M::coriolis_vector(t, q, qd, k, o); });
  add(n, [&](double* o) { M::gravity(t, q, k, o); });
  add(n, [&](double* o) { M::nonlinear_effects(t, q, qd, k, o); });
  add(n, [&](double* o) { M::inverse_dynamics(t, q, qd, qdd, k, o); });
  add(2 * n * n, [&](double* o) { M::inverse_dynamics_derivatives(t, q, qd, qdd, k, o, o + n * n); });
  add(n * n, [&](double* o) { M::gravity_derivative(t, q, k, o); });
  out.push_back(M::kinetic_energy(t, q, qd, k));
  out.push_back(M::potential_energy(t, q, k));
  for (int c = 0; c < M::n_contacts; ++c) {
    add(3, [&](double* o) { M::contact_position(c, t, q, k, o); });
    add(3 * n, [&](double* o) { M::contact_jacobian(c, t, q, k, o); });
    add(3, [&](double* o) { M::contact_jdot_qd(c, t, q, qd, k, o); });
  }
  add(12 * M::n_frames, [&](double* o) { M::frame_transforms(t, q, k, o); });
  return out;
}

}  // namespace tripodyn::test
