// The two-leg-stance push on pendulum2 (d = 0.9, m = 1, phi1(0) = pi/4):
// Algorithm 1 through the generated model equals the thesis' formula; both
// critical-push searches are bracketed and converge; the accurate f* agrees
// with an independent closed form (energy condition + quadrature, no ODE).

#include <catch2/catch.hpp>

#include <cmath>

#include "pendulum2.hpp"
#include "pendulum_push_closed_form.hpp"
#include "tripodyn/analysis/push.hpp"

namespace test_push {

using namespace tripodyn;
using namespace tripodyn::analysis;
using P = models::pendulum2;

namespace {

constexpr double d = 0.9, m = 1.0, g = 9.81, phi0 = M_PI / 4, T = 0.5;

const tripodyn::test::PendulumPush closed_form{};  // d = 0.9, m = 1, g = 9.81, phi0 = pi/4, T = 0.5

PushedPendulum<P> make(const ReducedDynamics<P>& rd) {
  PushSetup su;
  su.s0 = phi0;
  return PushedPendulum<P>(rd, 0, su);
}

}  // namespace

TEST_CASE("Algorithm 1 through the generated model is the thesis' Euler iteration", "[analysis][push]") {
  const ReducedDynamics<P> rd(P::Params{}, VirtualConstraint<P>::frozen(1, Eigen::Vector2d(d, 0.0)));
  const auto pp = make(rd);
  for (double f : {8.7, 8.95}) {
    const EulerRun e = pp.euler(f);
    REQUIRE(e.s.size() == 10001u);
    double phi = phi0, phid = 0;
    double worst = 0;
    for (int k = 0; k < 10000; ++k) {
      const double t = k * 5e-4;
      const double fk = t < T ? f : 0.0;
      const double phidd = (g * m * d * std::sin(phi) - fk * d) / (m * d * d);  // thesis eq. 3.94, push toward upright
      const double next = phi + phid * 5e-4;
      phid += phidd * 5e-4;
      phi = next;
      worst = std::max(worst, std::fabs(phi - e.s[static_cast<std::size_t>(k) + 1]));
    }
    CHECK(worst < 1e-9);
  }
}

TEST_CASE("critical push: bracketed, converged, and equal to the closed form", "[analysis][push]") {
  const ReducedDynamics<P> rd(P::Params{}, VirtualConstraint<P>::frozen(1, Eigen::Vector2d(d, 0.0)));
  const auto pp = make(rd);

  const CriticalPush ca = pp.critical_accurate(1.0, 1e-9);
  CHECK(pp.margin(ca.initial_lo) < 0);
  CHECK(pp.margin(ca.initial_hi) > 0);
  CHECK(ca.bracket_hi - ca.bracket_lo <= 1e-9);
  CHECK(std::fabs(ca.residual) < 1e-8);

  // independent: closed form time_to_phi1(f*) = T, solved with its own root finder
  CHECK(ca.f_star == Approx(closed_form.critical_push()).margin(1e-6));
  // and the state at T lies where the closed form says
  const auto x = pp.state_after_push(ca.f_star);
  CHECK(x[0] == Approx(closed_form.phi_at_end_of_critical_push(ca.f_star)).margin(1e-7));

  // the accurate trajectories on either side: back below f*, over above
  const auto crosses = [&](double f) {
    const Trajectory tr = pp.accurate(f, 5.0, 1e-3);
    for (const auto& s : tr.samples)
      if (s.s < 0) return true;
    return false;
  };
  CHECK_FALSE(crosses(ca.f_star - 1e-4));
  CHECK(crosses(ca.f_star + 1e-4));

  const CriticalPush ce = pp.critical_euler(1.0, 1e-9);
  CHECK_FALSE(pp.euler(ce.initial_lo, false).crosses);
  CHECK(pp.euler(ce.initial_hi, false).crosses);
  CHECK(ce.bracket_hi - ce.bracket_lo <= 1e-9);
  CHECK(pp.euler(ce.f_star, false).crosses);
  CHECK_FALSE(pp.euler(ce.bracket_lo, false).crosses);
  // independent: bisection on the hand-written Algorithm 1 from the bracket [m g sin phi0, m g]
  REQUIRE_FALSE(closed_form.euler_crosses(m * g * std::sin(phi0)));
  REQUIRE(closed_form.euler_crosses(m * g));
  CHECK(ce.f_star == Approx(closed_form.critical_push_euler(1e-10)).margin(2e-9));
  // Euler needs a different push than the exact dynamics (its error near the unstable top)
  CHECK(std::fabs(ce.f_star - ca.f_star) > 1e-4);
}

TEST_CASE("eq. 2.24 bounds the measured Euler error", "[analysis][push]") {
  const ReducedDynamics<P> rd(P::Params{}, VirtualConstraint<P>::frozen(1, Eigen::Vector2d(d, 0.0)));
  const auto pp = make(rd);
  for (double t : {0.5, 2.0, 5.0}) {
    const EulerErrorBound b = pp.euler_error(8.8, t);
    CHECK(b.C >= 1.0);  // ||[[0, 1], [(g/d) cos phi, 0]]||_2 = max(1, (g/d)|cos phi|)
    CHECK(b.C <= g / d + 1e-6);
    CHECK(b.measured > 0);
    CHECK(b.measured <= b.bound);
  }
}

TEST_CASE("Euler against the exact motion at 5 s: the angle error alone, and the state error", "[analysis][push]") {
  const ReducedDynamics<P> rd(P::Params{}, VirtualConstraint<P>::frozen(1, Eigen::Vector2d(d, 0.0)));
  const auto pp = make(rd);
  // by hand: Algorithm 1 (h = 5e-4) and classical RK4 with h = 5e-5; the push is on for the whole RK4 step when
  // the step starts before T (the steps meet T exactly, so the discontinuity costs no order)
  const auto rhs = [](double t, double phi, double f) {
    return (g * m * d * std::sin(phi) - (t < T ? f : 0.0) * d) / (m * d * d);
  };
  const auto by_hand = [&](double f, double t_end, double& angle_at, double& state_at, double& angle_max,
                           double& state_max) {
    double pe = phi0, ve = 0, pr = phi0, vr = 0;
    angle_max = state_max = 0;
    const double he = 5e-4;
    const int sub = 10;  // RK4 steps per Euler step
    const double hr = he / sub;
    const int K = static_cast<int>(std::lround(t_end / he));
    for (int k = 0; k < K; ++k) {
      const double t = k * he;
      const double next = pe + ve * he;
      ve += rhs(t, pe, f) * he;
      pe = next;
      for (int j = 0; j < sub; ++j) {
        const double tj = t + j * hr, ts = tj < T - 1e-12 ? 0.0 : T;  // the push's time for all four stages
        const double k1p = vr, k1v = rhs(ts, pr, f);
        const double k2p = vr + 0.5 * hr * k1v, k2v = rhs(ts, pr + 0.5 * hr * k1p, f);
        const double k3p = vr + 0.5 * hr * k2v, k3v = rhs(ts, pr + 0.5 * hr * k2p, f);
        const double k4p = vr + hr * k3v, k4v = rhs(ts, pr + hr * k3p, f);
        pr += hr / 6 * (k1p + 2 * k2p + 2 * k3p + k4p);
        vr += hr / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
      }
      angle_at = std::fabs(pe - pr);
      state_at = std::hypot(pe - pr, ve - vr);
      angle_max = std::max(angle_max, angle_at);
      state_max = std::max(state_max, state_at);
    }
  };
  for (double f : {8.7, 8.8, 8.9}) {
    double a_at, s_at, a_max, s_max;
    by_hand(f, 5.0, a_at, s_at, a_max, s_max);
    const EulerErrorBound b = pp.euler_error(f, 5.0);
    INFO("f = " << f << ": by hand angle error at 5 s " << a_at << " rad (max " << a_max << "), state error at 5 s "
                << s_at << " (max " << s_max << ")");
    CHECK(b.angle_at_t == Approx(a_at).epsilon(1e-5));
    CHECK(b.state_at_t == Approx(s_at).epsilon(1e-5));
    CHECK(b.measured_angle == Approx(a_max).epsilon(1e-5));
    CHECK(b.measured == Approx(s_max).epsilon(1e-5));
    // the thesis' statement |eps_5| < 0.4 rad holds for the angle at 5 s at each of its forces
    CHECK(a_at < 0.4);
  }
  // the values the text quotes, rounded: 0.03, 0.11, 0.39 rad
  double a_at, s_at, a_max, s_max;
  by_hand(8.7, 5.0, a_at, s_at, a_max, s_max);
  CHECK(a_at == Approx(0.03).margin(0.01));
  by_hand(8.8, 5.0, a_at, s_at, a_max, s_max);
  CHECK(a_at == Approx(0.11).margin(0.01));
  by_hand(8.9, 5.0, a_at, s_at, a_max, s_max);
  CHECK(a_at == Approx(0.39).margin(0.01));
}

}  // namespace test_push
