#pragma once
/// @file gait/kick_and_swing_step.hpp
/// The kick-and-swing step of a tripod (thesis §3.2), as a controller of the
/// hybrid simulator (tripodyn/hybrid/simulate_hybrid.hpp), built from the
/// generated model and the runtime alone, for any TripodModel M (tripod15,
/// tripod15_rt at runtime masses and lengths: the legs' geometry comes from
/// M::legs and M::param at the Params given):
///
///  1. three-leg stance (held as in 3.): the back leg C kicks — a torque on its hip pitch
///     pushes foot C into the ground (the platform's C side rises), then pulls
///     it back, until foot C's normal force crosses 0: lift-off;
///  2. two-leg stance on feet A and B: legs A and B held in their posture by
///     PD control, the tilt φ about the A-B foot line passive (no torque acts
///     on it), and the swing leg C on a virtual holonomic constraint of the
///     tilt, q_C = Φ(φ), by computed torque on the constrained dynamics:
///     foot C clears the ground and moves outward, and the constraint puts it
///     on the ground at the tilt φ_land, where it lands: touchdown, impact;
///  3. three-leg stance again: every leg held (PD, kp_land) at the joint angles
///     that level the platform at the posture's height over the centroid of
///     the feet where they stand (stance_reference: analysis/leg_ik.hpp).
///
/// The tilt. Feet A and B are symmetric about the platform's x axis and leg C
/// lies on it, so the motion stays in the x-z plane (y, yaw, roll stay 0) and
/// the A-B foot line is parallel to y: the tilt is the platform's pitch q5
/// (positive: the C side down). Legs A and B held, the robot turns rigidly
/// about that line, and a point at (X, Z) from the line (platform frame, X
/// along x, Z up) is at height H = Z cos φ − X sin φ.
///
/// The constraint. Φ(φ) puts foot C at X(φ) = X_land + k_x (φ − φ_land),
/// Z(φ) = X(φ) tan φ_land + k_z (φ_land − φ) from the foot line (through leg
/// C's inverse kinematics, analysis/leg_ik.hpp): then
/// H(φ) = cos φ [X (tan φ_land − tan φ) + k_z (φ_land − φ)] > 0 for φ < φ_land
/// and H(φ_land) = 0 — the foot is off the ground on the whole swing and
/// lands at the tilt φ_land, X_land from the foot line.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>

#include <Eigen/Dense>

#include "tripodyn/analysis/leg_ik.hpp"
#include "tripodyn/analysis/tripod_legs.hpp"
#include "tripodyn/constrained_dynamics.hpp"
#include "tripodyn/contact_kinematics.hpp"
#include "tripodyn/data.hpp"
#include "tripodyn/gravity.hpp"
#include "tripodyn/hybrid/event.hpp"

namespace tripodyn::gait {

/// First coordinate (hip yaw) of leg A, B, C, from the generated header's legs.
template <analysis::TripodModel M>
inline constexpr int leg_A = analysis::first_coordinate<M>(analysis::leg_A);
template <analysis::TripodModel M>
inline constexpr int leg_B = analysis::first_coordinate<M>(analysis::leg_B);
template <analysis::TripodModel M>
inline constexpr int leg_C = analysis::first_coordinate<M>(analysis::leg_C);
inline constexpr int pitch = 4;  ///< q5: the tilt about the A-B foot line
inline constexpr int height = 2;  ///< q3: the platform's height
/// The smoothstep u² (3 − 2u): 0 at u = 0, 1 at u = 1, flat at both (no jump of a rate where a blend
/// starts or ends); u in [0, 1].
inline constexpr double smoothstep(double u) { return u * u * (3 - 2 * u); }
inline constexpr double hip_pitch0 = std::numbers::pi / 6, knee0 = std::numbers::pi / 3;  ///< thesis Fig. 4.1's posture

/// The platform's height over the feet in the posture of Fig. 4.1 (hip pitch π/6, knee π/3):
/// d2 sin q2 + d3 sin(q2 + q3), 0.6 m for tripod15's 0.4 m links, 0.3 m for the prototype's 0.2 m.
template <analysis::TripodModel M>
double stance_height(const typename M::Params& params) {
  return -analysis::insect_leg<M>(params, analysis::leg_A).foot({0.0, hip_pitch0, knee0}).z();
}

/// The stance posture: platform level at height z (< 0: stance_height) over the origin, legs at Fig. 4.1's angles.
template <analysis::TripodModel M>
Vector<M> posture(const typename M::Params& params, double z = -1.0) {
  Vector<M> q = Vector<M>::Zero();
  q(height) = z < 0.0 ? stance_height<M>(params) : z;
  for (int leg : {leg_A<M>, leg_B<M>, leg_C<M>}) {
    q(leg + 1) = hip_pitch0;
    q(leg + 2) = knee0;
  }
  return q;
}

struct StepParameters {
  /// PD of the held legs, N m/rad, N m s/rad: the single step's stiff hold (examples/kick_and_swing); the gait's
  /// is soft, gait_parameters() (gait_return_map.hpp).
  double kp = 1500.0, kd = 40.0;
  double kp_land = 150.0, kd_land = 5.0;  ///< ... in three-leg stance after the step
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

  // --- the friction-feasible and the sideways step (defaults: off, the step above) --------------------------------
  /// The push rises from 0 by a smoothstep over this time, s (0: at once). A torque that jumps makes the
  /// feet's forces jump with it (λ is affine in τ): the first sample of an instant push was the orbit's
  /// worst friction ratio.
  double push_ramp = 0.0;
  /// The push turns into the pull by a smoothstep over this time after kick_start + push_time, s (0: at
  /// once). Foot C's normal force then falls through 0 in the flow (a lift-off the state triggers) instead
  /// of jumping through it at the switch.
  double pull_ramp = 0.0;
  /// Three-leg stance: + the joint torques that hold q statically on normal forces alone (static_torques):
  /// a soft hold keeps its posture (a PD alone sags by τ / kp), and a stance that starts after an impact,
  /// its hold's error zero, does not sag while the error builds up.
  bool gravity_feedforward = false;
  /// Every stance: the internal forces (the feet pushing against each other along the lines between
  /// them, which move nothing) chosen to minimise Σ_k (|λ_t,k| / λ_n,k)² (distribute_forces).
  bool distribute_forces = false;
  double min_normal_weight = 1.0;  ///< N: distribute_forces weighs foot k by 1 / max(λ_n,k, this)
  /// The stance reference's yaw from the feet: the platform turned so that its legs' mounts point, on
  /// average, at their feet from the feet's centroid (false: the yaw of q, never corrected).
  bool face_feet = false;
  /// Foot C lands this much to the side (platform y) of the platform's x axis, m; the constraint's y moves
  /// there by a smoothstep in the tilt from phi_lift to side_end · phi_land (at rest sideways when it lands).
  double step_side = 0.0;
  double phi_lift = 0.0;  ///< rad
  double side_end = 0.7;
};

/// The times on the step's clock at which the controller's τ jumps: the push's start and its switch to the pull
/// (for HybridOptions::switch_times, which stops the integration at them instead of stepping across).
inline std::array<double, 2> switch_times(const StepParameters& p) { return {p.kick_start, p.kick_start + p.push_time}; }

/// The kick-and-swing controller: τ = u(t, q, q̇, mode).
template <analysis::TripodModel M>
class StepController {
 public:
  using Vec = Vector<M>;
  using Params = typename M::Params;

  explicit StepController(const StepParameters& p = {}, const Params& params = Params{})
      : p_(p), data_(params), settle_from_(posture<M>(params)), stance_ref_(settle_from_), z_stance_(stance_height<M>(params)) {
    for (int k = 0; k < 3; ++k) legs_[k] = analysis::insect_leg<M>(params, k);
    const Eigen::Vector3d foot_a = legs_[0].foot({0.0, hip_pitch0, knee0});
    line_x_ = foot_a.x();
    line_z_ = foot_a.z();
    x_stand_ = legs_[2].foot({0.0, hip_pitch0, knee0}).x() - line_x_;
    x_land_ = x_stand_ + p.step;
  }

  /// τ for the phase that the mode and the state say: the kick (three feet, foot C where it stood), the
  /// swing (feet A and B), the stance after the step (three feet, foot C out where it landed).
  Vec operator()(double t, const Vec& q, const Vec& qd, Mode<M> mode);

  /// τ = (*this)(t, q, q̇, mode) and the constrained dynamics under it in data with these options (what
  /// constrained_dynamics(data, q, q̇, τ, mode, opt) gives, up to rounding: hybrid/flow.hpp's
  /// DynamicsController). The swing's computed torque solves the dynamics at its τ already (swing): its
  /// q̈ and λ are those, not a second solve.
  ConstrainedDynamicsResult torques_and_dynamics(Data<M>& data, double t, const Vec& q, const Vec& qd, Mode<M> mode,
                                                 const ConstraintOptions& opt, Vec& tau);

  /// The torques of the phase alone (before static_torques and distribute_forces).
  Vec phase_torques(double t, const Vec& q, const Vec& qd, Mode<M> mode);

  /// The configuration the hold before the kick starts from (its reference moves from there to
  /// stance_reference): the state at t = 0, e.g. just after the impact of the previous step.
  void settle_from(const Vec& q0) { settle_from_ = q0; }

  /// Three-leg stance: the joint angles that put the platform level at the posture's height over the
  /// centroid of the feet, with each foot where it is (inverse kinematics, analysis/leg_ik.hpp); constant
  /// while the feet are pinned.
  Vec stance_reference(const Vec& q);

  /// Whether foot C stands out where the step puts it (from the feet's positions: a function of q alone).
  bool stepped(const Vec& q) { return foot_c_from_line(q) > x_stand_ + 0.5 * p_.step; }

  /// Φ(φ): leg C's (hip yaw, hip pitch, knee) on the constraint at tilt φ.
  Eigen::Vector3d constraint(double phi) const;
  /// The reference legs A and B are held at in the swing: the last three-leg stance's stance_reference
  /// (what a step's tangent, gait_variational.hpp, differentiates and sets).
  const Vec& swing_hold_reference() const { return stance_ref_; }
  void set_swing_hold_reference(const Vec& ref) { stance_ref_ = ref; }
  const StepParameters& parameters() const { return p_; }
  const Params& params() const { return data_.params(); }
  double x_stand() const { return x_stand_; }  ///< foot C from the foot line before the step, m
  double x_land() const { return x_land_; }    ///< ... where the constraint lands it, m

  /// Foot C's distance from the A-B foot line (world x), m.
  double foot_c_from_line(const Vec& q);

  /// τ = g(q) − Jᵀ λ* on the joints (zero on the platform), λ* the feet's normal forces that carry the
  /// platform's rows of g (6 equations, 3 unknowns, consistent: gravity is vertical): with it q̈ = 0 at
  /// q̇ = 0, whatever q is (three feet pinned).
  Vec static_torques(const Vec& q);

 private:
  /// Leg C's extra hip-pitch torque of the kick at t: the push (rising by push_rise), then the pull (reached
  /// by a smoothstep over pull_ramp).
  double kick_torque(double t) const {
    const double t_switch = p_.kick_start + p_.push_time;
    if (t < t_switch) return p_.push * push_rise(t);
    if (!(p_.pull_ramp > 0.0) || t >= t_switch + p_.pull_ramp) return p_.pull;
    const double blend = smoothstep((t - t_switch) / p_.pull_ramp);
    return p_.pull + (1 - blend) * (p_.push * push_rise(t) - p_.pull);
  }

  /// The push's factor at t: a smoothstep from 0 at kick_start to 1 at kick_start + push_ramp.
  double push_rise(double t) const {
    if (!(p_.push_ramp > 0.0) || t >= p_.kick_start + p_.push_ramp) return 1.0;
    const double u = std::max(0.0, (t - p_.kick_start) / p_.push_ramp);
    return smoothstep(u);
  }

  /// The yaw at which the legs' mounts point, on average (circular mean), from the feet's centroid at their
  /// feet: ψ = arg Σ_k exp(i (angle(p_k − c) − mount_k)), the branch nearest `near`.
  static double facing_yaw(const Eigen::Vector3d (&feet)[3], const Eigen::Vector3d& centre, double near);

  /// The feet's internal forces. Δτ = −Jᵀ Δλ with J_platformᵀ Δλ = 0 (no net force or moment on the
  /// robot: equal and opposite forces along the line through two feet) leaves q̈ as it is and changes λ
  /// by Δλ (D q̈ + h = τ + Jᵀ λ, J q̈ = −J̇ q̇). Δλ = N a, N's columns those pairs (3 for three feet, 1
  /// for two), a the least squares of Σ_k |λ_t,k + Δλ_t,k|² / max(λ_n,k, min_normal_weight)². The feet
  /// are on the ground plane, so these forces are horizontal and λ_n is kept.
  template <int NF>
  void distribute_forces(const Vec& q, const Vec& qd, Vec& tau, Mode<M> mode);

  /// PD on the nine joints towards q_ref; no torque on the platform's coordinates.
  static Vec hold(const Vec& q, const Vec& qd, const Vec& q_ref, double kp, double kd) {
    Vec tau = -kp * (q - q_ref) - kd * qd;
    tau.template head<6>().setZero();
    return tau;
  }

  /// Two-leg stance: legs A and B held, leg C on q_C = Φ(φ) by computed torque. The constrained dynamics
  /// is affine in τ: q̈ = a0 + G τ_C, a0 from one evaluation and G's columns its response to a unit torque
  /// on each of leg C's joints (constrained_response: the same factorisations); leg C's torques give
  /// ÿ = −kp y − kd ẏ for y = q_C − Φ(φ), ÿ = q̈_C − Φ′ φ̈ − Φ″ φ̇².
  Vec swing(const Vec& q, const Vec& qd, Mode<M> mode) {
    Vec tau;
    swing_dynamics(data_, q, qd, mode, ConstraintOptions{}, tau);
    return tau;
  }
  /// The swing's τ, and in data the constrained dynamics under it: q̈ = a0 + G τ_C, λ = λ0 + Λ τ_C.
  ConstrainedDynamicsResult swing_dynamics(Data<M>& data, const Vec& q, const Vec& qd, Mode<M> mode,
                                           const ConstraintOptions& opt, Vec& tau);

  StepParameters p_;
  Data<M> data_;                // the controller's own workspace for the constrained dynamics
  Vec settle_from_;             // settle_from()
  Vec stance_ref_;              // the last three-leg stance's reference: legs A and B are held there in the swing
  double z_stance_;             // the platform's height of the stance reference, m
  bool swung_ = false;          // called in two-leg stance: foot C has lifted off
  analysis::InsectLeg legs_[3];  // A, B, C at the model's parameters
  double line_x_ = 0.0, line_z_ = 0.0, x_stand_ = 0.0, x_land_ = 0.0;
};

// The controller's larger members, defined outside the class: members defined in it are inline, and a
// file that calls them compiles them again despite `extern template class StepController<M>`
// (gait/gait_instantiation.hpp); these only the model's gait library compiles.

template <analysis::TripodModel M>
Vector<M> StepController<M>::operator()(double t, const Vec& q, const Vec& qd, Mode<M> mode) {
  Vec tau = phase_torques(t, q, qd, mode);
  if (p_.gravity_feedforward && mode == Mode<M>::all()) tau += static_torques(q);
  if (p_.distribute_forces && mode == Mode<M>::all()) distribute_forces<3>(q, qd, tau, mode);
  if (p_.distribute_forces && mode == Mode<M>::of({0, 1})) distribute_forces<2>(q, qd, tau, mode);
  return tau;
}

template <analysis::TripodModel M>
Vector<M> StepController<M>::phase_torques(double t, const Vec& q, const Vec& qd, Mode<M> mode) {
  const Mode<M> all = Mode<M>::all();
  if (mode == Mode<M>::of({0, 1})) return swung_ = true, swing(q, qd, mode);
  // landed, in a gait: the next step's hold at its t = 0 (settle_from = q), which the impact's mode resolution sees
  if (mode == all && swung_ && !p_.stance_after_step) return hold(q, qd, q, p_.kp_land, p_.kd_land);
  if (mode == all && p_.stance_after_step && stepped(q)) return hold(q, qd, stance_reference(q), p_.kp_land, p_.kd_land);
  if (mode == all) stance_ref_ = stance_reference(q);  // constant while the three feet are pinned
  if (mode == all && t < p_.kick_start) {
    const double blend = smoothstep(t / p_.kick_start);  // no jump of τ at the kick
    const Vec ref = settle_from_ + blend * (stance_ref_ - settle_from_);
    return hold(q, qd, ref, p_.kp_land + blend * (p_.kp - p_.kp_land), p_.kd_land + blend * (p_.kd - p_.kd_land));
  }
  Vec tau = hold(q, qd, stance_ref_, p_.kp, p_.kd);
  if (mode == all) tau(leg_C<M> + 1) += kick_torque(t);
  return tau;
}

template <analysis::TripodModel M>
Vector<M> StepController<M>::stance_reference(const Vec& q) {
  Eigen::Vector3d feet[3], centre = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) {
    feet[k] = contact_position(data_, q, k);
    centre += feet[k] / 3.0;
  }
  Vec ref = posture<M>(data_.params(), z_stance_);
  ref(0) = centre.x();
  ref(1) = centre.y();
  ref(3) = p_.face_feet ? facing_yaw(feet, centre, q(3)) : q(3);
  const double cy = std::cos(ref(3)), sy = std::sin(ref(3));
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d d = feet[k] - Eigen::Vector3d(ref(0), ref(1), ref(2));
    const Eigen::Vector3d target(cy * d.x() + sy * d.y(), -sy * d.x() + cy * d.y(), d.z());  // platform frame
    const analysis::LegIkResult ik = analysis::insect_leg_ik(legs_[k], target, analysis::KneeBranch::up);
    if (ik.ok()) ref.template segment<3>(leg_A<M> + 3 * k) = Eigen::Vector3d(ik.q[0], ik.q[1], ik.q[2]);
  }
  return ref;
}

template <analysis::TripodModel M>
Eigen::Vector3d StepController<M>::constraint(double phi) const {
  const double X = x_land_ + p_.k_x * (phi - p_.phi_land);
  const double Z = X * std::tan(p_.phi_land) + p_.k_z * (p_.phi_land - phi);
  const double u = std::clamp((phi - p_.phi_lift) / (p_.side_end * p_.phi_land - p_.phi_lift), 0.0, 1.0);
  const double Y = p_.step_side * u * u * (3 - 2 * u);
  const analysis::LegIkResult ik =
      analysis::insect_leg_ik(legs_[2], Eigen::Vector3d(X + line_x_, Y, Z + line_z_), analysis::KneeBranch::up);
  return Eigen::Vector3d(ik.q[0], ik.q[1], ik.q[2]);
}

template <analysis::TripodModel M>
double StepController<M>::foot_c_from_line(const Vec& q) {
  const double x_line = 0.5 * (contact_position(data_, q, 0).x() + contact_position(data_, q, 1).x());
  return contact_position(data_, q, 2).x() - x_line;
}

template <analysis::TripodModel M>
double StepController<M>::facing_yaw(const Eigen::Vector3d (&feet)[3], const Eigen::Vector3d& centre, double near) {
  double c = 0.0, s = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double a = std::atan2(feet[k].y() - centre.y(), feet[k].x() - centre.x()) -
                     M::legs[static_cast<std::size_t>(k)].mount_angle;
    c += std::cos(a);
    s += std::sin(a);
  }
  return near + std::remainder(std::atan2(s, c) - near, 2 * std::numbers::pi);
}

template <analysis::TripodModel M>
Vector<M> StepController<M>::static_torques(const Vec& q) {
  const Vec g = gravity(data_, q);
  Eigen::Matrix<double, 3, M::nq> Jz;  // the feet's normal (z) rows
  for (int k = 0; k < 3; ++k) Jz.row(k) = contact_jacobian(data_, q, k).row(2);
  const Eigen::Matrix<double, 6, 3> A = Jz.template leftCols<6>().transpose();
  // the normal equations: A has full column rank (the feet not on a line) and the system is consistent
  const Eigen::Vector3d n = (A.transpose() * A).ldlt().solve(A.transpose() * g.template head<6>());
  Vec tau = g - Jz.transpose() * n;
  tau.template head<6>().setZero();
  return tau;
}

template <analysis::TripodModel M>
template <int NF>
void StepController<M>::distribute_forces(const Vec& q, const Vec& qd, Vec& tau, Mode<M> mode) {
  if (!constrained_dynamics(data_, q, qd, tau, mode).ok()) return;
  constexpr int n_pairs = NF == 3 ? 3 : 1;
  Eigen::Matrix<double, 3 * NF, M::nq> J;
  Eigen::Matrix<double, 3 * NF, n_pairs> N = Eigen::Matrix<double, 3 * NF, n_pairs>::Zero();
  for (int k = 0; k < NF; ++k) J.template middleRows<3>(3 * k) = contact_jacobian(data_, q, k);
  for (int j = 0; j < n_pairs; ++j) {
    const int a = j, b = (j + 1) % NF;
    const Eigen::Vector3d e = (contact_position(data_, q, a) - contact_position(data_, q, b)).normalized();
    N.template block<3, 1>(3 * a, j) = e;
    N.template block<3, 1>(3 * b, j) = -e;
  }
  Eigen::Matrix<double, 2 * NF, n_pairs> A;
  Eigen::Matrix<double, 2 * NF, 1> r;
  for (int k = 0; k < NF; ++k) {
    const Eigen::Vector3d f = data_.force(k);
    const double w = 1.0 / std::max(f.z(), p_.min_normal_weight);
    A.template middleRows<2>(2 * k) = w * N.template middleRows<2>(3 * k);
    r.template segment<2>(2 * k) = w * f.template head<2>();
  }
  const Eigen::Matrix<double, n_pairs, 1> a = (A.transpose() * A).ldlt().solve(-A.transpose() * r);
  Vec dtau = -J.transpose() * (N * a);
  dtau.template head<6>().setZero();  // zero up to rounding: J_platformᵀ N = 0
  tau += dtau;
}

template <analysis::TripodModel M>
ConstrainedDynamicsResult StepController<M>::torques_and_dynamics(Data<M>& data, double t, const Vec& q, const Vec& qd,
                                                                  Mode<M> mode, const ConstraintOptions& opt, Vec& tau) {
  if (mode == Mode<M>::of({0, 1}) && !p_.distribute_forces) return swung_ = true, swing_dynamics(data, q, qd, mode, opt, tau);
  tau = (*this)(t, q, qd, mode);
  return constrained_dynamics(data, q, qd, tau, mode, opt);
}

template <analysis::TripodModel M>
ConstrainedDynamicsResult StepController<M>::swing_dynamics(Data<M>& data, const Vec& q, const Vec& qd, Mode<M> mode,
                                                            const ConstraintOptions& opt, Vec& tau) {
  constexpr int C = leg_C<M>;
  tau = hold(q, qd, stance_ref_, p_.kp, p_.kd);  // legs A and B where the three-leg stance held them
  tau.template segment<3>(C).setZero();
  const double phi = q(pitch), dphi = qd(pitch), h = 1e-4;
  const Eigen::Vector3d c0 = constraint(phi), cp = constraint(phi + h), cm = constraint(phi - h);
  const Eigen::Vector3d d1 = (cp - cm) / (2 * h), d2 = (cp - 2 * c0 + cm) / (h * h);  // Φ′, Φ″
  const ConstrainedDynamicsResult r = constrained_dynamics(data, q, qd, tau, mode, opt);
  if (!r.ok()) {  // q̈ undefined: so is τ (the flow reports it)
    tau.template segment<3>(C).setConstant(std::numeric_limits<double>::quiet_NaN());
    return r;
  }
  const Vec a0 = data.qdd;
  Eigen::Matrix<double, M::nq, 3> G;
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::ColMajor, max_contact_rows<M>, 3> dlambda(data.lambda.size(), 3);
  Eigen::Matrix3d LG;
  for (int i = 0; i < 3; ++i) {
    Vec unit = Vec::Zero(), g;
    unit(C + i) = 1.0;
    StackedVector<M> dl;
    constrained_response(data, unit, g, dl);
    G.col(i) = g;
    dlambda.col(i) = dl;
    LG.col(i) = g.template segment<3>(C) - d1 * g(pitch);
  }
  const Eigen::Vector3d y = q.template segment<3>(C) - c0, yd = qd.template segment<3>(C) - d1 * dphi;
  const Eigen::Vector3d rhs = -p_.kp_swing * y - p_.kd_swing * yd + d2 * dphi * dphi -
                              (a0.template segment<3>(C) - d1 * a0(pitch));
  const Eigen::Vector3d tau_c = LG.partialPivLu().solve(rhs);
  tau.template segment<3>(C) = tau_c;
  data.qdd.noalias() += G * tau_c;  // the dynamics is affine in τ
  data.lambda.noalias() += dlambda * tau_c;
  return r;
}

}  // namespace tripodyn::gait
