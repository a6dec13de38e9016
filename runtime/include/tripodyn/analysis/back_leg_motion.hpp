#pragma once
/// @file back_leg_motion.hpp
/// The back-leg motion of a three-leg stance, thesis eq. 3.43–3.46: leg C
/// keeps its hip yaw at θ1c = 0, its knee turns linearly in time, and its
/// hip pitch keeps the foot on the ground, so the platform slides at
/// constant height along the leg's direction.
///
/// Maths. The thesis prints eq. 3.45 garbled (θ3 = θ3₀/(t1 − t) − θ3₁ t/t1);
/// its text and script mean the straight line
///
///     θ3(t) = θ3₀ + (θ3₁ − θ3₀) t / t1,   θ̇3 = (θ3₁ − θ3₀) / t1,   θ̈3 = 0.
///
/// The foot stays at the initial depth below the hip (eq. 3.44):
/// F(θ2, θ3) = d2 sin θ2 + d3 sin(θ2 + θ3) − z0 = 0 with
/// z0 = d2 sin θ2₀ + d3 sin(θ2₀ + θ3₀).
/// With A = d2 + d3 cos θ3, B = d3 sin θ3, R = hypot(A, B), φ = atan2(B, A):
/// R sin(θ2 + φ) = z0, so θ2 = asin(z0/R) − φ (the foot ahead of the
/// hip-pitch joint, u = d2 cos θ2 + d3 cos(θ2 + θ3) >= 0) or
/// π − asin(z0/R) − φ (u <= 0); the branch is the one θ2₀ is on (u >= 0 on
/// a tie). No solution once R < z0: the leg cannot reach down to the ground.
/// Implicit differentiation, with F₂ = ∂F/∂θ2 = u, F₃ = d3 cos(θ2 + θ3):
///
///     θ̇2 = −F₃ θ̇3 / u,
///     θ̈2 = [(d2 sin θ2 + d3 sin θ23) θ̇2² + 2 d3 sin θ23 θ̇2 θ̇3 + d3 sin θ23 θ̇3²] / u   (θ̈3 = 0),
///
/// singular where u = 0 (the foot straight below the hip-pitch joint: θ̇2
/// grows like t^(−1/2) when the motion starts there, as the thesis' second
/// parameter set θ2₀ = θ3₀ = π/3 does). The horizontal reach is
/// ρ = d1 + u, with ρ̇ = u̇ = −d2 sin θ2 θ̇2 − d3 sin θ23 (θ̇2 + θ̇3) and
/// ρ̈ = ü by differentiating once more; the platform centre moves by −ρ
/// along the leg's direction while the foot stays put.

#include <cmath>
#include <limits>
#include <numbers>

#include "tripodyn/analysis/leg_ik.hpp"

namespace tripodyn::analysis {

/// Positions, velocities and accelerations of leg C at one time.
struct BackLegState {
  double t = 0.0;
  double theta2 = 0.0, theta3 = 0.0;        ///< hip pitch, knee
  double theta2_d = 0.0, theta3_d = 0.0;    ///< rates
  double theta2_dd = 0.0, theta3_dd = 0.0;  ///< accelerations
  double rho = 0.0, rho_d = 0.0, rho_dd = 0.0;  ///< horizontal reach from the hip-yaw axis and its rates
  bool reachable = true;  ///< false: the foot cannot reach the ground (R < z0)
  bool regular = true;    ///< false: u = 0, rates undefined (NaN)
};

/// Eq. 3.43–3.46 for the leg `leg`: θ3 from θ3₀ to θ3₁ in `duration` seconds.
class BackLegMotion {
 public:
  BackLegMotion(const InsectLeg& leg, double theta2_0, double theta3_0, double theta3_1, double duration)
      : leg_(leg), theta2_0_(theta2_0), theta3_0_(theta3_0), theta3_1_(theta3_1), duration_(duration) {
    depth_ = leg.d2 * std::sin(theta2_0) + leg.d3 * std::sin(theta2_0 + theta3_0);
    outward_ = leg.d2 * std::cos(theta2_0) + leg.d3 * std::cos(theta2_0 + theta3_0) >= 0.0;
  }

  /// z0: depth of the foot below the hip, i.e. the platform height.
  double depth() const noexcept { return depth_; }
  double duration() const noexcept { return duration_; }
  const InsectLeg& leg() const noexcept { return leg_; }
  /// true: θ2 on the branch with the foot ahead of the hip-pitch joint.
  bool outward_branch() const noexcept { return outward_; }

  BackLegState at(double t) const {
    BackLegState s;
    s.t = t;
    const double d2 = leg_.d2, d3 = leg_.d3;
    s.theta3_d = (theta3_1_ - theta3_0_) / duration_;
    s.theta3 = theta3_0_ + s.theta3_d * t;
    s.theta3_dd = 0.0;
    const double A = d2 + d3 * std::cos(s.theta3), B = d3 * std::sin(s.theta3);
    const double R = std::hypot(A, B), phi = std::atan2(B, A);
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    const double ratio = depth_ / R;
    if (ratio > 1.0 + 1e-12) {
      s.reachable = s.regular = false;
      s.theta2 = s.theta2_d = s.theta2_dd = s.rho = s.rho_d = s.rho_dd = nan;
      return s;
    }
    const double a = std::asin(std::fmin(1.0, ratio));
    s.theta2 = outward_ ? a - phi : std::numbers::pi - a - phi;
    const double s2 = std::sin(s.theta2), c2 = std::cos(s.theta2);
    const double s23 = std::sin(s.theta2 + s.theta3), c23 = std::cos(s.theta2 + s.theta3);
    const double u = d2 * c2 + d3 * c23;
    s.rho = leg_.d1 + u;
    // Near the tangency z0 = R the asin loses half the digits: u is then
    // only known to ~1e-8 (d2 + d3), and the rates ~ 1/u are meaningless.
    if (!(std::abs(u) > 1e-6 * (d2 + d3))) {
      s.regular = false;
      s.theta2_d = s.theta2_dd = s.rho_d = s.rho_dd = nan;
      return s;
    }
    const double w3 = s.theta3_d;
    s.theta2_d = -d3 * c23 * w3 / u;
    const double w2 = s.theta2_d, w23 = w2 + w3;
    s.theta2_dd = ((d2 * s2 + d3 * s23) * w2 * w2 + 2.0 * d3 * s23 * w2 * w3 + d3 * s23 * w3 * w3) / u;
    s.rho_d = -d2 * s2 * w2 - d3 * s23 * w23;
    s.rho_dd = -d2 * (c2 * w2 * w2 + s2 * s.theta2_dd) - d3 * (c23 * w23 * w23 + s23 * (s.theta2_dd + s.theta3_dd));
    return s;
  }

 private:
  InsectLeg leg_;
  double theta2_0_, theta3_0_, theta3_1_, duration_;
  double depth_ = 0.0;
  bool outward_ = true;
};

}  // namespace tripodyn::analysis
