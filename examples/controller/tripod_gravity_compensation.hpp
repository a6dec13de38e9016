#pragma once
// Gravity compensation for tripod15 standing on its three feet: the
// platform held at a pose, the feet pinned to the ground. The nine leg
// torques tau and the foot forces lambda (on the robot, world axes) must
// balance gravity with the platform's six coordinates unactuated (thesis
// eq. 2.5 at q̇ = q̈ = 0):
//
//   [S^T  J_c^T] [tau; lambda] = g(q),   S = [0 | I_9] (the legs actuated), J_c the feet's Jacobians (9 x 15).
//
// That is 15 equations for 18 unknowns (three feet pushing against each
// other cost nothing): the minimum-norm solution is taken (Eigen's complete
// orthogonal decomposition), the smallest torques and forces that hold the
// pose. Generated functions, the runtime's Data<M> and Eigen only.

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <numbers>

#include "tripod15.hpp"
#include "tripodyn/contact_kinematics.hpp"
#include "tripodyn/data.hpp"
#include "tripodyn/gravity.hpp"
#include "tripodyn/analysis/tripod_legs.hpp"

namespace tripodyn::examples {

using Tripod = tripodyn::models::tripod15;
using TripodVector = Vector<Tripod>;

/// tripod15's legs A, B, C, as its generated header gives them (legs, param).
inline std::array<analysis::InsectLeg, 3> tripod15_legs() {
  std::array<analysis::InsectLeg, 3> legs;
  for (int i = 0; i < 3; ++i) legs[static_cast<std::size_t>(i)] = analysis::insect_leg<Tripod>(Tripod::Params{}, i);
  return legs;
}

/// q of tripod15 with the platform at `base` = (x, y, z, yaw, pitch, roll)
/// (its floating row: Tx Ty Tz Rz Ry Rx) and the feet A, B, C at `feet`
/// (world), knees up; `ok` false if a foot is out of reach.
inline TripodVector standing_configuration(const Eigen::Matrix<double, 6, 1>& base, const std::array<Vector3, 3>& feet, bool& ok) {
  TripodVector q;
  q.head<6>() = base;
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(base[3], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(base[4], Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(base[5], Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  const auto legs = tripod15_legs();
  ok = true;
  for (std::size_t leg = 0; leg < 3; ++leg) {
    const Vector3 in_platform = R.transpose() * (feet[leg] - base.head<3>());
    const analysis::LegIkResult ik = analysis::insect_leg_ik(legs[leg], in_platform, analysis::KneeBranch::up);
    ok = ok && ik.ok();
    q.segment<3>(analysis::first_coordinate<Tripod>(static_cast<int>(leg))) = Vector3(ik.q[0], ik.q[1], ik.q[2]);
  }
  return q;
}

struct GravityCompensation {
  TripodVector tau = TripodVector::Zero();                        ///< zero on the platform's coordinates
  Eigen::Matrix<double, 9, 1> lambda = Eigen::Matrix<double, 9, 1>::Zero();  ///< forces on the feet A, B, C (world), 3 each
  double residual = 0;                                            ///< |S^T tau + J_c^T lambda - g|
};

/// Leg torques and foot forces that hold tripod15 still at q (q̇ = 0).
inline GravityCompensation gravity_compensation(Data<Tripod>& data, const TripodVector& q) {
  contact_jacobians(data, q);                 // J of the three feet: data.J_all
  const TripodVector g = gravity(data, q);    // data.g, from the same sines and cosines
  Eigen::Matrix<double, Tripod::nq, 18> A = Eigen::Matrix<double, Tripod::nq, 18>::Zero();
  A.block<9, 9>(6, 0).setIdentity();
  A.rightCols<9>() = data.J_all.transpose();
  const Eigen::Matrix<double, 18, 1> x = A.completeOrthogonalDecomposition().solve(g);
  GravityCompensation out;
  out.tau.tail<9>() = x.head<9>();
  out.lambda = x.tail<9>();
  out.residual = (A * x - g).norm();
  return out;
}

/// The example's stance: platform 0.35 m up, turned and tilted a little, feet
/// on the ground (z = 0) 0.45 m from the centre below their mounts.
inline TripodVector example_stance(bool& ok) {
  Eigen::Matrix<double, 6, 1> base;
  base << 0.02, -0.01, 0.35, 0.1, 0.05, -0.04;
  const auto legs = tripod15_legs();
  std::array<Vector3, 3> feet;
  for (std::size_t leg = 0; leg < 3; ++leg)
    feet[leg] = Vector3(0.45 * std::cos(legs[leg].mount_angle), 0.45 * std::sin(legs[leg].mount_angle), 0.0);
  return standing_configuration(base, feet, ok);
}

}  // namespace tripodyn::examples
