// The static-balance constraint (thesis App. B.2) on the semisimple model:
// along the curve the centre of mass is over the A-B foot line, checked by
// hand (semisimple_by_hand.hpp: the tilt that puts the centre of mass over
// the line for a given leg C pitch must be the curve's s), γ = 0 in the
// reduced dynamics, Φ′ against a difference of Φ, and the domain's ends are
// the extreme balancing tilts over every leg C pitch (by hand, a scan and
// golden-section search), outside which there is no balancing value.

#include <catch2/catch.hpp>

#include <cmath>

#include "semisimple.hpp"
#include "semisimple_by_hand.hpp"
#include "tripodyn/analysis/balance_constraint.hpp"
#include "tripodyn/analysis/reduced_dynamics.hpp"

namespace test_balance_constraint {

using namespace tripodyn;
using namespace tripodyn::analysis;
using M = models::semisimple;

namespace {

/// The extreme balancing tilt over all leg C pitches, by hand: sgn = +1 the largest, -1 the smallest.
double extreme_tilt_by_hand(const M::Params& p, double sgn) {
  const auto f = [&](double pitch) { return sgn * test::semisimple_frozen_by_hand(p, pitch).phi0; };
  int best = 0;
  const int n = 3600;
  for (int j = 1; j < n; ++j)
    if (f(-M_PI + 2 * M_PI * j / n) > f(-M_PI + 2 * M_PI * best / n)) best = j;
  double a = -M_PI + 2 * M_PI * (best - 1) / n, b = -M_PI + 2 * M_PI * (best + 1) / n;
  const double r = (std::sqrt(5.0) - 1) / 2;
  while (b - a > 1e-12) {  // golden section for the maximum of f
    const double x1 = b - r * (b - a), x2 = a + r * (b - a);
    (f(x1) > f(x2) ? b : a) = f(x1) > f(x2) ? x2 : x1;
  }
  return sgn * f(0.5 * (a + b));
}

}  // namespace

TEST_CASE("balance constraint: centre of mass over the foot line, gamma = 0, domain = extreme balancing tilts",
          "[analysis][balance]") {
  const M::Params p{};
  Vector<M> q0;
  q0 << 0.0, 0.0, M_PI / 6;
  const double s_star = test::semisimple_frozen_by_hand(p, M_PI / 6).phi0;
  const BalanceCurve<M> curve(p, 0, q0, 2, s_star, s_star - 1.0, s_star + 1.0);
  INFO("domain [" << curve.lower() << ", " << curve.upper() << "]");
  REQUIRE(curve.lower() < curve.upper());
  // the frozen posture's equilibrium lies on the curve
  CHECK(curve.value(s_star) == Approx(M_PI / 6).margin(1e-9));

  // the ends: the largest and smallest tilt any leg C pitch can balance, by hand
  CHECK(curve.upper() == Approx(extreme_tilt_by_hand(p, 1.0)).margin(1e-7));
  CHECK(curve.lower() == Approx(extreme_tilt_by_hand(p, -1.0)).margin(1e-7));
  CHECK_THROWS_AS(curve.value(curve.upper() + 1e-3), BalanceDomainError);
  CHECK_THROWS_AS(curve.value(curve.lower() - 1e-3), BalanceDomainError);

  const ReducedDynamics<M> rd(p, curve.constraint());
  const int n = 41;
  for (int i = 1; i < n; ++i) {
    const double s = curve.lower() + (curve.upper() - curve.lower()) * i / n;
    Vector<M> q, dq, ddq;
    rd.constraint().evaluate(s, q, dq, ddq);
    INFO("s = " << s << ", theta2c = " << q[2]);
    CHECK(q[0] == s);
    CHECK(q[1] == 0.0);
    // by hand: the tilt that balances this leg C pitch is s
    CHECK(test::semisimple_frozen_by_hand(p, q[2]).phi0 == Approx(s).margin(1e-9));
    CHECK(std::fabs(rd.coefficients(s).gamma) < 1e-9);
    // Phi' against a central difference of Phi
    const double h = 1e-6;
    CHECK(dq[2] == Approx((curve.value(s + h) - curve.value(s - h)) / (2 * h)).epsilon(1e-6).margin(1e-6));
  }
}

}  // namespace test_balance_constraint
