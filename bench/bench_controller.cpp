// One control step of examples/controller's computed-torque swing
// controller for leg3 (IK, J, Jdot qd, D, C qd + g, two 3x3 solves), the
// plant's simulation not included; and tripod15's gravity compensation on
// three feet (an 15 x 18 complete orthogonal decomposition: not a 1 kHz step).

#include <benchmark/benchmark.h>

#include "swing_simulation.hpp"
#include "tripod_gravity_compensation.hpp"

namespace {

using namespace tripodyn::examples;

void swing_leg_control_step(benchmark::State& st) {
  SwingLegController controller(tripodyn::models::leg3::Params{});
  const SwingTrajectory path = example_path();
  const auto start = controller.reference(path.at(0.1));
  const tripodyn::Vector<tripodyn::models::leg3> q = start.q, qd = start.qd;
  double t = 0;
  for (auto _ : st) {
    t = t >= path.duration ? 0.0 : t + 1e-3;  // a new foot sample, so a new IK, every step
    const auto tau = controller.torque(q, qd, path.at(t));
    benchmark::DoNotOptimize(tau.data());
  }
}
BENCHMARK(swing_leg_control_step)->Name("leg3/swing_control_step/emitted");

void tripod15_gravity_compensation(benchmark::State& st) {
  bool ok = false;
  const TripodVector q = example_stance(ok);
  tripodyn::Data<Tripod> data;
  for (auto _ : st) {
    data.invalidate();  // as at a new pose
    const GravityCompensation gc = gravity_compensation(data, q);
    benchmark::DoNotOptimize(gc.tau.data());
  }
}
BENCHMARK(tripod15_gravity_compensation)->Name("tripod15/gravity_compensation_3_feet/emitted");

}  // namespace
