#pragma once
// The two-leg-stance push of thesis §3.2.4 on the rigid pendulum (rod
// length d, mass m, phi from upright, phi(0) = phi0 at rest, a force f
// perpendicular to the rod toward upright for 0 <= t < T), computed without
// the generated code or the analysis layer: the critical push from the
// energy condition and a quadrature, and the thesis' Algorithm 1 written out
// from eq. 3.94. Shared by the analysis and CLI tests.

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <cstdint>

namespace tripodyn::test {

struct PendulumPush {
  double d = 0.9, m = 1.0, g = 9.81, phi0 = M_PI / 4, T = 0.5;

  /// During the push phi'' = (g/d) sin phi - f/(m d) = -V'(phi), V = (g/d) cos phi + f phi/(m d), so
  /// phi'^2/2 = V(phi0) - V(phi). Resting exactly upright after the push means E(T) = m g d: with the
  /// energy of the push phase that gives phi(T) = phi1 = phi0 - m g (1 - cos phi0)/f (the push's work
  /// f d (phi0 - phi1) lifts the mass to the top).
  double phi_at_end_of_critical_push(double f) const { return phi0 - m * g * (1 - std::cos(phi0)) / f; }

  /// The time to get from phi0 to phi1: T(f) = int_{phi1}^{phi0} dpsi / sqrt(2 (V(phi0) - V(psi))).
  double time_to_phi1(double f) const {
    const double phi1 = phi_at_end_of_critical_push(f);
    // psi = phi0 - w, w = u^2, removes the 1/sqrt singularity at phi0: with V(phi0) - V(phi0 - w) =
    // w r(w), r(w) = f/(m d) - (2 g/(d w)) sin(phi0 - w/2) sin(w/2), the integrand is 2/sqrt(2 r(u^2))
    const auto r = [&](double w) {
      const double sinc_half = w == 0 ? 0.5 : std::sin(w / 2) / w;  // sin(w/2)/w
      return f / (m * d) - 2 * g / d * std::sin(phi0 - w / 2) * sinc_half;
    };
    const auto integrand = [&](double u) { return 2.0 / std::sqrt(2 * r(u * u)); };
    return boost::math::quadrature::gauss_kronrod<double, 31>::integrate(integrand, 0.0, std::sqrt(phi0 - phi1), 15,
                                                                          1e-14);
  }

  /// The critical push: T(f*) = T, on a bracket where the push beats gravity at phi0 and T(f) is finite.
  double critical_push() const {
    std::uintmax_t it = 100;
    const auto r = boost::math::tools::toms748_solve([&](double f) { return time_to_phi1(f) - T; }, 8.0, 9.8,
                                                     boost::math::tools::eps_tolerance<double>(45), it);
    return 0.5 * (r.first + r.second);
  }

  /// Algorithm 1 (h = 5e-4, 10 000 steps, push on the steps with t_k < T): does the iterate reach phi < 0?
  bool euler_crosses(double f, double h = 5e-4, int steps = 10000) const {
    double phi = phi0, phid = 0;
    for (int k = 0; k < steps; ++k) {
      if (phi < 0) return true;
      const double fk = k * h < T ? f : 0.0;
      const double phidd = (g * m * d * std::sin(phi) - fk * d) / (m * d * d);
      const double next = phi + phid * h;
      phid += phidd * h;
      phi = next;
    }
    return phi < 0;
  }

  /// The smallest f for which euler_crosses, by bisection on [m g sin phi0, m g] to `tol`.
  double critical_push_euler(double tol = 1e-10) const {
    double lo = m * g * std::sin(phi0), hi = m * g;
    while (hi - lo > tol) (euler_crosses(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
    return hi;
  }
};

}  // namespace tripodyn::test
