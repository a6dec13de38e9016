#pragma once
/// @file python/gait_options.hpp
/// The keyword options of find_gait and find_travelling_gait (bind_gait.hpp,
/// bind_travelling_gait.hpp): the step's parameters (the ranges of `tripodyn
/// gait --gait`), Newton's, the DP's method and the orbit's output interval.

#include <pybind11/pybind11.h>

#include <string>

#include "tripodyn/analysis/fixed_point_newton.hpp"
#include "tripodyn/gait/gait_return_map.hpp"
#include "tripodyn/gait/gait_step_jacobian.hpp"
#include "tripodyn/python/analysis_options.hpp"
#include "tripodyn/python/array_arguments.hpp"

namespace tripodyn::python {

/// What find_gait() computes: the step's parameters and Newton's.
struct GaitOptions {
  gait::StepParameters step = gait::gait_parameters();
  FixedPointOptions newton;
  int warmup_steps = 4;  ///< find_gait_fixed_point's default (the friction-feasible gait's example takes 6)
  double dt = 1e-3;  ///< the orbit's output interval for the feasibility numbers, s (the CLI's --dt)
  gait::GaitJacobian jacobian = gait::GaitJacobian::variational;  ///< DP's method (the CLI's --jacobian)
};

/// x as Python writes it (for a message).
inline std::string number_text(double x) { return py::str(py::float_(x)); }

/// The option jacobian: 'variational' or 'differences' (`tripodyn gait --jacobian`).
inline gait::GaitJacobian jacobian_option(py::handle v, const char* f) {
  const auto name = option_value<std::string>(v, f, "jacobian", "'variational' or 'differences'");
  if (name == "variational") return gait::GaitJacobian::variational;
  if (name == "differences") return gait::GaitJacobian::differences;
  throw_value_error(std::string(f) + ": jacobian: expected 'variational' or 'differences', got '" + name + "'");
}

/// The step's, Newton's, the DP's and the orbit's option k of method f into o; false if k is none of them.
inline bool set_search_option(GaitOptions& o, const std::string& k, py::handle v, const char* f) {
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
    if (!(s.phi_land > 0.0 && s.phi_land < 0.5)) throw_value_error(std::string(f) + ": phi_land: expected 0 < phi_land < 0.5 rad");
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
  else if (k == "jacobian") o.jacobian = jacobian_option(v, f);
  else return false;
  return true;
}

/// The step's parameters find_gait and find_travelling_gait take (kick_and_swing_step.hpp).
#define TRIPODYN_GAIT_STEP_OPTIONS                                                                                \
  "kp, kd, kp_land, kd_land, push, push_time, push_ramp, pull, phi_land, step, k_x, k_z, kp_swing, kd_swing, "   \
  "kick_start, gravity_feedforward, distribute_forces, min_normal_weight, face_feet, step_side, phi_lift, "      \
  "side_end"

}  // namespace tripodyn::python
