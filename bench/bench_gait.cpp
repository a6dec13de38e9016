// The kick-and-swing gait of tripod15 (runtime tripodyn/gait/, docs/gait.md):
// one step of the return map from the fixed point (hold, kick, lift-off,
// swing on the virtual constraint, touchdown, impact: 0.46 s of robot time,
// dopri5 at 1e-10), the whole search for the gait (four warm-up steps, Newton
// with central-difference Jacobians of 30 steps each, the multipliers, the
// measured step), and one step sampled with its feasibility numbers.

#include <benchmark/benchmark.h>

#include "tripod15.hpp"
#include "tripodyn/gait/gait_feasibility.hpp"
#include "tripodyn/gait/gait_fixed_point.hpp"

namespace {

using T15 = tripodyn::models::tripod15;
using namespace tripodyn::gait;

const SectionCoordinates& fixed_point() {
  static const SectionCoordinates s(find_gait_fixed_point<T15>().newton.x);
  return s;
}

void BM_gait_step(benchmark::State& state) {
  const SectionCoordinates s = fixed_point();
  for (auto _ : state) {
    const GaitStep st = gait_step<T15>(s);
    if (!st.ok) state.SkipWithError(st.reason);
    benchmark::DoNotOptimize(st.next.data());
  }
}
BENCHMARK(BM_gait_step)->Unit(benchmark::kMillisecond);

void BM_gait_find_fixed_point(benchmark::State& state) {
  int newton = 0;
  for (auto _ : state) {
    const GaitFixedPoint g = find_gait_fixed_point<T15>();
    if (!g.newton.converged) state.SkipWithError(g.newton.reason);
    newton = g.newton.iterations;
    benchmark::DoNotOptimize(g.newton.x.data());
  }
  state.counters["newton_steps"] = newton;
}
BENCHMARK(BM_gait_find_fixed_point)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_gait_orbit_feasibility(benchmark::State& state) {
  const SectionCoordinates s = fixed_point();
  for (auto _ : state) {
    const GaitOrbit<T15> orbit = gait_orbit<T15>(s);
    if (!orbit.ok) state.SkipWithError(orbit.reason);
    const GaitFeasibility<T15> f = gait_feasibility<T15>(orbit);
    benchmark::DoNotOptimize(f.max_joint_torque);
  }
}
BENCHMARK(BM_gait_orbit_feasibility)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
