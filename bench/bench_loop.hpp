#pragma once
// The timed loop every benchmark on a static workspace shares: Call(w) again
// and again; each call leaves its results in the workspace, which
// ClobberMemory makes observable.

#include <benchmark/benchmark.h>

#include "bench_workspace.hpp"

namespace tripodyn::bench {

template <auto Call, class W>
void time_calls(benchmark::State& st, W& w) {
  for (auto _ : st) {
    Call(w);
    benchmark::DoNotOptimize(&w);
    benchmark::ClobberMemory();
  }
}

/// A step on bench_workspace.hpp's workspace of M.
template <class M, void (*Step)(Workspace<M>&)>
void timed_steps(benchmark::State& st) {
  time_calls<Step>(st, workspace<M>());
}

/// An emitted function of Emitted<M>, with the workspace's precomputed trig.
template <class M, void (*F)(Workspace<M>&, const typename M::Trig&)>
void with_precomputed_trig(Workspace<M>& w) {
  F(w, w.trig);
}

}  // namespace tripodyn::bench
