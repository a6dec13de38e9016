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
///     accepted state: a pivot <= relative_pivot_tolerance * max_i D_ii
///     (sparse_ltdl.hpp) → Status::singular_mass_matrix;
///   * NaN or infinity in the state or in q̈ → Status::non_finite_state;
///   * the adaptive step size cannot be adjusted → Status::integration_failed;
///   * a singular configuration passed *between* samples. D is positive
///     semi-definite, so its smallest pivot touches zero at a singular
///     configuration and rises again; a smooth trajectory can step over it
///     (pendulum2 falling straight through d = 0 is regular in d). When the
///     pivot ratio r = min_k d_k / max_i D_ii has a local minimum at an
///     accepted state that the parabola through the last three states does
///     not resolve (vertex below half the sampled minimum), the interval is
///     re-integrated from the older state with steps 16 times smaller,
///     zooming onto the minimum (up to 10 levels) until r falls below the
///     tolerance (singular, time reported) or the minimum converges above
///     it (a near miss: the run goes on with its original steps).
/// The result holds the last good state before the event. The observer may
/// have seen up to one output past an event found by zooming.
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

#include "tripodyn/forward_dynamics.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/sparse_ltdl.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

/// The integration method.
enum class Integrator { euler, rk4, dopri5 };

constexpr const char* to_string(Integrator i) noexcept {
  switch (i) {
    case Integrator::euler: return "euler";
    case Integrator::rk4: return "rk4";
    case Integrator::dopri5: return "dopri5";
  }
  return "unknown";
}

/// Options of simulate.
struct SimulationOptions {
  Integrator integrator = Integrator::dopri5;
  double dt = 1e-3;       ///< step (euler, rk4) or output interval (dopri5), s
  double abs_tol = 1e-10;  ///< dopri5 absolute error tolerance
  double rel_tol = 1e-10;  ///< dopri5 relative error tolerance
  double max_step = 0.0;   ///< dopri5 largest step, s (0: no limit)
  /// A pivot of D at or below this times max_i D_ii is a singular configuration.
  double relative_pivot_tolerance = 1e-8;
  /// Zoom into unresolved minima of the pivot ratio (see the file comment).
  bool resolve_pivot_dips = true;
};

/// Result of simulate.
template <GeneratedModel M>
struct SimulationResult {
  Status status = Status::ok;
  const char* reason = "reached the end time";
  double t = 0.0;        ///< time of (q, qd): t1 if ok, else the last good state's
  double t_event = 0.0;  ///< time at which the run stopped (singularity found), t1 if ok
  int pivot_index = -1;  ///< coordinate of the failing pivot (singular_mass_matrix)
  double min_pivot_ratio = 1.0;  ///< smallest pivot ratio seen at the states checked
  Vector<M> q = Vector<M>::Zero();
  Vector<M> qd = Vector<M>::Zero();
  std::size_t steps = 0;            ///< accepted steps (zoom steps not included)
  std::size_t rhs_evaluations = 0;  ///< forward-dynamics evaluations, zoom included
  std::size_t observations = 0;     ///< observer calls
  bool stopped_by_observer = false;
  constexpr bool ok() const noexcept { return status == Status::ok; }
};

/// An observer that does nothing.
struct NoObserver {
  template <class V>
  void operator()(double, const V&, const V&, double) const noexcept {}
};

namespace detail {

template <GeneratedModel M>
using OdeState = std::array<double, 2 * M::nq>;

template <std::size_t N>
bool all_finite(const std::array<double, N>& x) noexcept {
  for (double v : x)
    if (!std::isfinite(v)) return false;
  return true;
}

/// Shared by the right-hand side (odeint copies systems by value) and the loop.
template <GeneratedModel M>
struct OdeContext {
  const typename M::Constants* k = nullptr;
  const Vector<M>* tau = nullptr;
  PivotOptions pivot{};
  ForwardDynamicsData<M> rhs_data;
  ForwardDynamicsData<M> check_data;
  std::size_t evaluations = 0;
  bool failed = false;
  Status fail_status = Status::ok;
  double fail_t = 0.0;
  int fail_pivot = -1;

  void fail(Status s, double t, int pivot_index) noexcept {
    if (failed) return;
    failed = true;
    fail_status = s;
    fail_t = t;
    fail_pivot = pivot_index;
  }
  FactorizationInfo check(const OdeState<M>& x) {
    const Vector<M> q = Eigen::Map<const Vector<M>>(x.data());
    return factorize_mass_matrix<M>(*k, q, check_data, pivot);
  }
};

template <GeneratedModel M>
struct OdeRhs {
  OdeContext<M>* ctx;
  void operator()(const OdeState<M>& x, OdeState<M>& dxdt, double t) const {
    ++ctx->evaluations;
    const Vector<M> q = Eigen::Map<const Vector<M>>(x.data());
    const Vector<M> qd = Eigen::Map<const Vector<M>>(x.data() + M::nq);
    const FactorizationInfo info = forward_dynamics<M>(*ctx->k, q, qd, *ctx->tau, ctx->rhs_data, ctx->pivot);
    if (!info.ok() || !ctx->rhs_data.qdd.allFinite() || !qd.allFinite()) {
      ctx->fail(info.ok() ? Status::non_finite_state : info.status, t, info.pivot_index);
      dxdt.fill(0.0);
      return;
    }
    for (int k = 0; k < M::nq; ++k) {
      dxdt[static_cast<std::size_t>(k)] = x[static_cast<std::size_t>(M::nq + k)];
      dxdt[static_cast<std::size_t>(M::nq + k)] = ctx->rhs_data.qdd(k);
    }
  }
};

/// Value at the vertex of the parabola through three samples (t0 < t1 < t2);
/// r1 when the samples are not convex.
inline double parabola_vertex_value(double t0, double r0, double t1, double r1, double t2, double r2) noexcept {
  const double d0 = (r1 - r0) / (t1 - t0), d1 = (r2 - r1) / (t2 - t1);
  const double a = (d1 - d0) / (t2 - t0);
  if (!(a > 0.0)) return r1;
  const double ts = 0.5 * (t0 + t1) - d0 / (2.0 * a);
  return r0 + d0 * (ts - t0) + a * (ts - t0) * (ts - t1);
}

template <GeneratedModel M>
struct DipResult {
  Status status = Status::ok;  ///< ok: no singularity in the interval
  double t = 0.0;              ///< event time
  int pivot_index = -1;
  double min_ratio = 1.0;
  double t_before = 0.0;  ///< last good state before the event
  OdeState<M> x_before{};
};

/// Zoom onto the minimum of the pivot ratio over [ta, tb], re-integrating
/// from xa with `step(x, t, h)`.
template <GeneratedModel M, class Step>
DipResult<M> resolve_dip(OdeContext<M>& ctx, Step&& step, double ta, OdeState<M> xa, double tb) {
  constexpr int K = 16;
  DipResult<M> res;
  double best_prev = std::numeric_limits<double>::infinity();
  std::array<OdeState<M>, K + 1> xs;
  std::array<double, K + 1> rs;
  for (int level = 0; level < 10; ++level) {
    const double h = (tb - ta) / K;
    xs[0] = xa;
    rs[0] = ctx.check(xa).min_pivot_ratio;
    for (int i = 1; i <= K; ++i) {
      xs[i] = xs[i - 1];
      const double ti = ta + i * h;
      step(xs[i], ta + (i - 1) * h, h);
      Status st = Status::ok;
      double tev = ti;
      int piv = -1;
      FactorizationInfo info{};
      if (ctx.failed) {
        st = ctx.fail_status;
        tev = ctx.fail_t;
        piv = ctx.fail_pivot;
      } else if (!all_finite(xs[i])) {
        st = Status::non_finite_state;
      } else if (info = ctx.check(xs[i]); !info.ok()) {
        st = info.status;
        piv = info.pivot_index;
      }
      if (st != Status::ok) {
        res.status = st;
        res.t = tev;
        res.pivot_index = piv;
        res.min_ratio = std::fmin(best_prev, info.min_pivot_ratio);
        res.t_before = ta + (i - 1) * h;
        res.x_before = xs[i - 1];
        return res;
      }
      rs[i] = info.min_pivot_ratio;
    }
    const int imin = static_cast<int>(std::min_element(rs.begin(), rs.end()) - rs.begin());
    const bool converged = rs[imin] >= 0.99 * best_prev;
    best_prev = std::fmin(best_prev, rs[imin]);
    res.min_ratio = best_prev;
    if (converged) break;
    const int lo = std::max(imin - 1, 0), hi = std::min(imin + 1, K);
    xa = xs[lo];
    tb = ta + hi * h;
    ta = ta + lo * h;
  }
  return res;
}

template <class Obs, GeneratedModel M>
bool call_observer(Obs& obs, double t, const OdeState<M>& x, const typename M::Constants& k) {
  const Vector<M> q = Eigen::Map<const Vector<M>>(x.data());
  const Vector<M> qd = Eigen::Map<const Vector<M>>(x.data() + M::nq);
  const double E = mechanical_energy<M>(k, q, qd);
  using R = std::invoke_result_t<Obs&, double, const Vector<M>&, const Vector<M>&, double>;
  if constexpr (std::is_convertible_v<R, bool>) {
    return static_cast<bool>(obs(t, q, qd, E));
  } else {
    obs(t, q, qd, E);
    return true;
  }
}

}  // namespace detail

/// Integrate q̈ = D^-1 (τ − C q̇ − g) from (t0, q0, qd0) to t1 with the
/// method of `opt`, calling observe(t, q, qd, K + P) at every output time;
/// an observer returning bool stops the run by returning false. Stops with
/// a non-ok status at a singular or non-finite state (see the file comment).
template <GeneratedModel M, class Observer = NoObserver>
SimulationResult<M> simulate(const typename M::Constants& k, const Vector<M>& q0, const Vector<M>& qd0,
                             const Vector<M>& tau, double t0, double t1, Observer&& observe = {},
                             const SimulationOptions& opt = {}) {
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
  detail::OdeContext<M> ctx;
  ctx.k = &k;
  ctx.tau = &tau;
  ctx.pivot.relative_tolerance = opt.relative_pivot_tolerance;
  const detail::OdeRhs<M> rhs{&ctx};

  State x{};
  for (int k = 0; k < M::nq; ++k) {
    x[static_cast<std::size_t>(k)] = q0(k);
    x[static_cast<std::size_t>(M::nq + k)] = qd0(k);
  }
  const auto store = [&](double t, const State& s) {
    res.t = t;
    for (int k = 0; k < M::nq; ++k) {
      res.q(k) = s[static_cast<std::size_t>(k)];
      res.qd(k) = s[static_cast<std::size_t>(M::nq + k)];
    }
  };
  const auto stop = [&](Status st, const char* reason, double t_event, int pivot, double t_good, const State& good) {
    res.status = st;
    res.reason = reason;
    res.t_event = t_event;
    res.pivot_index = pivot;
    store(t_good, good);
    res.rhs_evaluations = ctx.evaluations;
    return res;
  };
  const auto reason_of = [](Status st) {
    switch (st) {
      case Status::singular_mass_matrix: return "singular mass matrix (pivot below the relative tolerance)";
      case Status::non_finite_state: return "non-finite state or acceleration";
      default: return to_string(st);
    }
  };
  const auto observe_at = [&](double t, const State& s) {
    ++res.observations;
    return detail::call_observer<std::remove_reference_t<Observer>, M>(observe, t, s, k);
  };

  // The initial state.
  if (!detail::all_finite(x)) return stop(Status::non_finite_state, "non-finite initial state", t0, -1, t0, x);
  {
    const FactorizationInfo info = ctx.check(x);
    res.min_pivot_ratio = info.min_pivot_ratio;
    if (!info.ok())
      return stop(info.status, "singular mass matrix at the initial state", t0, info.pivot_index, t0, x);
  }
  if (!observe_at(t0, x)) {
    res.stopped_by_observer = true;
    res.reason = "stopped by the observer";
    store(t0, x);
    return res;
  }

  // History of accepted states for the dip check: a (oldest), m, then the new b.
  struct Sample {
    double t;
    double r;
    State x;
  };
  Sample sa{}, sm{t0, res.min_pivot_ratio, x};
  bool have_a = false;

  // Checks an accepted state (tb, xb) reached from (ta_good, x_good);
  // returns a non-ok status if the run must stop, having filled res.
  const auto check_accepted = [&](double tb, const State& xb, double ta_good, const State& x_good,
                                  auto&& zoom_step) -> bool {
    if (ctx.failed) {
      stop(ctx.fail_status, reason_of(ctx.fail_status), ctx.fail_t, ctx.fail_pivot, ta_good, x_good);
      return false;
    }
    if (!detail::all_finite(xb)) {
      stop(Status::non_finite_state, "non-finite state", tb, -1, ta_good, x_good);
      return false;
    }
    const FactorizationInfo info = ctx.check(xb);
    res.min_pivot_ratio = std::fmin(res.min_pivot_ratio, info.min_pivot_ratio);
    if (!info.ok()) {
      stop(info.status, reason_of(info.status), tb, info.pivot_index, ta_good, x_good);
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
                              : reason_of(dip.status);
        stop(dip.status, why, dip.t, dip.pivot_index, dip.t_before, dip.x_before);
        return false;
      }
    }
    sa = sm;
    have_a = true;
    sm = Sample{tb, rb, xb};
    return true;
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
      if (!observe_at(t, x)) {
        res.stopped_by_observer = true;
        res.reason = "stopped by the observer";
        break;
      }
    }
    store(t, x);
    res.t_event = t;
    res.rhs_evaluations = ctx.evaluations;
    return res;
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
      const auto [ta, tb_raw] = dense.do_step(rhs);
      ++res.steps;
      // Samples: every output time in (ta, tb] (interpolated), then tb.
      // A step past t1 ends at t1. Each sample is checked before it is observed.
      const double tb = std::min(tb_raw, t1);
      if (ctx.failed && ctx.fail_t > t1) ctx.failed = false;  // beyond the end: not our business
      double t_good = ta;
      State x_good = x_old;
      while (t_out <= tb + t_eps && t_out <= t1 + t_eps) {
        t_out = std::min(t_out, t1);
        dense.calc_state(t_out, xo);
        if (!check_accepted(t_out, xo, t_good, x_good, zoom_step)) return res;
        t_good = t_out;
        x_good = xo;
        if (!observe_at(t_out, xo)) {
          res.stopped_by_observer = true;
          res.reason = "stopped by the observer";
          store(t_out, xo);
          res.t_event = t_out;
          res.rhs_evaluations = ctx.evaluations;
          return res;
        }
        t_out = t0 + static_cast<double>(++k_out) * opt.dt;
      }
      State xb = dense.current_state();
      if (tb < tb_raw) dense.calc_state(tb, xb);
      if (tb > t_good + t_eps && !check_accepted(tb, xb, t_good, x_good, zoom_step)) return res;
      if (tb >= t1) {
        // The last output at t1 exactly if the grid does not hit it.
        if (t1 - t_good > t_eps) {
          if (!observe_at(t1, xb)) res.stopped_by_observer = true;
        }
        store(t1, xb);
        res.t_event = t1;
        res.rhs_evaluations = ctx.evaluations;
        return res;
      }
    }
  } catch (const odeint::odeint_error&) {
    return stop(Status::integration_failed, "dopri5 found no acceptable step size", dense.current_time(), -1,
                sm.t, sm.x);
  }
  store(t1, dense.current_state());
  res.t_event = t1;
  res.rhs_evaluations = ctx.evaluations;
  return res;
}

}  // namespace tripodyn
