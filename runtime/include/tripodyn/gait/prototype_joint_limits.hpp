#pragma once
/// @file gait/prototype_joint_limits.hpp
/// The prototype's joint limits, copied from models/prototype.urdf (the
/// `<limit>` of each revolute joint: every leg has the same three). The
/// URDF's joint angles are tripod15's coordinates (tests/urdf compares the
/// imported model with tripod15 at the same q), so the limits apply to the
/// coordinates of leg A, B and C as they are. The URDF's `effort` (5 N m) is
/// its author's bound, not a measured motor: the motors' torques are thesis
/// Table 3.10's (analysis/motor_table.hpp).

#include <array>

namespace tripodyn::gait {

struct JointLimit {
  const char* joint;  ///< the URDF joint's name without the leg's letter
  double lower;       ///< rad
  double upper;       ///< rad
  double effort;      ///< N m
  double velocity;    ///< rad/s
};

/// Hip yaw, hip pitch, knee of one leg (the order of a leg's coordinates), models/prototype.urdf.
inline constexpr std::array<JointLimit, 3> prototype_joint_limits{{
    {"_hip_yaw", -1.57, 1.57, 5.0, 6.0},
    {"_hip_pitch", -1.57, 1.57, 5.0, 6.0},
    {"_knee", -2.6, 2.6, 5.0, 6.0},
}};

}  // namespace tripodyn::gait
