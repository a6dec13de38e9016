// What several states in the lanes of one call cost against one state a call:
// the emitted bodies of inverse dynamics, the mass matrix and ∂τ/∂q, ∂τ/∂q̇,
// as the generator's templates over the number type (<model>_templated.hpp,
// tripodyn-gen --templated), run on double and on a GCC vector of four
// doubles, both compiled for AVX2.
//
// Why: the evidence for emitting a tripod's legs as the lanes of one vector
// (docs/legs-as-lanes.md). If four lanes cost about what one
// double costs, code that computes the three legs once, in lanes, does the
// legs' work for the price of one leg. Not an API: the generated code has no
// batched functions.
//
// Beside it, tripod15's emitted functions three ways: as generated (the
// dynamics with the legs in lanes), tripod15_plain (tripodyn-gen --no-lanes:
// every leg in plain double) and monopod9 (bench/monopod9.yaml: tripod15 with
// legs B and C taken out), the cost of the base and one leg.

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>

#include "bench_loop.hpp"
#include "leg3_templated.hpp"
#include "tripod12_templated.hpp"
#include "monopod9.hpp"
#include "tripod15.hpp"
#include "tripod15_plain.hpp"

namespace templated = tripodyn::models::templated;

namespace {

using Lanes = double __attribute__((vector_size(32)));  // four doubles, one AVX2 register
constexpr int kLanes = 4;

/// Inputs and outputs of one call on the number type T, static and aligned
/// like bench_workspace.hpp's (nothing on the loop's stack).
template <class C, class T>
struct alignas(64) LaneWorkspace {
  static constexpr int nq = C::Model::nq;
  alignas(64) std::array<T, nq> q, qd, qdd, tau;
  alignas(64) std::array<T, nq * nq> a, b;
  typename C::template TrigOf<T> t;
  typename C::Constants k = C::Model::constants(typename C::Params{});
};

/// The states of the lanes: lane l of coordinate i at 0.1 i + 0.05 l (qd, qdd alike).
template <class C, class T>
LaneWorkspace<C, T>& lane_workspace() {
  static LaneWorkspace<C, T>* w = [] {
    static LaneWorkspace<C, T> block;
    auto set = [](T& x, auto value_of_lane) {
      if constexpr (std::is_same_v<T, double>) {
        x = value_of_lane(0);
      } else {
        for (int l = 0; l < kLanes; ++l) x[l] = value_of_lane(l);
      }
    };
    for (int i = 0; i < block.nq; ++i) {
      set(block.q[i], [i](int l) { return 0.1 * i + 0.05 * l; });
      set(block.qd[i], [i](int l) { return 0.3 - 0.02 * i + 0.01 * l; });
      set(block.qdd[i], [i](int l) { return -0.2 + 0.03 * i - 0.01 * l; });
    }
    for (std::size_t j = 0; j < block.t.s.size(); ++j) {  // any angles do for timing
      set(block.t.s[j], [j](int l) { return std::sin(0.2 * static_cast<double>(j) + 0.05 * l); });
      set(block.t.c[j], [j](int l) { return std::cos(0.2 * static_cast<double>(j) + 0.05 * l); });
    }
    return &block;
  }();
  return *w;
}

// One function per body and type, compiled for AVX2 with the template body
// inlined into it (flatten): without it the body is a function of its own,
// compiled for the baseline, where the vector type is two SSE2 registers
// (tripod15's inverse dynamics on four lanes then took 443 ns, not 140).
template <class C, class T>
[[gnu::target("avx2"), gnu::flatten, gnu::noinline]] void inverse_dynamics(LaneWorkspace<C, T>& w) {
  C::template inverse_dynamics<T>(w.t, w.q.data(), w.qd.data(), w.qdd.data(), w.k, w.tau.data());
}
template <class C, class T>
[[gnu::target("avx2"), gnu::flatten, gnu::noinline]] void mass_matrix(LaneWorkspace<C, T>& w) {
  C::template mass_matrix<T>(w.t, w.q.data(), w.k, w.a.data());
}
template <class C, class T>
[[gnu::target("avx2"), gnu::flatten, gnu::noinline]] void derivatives(LaneWorkspace<C, T>& w) {
  C::template inverse_dynamics_derivatives<T>(w.t, w.q.data(), w.qd.data(), w.qdd.data(), w.k, w.a.data(),
                                              w.b.data());
}

/// The call's time, and per state in the counter ns_per_state, so that the
/// one-state and four-lane rows compare directly.
template <class C, class T, void (*Call)(LaneWorkspace<C, T>&)>
void states_per_call(benchmark::State& st) {
  if (!__builtin_cpu_supports("avx2")) {
    st.SkipWithError("needs AVX2");
    return;
  }
  constexpr int states = std::is_same_v<T, double> ? 1 : kLanes;
  tripodyn::bench::time_calls<Call>(st, lane_workspace<C, T>());
  st.counters["ns_per_state"] =
      benchmark::Counter(static_cast<double>(st.iterations()) * states, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

}  // namespace

// The emitted (dispatched) functions, one state a call, with trig precomputed.
#define TRIPODYN_ONE_LEG_BENCHMARK(M, F)                                                                  \
  BENCHMARK(tripodyn::bench::timed_steps<                                                               \
                tripodyn::models::M, tripodyn::bench::with_precomputed_trig<                            \
                                         tripodyn::models::M, tripodyn::bench::Emitted<tripodyn::models::M>::F>>) \
      ->Name(#M "/" #F);
#define TRIPODYN_ONE_LEG_BENCHMARKS(F) \
  TRIPODYN_ONE_LEG_BENCHMARK(tripod15, F) TRIPODYN_ONE_LEG_BENCHMARK(tripod15_plain, F) TRIPODYN_ONE_LEG_BENCHMARK(monopod9, F)
TRIPODYN_ONE_LEG_BENCHMARKS(inverse_dynamics_derivatives)
TRIPODYN_ONE_LEG_BENCHMARKS(inverse_dynamics)
TRIPODYN_ONE_LEG_BENCHMARKS(mass_matrix)
TRIPODYN_ONE_LEG_BENCHMARKS(nonlinear_effects)
// the runtime's forward dynamics over each (trig, D, h, factorisation, solve)
#define TRIPODYN_FORWARD_DYNAMICS_BENCHMARK(M)                                                           \
  BENCHMARK(tripodyn::bench::timed_steps<tripodyn::models::M, tripodyn::bench::runtime_forward_dynamics<tripodyn::models::M>>) \
      ->Name(#M "/forward_dynamics+trig");
TRIPODYN_FORWARD_DYNAMICS_BENCHMARK(tripod15)
TRIPODYN_FORWARD_DYNAMICS_BENCHMARK(tripod15_plain)
TRIPODYN_FORWARD_DYNAMICS_BENCHMARK(monopod9)

#define TRIPODYN_LANE_BENCHMARKS(M, F)                                                                  \
  BENCHMARK(states_per_call<templated::M, double, F<templated::M, double>>)                            \
      ->Name(#M "/" #F "/1 state (double, AVX2)");                                                    \
  BENCHMARK(states_per_call<templated::M, Lanes, F<templated::M, Lanes>>)                              \
      ->Name(#M "/" #F "/4 states (4 lanes, AVX2)");

TRIPODYN_LANE_BENCHMARKS(leg3, inverse_dynamics)
TRIPODYN_LANE_BENCHMARKS(leg3, mass_matrix)
TRIPODYN_LANE_BENCHMARKS(leg3, derivatives)
TRIPODYN_LANE_BENCHMARKS(tripod12, inverse_dynamics)
TRIPODYN_LANE_BENCHMARKS(tripod12, mass_matrix)
TRIPODYN_LANE_BENCHMARKS(tripod12, derivatives)
