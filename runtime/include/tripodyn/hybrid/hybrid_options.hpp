#pragma once
/// @file hybrid/hybrid_options.hpp
/// The options and the result of simulate_hybrid (hybrid/simulate_hybrid.hpp).

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "tripodyn/hybrid/event.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/simulation_options.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

/// Options of simulate_hybrid. Every limit is off at its default (±infinity).
template <GeneratedModel M>
struct HybridOptions {
  static constexpr double inf = std::numeric_limits<double>::infinity();

  // --- integration (dopri5 with dense output, as simulate) ---------------------
  double dt = 1e-3;        ///< output interval, s: the observer is called at t0 + k dt
  double abs_tol = 1e-10;  ///< dopri5 absolute error tolerance
  double rel_tol = 1e-10;  ///< dopri5 relative error tolerance
  /// dopri5 largest step, s (0: no limit). Guards are sampled at each
  /// step's ends and midpoint (event_locator.hpp): a dip below 0 and back
  /// that the three samples do not hint at is not seen, and this bounds it.
  double max_step = 1e-2;
  /// The first step after an event, s: short, so that the accepted states
  /// see a foot that bounces or lifts off above contact_height_tolerance
  /// (which arms its touchdown guard) before it can land again.
  double restart_step = 1e-6;
  /// Times at which the controller's τ jumps (its law switches at a known time), s; +infinity: none.
  /// dopri5 crosses a jump of τ only after rejecting its steps down to about 1e-11 s, and then regrows
  /// them: the run instead ends a step just short of each such time (by the run's time tolerance,
  /// 1e-12 max(1, |t1|)), carries the state to it by one Euler step, evaluates the guards there under
  /// the new law (one that the jump takes below 0 fires at that time) and restarts the integration.
  std::array<double, 4> switch_times{inf, inf, inf, inf};
  double relative_pivot_tolerance = 1e-8;  ///< singular D (as SimulationOptions)
  double relative_rank_tolerance = 1e-9;   ///< singular J D^-1 Jᵀ (as ConstraintOptions)

  // --- events ---------------------------------------------------------------------
  double event_time_tolerance = 1e-12;  ///< width of the bracket the root finder stops at, s
  double restitution = 0.0;             ///< e of the impact map, in [0, 1]
  /// Friction coefficient μ: a stance foot with |λ_t| > μ λ_n slips, which
  /// stops the run (sliding is not modelled). infinity: no slip check.
  double friction = inf;
  /// A free foot's touchdown guard is armed once its height exceeds this
  /// (a foot that has just left the ground is not landing again), m; a free
  /// foot at or below it at an impact is a candidate of that impact.
  double contact_height_tolerance = 1e-9;
  double velocity_tolerance = 1e-9;  ///< m/s, as ImpactOptions
  /// The initial state: the feet of mode0 within this of the ground and at
  /// rest (m, m/s), the free feet not below the ground by more.
  double initial_contact_tolerance = 1e-6;
  double force_tolerance = 1e-9;     ///< N: λ_n >= −this is a foot that pushes (mode resolution)
  Vector<M> q_min = Vector<M>::Constant(-inf);  ///< joint limits (per coordinate)
  Vector<M> q_max = Vector<M>::Constant(inf);
  Vector<M> tau_max = Vector<M>::Constant(inf);  ///< torque limits |τ_i| <= tau_max(i)

  // --- stop conditions --------------------------------------------------------------
  int zeno_impacts = 10;      ///< this many touchdowns within zeno_window is a Zeno sequence
  double zeno_window = 1e-2;  ///< s
  double max_flight_time = inf;  ///< no foot on the ground for longer than this is a fall, s
  int height_coordinate = -1;    ///< the coordinate of the platform height (tripod15: 2), -1 none
  double min_height = -inf;      ///< q[height_coordinate] below this is a fall, m

  // --- budgets (a run is bounded in time and output) ----------------------------------------
  std::size_t max_steps = 20'000'000;                ///< accepted dopri5 steps
  std::size_t max_events = EventLog<M>::capacity;    ///< events logged (<= the log's capacity)
  std::size_t max_samples = 50'000'000;              ///< observer calls: a run needing more is refused up front
};

/// Result of simulate_hybrid. status ok: the end time was reached; else
/// the reason it stopped (Status::zeno_sequence, slip, fall, joint_limit,
/// torque_limit, event_budget_exhausted, step_budget_exhausted, a singular
/// state, invalid_argument); index: the foot or coordinate concerned, or
/// the failing pivot's.
template <GeneratedModel M>
struct HybridResult : Outcome {
  const char* reason = "reached the end time";
  double t = 0.0;  ///< time of (q, qd, mode): t1 if ok, else when the run stopped
  Vector<M> q = Vector<M>::Zero();
  Vector<M> qd = Vector<M>::Zero();
  Mode<M> mode{};
  EventLog<M> events;               ///< every event, in time order
  std::size_t steps = 0;            ///< accepted dopri5 steps
  std::size_t rhs_evaluations = 0;  ///< constrained-dynamics evaluations of the flow
  /// States the guards were evaluated at with the constrained dynamics (root finding included; a step's
  /// midpoint takes none while the guards that need it stay far from 0, event_locator.hpp).
  std::size_t guard_evaluations = 0;
  std::size_t observations = 0;     ///< observer calls
  bool stopped_by_observer = false;
  constexpr const char* what() const noexcept { return reason; }
};

/// An observer of simulate_hybrid that does nothing.
struct NoHybridObserver {
  template <class V, class S>
  void operator()(double, const V&, const V&, S) const noexcept {}
};

}  // namespace tripodyn
