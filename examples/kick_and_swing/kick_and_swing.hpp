#pragma once
// The kick-and-swing step of tripod15 (thesis §3.2), as a controller of the
// hybrid simulator (tripodyn/hybrid/simulate_hybrid.hpp), built from the
// generated model and the runtime alone:
//
//  1. three-leg stance (held as in 3.): the back leg C kicks — a torque on its hip pitch
//     pushes foot C into the ground (the platform's C side rises), then pulls
//     it back, until foot C's normal force crosses 0: lift-off;
//  2. two-leg stance on feet A and B: legs A and B held in their posture by
//     PD control, the tilt φ about the A-B foot line passive (no torque acts
//     on it), and the swing leg C on a virtual holonomic constraint of the
//     tilt, q_C = Φ(φ), by computed torque on the constrained dynamics:
//     foot C clears the ground and moves outward, and the constraint puts it
//     on the ground at the tilt φ_land, where it lands: touchdown, impact;
//  3. three-leg stance again: every leg held (PD, softer) at the joint angles
//     that level the platform at 0.6 m over the centroid of the feet where
//     they stand (stance_reference: analysis/leg_ik.hpp).
//
// The tilt. Feet A and B are symmetric about the platform's x axis and leg C
// lies on it, so the motion stays in the x-z plane (y, yaw, roll stay 0) and
// the A-B foot line is parallel to y: the tilt is the platform's pitch q5
// (positive: the C side down). Legs A and B held, the robot turns rigidly
// about that line, and a point at (X, Z) from the line (platform frame, X
// along x, Z up) is at height H = Z cos φ − X sin φ.
//
// The constraint. Φ(φ) puts foot C at X(φ) = X_land + k_x (φ − φ_land),
// Z(φ) = X(φ) tan φ_land + k_z (φ_land − φ) from the foot line (through leg
// C's inverse kinematics, analysis/leg_ik.hpp): then
// H(φ) = cos φ [X (tan φ_land − tan φ) + k_z (φ_land − φ)] > 0 for φ < φ_land
// and H(φ_land) = 0 — the foot is off the ground on the whole swing and
// lands at the tilt φ_land, X_land from the foot line.
#include <array>
#include <cmath>

#include <Eigen/Dense>

#include "tripod15.hpp"
#include "tripodyn/analysis/tripod_legs.hpp"
#include "tripodyn/tripodyn.hpp"

namespace kick_and_swing {

using M = tripodyn::models::tripod15;
using Vec = tripodyn::Vector<M>;
using Mode = tripodyn::Mode<M>;

// first coordinate of each leg, from the generated header's legs
inline constexpr int leg_A = tripodyn::analysis::first_coordinate<M>(tripodyn::analysis::leg_A);
inline constexpr int leg_B = tripodyn::analysis::first_coordinate<M>(tripodyn::analysis::leg_B);
inline constexpr int leg_C = tripodyn::analysis::first_coordinate<M>(tripodyn::analysis::leg_C);
/// Leg `leg` (0, 1, 2 = A, B, C) of tripod15 as its generated header gives it (legs, param).
inline tripodyn::analysis::InsectLeg insect_leg(int leg) { return tripodyn::analysis::insect_leg<M>(M::Params{}, leg); }
inline constexpr int pitch = 4;                         // q5: the tilt about the A-B foot line
inline constexpr double hip_pitch0 = M_PI / 6, knee0 = M_PI / 3;  // the posture of thesis Fig. 4.1

/// The stance posture, platform level at height z (feet 0.6 m below it: leg3's
/// foot depth d2 sin q2 + d3 sin(q2 + q3) = 0.4·½ + 0.4·1, docs/model-definitions.md).
inline Vec posture(double z = 0.6) {
  Vec q = Vec::Zero();
  q(2) = z;
  for (int leg : {leg_A, leg_B, leg_C}) {
    q(leg + 1) = hip_pitch0;
    q(leg + 2) = knee0;
  }
  return q;
}

struct StepParameters {
  double kp = 1500.0, kd = 40.0;           ///< PD of the held legs, N m/rad, N m s/rad
  double kp_land = 150.0, kd_land = 5.0;   ///< ... in three-leg stance after the step
  double push = 20.0;                      ///< kick: extra hip-pitch torque of leg C, N m, for t < push_time
  double push_time = 0.08;                 ///< s
  double pull = -10.0;                     ///< then this torque, until lift-off, N m
  double phi_land = 0.04;                  ///< tilt at which foot C lands, rad
  double step = 0.05;                      ///< foot C lands this much further out than it stood, m
  double k_x = 0.5, k_z = 0.2;             ///< the constraint's shape, m/rad
  double kp_swing = 4000.0, kd_swing = 120.0;  ///< error dynamics of the constraint, 1/s², 1/s
  /// The kick begins at this time, s; before it the three legs are held, the gains rising from (kp_land, kd_land)
  /// at t = 0 to (kp, kd) and the reference moving from settle_from() to stance_reference (a smoothstep: a
  /// stance just after an impact starts soft and where it is).
  double kick_start = 0.0;
  /// Whether a three-leg stance with foot C out by half the step or more is the stance after the step
  /// (kp_land, no kick); false: three-leg stance is always the kick (a return map stops at the touchdown).
  bool stance_after_step = true;
};

/// The kick-and-swing controller: τ = u(t, q, q̇, mode).
class StepController {
 public:
  explicit StepController(const StepParameters& p = {}) : p_(p), data_() {
    const tripodyn::analysis::InsectLeg leg_a = insect_leg(0);
    const Eigen::Vector3d foot_a = leg_a.foot({0.0, hip_pitch0, knee0});
    line_x_ = foot_a.x();
    line_z_ = foot_a.z();
    x_stand_ = leg_c_.foot({0.0, hip_pitch0, knee0}).x() - line_x_;
    x_land_ = x_stand_ + p.step;
  }

  /// τ for the phase that the mode and the state say: the kick (three feet, foot C where it stood), the
  /// swing (feet A and B), the stance after the step (three feet, foot C out where it landed).
  Vec operator()(double t, const Vec& q, const Vec& qd, Mode mode) {
    if (mode == Mode::of({0, 1})) return swung_ = true, swing(q, qd, mode);
    // landed, in a gait: the next step's hold at its t = 0 (settle_from = q), which the impact's mode resolution sees
    if (mode == Mode::all() && swung_ && !p_.stance_after_step) return hold(q, qd, q, p_.kp_land, p_.kd_land);
    if (mode == Mode::all() && p_.stance_after_step && stepped(q))
      return hold(q, qd, stance_reference(q), p_.kp_land, p_.kd_land);
    if (mode == Mode::all()) stance_ref_ = stance_reference(q);  // constant while the three feet are pinned
    if (mode == Mode::all() && t < p_.kick_start) {
      const double u = t / p_.kick_start, blend = u * u * (3 - 2 * u);  // smoothstep: no jump of τ at the kick
      const Vec ref = settle_from_ + blend * (stance_ref_ - settle_from_);
      return hold(q, qd, ref, p_.kp_land + blend * (p_.kp - p_.kp_land), p_.kd_land + blend * (p_.kd - p_.kd_land));
    }
    Vec tau = hold(q, qd, stance_ref_, p_.kp, p_.kd);
    if (mode == Mode::all()) tau(leg_C + 1) += t < p_.kick_start + p_.push_time ? p_.push : p_.pull;
    return tau;
  }

  /// The configuration the hold before the kick starts from (its reference moves from there to
  /// stance_reference): the state at t = 0, e.g. just after the impact of the previous step.
  void settle_from(const Vec& q0) { settle_from_ = q0; }

  /// Three-leg stance: the joint angles that put the platform level at height 0.6 over the centroid of
  /// the feet, with each foot where it is (inverse kinematics, analysis/leg_ik.hpp); constant while the feet are pinned.
  Vec stance_reference(const Vec& q) {
    Eigen::Vector3d feet[3], centre = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      feet[k] = tripodyn::contact_position(data_, q, k);
      centre += feet[k] / 3.0;
    }
    Vec ref = posture();
    ref(0) = centre.x();
    ref(1) = centre.y();
    const double cy = std::cos(q(3)), sy = std::sin(q(3));
    ref(3) = q(3);
    const tripodyn::analysis::InsectLeg legs[3] = {insect_leg(0), insect_leg(1), leg_c_};
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d d = feet[k] - Eigen::Vector3d(ref(0), ref(1), ref(2));
      const Eigen::Vector3d target(cy * d.x() + sy * d.y(), -sy * d.x() + cy * d.y(), d.z());  // platform frame
      const tripodyn::analysis::LegIkResult ik = tripodyn::analysis::insect_leg_ik(legs[k], target, tripodyn::analysis::KneeBranch::up);
      if (ik.ok()) ref.segment<3>(leg_A + 3 * k) = Eigen::Vector3d(ik.q[0], ik.q[1], ik.q[2]);
    }
    return ref;
  }

  /// Whether foot C stands out where the step puts it (from the feet's positions: a function of q alone).
  bool stepped(const Vec& q) { return foot_c_from_line(q) > x_stand_ + 0.5 * p_.step; }

  /// Φ(φ): leg C's (hip yaw, hip pitch, knee) on the constraint at tilt φ.
  Eigen::Vector3d constraint(double phi) const {
    const double X = x_land_ + p_.k_x * (phi - p_.phi_land);
    const double Z = X * std::tan(p_.phi_land) + p_.k_z * (p_.phi_land - phi);
    const tripodyn::analysis::LegIkResult ik =
        tripodyn::analysis::insect_leg_ik(leg_c_, Eigen::Vector3d(X + line_x_, 0.0, Z + line_z_), tripodyn::analysis::KneeBranch::up);
    return Eigen::Vector3d(ik.q[0], ik.q[1], ik.q[2]);
  }
  const StepParameters& parameters() const { return p_; }
  double x_stand() const { return x_stand_; }  ///< foot C from the foot line before the step, m
  double x_land() const { return x_land_; }    ///< ... where the constraint lands it, m

  /// Foot C's distance from the A-B foot line (world x), m.
  double foot_c_from_line(const Vec& q) {
    const double x_line = 0.5 * (tripodyn::contact_position(data_, q, 0).x() + tripodyn::contact_position(data_, q, 1).x());
    return tripodyn::contact_position(data_, q, 2).x() - x_line;
  }

 private:
  /// PD on the nine joints towards q_ref; no torque on the platform's coordinates.
  static Vec hold(const Vec& q, const Vec& qd, const Vec& q_ref, double kp, double kd) {
    Vec tau = -kp * (q - q_ref) - kd * qd;
    tau.head<6>().setZero();
    return tau;
  }

  /// Two-leg stance: legs A and B held, leg C on q_C = Φ(φ) by computed torque. The constrained dynamics
  /// is affine in τ: q̈ = a0 + G τ_C, with a0 and G's columns from four evaluations; leg C's torques give
  /// ÿ = −kp y − kd ẏ for y = q_C − Φ(φ), ÿ = q̈_C − Φ′ φ̈ − Φ″ φ̇².
  Vec swing(const Vec& q, const Vec& qd, Mode mode) {
    Vec tau = hold(q, qd, stance_ref_, p_.kp, p_.kd);  // legs A and B where the three-leg stance held them
    tau.segment<3>(leg_C).setZero();
    const double phi = q(pitch), dphi = qd(pitch), h = 1e-4;
    const Eigen::Vector3d c0 = constraint(phi), cp = constraint(phi + h), cm = constraint(phi - h);
    const Eigen::Vector3d d1 = (cp - cm) / (2 * h), d2 = (cp - 2 * c0 + cm) / (h * h);  // Φ′, Φ″
    tripodyn::constrained_dynamics(data_, q, qd, tau, mode);
    const Vec a0 = data_.qdd;
    Eigen::Matrix3d LG;
    for (int i = 0; i < 3; ++i) {
      Vec tau_i = tau;
      tau_i(leg_C + i) += 1.0;
      tripodyn::constrained_dynamics(data_, q, qd, tau_i, mode);
      const Vec g = data_.qdd - a0;
      LG.col(i) = g.segment<3>(leg_C) - d1 * g(pitch);
    }
    const Eigen::Vector3d y = q.segment<3>(leg_C) - c0, yd = qd.segment<3>(leg_C) - d1 * dphi;
    const Eigen::Vector3d rhs = -p_.kp_swing * y - p_.kd_swing * yd + d2 * dphi * dphi -
                                (a0.segment<3>(leg_C) - d1 * a0(pitch));
    tau.segment<3>(leg_C) = LG.partialPivLu().solve(rhs);
    return tau;
  }

  StepParameters p_;
  tripodyn::Data<M> data_;  // the controller's own workspace for the constrained dynamics
  Vec settle_from_ = posture();  // settle_from()
  bool swung_ = false;           // called in two-leg stance: foot C has lifted off
  Vec stance_ref_ = posture();   // the last three-leg stance's reference: legs A and B are held there in the swing
  tripodyn::analysis::InsectLeg leg_c_ = insect_leg(2);
  double line_x_ = 0.0, line_z_ = 0.0, x_stand_ = 0.0, x_land_ = 0.0;
};

}  // namespace kick_and_swing
