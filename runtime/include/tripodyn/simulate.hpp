#pragma once
/// @file simulate.hpp
/// Integration of the forward dynamics with Boost.Odeint, with detection of
/// singular configurations.
///
/// Maths. The state x = (q, q̇) (2 nq) obeys the first-order system
///
///     ẋ = (q̇, D(q)^-1 (τ − C(q, q̇) q̇ − g(q)))       (thesis eq. 2.15)
///
/// with a constant applied generalized force τ (for pendulum2, τ = (f, 0):
/// the rod force). Integrators:
///   * Integrator::euler  — explicit (forward) Euler, thesis Algorithm 1:
///     q̇_{i+1} = q̇_i + q̈_i dt, q_{i+1} = q_i + q̇_i dt, fixed dt;
///   * Integrator::rk4    — classic Runge–Kutta 4, fixed dt;
///   * Integrator::dopri5 — Dormand–Prince 5(4) with step-size control
///     (abs_tol, rel_tol, optional max_step), dense output, observed at the
///     fixed output times t0 + k dt (and t1). The singularity checks below
///     run at every output time and every step end, so dt also sets their
///     resolution when the steps are longer than dt.
/// The observer receives (t, q, q̇, K + P) at t0 and at every output time
/// (every step for the fixed-step methods) up to t1; with a constant τ the
/// conserved quantity is K + P − τᵀq.
///
/// Singularities. The run stops with a status, the time and a reason
/// instead of integrating through a singular state:
///   * the mass-matrix factorisation fails at any evaluation of ẋ or at an
///     accepted state: a pivot d_k <= relative_pivot_tolerance * D_kk, or a
///     D_kk <= relative_pivot_tolerance * its value at the initial state
///     (unit-invariant, sparse_ltdl.hpp) → Status::singular_mass_matrix;
///   * more than max_steps steps → Status::step_budget_exhausted (refused up
///     front, as invalid_argument, when the fixed steps or max_step already
///     need more; so is a relative tolerance below min_relative_tolerance);
///   * NaN or infinity in the state or in q̈ → Status::non_finite_state;
///   * the adaptive step size cannot be adjusted → Status::integration_failed;
///   * a singular configuration passed *between* samples. D is positive
///     semi-definite, so its smallest pivot touches zero at a singular
///     configuration and rises again; a smooth trajectory can step over it
///     (pendulum2 falling straight through d = 0 is regular in d). When the
///     pivot ratio r (min of d_k / D_kk and D_kk / D_kk(t0)) has a local minimum at an
///     accepted state that the parabola through the last three states does
///     not resolve (vertex below half the sampled minimum), the interval is
///     re-integrated from the older state with steps 16 times smaller,
///     zooming onto the minimum (up to 10 levels) until r falls below the
///     tolerance (singular, time reported) or the minimum converges above
///     it (a near miss: the run goes on with its original steps).
/// The result holds the last good state before the event.
///
/// Confirmed samples only. A zoom may find an event before the last
/// accepted state, so a sample is held back until the check of the next
/// state has passed (after which no event can be found before it) and only
/// then given to the observer; a run that stops gives it the held sample if
/// it lies before the event. The observer therefore sees exactly the
/// samples strictly before the event, in order, once each.
///
/// Files: simulation_options.hpp (options, result), ode_system.hpp (the
/// right-hand side), singularity_monitor.hpp (the zoom), this file (the
/// drivers).
///
/// No allocation per step: the state is a std::array (odeint's range
/// algebra, not resizable), and all Eigen objects are fixed-size.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

#include <Eigen/Core>
#include <boost/numeric/odeint/stepper/euler.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <boost/numeric/odeint/util/odeint_error.hpp>

#include <tuple>

#include "tripodyn/data.hpp"
#include "tripodyn/forward_dynamics.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/ode_system.hpp"
#include "tripodyn/simulation_options.hpp"
#include "tripodyn/singularity_monitor.hpp"
#include "tripodyn/sparse_ltdl.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

namespace detail {

/// Calls the observer with K + P at x. The sines and cosines of data are
/// used if data holds x's q, else computed aside: the cache that the next
/// step may reuse is left alone.
template <class Obs, GeneratedModel M>
bool call_observer(Obs& obs, double t, const OdeState<M>& x, const Data<M>& data) {
  const Vector<M> q = Eigen::Map<const Vector<M>>(x.data());
  const Vector<M> qd = Eigen::Map<const Vector<M>>(x.data() + M::nq);
  if constexpr (std::is_same_v<std::remove_cv_t<Obs>, NoObserver>) {
    return true;
  } else {
    typename M::Trig aside{};
    const bool cached = data.has_configuration() && (data.configuration().array() == q.array()).all();
    if (!cached) M::trig(q.data(), aside);
    const typename M::Trig& tr = cached ? data.trig : aside;
    const double E = M::kinetic_energy(tr, q.data(), qd.data(), data.constants()) +
                     M::potential_energy(tr, q.data(), data.constants());
    using R = std::invoke_result_t<Obs&, double, const Vector<M>&, const Vector<M>&, double>;
    if constexpr (std::is_convertible_v<R, bool>) {
      return static_cast<bool>(obs(t, q, qd, E));
    } else {
      obs(t, q, qd, E);
      return true;
    }
  }
}

inline const char* stop_reason(Status st) noexcept {
  switch (st) {
    case Status::singular_mass_matrix: return "singular mass matrix (pivot below the relative tolerance)";
    case Status::non_finite_state: return "non-finite state or acceleration";
    default: return to_string(st);
  }
}

}  // namespace detail

/// Integrate q̈ = D^-1 (τ − C q̇ − g) from (t0, q0, qd0) to t1 with the
/// method of `opt`, calling observe(t, q, qd, K + P) at every confirmed
/// output time; an observer returning bool stops the run by returning
/// false. Stops with a non-ok status at a singular or non-finite state (see
/// the file comment). `data` holds the parameters and is the workspace.
template <GeneratedModel M, class Observer = NoObserver>
SimulationResult<M> simulate(Data<M>& data, const Vector<M>& q0, const Vector<M>& qd0, const Vector<M>& tau,
                             double t0, double t1, Observer&& observe = {}, const SimulationOptions& opt = {}) {
  namespace odeint = boost::numeric::odeint;
  using State = detail::OdeState<M>;
  SimulationResult<M> res;
  res.t = t0;
  res.t_event = t0;
  res.q = q0;
  res.qd = qd0;
  if (!(t1 >= t0) || !(opt.dt > 0.0) || !std::isfinite(t1 - t0)) {
    res.status = Status::invalid_argument;
    res.reason = "invalid time interval or step (need t1 >= t0 and dt > 0)";
    return res;
  }
  const bool adaptive = opt.integrator == Integrator::dopri5;
  if (adaptive && !(opt.rel_tol >= min_relative_tolerance && opt.abs_tol > 0.0 && std::isfinite(opt.abs_tol))) {
    res.status = Status::invalid_argument;
    res.reason = "dopri5 tolerances out of range (need rel_tol >= 1e-14, the limit of double precision, and abs_tol > 0)";
    return res;
  }
  {
    // the steps the run needs at least: fixed steps, or the span over max_step
    const double h = adaptive ? opt.max_step : opt.dt;
    if (h > 0.0 && (t1 - t0) / h > static_cast<double>(opt.max_steps)) {
      res.status = Status::invalid_argument;
      res.reason = adaptive ? "max_step too small: the run would need more steps than max_steps"
                            : "dt too small: the run would need more steps than max_steps";
      return res;
    }
  }
  detail::OdeContext<M> ctx;
  ctx.data = &data;
  ctx.tau = &tau;
  ctx.pivot.relative_tolerance = opt.relative_pivot_tolerance;
  {
    // D_kk at the initial state: the reference a vanishing inertia is measured against
    compute_mass_matrix(data, q0);
    for (int k = 0; k < M::nq; ++k) ctx.reference_diagonal[static_cast<std::size_t>(k)] = data.D(k, k);
    ctx.pivot.reference_diagonal = ctx.reference_diagonal.data();
  }
  const detail::OdeRhs<M> rhs{&ctx};

  State x{};
  for (int k = 0; k < M::nq; ++k) {
    x[static_cast<std::size_t>(k)] = q0(k);
    x[static_cast<std::size_t>(M::nq + k)] = qd0(k);
  }

  // The one way out of a run: the state reported, the event time, the counts.
  const auto finish = [&](double t_event, double t_state, const State& s) {
    res.t = t_state;
    for (int k = 0; k < M::nq; ++k) {
      res.q(k) = s[static_cast<std::size_t>(k)];
      res.qd(k) = s[static_cast<std::size_t>(M::nq + k)];
    }
    res.t_event = t_event;
    res.rhs_evaluations = ctx.evaluations;
  };

  // The sample held back until the check of the next state confirms it.
  struct Held {
    bool full = false;
    double t = 0.0;
    State x{};
  } held;
  const auto hold = [&](double t, const State& s) {
    held.full = true;
    held.t = t;
    held.x = s;
  };
  // Gives the held sample to the observer; false (and res filled) if the observer stops the run.
  const auto release = [&]() {
    if (!held.full) return true;
    held.full = false;
    ++res.observations;
    if (detail::call_observer<std::remove_reference_t<Observer>, M>(observe, held.t, held.x, data)) return true;
    res.stopped_by_observer = true;
    res.reason = "stopped by the observer";
    finish(held.t, held.t, held.x);
    return false;
  };
  const auto stop = [&](Status st, const char* reason, double t_event, int pivot, double t_good, const State& good) {
    if (held.full && held.t < t_event) release();  // before the event: confirmed (the run stops anyway)
    held.full = false;
    res.status = st;
    res.reason = reason;
    res.stopped_by_observer = false;
    res.index = pivot;
    finish(t_event, t_good, good);
  };
  const auto end_of_run = [&](double t, const State& s) {
    if (release()) finish(t, t, s);
    return res;
  };

  // The initial state.
  if (!detail::all_finite(x)) {
    stop(Status::non_finite_state, "non-finite initial state", t0, -1, t0, x);
    return res;
  }
  {
    const FactorizationInfo info = ctx.check(x);
    res.min_pivot_ratio = info.min_pivot_ratio;
    if (!info.ok()) {
      stop(info.status, "singular mass matrix at the initial state", t0, info.index, t0, x);
      return res;
    }
  }
  hold(t0, x);

  // History of accepted states for the dip check: a (oldest), m, then the new b.
  struct Sample {
    double t;
    double r;
    State x;
  };
  Sample sa{}, sm{t0, res.min_pivot_ratio, x};
  bool have_a = false;

  // Checks an accepted state (tb, xb) reached from (ta_good, x_good) and
  // then releases the held sample, which no later event can precede.
  // False if the run must stop (res filled).
  const auto check_accepted = [&](double tb, const State& xb, double ta_good, const State& x_good,
                                  auto&& zoom_step) -> bool {
    if (ctx.failed) {
      stop(ctx.fail_status, detail::stop_reason(ctx.fail_status), ctx.fail_t, ctx.fail_pivot, ta_good, x_good);
      return false;
    }
    if (!detail::all_finite(xb)) {
      stop(Status::non_finite_state, "non-finite state", tb, -1, ta_good, x_good);
      return false;
    }
    const FactorizationInfo info = ctx.check(xb);
    res.min_pivot_ratio = std::fmin(res.min_pivot_ratio, info.min_pivot_ratio);
    if (!info.ok()) {
      stop(info.status, detail::stop_reason(info.status), tb, info.index, ta_good, x_good);
      return false;
    }
    const double rb = info.min_pivot_ratio;
    if (opt.resolve_pivot_dips && have_a && sm.r < sa.r && sm.r < rb &&
        detail::parabola_vertex_value(sa.t, sa.r, sm.t, sm.r, tb, rb) < 0.5 * sm.r) {
      const detail::DipResult<M> dip = detail::resolve_dip<M>(ctx, zoom_step, sa.t, sa.x, tb);
      res.min_pivot_ratio = std::fmin(res.min_pivot_ratio, dip.min_ratio);
      if (dip.status != Status::ok) {
        const char* why = dip.status == Status::singular_mass_matrix
                              ? "singular mass matrix between steps (pivot ratio minimum resolved below the tolerance)"
                              : detail::stop_reason(dip.status);
        stop(dip.status, why, dip.t, dip.pivot_index, dip.t_before, dip.x_before);
        return false;
      }
    }
    sa = sm;
    have_a = true;
    sm = Sample{tb, rb, xb};
    return release();
  };

  if (opt.integrator == Integrator::euler || opt.integrator == Integrator::rk4) {
    odeint::euler<State> euler;
    odeint::runge_kutta4<State> rk4;
    const auto step = [&](State& s, double t, double h) {
      if (opt.integrator == Integrator::euler)
        euler.do_step(rhs, s, t, h);
      else
        rk4.do_step(rhs, s, t, h);
    };
    const double span = t1 - t0;
    const auto n = static_cast<std::size_t>(std::ceil(span / opt.dt - 1e-9));
    double t = t0;
    for (std::size_t i = 1; i <= n; ++i) {
      const double tn = i == n ? t1 : t0 + static_cast<double>(i) * opt.dt;
      const State x_old = x;
      step(x, t, tn - t);
      ++res.steps;
      if (!check_accepted(tn, x, t, x_old, step)) return res;
      t = tn;
      hold(t, x);
    }
    return end_of_run(t, x);
  }

  // Dormand–Prince 5(4), controlled, dense output.
  odeint::runge_kutta_dopri5<State> zoom_stepper;
  const auto zoom_step = [&](State& s, double t, double h) {
    zoom_stepper.reset();  // FSAL: do not reuse the derivative of another state
    zoom_stepper.do_step(rhs, s, t, h);
  };
  auto dense = odeint::make_dense_output(opt.abs_tol, opt.rel_tol, opt.max_step, odeint::runge_kutta_dopri5<State>());
  dense.initialize(x, t0, std::min(opt.dt, t1 - t0 > 0.0 ? t1 - t0 : opt.dt));
  const double t_eps = 1e-12 * std::max(1.0, std::abs(t1));
  std::size_t k_out = 1;
  double t_out = t0 + opt.dt;
  State xo{};
  try {
    while (dense.current_time() < t1) {
      const State x_old = dense.current_state();
      if (res.steps >= opt.max_steps) {
        stop(Status::step_budget_exhausted, "step budget exhausted: dopri5 took max_steps steps before the end time",
             dense.current_time(), -1, sm.t, sm.x);
        return res;
      }
      auto [ta, tb_raw] = dense.do_step(rhs);
      ++res.steps;
      // A trial step that reached a state where the dynamics is not defined (non-finite, singular: a large
      // first step or output interval overshooting) is no result: retry it from the last good state with an
      // eighth of its length. Only a failure that persists down to a step of round-off size stops the run.
      for (int retry = 0; retry < 40 && (ctx.failed || !detail::all_finite(dense.current_state())) &&
                          (ctx.fail_t <= t1 || !ctx.failed) && tb_raw - ta > t_eps;
           ++retry) {
        ctx.failed = false;
        dense.initialize(x_old, ta, (tb_raw - ta) / 8);
        if (res.steps >= opt.max_steps) break;
        std::tie(ta, tb_raw) = dense.do_step(rhs);
        ++res.steps;
      }
      if (ctx.failed && ctx.fail_t <= t1) {  // it persisted: the failure is the dynamics', not the step's
        stop(ctx.fail_status, detail::stop_reason(ctx.fail_status), ctx.fail_t, ctx.fail_pivot, sm.t, sm.x);
        return res;
      }
      if (!detail::all_finite(dense.current_state())) {
        stop(Status::non_finite_state, "non-finite state", tb_raw, -1, sm.t, sm.x);
        return res;
      }
      // Samples: every output time in (ta, tb] (interpolated), then tb.
      // A step past t1 ends at t1. Each sample is checked before it is held.
      const double tb = std::min(tb_raw, t1);
      if (ctx.failed && ctx.fail_t > t1) ctx.failed = false;  // beyond the end: not our business
      double t_good = ta;
      State x_good = x_old;
      while (t_out <= tb + t_eps && t_out <= t1 + t_eps) {
        t_out = std::min(t_out, t1);
        dense.calc_state(t_out, xo);
        if (!check_accepted(t_out, xo, t_good, x_good, zoom_step)) return res;
        hold(t_out, xo);
        t_good = t_out;
        x_good = xo;
        t_out = t0 + static_cast<double>(++k_out) * opt.dt;
      }
      State xb = dense.current_state();
      if (tb < tb_raw) dense.calc_state(tb, xb);
      if (tb > t_good + t_eps && !check_accepted(tb, xb, t_good, x_good, zoom_step)) return res;
      if (tb >= t1) {
        if (t1 - t_good > t_eps) hold(t1, xb);  // the last output at t1 if the grid does not hit it
        return end_of_run(t1, xb);
      }
    }
  } catch (const odeint::odeint_error&) {
    stop(Status::integration_failed, "dopri5 found no acceptable step size", dense.current_time(), -1, sm.t, sm.x);
    return res;
  }
  return end_of_run(t1, dense.current_state());
}

}  // namespace tripodyn
