#pragma once
/// @file gait/leg_relabelling.hpp
// The symmetries of a tripod (tripod15, tripod15_rt: any TripodModel) that make a gait of kick-and-swing steps a
// fixed point (gait_return_map.hpp):
//
//  - relabel: the legs' names turned by one place, (A, B, C) ← (B, C, A).
//    The legs are identical and mounted at 2π/3, −2π/3 and 0 about the
//    platform's z axis (M::legs of the generated header), so the same robot is
//    described with the platform frame turned by α = 2π/3 about its own z
//    axis, R' = R Rz(α), and the leg mounted at angle β + α in the old frame
//    named as the one at β: leg A (at 2π/3) becomes the new C, C the new B.
//    Nothing physical changes: feet, energies and velocities are the same.
//    Applied three times it turns the frame by 2π: the identity.
//  - to_canonical_frame: the world frame moved by the rigid motion
//    (horizontal translation, yaw) that puts the platform centre over the
//    origin with yaw 0. Gravity is vertical and the ground the plane z = 0,
//    so the dynamics does not see it.
#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "tripodyn/analysis/tripod_legs.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn::gait {

/// Rz(ψ) Ry(θ) Rx(φ): the platform orientation of Z-Y-X Euler angles (yaw, pitch, roll).
inline Eigen::Matrix3d zyx_rotation(const Eigen::Vector3d& ypr) {
  using Eigen::AngleAxisd;
  return (AngleAxisd(ypr(0), Eigen::Vector3d::UnitZ()) * AngleAxisd(ypr(1), Eigen::Vector3d::UnitY()) *
          AngleAxisd(ypr(2), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// The Z-Y-X Euler angles of R (pitch in (−π/2, π/2)).
inline Eigen::Vector3d zyx_angles(const Eigen::Matrix3d& R) {
  return {std::atan2(R(1, 0), R(0, 0)), -std::asin(std::clamp(R(2, 0), -1.0, 1.0)), std::atan2(R(2, 1), R(2, 2))};
}

/// E with ω = E (ψ̇, θ̇, φ̇): the world angular velocity of Z-Y-X Euler rates.
inline Eigen::Matrix3d zyx_rate_matrix(const Eigen::Vector3d& ypr) {
  using Eigen::AngleAxisd;
  const Eigen::Matrix3d Rz = AngleAxisd(ypr(0), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d Ry = AngleAxisd(ypr(1), Eigen::Vector3d::UnitY()).toRotationMatrix();
  Eigen::Matrix3d E;
  E << Eigen::Vector3d::UnitZ(), Rz * Eigen::Vector3d::UnitY(), Rz * Ry * Eigen::Vector3d::UnitX();
  return E;
}

/// Which old leg (and foot) each new one is: new leg k is old leg relabelled_foot(k).
inline constexpr int relabelled_foot(int k) { return (k + 1) % 3; }

/// The platform frame's turn of the relabelling: from leg C's mount to leg A's (2π/3, the header's legs).
template <analysis::TripodModel M>
double relabelling_turn() {
  return M::legs[analysis::leg_A].mount_angle - M::legs[analysis::leg_C].mount_angle;
}

/// The state with the legs renamed (A, B, C) ← (B, C, A) and the platform frame turned by 2π/3 about its z axis.
template <analysis::TripodModel M>
void relabel(Vector<M>& q, Vector<M>& qd) {
  const Vector<M> q0 = q, qd0 = qd;
  const Eigen::Vector3d ypr = q0.template segment<3>(3);
  const Eigen::Vector3d omega = zyx_rate_matrix(ypr) * qd0.template segment<3>(3);  // unchanged: the same motion
  const Eigen::Matrix3d R = zyx_rotation(ypr) * Eigen::AngleAxisd(relabelling_turn<M>(), Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d ypr_new = zyx_angles(R);
  q.template segment<3>(3) = ypr_new;
  qd.template segment<3>(3) = zyx_rate_matrix(ypr_new).lu().solve(omega);
  using analysis::first_coordinate;
  for (int k = 0; k < 3; ++k) {
    q.template segment<3>(first_coordinate<M>(k)) = q0.template segment<3>(first_coordinate<M>(relabelled_foot(k)));
    qd.template segment<3>(first_coordinate<M>(k)) = qd0.template segment<3>(first_coordinate<M>(relabelled_foot(k)));
  }
}

/// The state in the world frame moved so that the platform centre is over the origin with yaw 0.
template <analysis::TripodModel M>
void to_canonical_frame(Vector<M>& q, Vector<M>& qd) {
  const Eigen::Rotation2Dd turn(-q(3));
  q(3) = 0.0;  // Z-Y-X: a turn of the world about z changes the yaw alone (and none of the Euler rates)
  q.template head<2>().setZero();
  qd.template head<2>() = turn * Eigen::Vector2d(qd.template head<2>());
}

}  // namespace tripodyn::gait
