#pragma once
// The timed loop every workspace benchmark shares: Step(w) again and again on
// the static workspace (bench_workspace.hpp); each step leaves its results
// there, which ClobberMemory makes observable.

#include <benchmark/benchmark.h>

#include "bench_workspace.hpp"

namespace tripodyn::bench {

template <class M, void (*Step)(Workspace<M>&)>
void timed_steps(benchmark::State& st) {
  auto& w = workspace<M>();
  for (auto _ : st) {
    Step(w);
    benchmark::DoNotOptimize(&w);
    benchmark::ClobberMemory();
  }
}

}  // namespace tripodyn::bench
