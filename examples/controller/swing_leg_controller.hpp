#pragma once
// Computed-torque control of leg3's swing foot, on the runtime's algorithms
// and Data<M>, closed-form leg IK, and Eigen: no GiNaC, and no allocation
// per step (Data<M> is fixed-size).
//
// Each control step, for the desired foot sample (p, v, a) at time t:
//   q_d   = IK(p)                                  (closed form, tripodyn/analysis/leg_ik.hpp, knee up)
//   qd_d  = J(q_d)^-1 v
//   qdd_d = J(q_d)^-1 (a - Jdot(q_d, qd_d) qd_d)   (J, Jdot qd: contact_jacobian, contact_jdot_qd)
//   tau   = D(q) (qdd_d + Kd (qd_d - qd) + Kp (q_d - q)) + C(q, qd) qd + g(q)
// with D and C qd + g of the controller's model (its own Params: the robot
// as it is believed to be). With the exact model the closed loop is
// e'' + Kd e' + Kp e = 0 for e = q_d - q, critically damped at wn.

#include <Eigen/Dense>

#include "leg3.hpp"
#include "swing_trajectory.hpp"
#include "tripodyn/contact_kinematics.hpp"
#include "tripodyn/data.hpp"
#include "tripodyn/analysis/tripod_legs.hpp"
#include "tripodyn/mass_matrix.hpp"
#include "tripodyn/nonlinear_effects.hpp"

namespace tripodyn::examples {

class SwingLegController {
 public:
  using M = tripodyn::models::leg3;
  using Vec3 = Vector<M>;

  /// The desired joint state of one foot sample.
  struct Reference {
    Vec3 q = Vec3::Zero(), qd = Vec3::Zero(), qdd = Vec3::Zero();
    bool reachable = false;  ///< false: the foot sample is out of reach; the last reachable reference is kept
  };

  /// `believed`: the model's parameters; `wn`: closed-loop natural frequency (rad/s).
  explicit SwingLegController(const M::Params& believed, double wn = 40.0)
      : measured_(believed), desired_(believed), leg_(analysis::insect_leg<M>(believed, 0)),
        kp_(wn * wn), kd_(2 * wn) {}

  /// Desired joint state for a foot sample (world = leg3's platform frame).
  const Reference& reference(const SwingTrajectory::Sample& foot) {
    const analysis::LegIkResult ik = analysis::insect_leg_ik(leg_, foot.p, analysis::KneeBranch::up, reference_.q[0]);
    if (!ik.ok()) {
      reference_.reachable = false;
      return reference_;
    }
    reference_.q = Vec3(ik.q[0], ik.q[1], ik.q[2]);
    const Eigen::PartialPivLU<Eigen::Matrix3d> J(Eigen::Matrix3d(contact_jacobian(desired_, reference_.q, 0)));
    reference_.qd = J.solve(foot.v);
    reference_.qdd = J.solve(foot.a - contact_jdot_qd(desired_, reference_.q, reference_.qd, 0));
    reference_.reachable = true;
    return reference_;
  }

  /// The joint torques for the measured state (q, qd) and a foot sample.
  Vec3 torque(const Vec3& q, const Vec3& qd, const SwingTrajectory::Sample& foot) {
    const Reference& r = reference(foot);
    const Matrix<M>& D = mass_matrix(measured_, q);
    const Vec3& h = nonlinear_effects(measured_, q, qd);
    return D * (r.qdd + kd_ * (r.qd - qd) + kp_ * (r.q - q)) + h;
  }

  /// World position of the foot at q (for the tracking error).
  Vector3 foot(const Vec3& q) { return contact_position(measured_, q, 0); }

  /// The reference of the last reference() or torque() call.
  const Reference& last_reference() const noexcept { return reference_; }
  double kp() const noexcept { return kp_; }
  double kd() const noexcept { return kd_; }
  const M::Params& believed() const noexcept { return measured_.params(); }

 private:
  Data<M> measured_;  // D, C qd + g at the measured q
  Data<M> desired_;   // J, Jdot qd at the desired q
  analysis::InsectLeg leg_;  // leg3's leg for the IK, from its generated header
  Reference reference_;
  double kp_, kd_;
};

}  // namespace tripodyn::examples
