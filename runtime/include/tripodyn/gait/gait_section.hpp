#pragma once
/// @file gait/gait_section.hpp
// The Poincaré section of the kick-and-swing gait (gait_return_map.hpp) and
// its chart: states of three-leg stance, just after a touchdown, in the
// canonical frame (leg_relabelling.hpp: platform over the origin, yaw 0).
//
// Such a state has its three feet on the ground (3 heights 0) and at rest
// (J q̇ = 0, 9 equations: the impact left them so), and x, y, yaw are 0 by
// the symmetry. What is left, 15 numbers, is the section coordinate s:
//   s(0..8)  = the nine joint angles (hip yaw, hip pitch, knee of legs A, B, C)
//   s(9..14) = platform ẋ, ẏ, ż, yaw rate, pitch rate, roll rate.
// lift(s) solves the rest: the platform's height, pitch and roll that put
// the three feet on the ground (Newton from the level posture: the plane of
// the feet fixes them, with the platform above the feet, uniquely), and the
// legs' joint rates that keep the feet at rest (J_legs q̇_legs =
// −J_platform q̇_platform, 9 x 9). (Solving each knee for its foot's height
// instead is not a chart: a knee has two roots, the shank either side of
// the vertical, and a landed leg may stand on either.)
#include <array>
#include <cmath>
#include <cstddef>

#include <Eigen/Dense>

#include "tripodyn/contact_kinematics.hpp"
#include "tripodyn/data.hpp"
#include "tripodyn/gait/kick_and_swing_step.hpp"

namespace tripodyn::gait {

using SectionCoordinates = Eigen::Matrix<double, 15, 1>;

/// The coordinates of q that s holds, in the order of s(0..8).
template <analysis::TripodModel M>
inline constexpr std::array<int, 9> section_positions{leg_A<M>,     leg_A<M> + 1, leg_A<M> + 2, leg_B<M>,    leg_B<M> + 1,
                                                      leg_B<M> + 2, leg_C<M>,     leg_C<M> + 1, leg_C<M> + 2};
/// The platform's coordinates that lift solves for: height, pitch, roll.
inline constexpr std::array<int, 3> section_platform{height, 4, 5};

/// s of a state of the section (the canonical frame's x, y, yaw, the knees and the legs' rates dropped).
template <analysis::TripodModel M>
SectionCoordinates section_chart(const Vector<M>& q, const Vector<M>& qd) {
  SectionCoordinates s;
  for (std::size_t i = 0; i < section_positions<M>.size(); ++i) s(static_cast<int>(i)) = q(section_positions<M>[i]);
  s.tail<6>() = qd.template head<6>();
  return s;
}

/// The state of s: feet on the ground (|height| < 1e-13 m) and at rest; false if Newton for the platform's
/// height, pitch and roll does not converge. The model's parameters are data's.
template <analysis::TripodModel M>
bool section_lift(const SectionCoordinates& s, Vector<M>& q, Vector<M>& qd, Data<M>& data) {
  q = posture<M>(data.params());
  q.template head<6>().setZero();
  q(height) = stance_height<M>(data.params());
  for (std::size_t i = 0; i < section_positions<M>.size(); ++i) q(section_positions<M>[i]) = s(static_cast<int>(i));
  for (int it = 0;; ++it) {
    Eigen::Vector3d h;
    Eigen::Matrix3d dh;
    for (int k = 0; k < 3; ++k) {
      h(k) = contact_position(data, q, k).z();
      const auto Jk = contact_jacobian(data, q, k);
      for (int j = 0; j < 3; ++j) dh(k, j) = Jk(2, section_platform[static_cast<std::size_t>(j)]);
    }
    if (h.cwiseAbs().maxCoeff() < 1e-13) break;
    if (it == 50) return false;
    const Eigen::Vector3d step = dh.partialPivLu().solve(h);
    if (!step.allFinite()) return false;
    for (int j = 0; j < 3; ++j) q(section_platform[static_cast<std::size_t>(j)]) -= step(j);
  }
  Eigen::Matrix<double, 9, M::nq> J;
  for (int k = 0; k < 3; ++k) J.template middleRows<3>(3 * k) = contact_jacobian(data, q, k);
  qd.setZero();
  qd.template head<6>() = s.tail<6>();
  const Eigen::Matrix<double, 9, 1> rhs = -J.template leftCols<6>() * qd.template head<6>();
  qd.template tail<9>() = J.template rightCols<9>().partialPivLu().solve(rhs);
  return true;
}

}  // namespace tripodyn::gait
