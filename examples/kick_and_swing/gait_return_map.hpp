#pragma once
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

#include "gait_section.hpp"
#include "kick_and_swing.hpp"
#include "leg_relabelling.hpp"
#include "tripodyn/tripodyn.hpp"

namespace kick_and_swing {

/// The gait's step parameters: those of one step landing where it stood and at a smaller tilt, a held
/// three-leg stance until the kick, no stance after it.
inline StepParameters gait_parameters() {
  StepParameters p;
  p.step = 0.0;
  p.phi_land = 0.03;  // at 0.04 the step after a landing unloads foot C within the hold: the orbit leaves the domain
  p.kick_start = 0.3;
  p.stance_after_step = false;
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
};

/// Observes a step: stops the run at the first sample after the touchdown; measures torques and forces.
class StepObserver {
 public:
  StepObserver(StepController& control, GaitStep& out, bool measure) : control_(control), out_(out), measure_(measure) {}
  bool operator()(double t, const Vec& q, const Vec& qd, Mode mode) {
    if (mode == Mode::of({0, 1})) swung_ = true;
    if (swung_ && mode == Mode::all()) return false;
    if (!measure_) return true;
    const Vec tau = control_(t, q, qd, mode);
    out_.max_abs_torque = std::max(out_.max_abs_torque, tau.cwiseAbs().maxCoeff());
    if (!tripodyn::constrained_dynamics(check_, q, qd, tau, mode).ok()) return true;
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
  StepController& control_;
  GaitStep& out_;
  bool measure_;
  bool swung_ = false;
  tripodyn::Data<M> check_;
};

/// P(s) and what the step did; ok false (and reason) if the step is not lift-off then touchdown of foot C.
inline GaitStep gait_step(const SectionCoordinates& s, const StepParameters& p = gait_parameters(), bool measure = false) {
  GaitStep out;
  tripodyn::Data<M> data;
  Vec q, qd;
  if (!section_lift(s, q, qd, data)) return out.reason = "a knee puts no foot on the ground", out;
  StepController control(p);
  control.settle_from(q);
  StepObserver observe(control, out, measure);
  tripodyn::HybridOptions<M> opt;
  opt.height_coordinate = 2;
  opt.min_height = 0.3;
  opt.max_events = 2;  // lift-off, touchdown: the run's pulling torque could lift the foot again after it
  const auto r = tripodyn::simulate_hybrid(data, q, qd, Mode::all(), control, 0.0, p.kick_start + 3.0, observe, opt);
  if (!r.ok() && r.status != tripodyn::Status::event_budget_exhausted) return out.reason = r.what(), out;
  if (r.events.size() != 2 || r.events[0].kind != tripodyn::EventKind::lift_off || r.events[0].foot != 2 ||
      r.events[1].kind != tripodyn::EventKind::touchdown || r.events[1].foot != 2 || r.events[1].after != Mode::all())
    return out.reason = "the step is not a lift-off of foot C then its touchdown on three feet", out;
  const auto& land = r.events[1];
  Vec q1 = land.q, qd1 = land.qd_after;
  out.period = land.t;
  out.translation = q1.head<2>();
  out.impact_loss = land.kinetic_energy_before - land.kinetic_energy_after;
  relabel(q1, qd1);
  out.yaw_turn = q1(3);
  to_canonical_frame(q1, qd1);
  out.next = section_chart(q1, qd1);
  out.ok = true;
  return out;
}

}  // namespace kick_and_swing
