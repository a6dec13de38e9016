#pragma once
/// @file gait/gait_step_jacobian.hpp
/// P(s) and DP(s) of the kick-and-swing step from one run of the hybrid
/// simulator and the variational equations along it (gait_variational.hpp):
/// three-leg stance from the section to the lift-off (split at kick_start
/// and at the pull's switch, where τ is not smooth in t), the lift-off's
/// saltation, the swing, the touchdown's event-time correction and impact
/// derivative, and the derivative of the chart of the relabelled landing
/// (and of the step's translation and turn, which the travelling gait's
/// cycle composes: travelling_gait_jacobian.hpp).
#include "tripodyn/gait/gait_variational.hpp"

namespace tripodyn::gait {

/// How DP is computed: the variational equations (gait_step_jacobian), or central differences of the map.
enum class GaitJacobian { variational, differences };

namespace detail {

template <analysis::TripodModel M>
using StepTangent = typename StepTangentFlow<M>::Tangent;
using EventTimeRow = Eigen::Matrix<double, 1, section_dimension>;

/// Three-leg stance from 0 to the lift-off at t_lift, Φ along.
template <analysis::TripodModel M>
bool tangent_stance(StepTangentFlow<M>& flow, Vector<M> q, Vector<M> qd, StepTangent<M>& Phi, double t_lift,
                    const VariationalOptions& opt) {
  const StepParameters& p = flow.control.parameters();
  const double t_switch = p.kick_start + p.push_time;
  const double gap = 1e-12;  // τ's jump stepped over: dopri5's last stage is at a segment's end
  const bool timed = std::abs(t_lift - t_switch) <= 1e-9;
  const double t_end = timed ? std::min(t_lift, t_switch) - gap : t_lift;
  flow.mode = Mode<M>::all();
  double t = 0.0;
  for (const double tb : {p.kick_start, t_switch - gap, t_end}) {
    const double end = std::min(tb, t_end);
    if (!(end > t)) continue;
    if (!integrate_tangent(flow, q, qd, Phi, t, end, opt)) return false;
    t = end == t_switch - gap ? t_switch + gap : end;
  }
  return true;
}

/// foot C's normal force in three-leg stance at (t, q, q̇).
template <analysis::TripodModel M>
double normal_force_c(StepTangentFlow<M>& flow, double t, const Vector<M>& q, const Vector<M>& qd) {
  const Vector<M> tau = flow.control(t, q, qd, Mode<M>::all());
  if (!constrained_dynamics(flow.data, q, qd, tau, Mode<M>::all()).ok()) return std::nan("");
  return flow.data.force(2).z();
}

/// The lift-off's event-time row δt = −∇g Φ / ġ of the guard g = λ_n,C (zero at the pull's switch) and
/// q̈ before it; false if singular.
template <analysis::TripodModel M>
bool lift_off_time(StepTangentFlow<M>& flow, const HybridEvent<M>& e, const StepTangent<M>& Phi, EventTimeRow& dt,
                   Vector<M>& qdd_minus) {
  const StepParameters& p = flow.control.parameters();
  dt.setZero();
  flow.mode = Mode<M>::all();
  if (!flow.evaluate(e.t, e.q, e.qd_before)) return false;
  qdd_minus = flow.data.qdd;
  if (std::abs(e.t - (p.kick_start + p.push_time)) <= 1e-9) return true;  // the guard jumps through 0 at a fixed time
  const SectionTangent<M> dq = Phi.template topRows<M::nq>(), dqd = Phi.template bottomRows<M::nq>();
  const SectionTangent<M> T = flow.torque_tangent(e.t, e.q, e.qd_before, dq, dqd);
  constexpr int row = 3 * 2 + 2;  // foot C's normal force among the three feet's
  SectionTangent<M> dqdd;
  ForceDirections<M, section_dimension> dlambda;
  constrained_tangent<M, section_dimension>(flow.data, flow.lin, dq, dqd, T, dqdd, dlambda);
  const EventTimeRow grad = dlambda.row(row);
  const double h = 1e-7;  // ġ along the flow (t and x together), a central difference
  const double rate = (normal_force_c(flow, e.t + h, e.q + h * e.qd_before, e.qd_before + h * qdd_minus) -
                       normal_force_c(flow, e.t - h, e.q - h * e.qd_before, e.qd_before - h * qdd_minus)) /
                      (2 * h);
  if (!std::isfinite(rate) || rate == 0.0) return false;
  dt = -grad / rate;
  return true;
}

/// The lift-off: Φ⁺ = Φ⁻ − (f⁺ − f⁻) δt, and the swing's memory (the held reference, its tangent at the event).
template <analysis::TripodModel M>
bool tangent_lift_off(StepTangentFlow<M>& flow, const HybridEvent<M>& e, const Vector<M>& held, StepTangent<M>& Phi) {
  EventTimeRow dt;
  Vector<M> qdd_minus;
  if (!lift_off_time(flow, e, Phi, dt, qdd_minus)) return false;
  const SectionTangent<M> dq_event = Phi.template topRows<M::nq>() + e.qd_before * dt;
  flow.memory_value = held;
  flow.memory = stance_reference_jacobian(flow.control, e.q) * dq_event;
  flow.mode = e.after;
  flow.control.set_swing_hold_reference(held);
  flow.probe.set_swing_hold_reference(held);
  if (!flow.evaluate(e.t, e.q, e.qd_before)) return false;
  Phi.template bottomRows<M::nq>() -= (flow.data.qdd - qdd_minus) * dt;
  return true;
}

/// The touchdown: Φ at the event (its time moved by the state), then the impact's derivative.
template <analysis::TripodModel M>
bool tangent_touchdown(StepTangentFlow<M>& flow, const HybridEvent<M>& e, double restitution, StepTangent<M>& Phi) {
  flow.mode = e.before;
  if (!flow.evaluate(e.t, e.q, e.qd_before)) return false;
  const Eigen::Matrix<double, 1, M::nq> dz = contact_jacobian(flow.data, e.q, e.foot).row(2);
  const double rate = dz.dot(e.qd_before);
  if (!(rate < 0.0)) return false;
  const EventTimeRow dt = -(dz * Phi.template topRows<M::nq>()) / rate;
  const SectionTangent<M> dq = Phi.template topRows<M::nq>() + e.qd_before * dt;
  const SectionTangent<M> dqd = Phi.template bottomRows<M::nq>() + flow.data.qdd * dt;
  const ImpactLinearization<M> I = linearize_impact_map(flow.data, flow.work, e.q, e.qd_before, e.impulse_set, restitution);
  if (!I.ok) return false;
  Phi.template topRows<M::nq>() = dq;
  Phi.template bottomRows<M::nq>() = I.dqdp_dq * dq + I.dqdp_dqdm * dqd;
  return true;
}

}  // namespace detail

/// P(s) and DP(s) by the variational equations (VariationalOptions); ok false (and reason) where gait_step
/// fails or the tangent cannot be integrated.
template <analysis::TripodModel M>
GaitStepJacobian gait_step_jacobian(const SectionCoordinates& s, const StepParameters& p = gait_parameters(),
                                    const typename M::Params& params = typename M::Params{},
                                    const VariationalOptions& opt = {}) {
  GaitStepJacobian out;
  const bool analytic = opt.controller == ControllerTangent::analytic && has_analytic_tangent(p);
  out.controller = analytic ? ControllerTangent::analytic : ControllerTangent::differences;
  StepTangentFlow<M> flow(p, params, analytic);
  Vector<M> q0, qd0;
  if (!section_lift<M>(s, q0, qd0, flow.data)) return out.reason = "no platform pose puts the three feet on the ground", out;
  StepController<M> control(p, params);
  control.settle_from(q0);
  StepObserver<M> observe(control, out.step, false);
  HybridOptions<M> hopt = step_options<M>(params);
  set_switch_times(hopt, p);
  const auto r = tripodyn::detail::simulate_hybrid_run(flow.data, q0, qd0, Mode<M>::all(), control, 0.0, step_end_time(p), observe, hopt);
  if (!r.ok() && r.status != Status::event_budget_exhausted) return out.reason = r.what(), out;
  if (!is_one_step<M>(r.events)) return out.reason = "the step is not a lift-off of foot C then its touchdown on three feet", out;
  detail::fill_step<M>(r.events[1], out.step);
  detail::StepTangent<M> Phi = section_lift_jacobian(flow.data, flow.work, q0, qd0);
  for (StepController<M>* c : {&flow.control, &flow.probe}) c->settle_from(q0);
  flow.memory_value = q0;
  flow.memory = Phi.template topRows<M::nq>();
  const auto& lift = r.events[0];
  const auto& land = r.events[1];
  Vector<M> q = lift.q, qd = lift.qd_before;
  const bool ok = detail::tangent_stance(flow, q0, qd0, Phi, lift.t, opt) &&
                  detail::tangent_lift_off(flow, lift, control.swing_hold_reference(), Phi) &&
                  integrate_tangent(flow, q, qd, Phi, lift.t, land.t, opt) &&
                  detail::tangent_touchdown(flow, land, hopt.restitution, Phi);
  out.rhs_evaluations = flow.evaluations;
  if (!ok) return out.reason = "the variational equations failed (a singular state or no acceptable step)", out;
  out.jacobian = landing_section_jacobian<M>(land.q, land.qd_after) * Phi;
  out.motion_jacobian = landing_motion_jacobian<M>(land.q) * Phi.template topRows<M::nq>();
  out.ok = true;
  return out;
}

}  // namespace tripodyn::gait
