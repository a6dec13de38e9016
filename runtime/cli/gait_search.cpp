// The gait search of `tripodyn gait` and `tripodyn reproduce`
// (compute_gait_report, gait_report.hpp): the runtime's gait analysis of the
// libraries of tripod15 and tripod15_rt, its numbers copied into a
// model-independent report. gait_report.cpp reads the options and writes the
// report.

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include "gait_report.hpp"

namespace tripodyn::cli {

namespace {

constexpr double off_ground = std::numeric_limits<double>::quiet_NaN();  // a foot off the ground: no force, no ratio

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
      g.normal_force[k] = on ? f.z() : off_ground;
      g.friction_ratio[k] = on && f.z() > 0.0 ? f.head<2>().norm() / f.z() : off_ground;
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

GaitReport compute_gait_report(const GaitRequest& req) {
  if (req.travel > 0.0)
    return req.runtime_model ? compute_travel<models::tripod15_rt>(req, req.params)
                             : compute_travel<models::tripod15>(req, models::tripod15::Params{});
  if (req.runtime_model) return compute<models::tripod15_rt>(req, req.params);
  return compute<models::tripod15>(req, models::tripod15::Params{});
}

}  // namespace tripodyn::cli
