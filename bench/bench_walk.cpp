// tripodyn walk's loop (runtime gait/walk.hpp): kick-and-swing steps of
// tripod15 one after the other in the hybrid simulator (dopri5, tolerances
// 1e-10), from the gait's section state, every output sample's q̈ and λ
// computed as `tripodyn walk` writes them (dt 5 ms) but nothing written.
// One step, and 1 000 steps (about 455 s of robot time).

#include <benchmark/benchmark.h>

#include "tripod15_gait.hpp"

namespace {

using W = tripodyn::models::tripod15;
using WVec = tripodyn::Vector<W>;

/// The start: the gait's section state after a few steps from the stance posture at rest (no Newton here).
void gait_start(WVec& q, WVec& qd) {
  q = tripodyn::gait::posture<W>(W::Params{});
  qd = WVec::Zero();
  const tripodyn::gait::WalkOptions<W> opt;
  const auto r = tripodyn::gait::walk<W>(
      q, qd, 30, opt, [](const auto&) {}, [](const auto&) { return true; }, [](int, const auto&) {});
  q = r.q;
  qd = r.qd;
}

void walk_steps(benchmark::State& state) {
  WVec q0, qd0;
  gait_start(q0, qd0);
  const int steps = static_cast<int>(state.range(0));
  const tripodyn::gait::WalkOptions<W> opt;
  std::size_t samples = 0;
  int walked = 0;
  for (auto _ : state) {
    samples = 0;
    const auto r = tripodyn::gait::walk<W>(
        q0, qd0, steps, opt, [](const auto&) {},
        [&](const tripodyn::gait::WalkSample<W>& s) { return benchmark::DoNotOptimize(s.qdd.data()), ++samples, true; },
        [](int, const auto&) {});
    if (!r.walked()) state.SkipWithError(r.reason.c_str());
    walked = r.steps_walked;
  }
  state.counters["steps_walked"] = walked;
  state.counters["samples"] = static_cast<double>(samples);
}
BENCHMARK(walk_steps)->Name("tripod15/walk/1_step")->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(walk_steps)->Name("tripod15/walk/1000_steps")->Arg(1000)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
