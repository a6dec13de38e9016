#pragma once
/// @file gait/gait_return_map.hpp
// The kick-and-swing step as a return map P on the section of
// gait_section.hpp (just after a touchdown, three-leg stance):
//
//   s → lift(s) → [hybrid run: legs held for kick_start, leg C kicks, lifts
//   off, swings on its virtual constraint, lands: the impact] → (q, q̇⁺) →
//   relabel (the landed leg C becomes B, leg A the next to kick, C) →
//   canonical frame (the step's horizontal translation and yaw taken out)
//   → chart → P(s).
//
// The controller's clock starts at the section, so a state of three-leg
// stance is on the section only at t = 0. A gait of steps by A, B, C in turn,
// each the same motion, is a fixed point s* = P(s*) (gait_fixed_point.hpp).
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "tripodyn/constrained_dynamics.hpp"
#include "tripodyn/gait/gait_section.hpp"
#include "tripodyn/gait/kick_and_swing_step.hpp"
#include "tripodyn/gait/leg_relabelling.hpp"
#include "tripodyn/hybrid/simulate_hybrid.hpp"

namespace tripodyn::gait {

/// The gait's step parameters: those of one step landing where it stood and at a smaller tilt, a held
/// three-leg stance until the kick, no stance after it. The hold is soft: the legs' PD near critical damping
/// (100 N m/rad, 2 N m s/rad: the three-leg stance's fastest closed-loop eigenvalue about −600 /s, not the
/// single step's −1.2e4 /s, which dopri5 follows only in 0.2 ms steps) and its posture kept by the static
/// torques fed forward in three-leg stance (a PD alone sags by τ / kp; docs/gait.md).
inline StepParameters gait_parameters() {
  StepParameters p;
  p.kp = p.kp_land = 100.0;
  p.kd = p.kd_land = 2.0;
  p.gravity_feedforward = true;
  p.step = 0.0;
  p.phi_land = 0.03;  // at 0.04 the step after a landing unloads foot C within the hold: the orbit leaves the domain
  p.kick_start = 0.3;
  p.stance_after_step = false;
  return p;
}

/// The friction-feasible gait's step parameters (docs/gait.md): gait_parameters() with the internal forces
/// distributed and the stance facing the feet, its own stiff hold (kp 1500, kd 40: the single step's); no push (the pull alone lifts
/// foot C: with the internal forces distributed the push only loaded the joints), a pull of 5 N m; a softer
/// snap onto the constraint at lift-off (kp_swing 1000, kd_swing 80); softer and more damped landing gains
/// (100, 3); landing at the tilt 0.025 rad (less fall, less momentum for the stance to stop).
inline StepParameters friction_gait_parameters() {
  StepParameters p = gait_parameters();
  p.kp = 1500.0;
  p.kd = 40.0;
  p.distribute_forces = true;
  p.gravity_feedforward = true;
  p.face_feet = true;
  p.push = 0.0;
  p.pull = -5.0;
  p.kp_swing = 1000.0;
  p.kd_swing = 80.0;
  p.kp_land = 100.0;
  p.kd_land = 3.0;
  p.phi_land = 0.025;
  return p;
}

/// One step from the section to the next.
struct GaitStep {
  bool ok = false;
  const char* reason = "";
  SectionCoordinates next = SectionCoordinates::Zero();  ///< P(s)
  double period = 0.0;               ///< section to section, s
  Eigen::Vector2d translation{0, 0};  ///< the platform's horizontal move over the step (start's frame), m
  double yaw_turn = 0.0;             ///< the platform frame's turn over the step, relabelling included, rad
  double impact_loss = 0.0;          ///< K⁻ − K⁺ at the touchdown, J
  // measured at the output samples (when measure is true):
  double max_abs_torque = 0.0;       ///< N m
  double min_normal_force = 1e300;   ///< over the stance feet, N
  double max_friction_ratio = 0.0;   ///< |λ_t| / λ_n over the stance feet
  // what the step's run cost (the hybrid simulator's counts, docs/performance.md):
  std::size_t integrator_steps = 0;   ///< dopri5 steps accepted
  std::size_t rhs_evaluations = 0;    ///< constrained-dynamics evaluations of the flow
  std::size_t guard_evaluations = 0;  ///< states the guards were evaluated at
};

/// Observes a step: stops the run at the first sample after the touchdown; measures torques and forces.
template <analysis::TripodModel M>
class StepObserver {
 public:
  using Vec = Vector<M>;
  StepObserver(StepController<M>& control, GaitStep& out, bool measure)
      : control_(control), out_(out), measure_(measure), check_(control.params()) {}
  bool operator()(double t, const Vec& q, const Vec& qd, Mode<M> mode) {
    if (mode == Mode<M>::of({0, 1})) swung_ = true;
    if (swung_ && mode == Mode<M>::all()) return false;
    if (!measure_) return true;
    const Vec tau = control_(t, q, qd, mode);
    out_.max_abs_torque = std::max(out_.max_abs_torque, tau.cwiseAbs().maxCoeff());
    if (!constrained_dynamics(check_, q, qd, tau, mode).ok()) return true;
    for (int k = 0; k < 3; ++k)  // a foot that would pull is at a lift-off: the sample is at the mode change
      if (mode.contains(k) && check_.force(k).z() < 0.0) return true;
    for (int k = 0; k < 3; ++k) {
      if (!mode.contains(k)) continue;
      const Eigen::Vector3d f = check_.force(k);
      out_.min_normal_force = std::min(out_.min_normal_force, f.z());
      if (f.z() > 1e-6) out_.max_friction_ratio = std::max(out_.max_friction_ratio, f.head<2>().norm() / f.z());
    }
    return true;
  }

 private:
  StepController<M>& control_;
  GaitStep& out_;
  bool measure_;
  bool swung_ = false;
  Data<M> check_;
};

/// The hybrid simulator's options of one step: a fall below half the stance height, two events at most
/// (lift-off, touchdown: the run's pulling torque could lift the foot again after it).
template <analysis::TripodModel M>
HybridOptions<M> step_options(const typename M::Params& params, double friction = HybridOptions<M>::inf) {
  HybridOptions<M> opt;
  opt.friction = friction;
  opt.height_coordinate = height;
  opt.min_height = 0.5 * stance_height<M>(params);
  opt.max_events = 2;
  return opt;
}

/// opt's switch times: the step controller's (switch_times), its clock started at t_start of the run's.
template <analysis::TripodModel M>
void set_switch_times(HybridOptions<M>& opt, const StepParameters& p, double t_start = 0.0) {
  opt.switch_times.fill(HybridOptions<M>::inf);
  const auto ts = switch_times(p);
  for (std::size_t i = 0; i < ts.size(); ++i) opt.switch_times[i] = t_start + ts[i];
}

/// The end time of a step's run: the kick's start and 3 s (a step lands well before it).
inline double step_end_time(const StepParameters& p) { return p.kick_start + 3.0; }

/// Whether a run's events are one step: foot C lifts off, then lands on three feet.
template <analysis::TripodModel M>
bool is_one_step(const EventLog<M>& events) {
  return events.size() == 2 && events[0].kind == EventKind::lift_off && events[0].foot == 2 &&
         events[1].kind == EventKind::touchdown && events[1].foot == 2 && events[1].after == Mode<M>::all();
}

namespace detail {

/// What the step did, from its touchdown: its period, translation, impact loss, turn and P(s).
template <analysis::TripodModel M>
void fill_step(const HybridEvent<M>& land, GaitStep& out) {
  Vector<M> q1 = land.q, qd1 = land.qd_after;
  out.period = land.t;
  out.translation = q1.template head<2>();
  out.impact_loss = land.kinetic_energy_before - land.kinetic_energy_after;
  relabel<M>(q1, qd1);
  out.yaw_turn = q1(3);
  to_canonical_frame<M>(q1, qd1);
  out.next = section_chart<M>(q1, qd1);
  out.ok = true;
}

}  // namespace detail

/// P(s) and what the step did; ok false (and reason) if the step is not lift-off then touchdown of foot C.
/// friction: the simulator's μ (a slip stops the run: the step fails); infinity: no slip check.
template <analysis::TripodModel M>
GaitStep gait_step(const SectionCoordinates& s, const StepParameters& p = gait_parameters(),
                   const typename M::Params& params = typename M::Params{}, bool measure = false,
                   double friction = HybridOptions<M>::inf) {
  GaitStep out;
  Data<M> data(params);
  Vector<M> q, qd;
  if (!section_lift<M>(s, q, qd, data)) return out.reason = "no platform pose puts the three feet on the ground", out;
  StepController<M> control(p, params);
  control.settle_from(q);
  StepObserver<M> observe(control, out, measure);
  HybridOptions<M> opt = step_options<M>(params, friction);
  set_switch_times(opt, p);
  const auto r = tripodyn::detail::simulate_hybrid_run(data, q, qd, Mode<M>::all(), control, 0.0, step_end_time(p), observe, opt);
  out.integrator_steps = r.steps;
  out.rhs_evaluations = r.rhs_evaluations;
  out.guard_evaluations = r.guard_evaluations;
  if (!r.ok() && r.status != Status::event_budget_exhausted) return out.reason = r.what(), out;
  if (!is_one_step<M>(r.events)) return out.reason = "the step is not a lift-off of foot C then its touchdown on three feet", out;
  detail::fill_step<M>(r.events[1], out);
  return out;
}

}  // namespace tripodyn::gait
