// The gait report of `tripodyn gait` and `tripodyn reproduce` (gait_report.hpp):
// its options read and checked, the report as JSON and as a summary. The
// search itself is gait_search.cpp.

#include "gait_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "cli_common.hpp"
#include "tripodyn/analysis/motor_table.hpp"

namespace tripodyn::cli {

TravelArguments parse_travel(const std::string& travel, const std::string& direction) {
  TravelArguments t;
  t.step_length = parse_number(travel, "--travel");
  if (!(t.step_length > 0.0 && t.step_length <= 0.05))
    throw UsageError(fmt::format("--travel: the advance a step in (0, 0.05] m, got {}", travel));
  t.direction = parse_number(direction, "--travel-direction");
  if (!(std::fabs(t.direction) <= 4.0))
    throw UsageError(fmt::format("--travel-direction: an angle in [-4, 4] rad, got {}", direction));
  return t;
}

gait::GaitJacobian parse_jacobian(const std::string& text) {
  if (text == "variational") return gait::GaitJacobian::variational;
  if (text == "differences") return gait::GaitJacobian::differences;
  throw UsageError(fmt::format("--jacobian: expected variational or differences, got '{}'", text));
}

models::tripod15_rt::Params prototype_params() {
  models::tripod15_rt::Params p;
  p.M = 3.0;  // models/prototype.urdf: platform 3 kg; hip link 0.04 m, thigh and shank 0.2 m
  p.d1 = 0.04;
  p.d2 = 0.2;
  p.d3 = 0.2;
  return p;
}

nlohmann::ordered_json gait_json(const GaitReport& r) {
  using json = nlohmann::ordered_json;
  json j;
  j["periodic"] = r.periodic;
  j["residual"] = r.residual;
  j["period_s"] = r.period;
  j["step_length_m"] = r.step_length;
  j["heading_change_rad"] = r.heading_change;
  json mu = json::array();
  for (const auto& m : r.multipliers) mu.push_back({m.real(), m.imag()});
  j["floquet_multipliers"] = mu;
  j["stable"] = r.stable;
  j["max_abs_torque_Nm"] = r.max_abs_torque;
  j["motor_limit_ratio"] = r.motor_limit_ratio;
  j["min_normal_force_N"] = r.min_normal_force_all;
  j["max_friction_ratio"] = r.max_friction_ratio_all;
  j["energy_per_step_J"] = r.energy_per_step;
  j["cost_of_transport"] = r.in_place ? json(nullptr) : json(r.cost_of_transport);  // in place: no finite cost
  j["section_state"] = {{"q", r.section_q}, {"qd", r.section_qd}};
  json events = json::array();
  for (const auto& e : r.events) events.push_back({{"t", e.t}, {"kind", e.kind}, {"contacts", e.contacts}});
  j["events"] = events;
  if (r.cycle_steps > 1)
    j["travel"] = {{"cycle_steps", r.cycle_steps},
                   {"cycle_translation_m", r.cycle_translation},
                   {"cycle_heading_change_rad", r.cycle_heading_change},
                   {"landing_offsets_m", r.landing_offsets},
                   {"step_periods_s", r.step_periods}};
  return j;
}

std::string gait_summary(const GaitReport& r) {
  std::string s = fmt::format("kick-and-swing gait of {}\n", r.robot);
  s += fmt::format("{}: {} ({} Newton steps, residual {:.3g})\n",
                   r.cycle_steps > 1 ? "period-3 orbit of the return map, its advance and turn prescribed"
                                     : "fixed point of the step's return map",
                   r.periodic ? "found" : "not found", r.newton_steps, r.residual);
  if (!r.found) return s + fmt::format("no step from the last iterate: {}\n", r.failure);
  const double rho = r.multipliers.empty() ? 0.0 : std::abs(r.multipliers.front());
  s += fmt::format("period {:.4f} s{}; {}: largest Floquet multiplier modulus {:.4f}\n", r.period,
                   r.cycle_steps > 1 ? fmt::format(" ({} steps, the orbit's)", r.cycle_steps) : "",
                   r.stable ? "stable open-loop" : "not stable", rho);
  if (r.cycle_steps > 1) {
    s += fmt::format("travelling: the cycle moves the platform by ({:.4g}, {:.4g}) m, heading change {:.3g} rad; landing "
                     "offsets (step, step_side) [m]:",
                     r.cycle_translation[0], r.cycle_translation[1], r.cycle_heading_change);
    for (const auto& o : r.landing_offsets) s += fmt::format(" ({:.4g}, {:.4g})", o[0], o[1]);
    s += "\n";
  }
  s += fmt::format("advance {:.3g} m a step, heading change {:.3g} rad a step{}\n", r.step_length, r.heading_change,
                   r.in_place ? " (steps in place)" : "");
  s += fmt::format("largest joint torque {:.3f} N m = {:.1f} x Table 3.10's {:.3f} N m motor (the gear ratio it would need)\n",
                   r.max_joint_torque, r.motor_limit_ratio, analysis::max_working_torque());
  s += fmt::format("joint torques |tau|max [N m], legs A, B, C (hip yaw, hip pitch, knee):");
  for (std::size_t i = 6; i < 15; ++i) s += fmt::format("{}{:.3f}", i % 3 == 0 ? "  " : " ", r.max_abs_torque[i]);
  s += fmt::format("\nsmallest normal force {:.3f} N (feet A, B, C: {:.3f}, {:.3f}, {:.3f})\n", r.min_normal_force_all,
                   r.min_normal_force[0], r.min_normal_force[1], r.min_normal_force[2]);
  s += fmt::format("largest friction ratio |lambda_t|/lambda_n {:.3f} (feet A, B, C: {:.3f}, {:.3f}, {:.3f}): mu >= that\n",
                   r.max_friction_ratio_all, r.max_friction_ratio[0], r.max_friction_ratio[1], r.max_friction_ratio[2]);
  s += fmt::format("joint limits (models/prototype.urdf): margin {:.3f} rad{}; largest rate {:.2f} x the 6 rad/s limit\n",
                   r.joint_limit_margin, r.joint_limit_margin < 0 ? " (beyond a limit)" : "", r.velocity_limit_ratio);
  s += fmt::format("energy lost per step {:.4f} J (the impact; = the actuators' net work), positive actuator work {:.4f} J\n",
                   r.energy_per_step, r.actuator_positive_work);
  s += r.in_place ? "cost of transport: none (the gait steps in place: no distance to divide by)\n"
                  : fmt::format("cost of transport {:.4g} (weight {:.2f} N)\n", r.cost_of_transport, r.weight);
  return s;
}

}  // namespace tripodyn::cli
