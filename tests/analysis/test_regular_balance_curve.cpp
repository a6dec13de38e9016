// The static-balance curve of semisimple in the chart of leg C's hip pitch
// (regular_balance_curve.hpp) and the motion through its fold
// (balance_fold_run.hpp), checked without the analysis code: the curve and
// its reduced inertia by hand (semisimple_balance_by_hand.hpp), the motion
// against the conserved angular momentum about the foot line (a quadrature,
// no ODE solver), against the tilt chart where both are valid, and against
// the energy balance K + P - (work of the hip torque) = const.

#include <catch2/catch.hpp>

#include <cmath>

#include "semisimple.hpp"
#include "semisimple_balance_by_hand.hpp"
#include "semisimple_by_hand.hpp"
#include "tripodyn/analysis/balance_fold_run.hpp"
#include "tripodyn/analysis/phase_portrait.hpp"

namespace test_regular_balance_curve {

using namespace tripodyn;
using namespace tripodyn::analysis;
using M = models::semisimple;

namespace {

BalanceCurve<M> tilt_chart(const M::Params& p) {
  Vector<M> q0;
  q0 << 0.0, 0.0, M_PI / 6;
  const double s_star = test::semisimple_frozen_by_hand(p, M_PI / 6).phi0;
  return BalanceCurve<M>(p, 0, q0, 2, s_star, s_star - 1.0, s_star + 1.0);
}

Vector<M> frozen() {
  Vector<M> q;
  q << 0.0, 0.0, M_PI / 6;
  return q;
}

/// The motion of the figures (Fig. 4.14-4.16): 30 % into the band, tilt rate +0.1 rad/s.
double start_tilt(const BalanceCurve<M>& c) { return c.lower() + 0.3 * (c.upper() - c.lower()); }

}  // namespace

TEST_CASE("regular balance curve: tilt, folds and reduced inertia by hand over a whole turn of the hip",
          "[analysis][balance]") {
  const M::Params p{};
  const test::SemisimpleBalanceByHand<M::Params> hand{p};
  const BalanceCurve<M> branch = tilt_chart(p);
  Vector<M> q = frozen();
  q[0] = test::semisimple_frozen_by_hand(p, M_PI / 6).phi0;
  const RegularBalanceCurve<M> curve(p, 0, q, 2);
  const ReducedDynamics<M> rd(p, curve.constraint());
  double min_alpha = INFINITY, max_alpha = -INFINITY;
  for (int j = 0; j <= 360; ++j) {
    const double th = -M_PI + 2 * M_PI * j / 360;
    INFO("theta2c = " << th);
    CHECK(curve.tilt(th) == Approx(hand.psi(th)).margin(1e-10));
    CHECK(curve.tilt_slope(th) == Approx(hand.d_psi(th)).margin(1e-7));
    const ReducedCoefficients k = rd.coefficients(th);
    CHECK(k.alpha == Approx(hand.alpha(th)).margin(1e-7));
    CHECK(std::fabs(k.gamma) < 1e-12);
    min_alpha = std::min(min_alpha, k.alpha);
    max_alpha = std::max(max_alpha, k.alpha);
  }
  // regular: the reduced inertia keeps its sign and stays bounded over the whole turn
  INFO("alpha over a turn in [" << min_alpha << ", " << max_alpha << "]");
  CHECK(min_alpha > 0);
  CHECK(max_alpha < 1.0);
  // its folds are the tilt chart's domain ends; there alpha = D_pt
  const auto up = curve.fold(1.0), down = curve.fold(-1.0);
  CHECK(up.tilt == Approx(branch.upper()).margin(1e-9));
  CHECK(down.tilt == Approx(branch.lower()).margin(1e-9));
  CHECK(rd.coefficients(up.coordinate).alpha == Approx(hand.D_pt(up.coordinate)).epsilon(1e-6));
}

TEST_CASE("regular balance curve: the motion agrees with the tilt chart where both are valid", "[analysis][balance]") {
  const M::Params p{};
  const BalanceCurve<M> branch = tilt_chart(p);
  const ReducedDynamics<M> by_tilt(p, branch.constraint());
  const double s0 = start_tilt(branch);
  TrajectoryOptions o;
  o.t_end = 1.2;  // the fold is reached at about 1.39 s
  o.dt = 0.05;
  const Trajectory a = integrate_reduced(by_tilt, s0, 0.1, o);
  REQUIRE(a.stop == TrajectoryStop::end_time);
  const BalanceFoldRun b = balance_fold_run<M>(p, branch, 0, 2, frozen(), s0, 0.1, 1.2, 0.05);
  REQUIRE(a.samples.size() == b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    INFO("t = " << a.samples[i].t);
    CHECK(b.samples[i].t == Approx(a.samples[i].t).margin(1e-12));
    CHECK(b.samples[i].tilt == Approx(a.samples[i].s).margin(1e-8));
    CHECK(b.samples[i].tilt_rate == Approx(a.samples[i].sd).margin(1e-7));
    CHECK(b.samples[i].coordinate == Approx(branch.value(a.samples[i].s)).margin(1e-7));
    const double tau_a = by_tilt.torques(a.samples[i].s, a.samples[i].sd, a.samples[i].sdd)[2];
    CHECK(b.samples[i].torque == Approx(tau_a).margin(1e-5));
  }
}

TEST_CASE("balance fold run: energy K + P minus the hip torque's work is constant through the fold",
          "[analysis][balance]") {
  const M::Params p{};
  const BalanceCurve<M> branch = tilt_chart(p);
  Vector<M> q = frozen();
  const double s0 = start_tilt(branch);
  q[0] = s0;
  q[2] = branch.value(s0);
  const RegularBalanceCurve<M> curve(p, 0, q, 2);
  const ReducedDynamics<M> rd(p, curve.constraint());
  const BalanceFoldRun run = balance_fold_run<M>(p, branch, 0, 2, frozen(), s0, 0.1, 5.0, 1e-3);
  REQUIRE(run.fold);
  REQUIRE(run.stop == TrajectoryStop::end_time);
  const auto& x = run.samples;
  const double e0 = rd.energy(x[0].coordinate, x[0].coordinate_rate);
  double work = 0, worst = 0, scale = 0;
  for (std::size_t i = 1; i < x.size(); ++i) {
    // trapezoid on tau th' (h = 1 ms; the energy error it leaves is far below the tolerance)
    work += 0.5 * (x[i].t - x[i - 1].t) *
            (x[i].torque * x[i].coordinate_rate + x[i - 1].torque * x[i - 1].coordinate_rate);
    const double e = rd.energy(x[i].coordinate, x[i].coordinate_rate);
    worst = std::max(worst, std::fabs(e - e0 - work));
    scale = std::max(scale, std::fabs(work));
  }
  INFO("largest |K + P - W - E0| " << worst << " J against |W| up to " << scale << " J");
  CHECK(scale > 0.1);
  CHECK(worst < 1e-4 * scale);
}

TEST_CASE("balance fold run: fold time, rate, kinetic energy and peak torque against the quadrature by hand",
          "[analysis][balance]") {
  const M::Params p{};
  const test::SemisimpleBalanceByHand<M::Params> hand{p};
  const BalanceCurve<M> branch = tilt_chart(p);
  const double s0 = start_tilt(branch), th0 = branch.value(s0);
  const test::BalanceRunByHand h = test::balance_run_by_hand(hand, th0, 0.1 / hand.d_psi(th0), 5.0);
  const BalanceFoldRun run = balance_fold_run<M>(p, branch, 0, 2, frozen(), s0, 0.1, 5.0, 1e-3);
  REQUIRE(run.fold);
  INFO("by hand: fold at t = " << h.t_fold << " s, theta2c " << h.th_fold << ", rate " << h.thd_fold << ", K "
                               << h.kinetic_fold << ", max |tau| " << h.max_torque);
  CHECK(run.fold->t == Approx(h.t_fold).margin(1e-6));
  CHECK(run.fold->coordinate == Approx(h.th_fold).margin(1e-6));
  CHECK(run.fold->tilt == Approx(h.phi_fold).margin(1e-9));
  CHECK(run.fold->tilt == Approx(branch.upper()).margin(1e-9));
  CHECK(run.fold->coordinate_rate == Approx(h.thd_fold).epsilon(1e-6));
  CHECK(run.fold->kinetic_energy == Approx(h.kinetic_fold).epsilon(1e-6));
  CHECK(run.tilt_reverses);
  CHECK(run.max_abs_torque == Approx(h.max_torque).epsilon(2e-3));
}

}  // namespace test_regular_balance_curve
