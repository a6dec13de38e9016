// ns per call of the emitted functions and of the runtime algorithms built
// on them, beside Orocos KDL on the same robots (names "<model>/<quantity>/<impl>";
// "+trig": the sines and cosines of q are computed inside the timed call, as
// KDL does, so those rows compare like with like).

#include <benchmark/benchmark.h>

#include "bench_loop.hpp"
#include "bench_workspace.hpp"
#include "kdl_peer.hpp"
#include "leg3.hpp"
#include "tripod12.hpp"
#include "tripod15.hpp"
#include "tripodyn/contacts.hpp"
#include "tripodyn/forward_dynamics.hpp"
#include "tripodyn/impact.hpp"

namespace {

using namespace tripodyn;

using bench::Emitted;
using bench::Workspace;
using bench::workspace;

// ---- emitted ------------------------------------------------------------
// Every emitted function gets the same loop, twice: with the sines and
// cosines precomputed (a caller that evaluates several functions at one q
// computes them once) and with M::trig in the timed call ("+trig").
// Inputs and outputs live in the static aligned workspace, not on this stack.
template <class M, int F, bool with_trig>
void emitted(benchmark::State& st) {
  auto& w = workspace<M>();
  for (auto _ : st) {
    if constexpr (with_trig) {
      M::trig(w.q.data(), w.trig_out);
      Emitted<M>::all[F].fn(w, w.trig_out);
    } else {
      Emitted<M>::all[F].fn(w, w.trig);
    }
    benchmark::DoNotOptimize(w.out);
    benchmark::ClobberMemory();
  }
}
// The runtime's algorithms (bench_workspace.hpp), one loop for all (bench_loop.hpp).
using bench::timed_steps;
template <class M>
void contact_jacobians(benchmark::State& st) {
  auto& w = workspace<M>();
  for (auto _ : st) {
    M::trig(w.q.data(), w.trig_out);
    for (int k = 0; k < M::n_contacts; ++k) {
      M::contact_jacobian(k, w.trig_out, w.q.data(), w.params, w.out);
      benchmark::DoNotOptimize(w.out);
    }
    benchmark::ClobberMemory();
  }
}
template <class M>
void impact_map(benchmark::State& st) {
  auto& w = workspace<M>();
  static Data<M> data;
  const auto S = ContactSet<M>::all();
  for (auto _ : st) {
    data.invalidate();  // every call computes D, its factorisation and the Jacobians afresh
    tripodyn::impact_map<M>(data, w.q, w.qd, S, 0.0);
    benchmark::DoNotOptimize(data.qd_plus.data());
    benchmark::ClobberMemory();
  }
}

template <class M>
void trig(benchmark::State& st) {
  auto& w = workspace<M>();
  for (auto _ : st) {
    M::trig(w.q.data(), w.trig_out);
    benchmark::DoNotOptimize(&w.trig_out);
    benchmark::ClobberMemory();
  }
}

// ---- KDL ----------------------------------------------------------------
template <class M, class Peer>
Peer make_peer() {
  if constexpr (std::is_same_v<M, models::leg3>) {
    return Peer();
  } else if constexpr (std::is_same_v<M, models::tripod15>) {
    return kdl_peer::TreePeer::tripod15();
  } else {
    return kdl_peer::TreePeer::tripod12();
  }
}
// One loop for every KDL quantity, as for the emitted ones.
template <class M, class Peer, class Out, class Call>
void kdl_loop(benchmark::State& st, Call call) {
  const auto& in = workspace<M>();
  Peer peer = make_peer<M, Peer>();
  Out out;
  for (auto _ : st) {
    call(peer, in, out.data());
    benchmark::DoNotOptimize(out.data());
  }
}
template <class M, class Peer>
void kdl_mass_matrix(benchmark::State& st) {
  kdl_loop<M, Peer, Matrix<M>>(st, [](Peer& k, const Workspace<M>& in, double* D) { k.mass_matrix(in.q.data(), D); });
}
template <class M, class Peer>
void kdl_coriolis_vector(benchmark::State& st) {
  kdl_loop<M, Peer, Vector<M>>(st, [](Peer& k, const Workspace<M>& in, double* out) {
    k.coriolis_vector(in.q.data(), in.qd.data(), out);
  });
}
template <class M, class Peer>
void kdl_gravity(benchmark::State& st) {
  kdl_loop<M, Peer, Vector<M>>(st, [](Peer& k, const Workspace<M>& in, double* out) { k.gravity(in.q.data(), out); });
}
template <class M, class Peer>
void kdl_inverse_dynamics(benchmark::State& st) {
  kdl_loop<M, Peer, Vector<M>>(st, [](Peer& k, const Workspace<M>& in, double* out) {
    k.inverse_dynamics(in.q.data(), in.qd.data(), in.qdd.data(), out);
  });
}
template <class M, class Peer>
void kdl_forward_dynamics(benchmark::State& st) {
  kdl_loop<M, Peer, Vector<M>>(st, [](Peer& k, const Workspace<M>& in, double* out) {
    k.forward_dynamics(in.q.data(), in.qd.data(), in.tau.data(), out);
  });
}

// Emitted<M>::all order: mass_matrix, coriolis_vector, gravity, nonlinear_effects,
// inverse_dynamics, inverse_dynamics_derivatives, gravity_derivative, mass_matrix_lower,
// mass_matrix_factorize, mass_matrix_solve
#define TRIPODYN_BENCH_EMITTED(M, label, F, quantity)                                 \
  BENCHMARK(emitted<models::M, F, false>)->Name(label "/" quantity "/emitted");        \
  BENCHMARK(emitted<models::M, F, true>)->Name(label "/" quantity "+trig/emitted");

#define TRIPODYN_BENCH_MODEL(M, label, Peer)                                                          \
  BENCHMARK(trig<models::M>)->Name(label "/trig (sin, cos of q)/emitted");                             \
  TRIPODYN_BENCH_EMITTED(M, label, 0, "mass_matrix")                                                  \
  TRIPODYN_BENCH_EMITTED(M, label, 1, "coriolis_vector")                                              \
  TRIPODYN_BENCH_EMITTED(M, label, 2, "gravity")                                                      \
  TRIPODYN_BENCH_EMITTED(M, label, 3, "nonlinear_effects")                                            \
  TRIPODYN_BENCH_EMITTED(M, label, 4, "inverse_dynamics")                                             \
  TRIPODYN_BENCH_EMITTED(M, label, 5, "inverse_dynamics_derivatives")                                 \
  TRIPODYN_BENCH_EMITTED(M, label, 6, "gravity_derivative")                                           \
  TRIPODYN_BENCH_EMITTED(M, label, 7, "mass_matrix_lower")                                            \
  TRIPODYN_BENCH_EMITTED(M, label, 8, "mass_matrix_factorize")                                        \
  BENCHMARK(timed_steps<models::M, bench::runtime_linearized_forward_dynamics<models::M>>)                \
      ->Name(label "/linearized_forward_dynamics+trig/emitted");                                      \
  BENCHMARK(timed_steps<models::M, bench::runtime_forward_dynamics<models::M>>)                           \
      ->Name(label "/forward_dynamics+trig/emitted");                                                 \
  BENCHMARK(timed_steps<models::M, bench::runtime_factorization<models::M>>)->Name(label "/ltdl_factorization/emitted"); \
  BENCHMARK(timed_steps<models::M, bench::runtime_solve<models::M>>)->Name(label "/ltdl_solve/emitted");   \
  BENCHMARK(contact_jacobians<models::M>)->Name(label "/contact_jacobians+trig/emitted");              \
  BENCHMARK(impact_map<models::M>)->Name(label "/impact_map_all_feet+trig/emitted");                   \
  BENCHMARK(kdl_mass_matrix<models::M, Peer>)->Name(label "/mass_matrix+trig/kdl");                    \
  BENCHMARK(kdl_coriolis_vector<models::M, Peer>)->Name(label "/coriolis_vector+trig/kdl");            \
  BENCHMARK(kdl_gravity<models::M, Peer>)->Name(label "/gravity+trig/kdl");                            \
  BENCHMARK(kdl_inverse_dynamics<models::M, Peer>)->Name(label "/inverse_dynamics+trig/kdl");          \
  BENCHMARK(kdl_forward_dynamics<models::M, Peer>)->Name(label "/forward_dynamics+trig/kdl");

TRIPODYN_BENCH_MODEL(leg3, "leg3", kdl_peer::Leg3Peer)
TRIPODYN_BENCH_MODEL(tripod15, "tripod15", kdl_peer::TreePeer)
TRIPODYN_BENCH_MODEL(tripod12, "tripod12", kdl_peer::TreePeer)

}  // namespace
