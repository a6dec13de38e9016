// The two-leg-stance push on pendulum2 (d = 0.9, m = 1, phi1(0) = pi/4):
// Algorithm 1 through the generated model equals the thesis' formula; both
// critical-push searches are bracketed and converge; the accurate f* agrees
// with an independent closed form (energy condition + quadrature, no ODE).

#include <catch2/catch.hpp>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/tools/roots.hpp>
#include <cmath>

#include "pendulum2.hpp"
#include "tripodyn/analysis/push.hpp"

using namespace tripodyn;
using namespace tripodyn::analysis;
using P = models::pendulum2;

namespace {

constexpr double d = 0.9, m = 1.0, g = 9.81, phi0 = M_PI / 4, T = 0.5;

/// Closed form of the critical push. During the push phi'' = (g/d) sin phi - f/(m d) = -V'(phi),
/// V = (g/d) cos phi + f phi/(m d), so phi'^2/2 = V(phi0) - V(phi). Resting exactly upright after the
/// push means E(T) = m g d: with the energy of the push phase that gives phi(T) = phi1 =
/// phi0 - m g (1 - cos phi0)/f (the push's work f d (phi0 - phi1) lifts the mass to the top). The time
/// to get there, T(f) = int_{phi1}^{phi0} dpsi / sqrt(2 (V(phi0) - V(psi))), must be the push's 0.5 s.
double time_to_phi1(double f) {
  const double phi1 = phi0 - m * g * (1 - std::cos(phi0)) / f;
  // psi = phi0 - w, w = u^2, removes the 1/sqrt singularity at phi0: with V(phi0) - V(phi0 - w) =
  // w r(w), r(w) = f/(m d) - (2 g/(d w)) sin(phi0 - w/2) sin(w/2), the integrand is 2/sqrt(2 r(u^2))
  const auto r = [&](double w) {
    const double sinc_half = w == 0 ? 0.5 : std::sin(w / 2) / w;  // sin(w/2)/w
    return f / (m * d) - 2 * g / d * std::sin(phi0 - w / 2) * sinc_half;
  };
  const auto integrand = [&](double u) { return 2.0 / std::sqrt(2 * r(u * u)); };
  return boost::math::quadrature::gauss_kronrod<double, 31>::integrate(integrand, 0.0, std::sqrt(phi0 - phi1), 15, 1e-14);
}

/// The thesis' Algorithm 1 written out from eq. 3.94 (no generated code):
/// does the iterate reach phi1 < 0 within its 10 000 steps?
bool thesis_euler_crosses(double f) {
  double phi = phi0, phid = 0;
  for (int k = 0; k < 10000; ++k) {
    if (phi < 0) return true;
    const double fk = k * 5e-4 < T ? f : 0.0;
    const double phidd = (g * m * d * std::sin(phi) - fk * d) / (m * d * d);
    const double next = phi + phid * 5e-4;
    phid += phidd * 5e-4;
    phi = next;
  }
  return phi < 0;
}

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

  // independent: closed form time_to_phi1(f*) = T, solved here with its own root finder
  std::uintmax_t it = 100;
  const auto r = boost::math::tools::toms748_solve([](double f) { return time_to_phi1(f) - T; }, 8.0, 9.8,
                                                   boost::math::tools::eps_tolerance<double>(45), it);
  const double f_closed = 0.5 * (r.first + r.second);
  CHECK(ca.f_star == Approx(f_closed).margin(1e-6));
  // and the state at T lies where the closed form says
  const auto x = pp.state_after_push(ca.f_star);
  CHECK(x[0] == Approx(phi0 - m * g * (1 - std::cos(phi0)) / ca.f_star).margin(1e-7));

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
  double lo = m * g * std::sin(phi0), hi = m * g;
  REQUIRE_FALSE(thesis_euler_crosses(lo));
  REQUIRE(thesis_euler_crosses(hi));
  while (hi - lo > 1e-10) (thesis_euler_crosses(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
  CHECK(ce.f_star == Approx(hi).margin(2e-9));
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
