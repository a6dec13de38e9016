// Code placement: the same hot calls in builds that differ only in an
// unrelated function of TRIPODYN_PLACEMENT_PAD bytes, which moves every
// function after it (this file's and the model libraries', linked after it)
// by that many bytes. Where a call's time depends on its code's address,
// the builds disagree; docs/performance.md gives the numbers.

#include <benchmark/benchmark.h>

#include "bench_loop.hpp"
#include "bench_workspace.hpp"
#include "leg3.hpp"
#include "tripod15.hpp"

#ifndef TRIPODYN_PLACEMENT_PAD
#define TRIPODYN_PLACEMENT_PAD 0
#endif
#define TRIPODYN_STRINGIZE_(x) #x
#define TRIPODYN_STRINGIZE(x) TRIPODYN_STRINGIZE_(x)

// Never called; kept by `used`.
[[gnu::used, gnu::noinline]] void unrelated_function() { asm volatile(".skip " TRIPODYN_STRINGIZE(TRIPODYN_PLACEMENT_PAD) ", 0x90"); }

namespace {

using namespace tripodyn;

template <class M>
void inverse_dynamics_with_trig(benchmark::State& st) {
  auto& w = bench::workspace<M>();
  for (auto _ : st) {
    M::trig(w.q.data(), w.trig_out);
    M::inverse_dynamics(w.trig_out, w.q.data(), w.qd.data(), w.qdd.data(), w.params, w.out);
    benchmark::DoNotOptimize(w.out);
    benchmark::ClobberMemory();
  }
}

template <class M>
void mass_matrix(benchmark::State& st) {
  auto& w = bench::workspace<M>();
  for (auto _ : st) {
    M::mass_matrix_lower(w.trig, w.q.data(), w.params, w.out);
    benchmark::DoNotOptimize(w.out);
    benchmark::ClobberMemory();
  }
}

BENCHMARK(inverse_dynamics_with_trig<models::tripod15>)->Name("tripod15/inverse_dynamics+trig");
BENCHMARK(inverse_dynamics_with_trig<models::leg3>)->Name("leg3/inverse_dynamics+trig");
BENCHMARK(mass_matrix<models::tripod15>)->Name("tripod15/mass_matrix_lower");
BENCHMARK(bench::timed_steps<models::tripod15, bench::runtime_forward_dynamics<models::tripod15>>)
    ->Name("tripod15/forward_dynamics+trig");

}  // namespace
