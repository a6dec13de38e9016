// The two-leg-stance push on pendulum2 (d = 0.9, m = 1, phi1(0) = pi/4):
// Algorithm 1 through the generated model equals the thesis' formula; both
// critical-push searches are bracketed and converge; the accurate f* agrees
// with an independent closed form (energy condition + quadrature, no ODE).

#include <catch2/catch.hpp>

#include <cmath>

#include "pendulum2.hpp"
#include "pendulum_push_closed_form.hpp"
#include "tripodyn/analysis/push.hpp"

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
