// The hybrid simulator (runtime hybrid/simulate_hybrid.hpp): one drop-and-land
// of tripod15 — flat from 5 cm in the posture of thesis Fig. 4.1 (hip pitch
// π/6, knee π/3 on every leg), a flight of 0.101 s, the touchdown of all three
// feet located on the dense output, the impact (e = 0) and 0.2 s of three-leg
// stance under a PD controller holding the posture: about 0.3 s of robot time.
// And one evaluation of the constrained dynamics that every right-hand side of
// a stance takes (trig, D's factorisation, the contacts' Jacobians, C q̇ + g,
// the Schur complement and q̈, λ), with three and with two feet pinned.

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

/// The constrained dynamics at two configurations near the posture, one after the other (a configuration
/// held from the last call would reuse its factorisation), feet 0 .. n_feet - 1 pinned.
void BM_constrained_dynamics_tripod15(benchmark::State& state) {
  tripodyn::Data<T15> data;
  Vector<T15> q[2] = {posture(0.6), posture(0.6)};
  q[1](7) += 1e-3;
  Vector<T15> qd = Vector<T15>::Zero(), tau = Vector<T15>::Zero();
  for (int i = 0; i < T15::nq; ++i) qd(i) = 0.1 * std::sin(i + 1.0);
  tau.tail<9>().setConstant(2.0);
  const Mode<T15> mode = state.range(0) == 3 ? Mode<T15>::all() : Mode<T15>::of({0, 1});
  std::size_t i = 0;
  for (auto _ : state) {
    const auto r = tripodyn::constrained_dynamics(data, q[i++ & 1], qd, tau, mode);
    if (!r.ok()) state.SkipWithError(r.what());
    benchmark::DoNotOptimize(data.qdd.data());
  }
}
BENCHMARK(BM_constrained_dynamics_tripod15)->Arg(3)->Arg(2)->ArgName("feet")->Unit(benchmark::kNanosecond);

}  // namespace

BENCHMARK_MAIN();
