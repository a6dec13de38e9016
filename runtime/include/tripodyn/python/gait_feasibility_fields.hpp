#pragma once
/// @file python/gait_feasibility_fields.hpp
/// find_gait()'s feasibility numbers (gait/gait_feasibility.hpp, measured
/// along the orbit that gait/gait_orbit.hpp samples), under the names of
/// `tripodyn gait --json` where it has them.

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "tripodyn/gait/gait_feasibility.hpp"
#include "tripodyn/python/results.hpp"

namespace tripodyn::python {

/// The fields add_feasibility_fields sets (None where the orbit could not be sampled).
inline constexpr const char* gait_feasibility_names[] = {
    "step_length_m", "heading_change_rad", "max_abs_torque_Nm", "max_joint_torque_Nm", "motor_limit_ratio",
    "min_normal_force_N", "max_friction_ratio", "min_normal_force_per_foot_N", "max_friction_ratio_per_foot",
    "joint_limit_margin_rad", "velocity_limit_ratio", "energy_per_step_J", "actuator_net_work_J",
    "actuator_positive_work_J", "weight_N", "in_place", "cost_of_transport", "events"};

template <class V>
py::array_t<double> array_of(const V& v) {
  return to_array(std::vector<double>(v.begin(), v.end()));
}

template <analysis::TripodModel M>
py::list gait_events(const EventLog<M>& events) {
  py::list out;
  for (const auto& e : events) {
    py::list contacts;
    for (int k = 0; k < M::n_contacts; ++k)
      if (e.after.contains(k)) contacts.append(M::contact_names[static_cast<std::size_t>(k)]);
    py::dict d;
    d["t"] = e.t;
    d["kind"] = std::string(to_string(e.kind));
    d["contacts"] = contacts;
    out.append(d);
  }
  return out;
}

/// The orbit's feasibility into d; every field None (and orbit_failure the reason) if it was not sampled.
template <analysis::TripodModel M>
void add_feasibility_fields(py::dict& d, const gait::GaitOrbit<M>& orbit, const gait::GaitFeasibility<M>& f) {
  d["orbit_failure"] = std::string(orbit.reason);
  if (!orbit.ok) {
    for (const char* name : gait_feasibility_names) d[name] = py::none();
    return;
  }
  d["step_length_m"] = f.step_length;
  d["heading_change_rad"] = f.heading_change;
  d["max_abs_torque_Nm"] = array_of(f.max_abs_torque);
  d["max_joint_torque_Nm"] = f.max_joint_torque;
  d["motor_limit_ratio"] = f.motor_limit_ratio;
  d["min_normal_force_N"] = f.min_normal_force_all;
  d["max_friction_ratio"] = f.max_friction_ratio_all;
  d["min_normal_force_per_foot_N"] = array_of(f.min_normal_force);
  d["max_friction_ratio_per_foot"] = array_of(f.max_friction_ratio);
  d["joint_limit_margin_rad"] = f.joint_limit_margin;
  d["velocity_limit_ratio"] = f.velocity_limit_ratio;
  d["energy_per_step_J"] = f.energy_per_step;
  d["actuator_net_work_J"] = f.actuator_net_work;
  d["actuator_positive_work_J"] = f.actuator_positive_work;
  d["weight_N"] = f.weight;
  d["in_place"] = f.in_place;
  d["cost_of_transport"] = f.in_place ? py::object(py::none()) : py::object(py::float_(f.cost_of_transport));
  d["events"] = gait_events<M>(orbit.events);
}

}  // namespace tripodyn::python
