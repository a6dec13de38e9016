// The gait report of `tripodyn gait` and `tripodyn reproduce` (gait_report.hpp):
// the runtime's gait analysis instantiated for tripod15 and tripod15_rt, its
// numbers copied into a model-independent report.

#include "gait_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "cli_common.hpp"
#include "tripod15_gait.hpp"
#include "tripodyn/analysis/motor_table.hpp"

namespace tripodyn::cli {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

template <class M>
std::vector<std::string> foot_names(Mode<M> mode) {
  std::vector<std::string> names;
  for (int k = 0; k < M::n_contacts; ++k)
    if (mode.contains(k)) names.emplace_back(M::contact_names[static_cast<std::size_t>(k)]);
  return names;
}

template <class M>
int mode_bits(Mode<M> mode) {
  int bits = 0;
  for (int k = 0; k < M::n_contacts; ++k) bits |= mode.contains(k) ? 1 << k : 0;
  return bits;
}

template <class V>
std::array<double, 15> to_array(const V& v) {
  std::array<double, 15> a{};
  for (int i = 0; i < 15; ++i) a[static_cast<std::size_t>(i)] = v(i);
  return a;
}

/// The orbit's samples and events, their times t0 later (a step of a cycle after the earlier ones).
template <class M>
void copy_samples(const gait::GaitOrbit<M>& orbit, GaitReport& r, double t0 = 0.0) {
  for (const gait::OrbitSample<M>& s : orbit.samples) {
    GaitSample g;
    g.t = t0 + s.t;
    g.mode = mode_bits<M>(s.mode);
    g.q = to_array(s.q);
    g.qd = to_array(s.qd);
    g.tau = to_array(s.tau);
    for (std::size_t k = 0; k < 3; ++k) {
      const bool on = s.mode.contains(static_cast<int>(k)) && !s.at_mode_change;
      const Eigen::Vector3d& f = s.force[k];
      g.normal_force[k] = on ? f.z() : nan;
      g.friction_ratio[k] = on && f.z() > 0.0 ? f.head<2>().norm() / f.z() : nan;
    }
    r.samples.push_back(g);
  }
  for (const auto& e : orbit.events) r.events.push_back({t0 + e.t, to_string(e.kind), foot_names<M>(e.after)});
  const auto& land = orbit.events[1];
  r.touchdown_pitch = land.q(gait::pitch);
  r.touchdown_pitch_rate_before = land.qd_before(gait::pitch);
  r.touchdown_pitch_rate_after = land.qd_after(gait::pitch);
}

template <class M>
void copy_feasibility(const gait::GaitFeasibility<M>& f, GaitReport& r) {
  r.max_abs_torque = to_array(f.max_abs_torque);
  r.max_joint_torque = f.max_joint_torque;
  r.motor_limit_ratio = f.motor_limit_ratio;
  r.min_normal_force = f.min_normal_force;
  r.max_friction_ratio = f.max_friction_ratio;
  r.min_normal_force_all = f.min_normal_force_all;
  r.max_friction_ratio_all = f.max_friction_ratio_all;
  r.joint_limit_margin = f.joint_limit_margin;
  r.velocity_limit_ratio = f.velocity_limit_ratio;
  r.energy_per_step = f.energy_per_step;
  r.actuator_positive_work = f.actuator_positive_work;
  r.weight = f.weight;
  r.step_length = f.step_length;
  r.heading_change = f.heading_change;
  r.in_place = f.in_place;
  r.cost_of_transport = f.cost_of_transport;
}

/// Newton's outcome and the multipliers (by decreasing modulus; stable if all are inside the unit circle).
void copy_newton(const FixedPointResult& newton, const Eigen::VectorXcd& multipliers, GaitReport& r) {
  r.periodic = newton.converged;
  r.newton_reason = newton.reason;
  r.newton_steps = newton.iterations;
  r.residual = newton.residual;
  for (int i = 0; i < multipliers.size(); ++i) r.multipliers.push_back(multipliers(i));
  std::sort(r.multipliers.begin(), r.multipliers.end(),
            [](std::complex<double> a, std::complex<double> b) { return std::abs(a) > std::abs(b); });
  r.stable = r.periodic && !r.multipliers.empty() &&
             std::all_of(r.multipliers.begin(), r.multipliers.end(), [](std::complex<double> m) { return std::abs(m) < 1.0; });
}

template <class M>
GaitReport compute(const GaitRequest& req, const typename M::Params& params) {
  GaitReport r;
  r.robot = req.robot;
  const gait::GaitFixedPoint g = gait::find_gait_fixed_point<M>(req.step, params, 4, {}, req.jacobian);
  copy_newton(g.newton, g.multipliers, r);
  const gait::SectionCoordinates s(g.newton.x);
  const gait::GaitOrbit<M> orbit = gait::gait_orbit<M>(s, req.step, params, req.dt);
  if (!orbit.ok) {
    r.failure = orbit.reason;
    return r;
  }
  r.found = true;
  r.period = orbit.step.period;
  r.section_q = to_array(orbit.q0);
  r.section_qd = to_array(orbit.qd0);
  copy_samples(orbit, r);
  copy_feasibility(gait::gait_feasibility<M>(orbit, params), r);
  return r;
}

/// The feasibility over the cycle's steps: the worst of each number, the energies their mean a step.
template <class M>
gait::GaitFeasibility<M> cycle_feasibility(const std::vector<gait::GaitFeasibility<M>>& f) {
  gait::GaitFeasibility<M> a = f.front();
  for (std::size_t k = 1; k < f.size(); ++k) {
    const gait::GaitFeasibility<M>& b = f[k];
    a.max_abs_torque = a.max_abs_torque.cwiseMax(b.max_abs_torque);
    for (std::size_t i = 0; i < 3; ++i) {
      a.min_normal_force[i] = std::min(a.min_normal_force[i], b.min_normal_force[i]);
      a.max_friction_ratio[i] = std::max(a.max_friction_ratio[i], b.max_friction_ratio[i]);
    }
    a.min_normal_force_all = std::min(a.min_normal_force_all, b.min_normal_force_all);
    a.max_friction_ratio_all = std::max(a.max_friction_ratio_all, b.max_friction_ratio_all);
    a.joint_limit_margin = std::min(a.joint_limit_margin, b.joint_limit_margin);
    a.velocity_limit_ratio = std::max(a.velocity_limit_ratio, b.velocity_limit_ratio);
    a.max_joint_torque = std::max(a.max_joint_torque, b.max_joint_torque);
    a.motor_limit_ratio = std::max(a.motor_limit_ratio, b.motor_limit_ratio);
    a.energy_per_step += b.energy_per_step;
    a.actuator_net_work += b.actuator_net_work;
    a.actuator_positive_work += b.actuator_positive_work;
  }
  const double n = static_cast<double>(f.size());
  a.energy_per_step /= n;
  a.actuator_net_work /= n;
  a.actuator_positive_work /= n;
  return a;
}

/// The travelling gait: the period-3 orbit, each of its steps sampled and measured.
template <class M>
GaitReport compute_travel(const GaitRequest& req, const typename M::Params& params) {
  GaitReport r;
  r.robot = req.robot;
  gait::TravelOptions opt;
  opt.step_length = req.travel;
  opt.direction = req.travel_direction;
  opt.base = req.step;
  opt.jacobian = req.jacobian;
  const gait::TravellingGait g = gait::find_travelling_gait<M>(opt, params);
  copy_newton(g.newton, g.multipliers, r);
  r.cycle_steps = gait::cycle_steps;
  if (!g.cycle.ok) return r.failure = g.cycle.reason, r;
  std::vector<gait::GaitFeasibility<M>> f;
  gait::SectionCoordinates s = g.section;
  for (std::size_t k = 0; k < g.steps.size(); ++k) {
    const gait::GaitOrbit<M> orbit = gait::gait_orbit<M>(s, g.steps[k], params, req.dt);
    if (!orbit.ok) return r.failure = orbit.reason, r;
    if (k == 0) r.section_q = to_array(orbit.q0), r.section_qd = to_array(orbit.qd0);
    r.step_first_sample.push_back(r.samples.size());
    copy_samples(orbit, r, r.period);
    f.push_back(gait::gait_feasibility<M>(orbit, params));
    r.period += orbit.step.period;
    r.step_periods.push_back(orbit.step.period);
    r.landing_offsets.push_back({g.steps[k].step, g.steps[k].step_side});
    s = orbit.step.next;
  }
  r.found = true;
  copy_feasibility(cycle_feasibility(f), r);
  r.cycle_translation = {g.cycle.translation.x(), g.cycle.translation.y()};
  r.cycle_heading_change = g.cycle.heading_change;
  r.step_length = g.cycle.translation.norm() / gait::cycle_steps;
  r.heading_change = g.cycle.heading_change / gait::cycle_steps;
  r.in_place = !(r.step_length >= gait::in_place_step_length);
  r.cost_of_transport = r.in_place ? GaitReport::inf : r.energy_per_step / (r.weight * r.step_length);
  return r;
}

}  // namespace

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

GaitReport compute_gait_report(const GaitRequest& req) {
  if (req.travel > 0.0)
    return req.runtime_model ? compute_travel<models::tripod15_rt>(req, req.params)
                             : compute_travel<models::tripod15>(req, models::tripod15::Params{});
  if (req.runtime_model) return compute<models::tripod15_rt>(req, req.params);
  return compute<models::tripod15>(req, models::tripod15::Params{});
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
