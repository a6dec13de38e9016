#pragma once
/// @file python/bind_travelling_gait.hpp
/// model.find_travelling_gait(**options) on a tripod15-family model: the
/// kick-and-swing gait that travels (gait/travelling_gait.hpp, what
/// `tripodyn gait --travel` finds): a period-3 orbit of the return map
/// advancing step_length a step along direction, its Floquet multipliers and
/// the cycle from s*. The result's names are those of `tripodyn gait --travel
/// --json` (its "travel" object's at the top level). Bound with find_gait
/// (bind_gait.hpp).

#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <complex>
#include <memory>
#include <string>
#include <vector>

#include "tripodyn/gait/travelling_gait.hpp"
#include "tripodyn/python/analysis_options.hpp"
#include "tripodyn/python/array_arguments.hpp"
#include "tripodyn/python/gait_options.hpp"
#include "tripodyn/python/model_state.hpp"
#include "tripodyn/python/periodic_orbit_fields.hpp"
#include "tripodyn/python/results.hpp"

namespace tripodyn::python {

/// find_travelling_gait's options: the base step's, Newton's and the DP's (as find_gait's), the advance, its
/// direction and the warm-up cycles.
inline gait::TravelOptions travel_options(const py::kwargs& options) {
  const char* f = "find_travelling_gait";
  gait::TravelOptions t;
  GaitOptions o;  // the base step and Newton's options, read as find_gait reads them
  o.step = t.base;
  o.newton = t.newton;
  for (const auto& item : options) {  // not `[key, value]`: clang 14's lambdas cannot capture a structured binding
    const py::handle value = item.second;
    if (value.is_none()) continue;
    const std::string k = py::str(item.first);
    const auto number = [&] { return finite_number(option_value<double>(value, f, k, "a number"), k.c_str()); };
    if (k == "step_length") {  // the ranges of `tripodyn gait --travel`, --travel-direction
      t.step_length = number();
      if (!(t.step_length > 0.0 && t.step_length <= 0.05))
        throw_value_error(std::string(f) + ": step_length: expected 0 < step_length <= 0.05 m");
    } else if (k == "direction") {
      t.direction = number();
      if (!(std::fabs(t.direction) <= 4.0)) throw_value_error(std::string(f) + ": direction: expected -4 to 4 rad");
    } else if (k == "warmup_cycles") {
      t.warmup_cycles = option_value<int>(value, f, k, "an integer");
      if (t.warmup_cycles < 0 || t.warmup_cycles > 100)
        throw_value_error(std::string(f) + ": warmup_cycles: expected 0 to 100, got " + std::to_string(t.warmup_cycles));
    } else if (k == "preset" || k == "warmup_steps" || k == "dt" || !set_search_option(o, k, value, f)) {
      unknown_option(f, k, "step_length, direction, warmup_cycles, " TRIPODYN_GAIT_STEP_OPTIONS ", tolerance, "
                           "max_iterations, jacobian_step, jacobian");
    }
  }
  t.base = o.step;
  t.newton = o.newton;
  t.jacobian = o.jacobian;
  return t;
}

template <GeneratedModel M>
py::object travelling_gait_result(const gait::TravellingGait& g, const typename M::Params& params) {
  const auto vec = [](const auto& v) { return to_array(std::vector<double>(v.data(), v.data() + v.size())); };
  py::dict d;
  add_periodic_orbit_fields<M>(d, g.newton, g.section, g.multipliers, g.jacobian, params);
  d["foot_move_m"] = vec(g.foot_move);
  d["side_trim_m"] = g.side_trim;
  d["cycle_ok"] = g.cycle.ok;
  d["cycle_failure"] = std::string(g.cycle.reason);
  d["cycle_steps"] = gait::cycle_steps;
  d["period_s"] = g.cycle.period;
  d["cycle_translation_m"] = vec(g.cycle.translation);
  d["cycle_heading_change_rad"] = g.cycle.heading_change;
  d["step_length_m"] = g.cycle.translation.norm() / gait::cycle_steps;
  d["heading_change_rad"] = g.cycle.heading_change / gait::cycle_steps;
  py::array_t<double> offsets({gait::cycle_steps, 2});
  std::vector<double> periods;
  for (int k = 0; k < gait::cycle_steps; ++k) {
    offsets.mutable_at(k, 0) = g.steps[static_cast<std::size_t>(k)].step;
    offsets.mutable_at(k, 1) = g.steps[static_cast<std::size_t>(k)].step_side;
    periods.push_back(g.cycle.steps[static_cast<std::size_t>(k)].period);
  }
  d["landing_offsets_m"] = offsets;
  d["step_periods_s"] = to_array(periods);
  return namespace_of(d);
}

template <GeneratedModel M>
void bind_travelling_gait(py::class_<ModelState<M>>& cls) {
  static_assert(analysis::TripodModel<M>, "gait: the model needs the coordinates and feet of tripod15");
  cls.def("find_travelling_gait", [](ModelState<M>& m, const py::kwargs& options) {
        const gait::TravelOptions o = travel_options(options);
        const typename M::Params params = m.params();
        const auto g = std::make_unique<gait::TravellingGait>();
        {
          py::gil_scoped_release unlocked;
          *g = gait::find_travelling_gait<M>(o, params);
        }
        return travelling_gait_result<M>(*g, params);
      },
      "The travelling kick-and-swing gait (what `tripodyn gait --travel` finds): a period-3 orbit of the return map "
      "(kick legs C, A, B), Newton on the section state, the cycle's foot move and sideways trim, from warmup_cycles "
      "cycles walked from rest. Options: step_length (m a step, 0.004; the CLI's --travel), direction (rad in the "
      "first step's frame, -0.4084; --travel-direction), warmup_cycles (3), the base step's (as find_gait's, from "
      "the friction-feasible step with kp_swing 2500, kd_swing 100, side_end 1), Newton's (tolerance, "
      "max_iterations, jacobian_step) and jacobian ('variational', the default: the chain rule through the steps' "
      "variational equations; 'differences': central differences; the CLI's --jacobian). Result: periodic, "
      "newton_reason, newton_steps, residual, section (s*), section_q, section_qd, floquet_multipliers (of DP3, by "
      "decreasing modulus), stable, jacobian (DP3), foot_move_m (D), side_trim_m (e), the cycle from s*: cycle_ok, "
      "cycle_failure, cycle_steps (3), period_s, cycle_translation_m, cycle_heading_change_rad, step_length_m, "
      "heading_change_rad (a step's), landing_offsets_m (3 x 2: each step's step, step_side), step_periods_s. The "
      "names are those of `tripodyn gait --travel --json`.");
}

}  // namespace tripodyn::python
