#pragma once
/// @file gait/gait_orbit.hpp
/// One step of the kick-and-swing gait sampled at the hybrid simulator's
/// output times (t = k dt from the section until the touchdown) and at its
/// two events: the state, the mode, the controller's torques and the
/// ground's force on each stance foot (λ of the constrained dynamics of the
/// mode at that state and torque). From the fixed point s* it is the
/// periodic orbit; gait_feasibility.hpp measures it. Analysis code: it
/// allocates (one sample a dt).

#include <algorithm>
#include <array>
#include <vector>

#include <Eigen/Dense>

#include "tripodyn/constrained_dynamics.hpp"
#include "tripodyn/gait/gait_return_map.hpp"

namespace tripodyn::gait {

template <analysis::TripodModel M>
struct OrbitSample {
  double t = 0.0;  ///< s from the section
  Mode<M> mode{};
  Vector<M> q = Vector<M>::Zero(), qd = Vector<M>::Zero(), qdd = Vector<M>::Zero();
  Vector<M> tau = Vector<M>::Zero();           ///< the controller's τ, N m
  std::array<Eigen::Vector3d, 3> force{};       ///< the ground's force on each foot, world axes (0 off the ground), N
  /// A stance foot would pull at this sample (λ_n < 0): the sample is at a lift-off the simulator resolves
  /// just after it; its forces are not those of a flow.
  bool at_mode_change = false;
};

template <analysis::TripodModel M>
struct GaitOrbit {
  bool ok = false;
  const char* reason = "";
  Vector<M> q0 = Vector<M>::Zero(), qd0 = Vector<M>::Zero();  ///< the section state, lifted
  /// t = 0, dt, 2 dt, ... and the events: the lift-off (in two-leg stance) and the touchdown (before the impact)
  std::vector<OrbitSample<M>> samples;
  EventLog<M> events;                   ///< lift-off of foot C, its touchdown
  GaitStep step;                        ///< P(s) and what gait_step measures
};

/// The step from s sampled every dt (the step's parameters p, the model's params).
template <analysis::TripodModel M>
GaitOrbit<M> gait_orbit(const SectionCoordinates& s, const StepParameters& p = gait_parameters(),
                        const typename M::Params& params = typename M::Params{}, double dt = 1e-3) {
  GaitOrbit<M> out;
  out.step = gait_step<M>(s, p, params, true);
  if (!out.step.ok) return out.reason = out.step.reason, out;
  Data<M> data(params), check(params);
  if (!section_lift<M>(s, out.q0, out.qd0, data)) return out.reason = "no platform pose puts the three feet on the ground", out;
  StepController<M> control(p, params);
  control.settle_from(out.q0);
  bool swung = false;
  const auto sample = [&](double t, const Vector<M>& q, const Vector<M>& qd, Mode<M> mode) {
    OrbitSample<M> smp;
    smp.t = t;
    smp.mode = mode;
    smp.q = q;
    smp.qd = qd;
    smp.tau = control(t, q, qd, mode);
    if (constrained_dynamics(check, q, qd, smp.tau, mode).ok()) {
      smp.qdd = check.qdd;
      for (int k = 0; k < 3; ++k) {
        smp.force[static_cast<std::size_t>(k)] = check.force(k);
        smp.at_mode_change = smp.at_mode_change || (mode.contains(k) && check.force(k).z() < 0.0);
      }
    }
    return smp;
  };
  const auto observe = [&](double t, const Vector<M>& q, const Vector<M>& qd, Mode<M> mode) {
    if (mode == Mode<M>::of({0, 1})) swung = true;
    if (swung && mode == Mode<M>::all()) return false;  // landed: the next step's section
    out.samples.push_back(sample(t, q, qd, mode));
    return true;
  };
  HybridOptions<M> opt = step_options<M>(params);
  opt.dt = dt;
  set_switch_times(opt, p);
  const auto r = tripodyn::detail::simulate_hybrid_run(data, out.q0, out.qd0, Mode<M>::all(), control, 0.0, step_end_time(p), observe, opt);
  if (!r.ok() && r.status != Status::event_budget_exhausted) return out.reason = r.what(), out;
  if (!is_one_step<M>(r.events)) return out.reason = "the step is not a lift-off of foot C then its touchdown on three feet", out;
  out.events = r.events;
  // the two events as samples of the swing: its start (lift-off) and its end (touchdown, before the impact), so
  // that the samples cover the step [0, touchdown] and the swing's torque is sampled where it starts and ends
  const auto& lift = r.events[0];
  const auto& land = r.events[1];
  const auto at = std::find_if(out.samples.begin(), out.samples.end(), [&](const OrbitSample<M>& x) { return x.t > lift.t; });
  out.samples.insert(at, sample(lift.t, lift.q, lift.qd_after, lift.after));
  out.samples.push_back(sample(land.t, land.q, land.qd_before, land.before));
  out.ok = true;
  return out;
}

}  // namespace tripodyn::gait
