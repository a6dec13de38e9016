#pragma once
// The semisimple model with leg C frozen, by hand (no generated code): a
// rigid body turning about the A-B foot line. Its equilibrium tilt puts the
// centre of mass above the line, phi0* = atan2(sum m y, sum m z), and its
// saddle rate is sqrt(m g l / I) with l the distance of the centre of mass
// from the line and I the inertia about it. Shared by the analysis and CLI
// tests; Params is the generated semisimple::Params (the bodies of
// models/semisimple.yaml: the platform, a cylinder of radius r and
// thickness t, and a point mass mk at each knee).

#include <cmath>

namespace tripodyn::test {

struct FrozenTilt {
  double phi0 = 0.0;  ///< equilibrium tilt
  double rate = 0.0;  ///< sqrt(m g l / I): the saddle's eigenvalues are +-rate
};

/// Leg C frozen at hip yaw theta1c = 0 and hip pitch theta2c = leg_c_pitch.
template <class Params>
FrozenTilt semisimple_frozen_by_hand(const Params& p, double leg_c_pitch) {
  // bodies at phi0 = 0 in the world (y, z); platform centre (-rho/2, h); knees
  const double h = p.d2 * std::sin(p.theta_s2) + p.d3 * std::sin(p.theta_s2 + p.theta_s3);
  const double rho = p.r + p.d1 + p.d2 * std::cos(p.theta_s2) + p.d3 * std::cos(p.theta_s2 + p.theta_s3);
  double m = p.M, my = -p.M * rho / 2, mz = p.M * h;
  double I = p.M * (3 * p.r * p.r + p.t * p.t) / 12 + p.M * (rho * rho / 4 + h * h);
  const auto knee = [&](double psi, double pitch) {
    const double px = p.r * std::cos(psi) + (p.d1 + p.d2 * std::cos(pitch)) * std::cos(psi);
    const double y = -rho / 2 - px, z = h - p.d2 * std::sin(pitch);
    m += p.mk;
    my += p.mk * y;
    mz += p.mk * z;
    I += p.mk * (y * y + z * z);
  };
  knee(2 * M_PI / 3, p.theta_s2);
  knee(-2 * M_PI / 3, p.theta_s2);
  knee(0.0, leg_c_pitch);
  const double l = std::hypot(my, mz) / m;
  return {std::atan2(my, mz), std::sqrt(m * p.g * l / I)};
}

}  // namespace tripodyn::test
