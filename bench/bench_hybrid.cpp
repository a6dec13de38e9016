// The hybrid simulator (runtime hybrid/simulate_hybrid.hpp): one drop-and-land
// of tripod15 — flat from 5 cm in the posture of thesis Fig. 4.1 (hip pitch
// π/6, knee π/3 on every leg), a flight of 0.101 s, the touchdown of all three
// feet located on the dense output, the impact (e = 0) and 0.2 s of three-leg
// stance under a PD controller holding the posture: about 0.3 s of robot time.

#include <benchmark/benchmark.h>

#include <cmath>

#include "tripod15.hpp"
#include "tripodyn/tripodyn.hpp"

namespace {

using T15 = tripodyn::models::tripod15;
using tripodyn::Mode;
using tripodyn::Vector;

Vector<T15> posture(double z) {
  Vector<T15> q = Vector<T15>::Zero();
  q(2) = z;
  for (int leg = 0; leg < 3; ++leg) {
    q(7 + 3 * leg) = M_PI / 6;
    q(8 + 3 * leg) = M_PI / 3;
  }
  return q;
}

struct HoldPosture {
  Vector<T15> q_ref = posture(0.6);
  Vector<T15> operator()(double, const Vector<T15>& q, const Vector<T15>& qd, Mode<T15>) const {
    Vector<T15> tau = -400.0 * (q - q_ref) - 20.0 * qd;
    tau.head<6>().setZero();
    return tau;
  }
};

void BM_hybrid_tripod15_drop_and_land(benchmark::State& state) {
  tripodyn::Data<T15> data;
  const Vector<T15> q0 = posture(0.65);  // feet 0.6 m below the platform: 5 cm above the ground
  std::size_t steps = 0, evaluations = 0, events = 0;
  for (auto _ : state) {
    const auto r = tripodyn::simulate_hybrid(data, q0, Vector<T15>::Zero(), Mode<T15>{}, HoldPosture{}, 0.0, 0.3);
    if (!r.ok()) state.SkipWithError(r.what());
    steps = r.steps;
    evaluations = r.rhs_evaluations + r.guard_evaluations;
    events = r.events.size();
    benchmark::DoNotOptimize(r.q.data());
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["dynamics_evaluations"] = static_cast<double>(evaluations);
  state.counters["events"] = static_cast<double>(events);
}
BENCHMARK(BM_hybrid_tripod15_drop_and_land)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
