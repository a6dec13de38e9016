#pragma once
// The Poincaré section of the kick-and-swing gait (gait_return_map.hpp) and
// its chart: states of three-leg stance, just after a touchdown, in the
// canonical frame (leg_relabelling.hpp: platform over the origin, yaw 0).
//
// Such a state has its three feet on the ground (3 heights 0) and at rest
// (J q̇ = 0, 9 equations: the impact left them so), and x, y, yaw are 0 by
// the symmetry. What is left, 15 numbers, is the section coordinate s:
//   s(0..8)  = platform z, pitch, roll; hip yaw and hip pitch of legs A, B, C
//   s(9..14) = platform ẋ, ẏ, ż, yaw rate, pitch rate, roll rate.
// lift(s) solves the rest: each knee puts its foot on the ground (Newton in
// the knee angle, branch of the stance posture), the legs' joint rates keep
// the feet at rest (J_legs q̇_legs = −J_platform q̇_platform, 9 x 9).
#include <array>
#include <cmath>

#include <Eigen/Dense>

#include "kick_and_swing.hpp"

namespace kick_and_swing {

using SectionCoordinates = Eigen::Matrix<double, 15, 1>;

/// The coordinates of q that s holds, in the order of s(0..8).
inline constexpr std::array<int, 9> section_positions{2, 4, 5, leg_A, leg_A + 1, leg_B, leg_B + 1, leg_C, leg_C + 1};

/// s of a state of the section (the canonical frame's x, y, yaw, the knees and the legs' rates dropped).
inline SectionCoordinates section_chart(const Vec& q, const Vec& qd) {
  SectionCoordinates s;
  for (std::size_t i = 0; i < section_positions.size(); ++i) s(static_cast<int>(i)) = q(section_positions[i]);
  s.tail<6>() = qd.head<6>();
  return s;
}

/// The state of s: feet on the ground (|height| < 1e-13 m) and at rest; false if a knee finds no root.
inline bool section_lift(const SectionCoordinates& s, Vec& q, Vec& qd, tripodyn::Data<M>& data) {
  q = posture();
  q.head<6>().setZero();
  for (std::size_t i = 0; i < section_positions.size(); ++i) q(section_positions[i]) = s(static_cast<int>(i));
  const int knees[3] = {leg_A + 2, leg_B + 2, leg_C + 2};
  for (int k = 0; k < 3; ++k) {
    for (int it = 0;; ++it) {
      const double h = tripodyn::contact_position(data, q, k).z();
      if (std::abs(h) < 1e-13) break;
      const double dh = tripodyn::contact_jacobian(data, q, k)(2, knees[k]);
      if (it == 50 || !(std::abs(dh) > 1e-9)) return false;
      q(knees[k]) -= h / dh;
    }
  }
  Eigen::Matrix<double, 9, M::nq> J;
  for (int k = 0; k < 3; ++k) J.middleRows<3>(3 * k) = tripodyn::contact_jacobian(data, q, k);
  qd.setZero();
  qd.head<6>() = s.tail<6>();
  const Eigen::Matrix<double, 9, 1> rhs = -J.leftCols<6>() * qd.head<6>();
  qd.tail<9>() = J.rightCols<9>().partialPivLu().solve(rhs);
  return true;
}

}  // namespace kick_and_swing
