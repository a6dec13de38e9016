#pragma once
/// @file hybrid/simulate_hybrid.hpp
/// The hybrid simulator: a legged robot whose feet land, push, lift off
/// and slip (docs/hybrid-simulation.md).
///
/// Mode: the set of feet on the ground, S (hybrid/event.hpp).
/// Flow: the constrained dynamics of S (thesis eq. 2.5, λ from the KKT
/// system) under the caller's controller τ = u(t, q, q̇, S)
/// (hybrid/flow.hpp), integrated by dopri5 with dense output.
/// Guards: touchdown of a free foot (height crosses 0 moving down),
/// lift-off (a stance foot's λ_z crosses 0), slip (|λ_t| > μ λ_z), joint
/// and torque limits, a fall (hybrid/guards.hpp); located to
/// event_time_tolerance by TOMS 748 on the dense output
/// (hybrid/event_locator.hpp).
/// Reset: the impact map with restitution e and the Table 3.8 resolution
/// of the new stance set; the feet that would pull lift off at once
/// (hybrid/reset.hpp).
///
/// Every event is logged (time, kind, foot, modes, kinetic energy before
/// and after) in the result's fixed-capacity EventLog. The run is bounded
/// (steps, events, observer calls) and stops with a status and reason on a
/// Zeno sequence, a slip, a limit, a fall, a singular state or an impact
/// without solution. Nothing is allocated: the state is a std::array, every
/// Eigen object fixed-size, the log fixed storage.

#include <cmath>
#include <type_traits>

#include "tripodyn/data.hpp"
#include "tripodyn/hybrid/event.hpp"
#include "tripodyn/hybrid/flow.hpp"
#include "tripodyn/hybrid/hybrid_callbacks.hpp"
#include "tripodyn/hybrid/hybrid_options.hpp"
#include "tripodyn/hybrid/hybrid_run.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/simulation_options.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

namespace detail {

/// Why a hybrid run cannot start (nullptr: it can).
template <GeneratedModel M>
const char* invalid_hybrid(double t0, double t1, const HybridOptions<M>& opt) {
  if (!(t1 >= t0) || !(opt.dt > 0.0) || !std::isfinite(t1 - t0))
    return "invalid time interval or output step (need t1 >= t0 and dt > 0)";
  if (!(opt.rel_tol >= min_relative_tolerance && opt.abs_tol > 0.0 && std::isfinite(opt.abs_tol)))
    return "dopri5 tolerances out of range (need rel_tol >= 1e-14 and abs_tol > 0)";
  if (!(opt.max_step >= 0.0) || (opt.max_step > 0.0 && (t1 - t0) / opt.max_step > static_cast<double>(opt.max_steps)))
    return "max_step negative or so small that the run would need more steps than max_steps";
  if ((t1 - t0) / opt.dt + 2.0 > static_cast<double>(opt.max_samples))
    return "dt too small: the run would call the observer more than max_samples times";
  if (!(opt.restitution >= 0.0 && opt.restitution <= 1.0)) return "restitution outside [0, 1]";
  if (!(opt.friction >= 0.0)) return "friction coefficient negative or NaN";
  if (!(opt.event_time_tolerance > 0.0 && opt.restart_step > 0.0)) return "event_time_tolerance and restart_step must be > 0";
  if (!(opt.zeno_impacts >= 2 && opt.zeno_impacts <= 64 && opt.zeno_window >= 0.0))
    return "zeno_impacts outside [2, 64] or zeno_window negative";
  if (opt.max_events > EventLog<M>::capacity) return "max_events above the event log's capacity";
  if (opt.height_coordinate < -1 || opt.height_coordinate >= M::nq) return "height_coordinate out of range";
  if (!(opt.contact_height_tolerance >= 0.0 && opt.velocity_tolerance >= 0.0 && opt.force_tolerance >= 0.0 &&
        opt.initial_contact_tolerance >= 0.0))
    return "negative contact tolerance";
  if (!(opt.max_flight_time >= 0.0)) return "max_flight_time negative or NaN";
  return nullptr;
}

}  // namespace detail

namespace detail {

/// simulate_hybrid with the caller's controller and observer types: what
/// simulate_hybrid_core compiles once per model, and what the gait's step
/// calls with its own controller (compiled once per model in its library).
template <GeneratedModel M, class Controller, class Observer>
HybridResult<M> simulate_hybrid_run(Data<M>& data, const Vector<M>& q0, const Vector<M>& qd0, Mode<M> mode0,
                                    Controller& control, double t0, double t1, Observer& observe,
                                    const HybridOptions<M>& opt) {
  HybridResult<M> res;
  res.t = t0;
  res.q = q0;
  res.qd = qd0;
  res.mode = mode0;
  if (const char* why = detail::invalid_hybrid<M>(t0, t1, opt)) {
    res.status = Status::invalid_argument;
    res.reason = why;
    return res;
  }
  detail::HybridRun<M, Controller, Observer> run(data, control, observe, opt, t0, t1, res);
  if (!run.start(q0, qd0, mode0)) return res;
  run.run();
  return res;
}

}  // namespace detail

/// simulate_hybrid with the controller and observer behind one indirect
/// call each (hybrid/hybrid_callbacks.hpp): one function per model, which
/// the model's runtime library compiles once (tripodyn/runtime_instantiation.hpp).
template <GeneratedModel M>
HybridResult<M> simulate_hybrid_core(Data<M>& data, const Vector<M>& q0, const Vector<M>& qd0, Mode<M> mode0,
                                     HybridControllerRef<M> control, double t0, double t1,
                                     HybridObserverRef<M> observe, const HybridOptions<M>& opt) {
  return detail::simulate_hybrid_run<M>(data, q0, qd0, mode0, control, t0, t1, observe, opt);
}

/// Simulate from (t0, q0, q̇0) with the feet of mode0 on the ground to t1
/// under the controller u(t, q, q̇, mode) -> τ (HybridController), calling
/// observe(t, q, q̇, mode) at t0 + k dt (and t1); an observer returning bool
/// stops the run by returning false. The feet of mode0 must be on the
/// ground at rest and the free feet not below it (initial_contact_tolerance;
/// else Status::invalid_argument, index the foot); the feet of mode0 are
/// pinned where they are, and one that would pull lifts off at t0 (logged).
/// A thin wrapper: the run is simulate_hybrid_core's.
template <GeneratedModel M, class Controller, class Observer = NoHybridObserver>
  requires HybridController<std::remove_reference_t<Controller>, M>
HybridResult<M> simulate_hybrid(Data<M>& data, const Vector<M>& q0, const Vector<M>& qd0, Mode<M> mode0,
                                Controller&& control, double t0, double t1, Observer&& observe = {},
                                const HybridOptions<M>& opt = {}) {
  return simulate_hybrid_core<M>(data, q0, qd0, mode0, HybridControllerRef<M>(control), t0, t1,
                                 HybridObserverRef<M>(observe), opt);
}

}  // namespace tripodyn
