#pragma once
// The swing foot's path (thesis §3.2.4, eq. 3.89-3.92): from a point on the
// ground to another, above the ground in between, leaving and touching down
// vertically:
//
//   p(s) = p0 + (p1 - p0) sigma(s) + (0, 0, dz sin(pi s)),   s = (t - t0) / T in [0, 1],
//   sigma(s) = 10 s^3 - 15 s^4 + 6 s^5   (minimum jerk: sigma', sigma'' = 0 at both ends)
//
// z > 0 above the ground for 0 < s < 1 (3.90), z = ground at s = 0 and 1 (3.91),
// and the velocity at both ends is vertical, along (0, 0, dz) (3.92).
// Position, velocity and acceleration in closed form; no allocation.

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tripodyn::examples {

struct SwingTrajectory {
  Eigen::Vector3d p0, p1;  ///< lift-off and touch-down points (same ground height)
  double dz = 0.05;        ///< height of the arc, m
  double duration = 0.5;   ///< T, s

  struct Sample {
    Eigen::Vector3d p, v, a;
  };

  Sample at(double t) const {
    const double s = std::clamp(t / duration, 0.0, 1.0);
    const double sigma = s * s * s * (10 - 15 * s + 6 * s * s);
    const double dsigma = 30 * s * s * (1 - s) * (1 - s) / duration;
    const double ddsigma = 60 * s * (1 - s) * (1 - 2 * s) / (duration * duration);
    const double w = std::numbers::pi / duration;
    const bool inside = t >= 0 && t <= duration;
    Sample out;
    out.p = p0 + (p1 - p0) * sigma;
    out.p.z() += dz * std::sin(std::numbers::pi * s);
    out.v = (p1 - p0) * (inside ? dsigma : 0.0);
    out.v.z() += inside ? dz * w * std::cos(std::numbers::pi * s) : 0.0;
    out.a = (p1 - p0) * (inside ? ddsigma : 0.0);
    out.a.z() += inside ? -dz * w * w * std::sin(std::numbers::pi * s) : 0.0;
    return out;
  }
};

}  // namespace tripodyn::examples
