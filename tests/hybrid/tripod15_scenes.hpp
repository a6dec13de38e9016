#pragma once
// tripod15 set-ups of the hybrid tests and the benchmark: the posture of
// thesis Fig. 4.1 on every leg (hip yaw 0, hip pitch π/6, knee π/3), whose
// feet are 0.6 m below the platform (leg3's foot height, docs/model-definitions.md:
// z = −(d2 sin q2 + d3 sin(q2 + q3)) = −(0.4·½ + 0.4·1)), and a PD controller
// that holds it.
#include <cmath>

#include "tripod15_runtime.hpp"
#include "tripodyn/tripodyn.hpp"

namespace tripodyn::testing {

using T15 = tripodyn::models::tripod15;

inline constexpr double tripod15_g = 9.81;           // models/tripod15.yaml
inline constexpr double tripod15_foot_depth = 0.6;  // foot below the platform in the posture below

/// The posture with the platform level at height z (its feet at z − 0.6).
inline Vector<T15> tripod15_posture(double z) {
  Vector<T15> q = Vector<T15>::Zero();
  q(2) = z;
  for (int leg = 0; leg < 3; ++leg) {
    q(6 + 3 * leg + 1) = M_PI / 6;
    q(6 + 3 * leg + 2) = M_PI / 3;
  }
  return q;
}

/// τ = −Kp (q − q_ref) − Kd q̇ on the nine joints, zero on the base.
struct HoldPosture {
  Vector<T15> q_ref = tripod15_posture(0.6);
  double kp = 400.0, kd = 20.0;
  Vector<T15> operator()(double, const Vector<T15>& q, const Vector<T15>& qd, Mode<T15>) const {
    Vector<T15> tau = -kp * (q - q_ref) - kd * qd;
    tau.head<6>().setZero();
    return tau;
  }
};

}  // namespace tripodyn::testing
