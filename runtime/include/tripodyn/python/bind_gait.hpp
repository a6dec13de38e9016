#pragma once
/// @file python/bind_gait.hpp
/// model.find_gait(**options) on a tripod15-family model: the periodic
/// kick-and-swing gait (gait/gait_fixed_point.hpp, what `tripodyn gait`
/// finds): the fixed point of the step's return map by Newton shooting, its
/// Floquet multipliers, and what one step from it does. The result's names
/// are those of `tripodyn gait --json` where the two say the same thing.

#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <complex>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "tripodyn/gait/gait_fixed_point.hpp"
#include "tripodyn/python/analysis_options.hpp"
#include "tripodyn/python/array_arguments.hpp"
#include "tripodyn/python/gait_feasibility_fields.hpp"
#include "tripodyn/python/model_state.hpp"
#include "tripodyn/python/results.hpp"

namespace tripodyn::python {

/// What find_gait() computes: the step's parameters and Newton's.
struct GaitOptions {
  gait::StepParameters step = gait::gait_parameters();
  FixedPointOptions newton;
  int warmup_steps = 4;  ///< find_gait_fixed_point's default (the friction-feasible gait's example takes 6)
  double dt = 1e-3;  ///< the orbit's output interval for the feasibility numbers, s (the CLI's --dt)
};

/// x as Python writes it (for a message).
inline std::string number_text(double x) { return py::str(py::float_(x)); }

inline void set_gait_option(GaitOptions& o, const std::string& k, py::handle v) {
  const char* f = "find_gait";
  const auto number = [&] { return finite_number(option_value<double>(v, f, k, "a number"), k.c_str()); };
  const auto within = [&](double lo, double hi) {  // the ranges of `tripodyn gait --gait`
    const double x = number();
    if (!(x >= lo && x <= hi))
      throw_value_error(std::string(f) + ": " + k + ": expected " + number_text(lo) + " to " + number_text(hi));
    return x;
  };
  const auto gain = [&] { return within(0.0, 1e6); };
  const auto flag = [&] { return option_value<bool>(v, f, k, "True or False"); };
  const auto count = [&](int lo, int hi) {
    const int n = option_value<int>(v, f, k, "an integer");
    if (n < lo || n > hi)
      throw_value_error(std::string(f) + ": " + k + ": expected " + std::to_string(lo) + " to " + std::to_string(hi) +
                        ", got " + std::to_string(n));
    return n;
  };
  gait::StepParameters& s = o.step;
  if (k == "kp") s.kp = gain();
  else if (k == "kd") s.kd = gain();
  else if (k == "kp_land") s.kp_land = gain();
  else if (k == "kd_land") s.kd_land = gain();
  else if (k == "push") s.push = within(-1e4, 1e4);
  else if (k == "push_time") s.push_time = gain();
  else if (k == "push_ramp") s.push_ramp = gain();
  else if (k == "pull") s.pull = within(-1e4, 1e4);
  else if (k == "phi_land") {
    s.phi_land = number();
    if (!(s.phi_land > 0.0 && s.phi_land < 0.5)) throw_value_error("find_gait: phi_land: expected 0 < phi_land < 0.5 rad");
  } else if (k == "step") s.step = within(-1.0, 1.0);
  else if (k == "k_x") s.k_x = gain();
  else if (k == "k_z") s.k_z = gain();
  else if (k == "kp_swing") s.kp_swing = gain();
  else if (k == "kd_swing") s.kd_swing = gain();
  else if (k == "kick_start") s.kick_start = within(0.0, 10.0);
  else if (k == "gravity_feedforward") s.gravity_feedforward = flag();
  else if (k == "distribute_forces") s.distribute_forces = flag();
  else if (k == "min_normal_weight") s.min_normal_weight = gain();
  else if (k == "face_feet") s.face_feet = flag();
  else if (k == "step_side") s.step_side = within(-1.0, 1.0);
  else if (k == "phi_lift") s.phi_lift = within(-0.5, 0.5);
  else if (k == "side_end") s.side_end = within(0.0, 1.0);
  else if (k == "dt") o.dt = within(1e-6, 0.1);
  else if (k == "warmup_steps") o.warmup_steps = count(0, 100);
  else if (k == "tolerance") o.newton.tolerance = within(0.0, 1.0);
  else if (k == "max_iterations") o.newton.max_iterations = count(0, 100);
  else if (k == "jacobian_step") o.newton.jacobian_step = within(1e-12, 1e-1);
  else if (k != "preset")
    unknown_option(f, k, "preset, kp, kd, kp_land, kd_land, push, push_time, push_ramp, pull, phi_land, step, k_x, k_z, "
                         "kp_swing, kd_swing, kick_start, gravity_feedforward, distribute_forces, min_normal_weight, "
                         "face_feet, step_side, phi_lift, side_end, warmup_steps, tolerance, max_iterations, "
                         "jacobian_step, dt");
}

/// What a step did (gait_step from s): into d.
inline void add_step_fields(py::dict& d, const gait::GaitStep& st) {
  d["step_ok"] = st.ok;
  d["step_failure"] = std::string(st.reason);
  d["period_s"] = st.period;
  d["translation_m"] = to_array({st.translation.x(), st.translation.y()});
  d["yaw_turn_rad"] = st.yaw_turn;
  d["impact_loss_J"] = st.impact_loss;
}

/// ... and what it measured at the integrator's output samples (gait_return_map).
template <GeneratedModel M>
void add_step_measures(py::dict& d, const gait::GaitStep& st) {
  d["step_length_m"] = gait::advance_per_step(st.translation, st.yaw_turn);
  d["heading_change_rad"] = std::remainder(st.yaw_turn - gait::relabelling_turn<M>(), 2.0 * std::numbers::pi);
  d["max_torque_Nm"] = st.max_abs_torque;
  d["min_normal_force_N"] = st.min_normal_force;
  d["max_friction_ratio"] = st.max_friction_ratio;
}

/// What find_gait computes, with the GIL released.
template <GeneratedModel M>
struct GaitSearch {
  gait::GaitFixedPoint g;
  gait::GaitOrbit<M> orbit;
  gait::GaitFeasibility<M> feasibility;
};

template <GeneratedModel M>
py::object gait_result(const GaitSearch<M>& search, const typename M::Params& params) {
  const gait::GaitFixedPoint& g = search.g;
  const auto vec = [](const Eigen::VectorXd& v) { return to_array(std::vector<double>(v.data(), v.data() + v.size())); };
  py::dict d;
  d["periodic"] = g.newton.converged;
  d["newton_reason"] = std::string(g.newton.reason);
  d["newton_steps"] = g.newton.iterations;
  d["residual"] = g.newton.residual;
  d["section"] = vec(g.newton.x);
  Vector<M> q, qd;
  Data<M> data(params);
  const bool lifted = gait::section_lift<M>(gait::SectionCoordinates(g.newton.x), q, qd, data);
  d["section_q"] = lifted ? py::object(vec(q)) : py::none();
  d["section_qd"] = lifted ? py::object(vec(qd)) : py::none();
  py::array_t<std::complex<double>> mu(g.multipliers.size());
  bool inside = g.multipliers.size() > 0;
  for (Eigen::Index i = 0; i < g.multipliers.size(); ++i) {
    mu.mutable_at(i) = g.multipliers(i);
    inside = inside && std::abs(g.multipliers(i)) < 1.0;
  }
  d["floquet_multipliers"] = mu;
  d["stable"] = g.newton.converged && inside;
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  py::array_t<double> dp({g.newton.jacobian.rows(), g.newton.jacobian.cols()});
  Eigen::Map<RowMajor>(dp.mutable_data(), g.newton.jacobian.rows(), g.newton.jacobian.cols()) = g.newton.jacobian;
  d["jacobian"] = dp;
  add_step_fields(d, g.step);
  add_feasibility_fields<M>(d, search.orbit, search.feasibility);
  return namespace_of(d);
}

/// The options: preset first ('gait': gait_parameters(), 'friction': friction_gait_parameters()), then the others.
inline GaitOptions gait_options(const py::kwargs& options) {
  GaitOptions o;
  if (options.contains("preset") && !options["preset"].is_none()) {
    const auto preset = option_value<std::string>(options["preset"], "find_gait", "preset", "'gait' or 'friction'");
    if (preset == "friction") o.step = gait::friction_gait_parameters();
    else if (preset != "gait") throw_value_error("find_gait: preset: expected 'gait' or 'friction', got '" + preset + "'");
  }
  for (const auto& [key, value] : options)
    if (!value.is_none()) set_gait_option(o, py::str(key), value);
  return o;
}

template <GeneratedModel M>
void bind_gait(py::class_<ModelState<M>>& cls) {
  static_assert(analysis::TripodModel<M>, "gait: the model needs the coordinates and feet of tripod15");
  cls.def("find_gait", [](ModelState<M>& m, const py::kwargs& options) {
        const GaitOptions o = gait_options(options);
        const typename M::Params params = m.params();
        const auto r = std::make_unique<GaitSearch<M>>();
        {
          py::gil_scoped_release unlocked;
          r->g = gait::find_gait_fixed_point<M>(o.step, params, o.warmup_steps, o.newton);
          r->orbit = gait::gait_orbit<M>(gait::SectionCoordinates(r->g.newton.x), o.step, params, o.dt);
          if (r->orbit.ok) r->feasibility = gait::gait_feasibility<M>(r->orbit, params);
        }
        return gait_result<M>(*r, params);
      },
      "The periodic kick-and-swing gait (what `tripodyn gait` finds): Newton shooting on the step's return map P from "
      "warmup_steps steps started at rest. Options: preset ('gait', the default, or 'friction': the friction-feasible "
      "gait's parameters, docs/gait.md), the step's (kp, kd, kp_land, kd_land, push, push_time, push_ramp, pull, "
      "phi_land, step, k_x, k_z, kp_swing, kd_swing, kick_start, gravity_feedforward, distribute_forces, "
      "min_normal_weight, face_feet, step_side, phi_lift, side_end: gait/kick_and_swing_step.hpp), Newton's (warmup_steps, tolerance, max_iterations, "
      "jacobian_step) and dt (the orbit's samples, 1e-3 s). Result: periodic, newton_reason, newton_steps, residual = "
      "|P(s) - s|, section (s*: the nine joint angles and the platform's six rates), section_q, section_qd (the state "
      "it is), floquet_multipliers (complex, by decreasing modulus), stable, jacobian (DP); the step from s*: step_ok, "
      "step_failure, period_s, translation_m, yaw_turn_rad (the frame's, relabelling included), impact_loss_J; along "
      "the orbit sampled every dt (orbit_failure if it could not be): step_length_m, heading_change_rad, "
      "max_abs_torque_Nm (15), max_joint_torque_Nm, motor_limit_ratio (to Table 3.10's motor), min_normal_force_N, "
      "max_friction_ratio, min_normal_force_per_foot_N, max_friction_ratio_per_foot, joint_limit_margin_rad, "
      "velocity_limit_ratio (prototype.urdf's limits), energy_per_step_J, actuator_net_work_J, "
      "actuator_positive_work_J, weight_N, in_place, cost_of_transport (None in place), events (t, kind, contacts). "
      "The names are those of `tripodyn gait --json`.");
  cls.def("gait_return_map", [](ModelState<M>& m, const py::object& s, const py::kwargs& options) {
        const ArrayArgument a = vector_argument(s, "s", 15, false);
        const int bad = first_non_finite(a.data, 15);
        if (bad >= 0) throw_value_error("gait_return_map: s[" + std::to_string(bad) + "] is not finite");
        const gait::SectionCoordinates x = Eigen::Map<const gait::SectionCoordinates>(a.data);
        const GaitOptions o = gait_options(options);
        const typename M::Params params = m.params();
        gait::GaitStep st;
        {
          py::gil_scoped_release unlocked;
          st = gait::gait_step<M>(x, o.step, params, true);
        }
        py::dict d;
        d["next"] = to_array(std::vector<double>(st.next.data(), st.next.data() + st.next.size()));
        add_step_fields(d, st);
        add_step_measures<M>(d, st);
        return namespace_of(d);
      },
      py::arg("s"),
      "One kick-and-swing step from the section state s (15: the nine joint angles, the platform's six rates), the "
      "return map of find_gait: next = P(s), and step_ok, step_failure, period_s, translation_m, yaw_turn_rad, "
      "step_length_m, heading_change_rad, impact_loss_J, max_torque_Nm, min_normal_force_N, max_friction_ratio. "
      "Options: the step's, as find_gait's.");
}

}  // namespace tripodyn::python
