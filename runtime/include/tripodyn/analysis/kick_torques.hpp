#pragma once
/// @file kick_torques.hpp
/// What leg C's motors must hold to kick a tripod over the A-B foot line
/// (thesis §3.2.4, the push of Fig. 4.9 brought to the robot).
///
/// The push pendulum (analysis/push.hpp) needs a moment f* d about its pivot.
/// On the robot in three-leg stance the pivot is the A-B foot line and the
/// push is the ground's force on foot C. Foot C is on the ground, at the
/// horizontal distance h_C from the line, so a horizontal force there has no
/// moment about it: the smallest force that gives the moment is vertical,
///
///     n = moment / h_C,   λ_C = (0, 0, n)  (ground on foot C, world axes),
///
/// and the motors of leg C hold it with τ_C = −J_C,lᵀ λ_C (the model's joint
/// convention D q̈ + h = τ + Jᵀ λ, as in three_leg_stance.hpp): hip yaw, hip
/// pitch, knee. This is the kick's share on top of the stance's own static
/// torques, at the stance posture at t = 0 of the three-leg-stance setup.

#include <Eigen/Core>

#include "tripodyn/analysis/three_leg_stance.hpp"

namespace tripodyn::analysis {

struct KickTorques {
  StanceError error = StanceError::none;
  std::string message;
  double moment = 0.0;               ///< about the A-B foot line, N m
  double foot_line_distance = 0.0;   ///< h_C, m
  double normal_force = 0.0;         ///< n, N
  Eigen::Vector3d tau = Eigen::Vector3d::Zero();  ///< leg C: hip yaw, hip pitch, knee, N m
  bool ok() const noexcept { return error == StanceError::none; }
};

/// Leg C's joint torques for a vertical kick of `moment` about the A-B foot
/// line, at the stance posture of `setup` (its t = 0).
template <TripodModel M>
KickTorques kick_torques(const typename M::Params& p, double moment, ThreeLegStanceSetup setup = {}) {
  KickTorques out;
  out.moment = moment;
  setup.steps = 1;
  const auto k = M::constants(p);
  const ThreeLegStanceResult<M> st = three_leg_stance<M>(p, k, setup);
  if (!st.ok()) {
    out.error = st.error;
    out.message = st.message;
    return out;
  }
  const Vector<M>& q = st.samples.front().q;
  out.foot_line_distance = st.hc;
  out.normal_force = moment / st.hc;
  typename M::Trig tr;
  M::trig(q.data(), tr);
  ContactJacobian<M> J;
  M::contact_jacobian(foot_contact<M>(leg_C), tr, q.data(), k, J.data());
  const Eigen::Vector3d lambda(0.0, 0.0, out.normal_force);
  out.tau = -J.template middleCols<3>(first_coordinate<M>(leg_C)).transpose() * lambda;
  return out;
}

}  // namespace tripodyn::analysis
