#pragma once
/// @file python/bind_gait.hpp
/// model.find_gait(**options) on a tripod15-family model: the periodic
/// kick-and-swing gait (gait/gait_fixed_point.hpp, what `tripodyn gait`
/// finds): the fixed point of the step's return map by Newton shooting, its
/// Floquet multipliers, and what one step from it does. The result's names
/// are those of `tripodyn gait --json` where the two say the same thing.
/// With it, find_travelling_gait (bind_travelling_gait.hpp).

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
#include "tripodyn/python/bind_travelling_gait.hpp"
#include "tripodyn/python/gait_feasibility_fields.hpp"
#include "tripodyn/python/gait_options.hpp"
#include "tripodyn/python/model_state.hpp"
#include "tripodyn/python/periodic_orbit_fields.hpp"
#include "tripodyn/python/results.hpp"

namespace tripodyn::python {

inline void set_gait_option(GaitOptions& o, const std::string& k, py::handle v) {
  const char* f = "find_gait";
  if (k != "preset" && !set_search_option(o, k, v, f))
    unknown_option(f, k, "preset, " TRIPODYN_GAIT_STEP_OPTIONS ", warmup_steps, tolerance, max_iterations, "
                         "jacobian_step, jacobian, dt");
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
  py::dict d;
  add_periodic_orbit_fields<M>(d, g.newton, gait::SectionCoordinates(g.newton.x), g.multipliers, g.newton.jacobian,
                               params);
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
          r->g = gait::find_gait_fixed_point<M>(o.step, params, o.warmup_steps, o.newton, o.jacobian);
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
      "jacobian_step), jacobian (DP's method: 'variational', the default, the variational equations, or 'differences', "
      "central differences of P; the CLI's --jacobian) and dt (the orbit's samples, 1e-3 s). Result: periodic, newton_reason, newton_steps, residual = "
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
  bind_travelling_gait<M>(cls);
}

}  // namespace tripodyn::python
