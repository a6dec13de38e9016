#pragma once
/// @file leg_ik.hpp
/// Closed-form inverse kinematics of the 3-DOF insect leg (thesis §3.1.2,
/// eq. 3.4; the legs of leg3, tripod15 and semisimple in docs/model-definitions.md).
///
/// Maths. A leg is mounted on the platform by the row Rz(θ0) Tx(r): its
/// hip-yaw axis is the vertical line through r (cos θ0, sin θ0, 0) of the
/// platform frame. In that mount frame (x along the mount direction, z up)
/// the foot is at (thesis eq. 3.4; docs/model-definitions.md, leg3)
///
///     x = ρ cos q1,  y = ρ sin q1,  z = −(d2 sin q2 + d3 sin(q2 + q3)),
///     ρ = d1 + d2 cos q2 + d3 cos(q2 + q3).
///
/// Inverse: q1 = atan2(y, x); in the leg plane the hip-pitch joint sits at
/// horizontal distance d1 from the yaw axis, and the foot at
/// u = hypot(x, y) − d1 outward and w = −z downward from it. The planar
/// two-link problem u = d2 c2 + d3 c23, w = d2 s2 + d3 s23 gives
///
///     cos q3 = (u² + w² − d2² − d3²) / (2 d2 d3),
///     q3 = ±acos(cos q3),   q2 = atan2(w, u) − atan2(d3 sin q3, d2 + d3 cos q3),
///
/// reachable iff |d2 − d3| <= L = hypot(u, w) <= d2 + d3. The two signs of
/// q3 are the two knee branches: q3 >= 0 puts the knee above the line from
/// the hip-pitch joint to the foot (the thesis' postures, e.g. q3 = π/3),
/// q3 <= 0 below it. (The hip-flip solutions q1 + π with the leg folded
/// back over the yaw axis are not returned.) On the yaw axis (x = y = 0)
/// q1 is free; the caller's hint is kept.

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <string_view>

#include <Eigen/Core>

namespace tripodyn::analysis {

/// The two solutions of the knee.
enum class KneeBranch : int {
  up,    ///< q3 >= 0: knee above the hip-pitch-to-foot line (the thesis' postures)
  down,  ///< q3 <= 0: knee below it
};

constexpr const char* to_string(KneeBranch b) noexcept { return b == KneeBranch::up ? "up" : "down"; }

/// Geometry of one insect leg: its mount on the platform and its link lengths,
/// as a model has them (insect_leg<M>() in tripod_legs.hpp reads them off the
/// generated header; unset is NaN, never a plausible length).
struct InsectLeg {
  double mount_radius = std::numeric_limits<double>::quiet_NaN();  ///< r: platform centre to the hip-yaw axis
  double mount_angle = std::numeric_limits<double>::quiet_NaN();   ///< θ0: direction of the mount in the platform frame
  double d1 = std::numeric_limits<double>::quiet_NaN();            ///< hip link (yaw axis to pitch axis)
  double d2 = std::numeric_limits<double>::quiet_NaN();            ///< thigh
  double d3 = std::numeric_limits<double>::quiet_NaN();            ///< shank

  /// Shortest and longest hip-pitch-joint-to-foot distance.
  double reach_min() const noexcept { return std::abs(d2 - d3); }
  double reach_max() const noexcept { return d2 + d3; }

  /// A point of the platform frame in this leg's mount frame.
  Eigen::Vector3d to_mount_frame(const Eigen::Vector3d& p_platform) const noexcept {
    const double c = std::cos(mount_angle), s = std::sin(mount_angle);
    const double x = p_platform.x() - mount_radius * c, y = p_platform.y() - mount_radius * s;
    return {c * x + s * y, -s * x + c * y, p_platform.z()};
  }
  /// A point of the mount frame in the platform frame.
  Eigen::Vector3d to_platform_frame(const Eigen::Vector3d& p_mount) const noexcept {
    const double c = std::cos(mount_angle), s = std::sin(mount_angle);
    return {mount_radius * c + c * p_mount.x() - s * p_mount.y(), mount_radius * s + s * p_mount.x() + c * p_mount.y(),
            p_mount.z()};
  }
  /// Foot position in the platform frame for leg angles q (eq. 3.4 + mount).
  Eigen::Vector3d foot(const std::array<double, 3>& q) const noexcept {
    const double rho = d1 + d2 * std::cos(q[1]) + d3 * std::cos(q[1] + q[2]);
    return to_platform_frame({rho * std::cos(q[0]), rho * std::sin(q[0]), -(d2 * std::sin(q[1]) + d3 * std::sin(q[1] + q[2]))});
  }
};

/// Outcome of insect_leg_ik.
struct LegIkResult {
  bool reachable = false;
  std::array<double, 3> q{};  ///< (hip yaw, hip pitch, knee); valid only if reachable
  double distance = 0.0;      ///< L: hip-pitch joint to the target
  double reach_min = 0.0, reach_max = 0.0;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< as given (platform frame)

  constexpr bool ok() const noexcept { return reachable; }
  /// "foot_C: target (0.95, 0, -0.6) in the platform frame is 0.934 m from the
  /// hip-pitch joint, outside the leg's reach [0, 0.8] m".
  std::string describe(std::string_view foot) const {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "target (%.6g, %.6g, %.6g) in the platform frame is %.6g m from the hip-pitch joint, "
                  "%s the leg's reach [%.6g, %.6g] m",
                  target.x(), target.y(), target.z(), distance, reachable ? "within" : "outside", reach_min, reach_max);
    return std::string(foot) + ": " + buf;
  }
};

/// Leg angles that put the foot of `leg` at `target` (platform frame), on
/// the knee branch `branch`. `q1_hint` is used only when the target is on
/// the yaw axis. A target within `tolerance` (m) outside the reach is
/// clamped onto it (round-off at a stretched or folded knee).
inline LegIkResult insect_leg_ik(const InsectLeg& leg, const Eigen::Vector3d& target, KneeBranch branch,
                                 double q1_hint = 0.0, double tolerance = 1e-12) {
  LegIkResult r;
  r.target = target;
  r.reach_min = leg.reach_min();
  r.reach_max = leg.reach_max();
  const Eigen::Vector3d p = leg.to_mount_frame(target);
  const double rho = std::hypot(p.x(), p.y());
  const double q1 = rho > 0.0 ? std::atan2(p.y(), p.x()) : q1_hint;
  const double u = rho - leg.d1, w = -p.z();
  r.distance = std::hypot(u, w);
  if (!(r.distance >= r.reach_min - tolerance && r.distance <= r.reach_max + tolerance)) return r;
  double c3 = (u * u + w * w - leg.d2 * leg.d2 - leg.d3 * leg.d3) / (2.0 * leg.d2 * leg.d3);
  c3 = std::fmin(1.0, std::fmax(-1.0, c3));
  const double q3 = (branch == KneeBranch::up ? 1.0 : -1.0) * std::acos(c3);
  const double q2 = std::atan2(w, u) - std::atan2(leg.d3 * std::sin(q3), leg.d2 + leg.d3 * std::cos(q3));
  r.q = {q1, std::remainder(q2, 2.0 * std::numbers::pi), q3};
  r.reachable = true;
  return r;
}

}  // namespace tripodyn::analysis
