#pragma once
/// @file gait/gait_feasibility.hpp
/// Whether a robot can walk the kick-and-swing gait: measured along its
/// periodic orbit (gait_orbit.hpp) at the integrator's output times.
///
///  - the ground's normal force on each stance foot (≥ 0: the foot pushes),
///    the friction ratio |λ_t| / λ_n it needs (against a foot's μ);
///  - each joint's range and largest rate against the prototype's limits
///    (prototype_joint_limits.hpp, models/prototype.urdf);
///  - each joint's largest |τ| against the motors of thesis Table 3.10
///    (analysis/motor_table.hpp: 0.673 N m, the largest working torque).
///    The thesis gives no gear ratio; motor_limit_ratio = max |τ| / 0.673 N m
///    is the ratio an ideal (lossless) gearbox would need;
///  - the energy lost per step: on a periodic orbit the mechanical energy
///    repeats (the relabelling and the canonical frame keep it), so the
///    actuators' net work over a step equals the kinetic energy the
///    touchdown's impact takes, K⁻ − K⁺; and the cost of transport
///    E / (m g L), m g the robot's weight (∂V/∂z of the platform's height),
///    L the distance the platform advances per step (the net move over three
///    steps A, B, C, over 3). A gait that steps in place (L below
///    in_place_step_length) has no finite cost of transport: infinity.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>

#include <Eigen/Dense>

#include "tripodyn/analysis/motor_table.hpp"
#include "tripodyn/gait/gait_orbit.hpp"
#include "tripodyn/gait/prototype_joint_limits.hpp"
#include "tripodyn/gravity.hpp"

namespace tripodyn::gait {

/// Below this advance per step, m, a gait steps in place (its cost of transport is infinite).
inline constexpr double in_place_step_length = 1e-3;

template <analysis::TripodModel M>
struct GaitFeasibility {
  static constexpr double inf = std::numeric_limits<double>::infinity();
  // feet (samples of the flow: those at a mode change left out)
  std::array<double, 3> min_normal_force{inf, inf, inf};  ///< per foot, over its stance samples, N
  std::array<double, 3> max_friction_ratio{0, 0, 0};      ///< per foot, |λ_t| / λ_n
  double min_normal_force_all = inf;                      ///< N
  double max_friction_ratio_all = 0.0;
  // joints
  Vector<M> max_abs_torque = Vector<M>::Zero();  ///< per coordinate (0 on the platform's), N m
  Vector<M> q_min = Vector<M>::Constant(inf), q_max = Vector<M>::Constant(-inf);  ///< range per coordinate
  Vector<M> max_abs_rate = Vector<M>::Zero();    ///< |q̇| per coordinate
  double joint_limit_margin = inf;  ///< smallest distance of a joint to its URDF limit, rad (< 0: beyond it)
  double velocity_limit_ratio = 0.0;  ///< largest |q̇| / URDF velocity limit
  double max_joint_torque = 0.0;      ///< N m
  double motor_limit_ratio = 0.0;     ///< max_joint_torque / Table 3.10's largest working torque = the gear ratio needed
  // energy
  double energy_per_step = 0.0;       ///< K⁻ − K⁺ of the touchdown = the actuators' net work per step, J
  double actuator_net_work = 0.0;     ///< ∫ τ·q̇ dt by the trapezoid rule over the samples, J (≈ energy_per_step)
  double actuator_positive_work = 0.0;  ///< ∫ Σ max(τ_i q̇_i, 0) dt, the same way, J
  double weight = 0.0;                ///< m g, N
  double step_length = 0.0;           ///< the platform's advance per step, m
  double heading_change = 0.0;        ///< the platform's own yaw per step (relabelling's turn taken out), rad
  bool in_place = true;               ///< step_length < in_place_step_length
  double cost_of_transport = inf;     ///< energy_per_step / (weight step_length); infinity in place
};

/// The advance per step of a gait whose step moves the platform by `translation` (in the step's frame)
/// and turns the frame by `yaw_turn` (the relabelling's turn included): the three steps A, B, C composed.
inline double advance_per_step(const Eigen::Vector2d& translation, double yaw_turn) {
  const Eigen::Rotation2Dd turn(yaw_turn);
  const Eigen::Vector2d cycle = translation + turn * translation + turn * (turn * translation);
  return cycle.norm() / 3.0;
}

/// The feasibility numbers of a sampled step (gait_orbit of the fixed point).
template <analysis::TripodModel M>
GaitFeasibility<M> gait_feasibility(const GaitOrbit<M>& orbit, const typename M::Params& params = typename M::Params{}) {
  GaitFeasibility<M> f;
  for (std::size_t i = 0; i < orbit.samples.size(); ++i) {
    const OrbitSample<M>& s = orbit.samples[i];
    f.max_abs_torque = f.max_abs_torque.cwiseMax(s.tau.cwiseAbs());
    f.q_min = f.q_min.cwiseMin(s.q);
    f.q_max = f.q_max.cwiseMax(s.q);
    f.max_abs_rate = f.max_abs_rate.cwiseMax(s.qd.cwiseAbs());
    if (i > 0) {  // trapezoid: the power at both ends of the interval
      const OrbitSample<M>& a = orbit.samples[i - 1];
      const double h = s.t - a.t;
      f.actuator_net_work += 0.5 * h * (a.tau.dot(a.qd) + s.tau.dot(s.qd));
      f.actuator_positive_work += 0.5 * h * (a.tau.cwiseProduct(a.qd).cwiseMax(0.0).sum() +
                                             s.tau.cwiseProduct(s.qd).cwiseMax(0.0).sum());
    }
    if (s.at_mode_change) continue;
    for (int k = 0; k < 3; ++k) {
      if (!s.mode.contains(k)) continue;
      const auto ku = static_cast<std::size_t>(k);
      const Eigen::Vector3d& F = s.force[ku];
      f.min_normal_force[ku] = std::min(f.min_normal_force[ku], F.z());
      if (F.z() > 0.0) f.max_friction_ratio[ku] = std::max(f.max_friction_ratio[ku], F.head<2>().norm() / F.z());
    }
  }
  for (int k = 0; k < 3; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    f.min_normal_force_all = std::min(f.min_normal_force_all, f.min_normal_force[ku]);
    f.max_friction_ratio_all = std::max(f.max_friction_ratio_all, f.max_friction_ratio[ku]);
    for (int j = 0; j < 3; ++j) {
      const int i = analysis::first_coordinate<M>(k) + j;
      const JointLimit& lim = prototype_joint_limits[static_cast<std::size_t>(j)];
      f.joint_limit_margin = std::min({f.joint_limit_margin, f.q_min(i) - lim.lower, lim.upper - f.q_max(i)});
      f.velocity_limit_ratio = std::max(f.velocity_limit_ratio, f.max_abs_rate(i) / lim.velocity);
      f.max_joint_torque = std::max(f.max_joint_torque, f.max_abs_torque(i));
    }
  }
  f.motor_limit_ratio = f.max_joint_torque / analysis::max_working_torque();
  f.energy_per_step = orbit.step.impact_loss;
  Data<M> data(params);
  f.weight = gravity(data, orbit.q0)(height);
  f.step_length = advance_per_step(orbit.step.translation, orbit.step.yaw_turn);
  f.heading_change = std::remainder(orbit.step.yaw_turn - relabelling_turn<M>(), 2.0 * std::numbers::pi);
  f.in_place = !(f.step_length >= in_place_step_length);
  if (!f.in_place) f.cost_of_transport = f.energy_per_step / (f.weight * f.step_length);
  return f;
}

}  // namespace tripodyn::gait
