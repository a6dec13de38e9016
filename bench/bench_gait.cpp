// The kick-and-swing gait of tripod15 (runtime tripodyn/gait/, docs/gait.md):
// one step of the return map from the fixed point (hold, kick, lift-off,
// swing on the virtual constraint, touchdown, impact: 0.46 s of robot time,
// dopri5 at 1e-10), DP at the fixed point both ways (the variational
// equations along one step; central differences, 30 steps), the whole search
// for the gait both ways (four warm-up steps, Newton, the multipliers, the
// measured step), one step sampled with its feasibility numbers, and the
// travelling gait (a period-3 orbit, 18 unknowns): its Newton Jacobian and
// its whole search, both ways.

#include <benchmark/benchmark.h>

#include "tripod15_gait.hpp"

namespace {

using T15 = tripodyn::models::tripod15;
using namespace tripodyn::gait;

const SectionCoordinates& fixed_point() {
  static const SectionCoordinates s(find_gait_fixed_point<T15>().newton.x);
  return s;
}

void BM_gait_step(benchmark::State& state) {
  const SectionCoordinates s = fixed_point();
  GaitStep st;
  for (auto _ : state) {
    st = gait_step<T15>(s);
    if (!st.ok) state.SkipWithError(st.reason);
    benchmark::DoNotOptimize(st.next.data());
  }
  state.counters["dopri5_steps"] = static_cast<double>(st.integrator_steps);
  state.counters["rhs_evaluations"] = static_cast<double>(st.rhs_evaluations);
  state.counters["guard_evaluations"] = static_cast<double>(st.guard_evaluations);
}
BENCHMARK(BM_gait_step)->Unit(benchmark::kMillisecond);

void BM_gait_jacobian_variational(benchmark::State& state) {
  const SectionCoordinates s = fixed_point();
  std::size_t evaluations = 0;
  for (auto _ : state) {
    const GaitStepJacobian j = gait_step_jacobian<T15>(s);
    if (!j.ok) state.SkipWithError(j.reason);
    evaluations = j.rhs_evaluations;
    benchmark::DoNotOptimize(j.jacobian.data());
  }
  state.counters["rhs_evaluations"] = static_cast<double>(evaluations);
}
BENCHMARK(BM_gait_jacobian_variational)->Unit(benchmark::kMillisecond);

void BM_gait_jacobian_differences(benchmark::State& state) {
  const Eigen::VectorXd s = fixed_point();
  for (auto _ : state) {
    const auto J = tripodyn::central_difference_jacobian(gait_map<T15>(gait_parameters()), s, 1e-5);
    if (!J) state.SkipWithError("a step near s* fails");
    benchmark::DoNotOptimize(J->data());
  }
}
BENCHMARK(BM_gait_jacobian_differences)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_gait_find_fixed_point(benchmark::State& state) {
  const auto jacobian = state.range(0) == 0 ? GaitJacobian::variational : GaitJacobian::differences;
  int newton = 0;
  for (auto _ : state) {
    const GaitFixedPoint g = find_gait_fixed_point<T15>(gait_parameters(), {}, 4, {}, jacobian);
    if (!g.newton.converged) state.SkipWithError(g.newton.reason);
    newton = g.newton.iterations;
    benchmark::DoNotOptimize(g.newton.x.data());
  }
  state.counters["newton_steps"] = newton;
}
// argument 0: DP from the variational equations, 1: by central differences
BENCHMARK(BM_gait_find_fixed_point)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_travelling_gait_search(benchmark::State& state) {
  TravelOptions opt;
  opt.jacobian = state.range(0) == 0 ? GaitJacobian::variational : GaitJacobian::differences;
  int newton = 0;
  for (auto _ : state) {
    const TravellingGait g = find_travelling_gait<T15>(opt);
    if (!g.newton.converged) state.SkipWithError(g.newton.reason);
    newton = g.newton.iterations;
    benchmark::DoNotOptimize(g.newton.x.data());
  }
  state.counters["newton_steps"] = newton;
}
// argument 0: DF from the steps' variational equations, 1: by central differences (108 steps a Jacobian)
BENCHMARK(BM_travelling_gait_search)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_travelling_gait_jacobian(benchmark::State& state) {
  TravelOptions opt;
  static const TravellingGait g = find_travelling_gait<T15>(opt);
  const Eigen::VectorXd z = g.newton.x;
  const Eigen::Vector2d target = 3.0 * opt.step_length * Eigen::Vector2d(std::cos(opt.direction), std::sin(opt.direction));
  const auto F = travel_equations<T15>(opt.base, target, {});
  for (auto _ : state) {
    const auto J = state.range(0) == 0 ? travel_jacobian<T15>(z, opt.base)
                                       : tripodyn::central_difference_jacobian(F, z, opt.newton.jacobian_step);
    if (!J) state.SkipWithError("a step near z* fails");
    benchmark::DoNotOptimize(J->data());
  }
}
// DF at z* of the travelling gait: argument 0 the chain rule through the variational equations, 1 differences
BENCHMARK(BM_travelling_gait_jacobian)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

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
