#pragma once
// Inputs and outputs of the measured calls, in one static, cache-line-aligned
// block per model: never on the benchmark loop's stack, where a different
// frame layout alone moved tripod15's mass matrix from 141 to 382 ns.
// Shared by the timing benchmarks and the callgrind driver so both measure
// the same layout.

#include <random>
#include <type_traits>

#include "tripod12.hpp"
#include "tripodyn/forward_dynamics.hpp"
#include "tripodyn/linearization.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn::bench {

template <class M>
struct alignas(64) Workspace {
  alignas(64) Vector<M> q, qd, qdd, tau;
  alignas(64) typename M::Trig trig;           ///< sin/cos of q, for the "without trig" calls
  alignas(64) typename M::Trig trig_out;       ///< written by the "with trig" calls
  alignas(64) double out[M::nq * M::nq * 2];   ///< the output of any call (room for two nq x nq)
  alignas(64) typename M::Constants params = M::constants(typename M::Params{});  ///< once per parameter set
  alignas(64) Data<M> fd;  ///< the runtime's workspace (default parameters)
  alignas(64) LinearizationData<M> linearization;
  alignas(64) Matrix<M> D;                        ///< D(q)
  alignas(64) MassMatrixFactorization<M> factor;  ///< its factorisation, for the solve alone
  alignas(64) typename M::MassMatrixFactor emitted_factor;  ///< M::mass_matrix_factorize's, for M::mass_matrix_solve alone
  FactorizationInfo factor_info;
};

/// The block of model M, filled once from a fixed seed: q, qd, qdd, tau
/// uniform in [-0.8, 0.8] (tripod12 away from its foot-angle singularity).
template <class M>
Workspace<M>& workspace() {
  static Workspace<M>* w = [] {
    static Workspace<M> block;
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(-0.8, 0.8);
    for (int i = 0; i < M::nq; ++i) {
      block.q[i] = u(rng);
      block.qd[i] = u(rng);
      block.qdd[i] = u(rng);
      block.tau[i] = u(rng);
    }
    if constexpr (std::is_same_v<M, models::tripod12>) block.q[1] = 0.7;
    M::trig(block.q.data(), block.trig);
    M::mass_matrix(block.trig, block.q.data(), block.params, block.D.data());
    block.factor_info = block.factor.factorize(block.trig, block.q, block.params);
    M::mass_matrix_factorize(block.trig, block.q.data(), block.params, 1e-12, nullptr, block.emitted_factor);
    return &block;
  }();
  return *w;
}

/// The emitted functions measured, each called on the workspace with the
/// sines and cosines `t` (precomputed, or computed in the same call).
template <class M>
struct Emitted {
  using Trig = typename M::Trig;
  using W = Workspace<M>;
  static void mass_matrix(W& w, const Trig& t) { M::mass_matrix(t, w.q.data(), w.params, w.out); }
  static void mass_matrix_lower(W& w, const Trig& t) { M::mass_matrix_lower(t, w.q.data(), w.params, w.out); }
  static void coriolis_vector(W& w, const Trig& t) { M::coriolis_vector(t, w.q.data(), w.qd.data(), w.params, w.out); }
  static void gravity(W& w, const Trig& t) { M::gravity(t, w.q.data(), w.params, w.out); }
  static void nonlinear_effects(W& w, const Trig& t) {
    M::nonlinear_effects(t, w.q.data(), w.qd.data(), w.params, w.out);
  }
  static void inverse_dynamics(W& w, const Trig& t) {
    M::inverse_dynamics(t, w.q.data(), w.qd.data(), w.qdd.data(), w.params, w.out);
  }
  static void inverse_dynamics_derivatives(W& w, const Trig& t) {
    M::inverse_dynamics_derivatives(t, w.q.data(), w.qd.data(), w.qdd.data(), w.params, w.out, w.out + M::nq * M::nq);
  }
  static void gravity_derivative(W& w, const Trig& t) { M::gravity_derivative(t, w.q.data(), w.params, w.out); }
  static void mass_matrix_factorize(W& w, const Trig& t) {
    M::mass_matrix_factorize(t, w.q.data(), w.params, 1e-12, nullptr, w.emitted_factor);
  }
  /// One right-hand side (tau), solved in out.
  static void mass_matrix_solve(W& w, const Trig&) {
    for (int i = 0; i < M::nq; ++i) w.out[i] = w.tau[i];
    M::mass_matrix_solve(w.emitted_factor, w.out);
  }
  using Fn = void (*)(W&, const Trig&);
  struct Entry {
    const char* name;
    Fn fn;
  };
  static constexpr Entry all[] = {{"mass_matrix", mass_matrix},
                                  {"coriolis_vector", coriolis_vector},
                                  {"gravity", gravity},
                                  {"nonlinear_effects", nonlinear_effects},
                                  {"inverse_dynamics", inverse_dynamics},
                                  {"inverse_dynamics_derivatives", inverse_dynamics_derivatives},
                                  {"gravity_derivative", gravity_derivative},
                                  {"mass_matrix_lower", mass_matrix_lower},
                                  {"mass_matrix_factorize", mass_matrix_factorize},
                                  {"mass_matrix_solve", mass_matrix_solve}};
};

/// The runtime's forward dynamics (trig, D and h, factorisation, solve).
template <class M>
void runtime_forward_dynamics(Workspace<M>& w) {
  w.fd.invalidate();  // every call computes D and its factorisation afresh (no reuse at the same q)
  tripodyn::forward_dynamics<M>(w.fd, w.q, w.qd, w.tau);
}

/// Forward dynamics' factorisation step alone (the model's
/// mass_matrix_factorize through MassMatrixFactorization: D's lower
/// triangle and its L^T D L) and the solve of one right-hand side with it.
template <class M>
void runtime_factorization(Workspace<M>& w) {
  w.factor_info = w.factor.factorize(w.trig, w.q, w.params);
}
template <class M>
void runtime_solve(Workspace<M>& w) {
  w.qdd = w.tau;
  w.factor.solve_in_place(w.qdd);
}

/// The runtime's linearised forward dynamics (A, B at a state).
template <class M>
void runtime_linearized_forward_dynamics(Workspace<M>& w) {
  w.fd.invalidate();  // no reuse at the same q
  tripodyn::linearized_forward_dynamics<M>(w.fd, w.q, w.qd, w.tau, w.linearization);
}

}  // namespace tripodyn::bench
