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
#include "tripodyn/mass_matrix_factorization.hpp"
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

namespace detail {

/// Why a run cannot start (nullptr: it can): the interval, the tolerances, the step budget.
inline const char* invalid_simulation(double t0, double t1, const SimulationOptions& opt) {
  if (!(t1 >= t0) || !(opt.dt > 0.0) || !std::isfinite(t1 - t0))
    return "invalid time interval or step (need t1 >= t0 and dt > 0)";
  const bool adaptive = opt.integrator == Integrator::dopri5;
  if (adaptive && !(opt.rel_tol >= min_relative_tolerance && opt.abs_tol > 0.0 && std::isfinite(opt.abs_tol)))
    return "dopri5 tolerances out of range (need rel_tol >= 1e-14, the limit of double precision, and abs_tol > 0)";
  // the steps the run needs at least: fixed steps, or the span over max_step
  const double h = adaptive ? opt.max_step : opt.dt;
  if (h > 0.0 && (t1 - t0) / h > static_cast<double>(opt.max_steps))
    return adaptive ? "max_step too small: the run would need more steps than max_steps"
                    : "dt too small: the run would need more steps than max_steps";
  return nullptr;
}

/// One run of simulate(): the state, the sample held back until the next
/// state confirms it, the checks of every accepted state, and the two ways
/// of stepping. Every way out fills the result through stop() or
/// end_of_run().
template <GeneratedModel M, class Observer>
class SimulationRun {
 public:
  using State = OdeState<M>;

  SimulationRun(Data<M>& data, const Vector<M>& tau, Observer& observe, const SimulationOptions& opt, double t0,
                double t1, SimulationResult<M>& res)
      : data_(data), observe_(observe), opt_(opt), t0_(t0), t1_(t1), res_(res) {
    ctx_.data = &data;
    ctx_.tau = &tau;
    ctx_.pivot.relative_tolerance = opt.relative_pivot_tolerance;
  }
  SimulationRun(const SimulationRun&) = delete;  // rhs_ points into ctx_
  SimulationRun& operator=(const SimulationRun&) = delete;

  /// The initial state checked and held; false if the run stops there (the result is final).
  bool start(const Vector<M>& q0, const Vector<M>& qd0) {
    // D_kk at the initial state: the reference a vanishing inertia is measured against
    compute_mass_matrix(data_, q0);
    for (int k = 0; k < M::nq; ++k) ctx_.reference_diagonal[static_cast<std::size_t>(k)] = data_.D(k, k);
    ctx_.pivot.reference_diagonal = ctx_.reference_diagonal.data();
    for (int k = 0; k < M::nq; ++k) {
      x_[static_cast<std::size_t>(k)] = q0(k);
      x_[static_cast<std::size_t>(M::nq + k)] = qd0(k);
    }
    if (!all_finite(x_)) {
      stop(Status::non_finite_state, "non-finite initial state", t0_, -1, t0_, x_);
      return false;
    }
    const FactorizationInfo info = ctx_.check(x_);
    res_.min_pivot_ratio = info.min_pivot_ratio;
    if (!info.ok()) {
      stop(info.status, "singular mass matrix at the initial state", t0_, info.index, t0_, x_);
      return false;
    }
    sm_ = Sample{t0_, res_.min_pivot_ratio, x_};
    hold(t0_, x_);
    return true;
  }

  /// Euler or RK4 at the fixed step dt (the last step ends at t1).
  void fixed_steps() {
    boost::numeric::odeint::euler<State> euler;
    boost::numeric::odeint::runge_kutta4<State> rk4;
    const auto step = [&](State& s, double t, double h) {
      if (opt_.integrator == Integrator::euler)
        euler.do_step(rhs_, s, t, h);
      else
        rk4.do_step(rhs_, s, t, h);
    };
    const auto n = static_cast<std::size_t>(std::ceil((t1_ - t0_) / opt_.dt - 1e-9));
    double t = t0_;
    for (std::size_t i = 1; i <= n; ++i) {
      const double tn = i == n ? t1_ : t0_ + static_cast<double>(i) * opt_.dt;
      const State x_old = x_;
      step(x_, t, tn - t);
      ++res_.steps;
      if (!check_accepted(tn, x_, t, x_old, step)) return;
      t = tn;
      hold(t, x_);
    }
    end_of_run(t, x_);
  }

  /// Dormand–Prince 5(4), controlled, dense output: every output time in (ta, tb] of a step, then tb.
  void dopri5() {
    namespace odeint = boost::numeric::odeint;
    auto dense = odeint::make_dense_output(opt_.abs_tol, opt_.rel_tol, opt_.max_step, odeint::runge_kutta_dopri5<State>());
    dense.initialize(x_, t0_, std::min(opt_.dt, t1_ - t0_ > 0.0 ? t1_ - t0_ : opt_.dt));
    try {
      while (dense.current_time() < t1_) {
        if (res_.steps >= opt_.max_steps) {
          stop(Status::step_budget_exhausted, "step budget exhausted: dopri5 took max_steps steps before the end time",
               dense.current_time(), -1, sm_.t, sm_.x);
          return;
        }
        if (!dense_step(dense)) return;
      }
    } catch (const odeint::odeint_error&) {
      stop(Status::integration_failed, "dopri5 found no acceptable step size", dense.current_time(), -1, sm_.t, sm_.x);
      return;
    }
    if (!finished_) end_of_run(t1_, dense.current_state());
  }

 private:
  struct Held {
    bool full = false;
    double t = 0.0;
    State x{};
  };
  /// Accepted states for the dip check: a (oldest), m, then the new b.
  struct Sample {
    double t = 0.0;
    double r = 0.0;
    State x{};
  };

  /// One controlled step and its samples; false if the run stops or has ended (the result is final).
  template <class Dense>
  bool dense_step(Dense& dense) {
    const State x_old = dense.current_state();
    auto [ta, tb_raw] = dense.do_step(rhs_);
    ++res_.steps;
    // A trial step that reached a state where the dynamics is not defined (non-finite, singular: a large first
    // step or output interval overshooting) is no result: retry it from the last good state with an eighth of its
    // length. Only a failure that persists down to a step of round-off size stops the run.
    for (int retry = 0; retry < 40 && (ctx_.failed || !all_finite(dense.current_state())) &&
                        (ctx_.fail_t <= t1_ || !ctx_.failed) && tb_raw - ta > t_eps();
         ++retry) {
      ctx_.failed = false;
      dense.initialize(x_old, ta, (tb_raw - ta) / 8);
      if (res_.steps >= opt_.max_steps) break;
      std::tie(ta, tb_raw) = dense.do_step(rhs_);
      ++res_.steps;
    }
    if (ctx_.failed && ctx_.fail_t <= t1_) {  // it persisted: the failure is the dynamics', not the step's
      stop(ctx_.fail_status, stop_reason(ctx_.fail_status), ctx_.fail_t, ctx_.fail_index, sm_.t, sm_.x);
      return false;
    }
    if (!all_finite(dense.current_state())) {
      stop(Status::non_finite_state, "non-finite state", tb_raw, -1, sm_.t, sm_.x);
      return false;
    }
    // Samples: every output time in (ta, tb] (interpolated), then tb. A step past t1 ends at t1. Each sample is
    // checked before it is held.
    const double tb = std::min(tb_raw, t1_);
    if (ctx_.failed && ctx_.fail_t > t1_) ctx_.failed = false;  // beyond the end: not our business
    const auto zoom_step = [this](State& s, double t, double h) {
      zoom_stepper_.reset();  // FSAL: do not reuse the derivative of another state
      zoom_stepper_.do_step(rhs_, s, t, h);
    };
    double t_good = ta;
    State x_good = x_old, xo{};
    while (t_out_ <= tb + t_eps() && t_out_ <= t1_ + t_eps()) {
      t_out_ = std::min(t_out_, t1_);
      dense.calc_state(t_out_, xo);
      if (!check_accepted(t_out_, xo, t_good, x_good, zoom_step)) return false;
      hold(t_out_, xo);
      t_good = t_out_;
      x_good = xo;
      t_out_ = t0_ + static_cast<double>(++k_out_) * opt_.dt;
    }
    State xb = dense.current_state();
    if (tb < tb_raw) dense.calc_state(tb, xb);
    if (tb > t_good + t_eps() && !check_accepted(tb, xb, t_good, x_good, zoom_step)) return false;
    if (tb >= t1_) {
      if (t1_ - t_good > t_eps()) hold(t1_, xb);  // the last output at t1 if the grid does not hit it
      end_of_run(t1_, xb);
      return false;
    }
    return true;
  }

  double t_eps() const { return 1e-12 * std::max(1.0, std::abs(t1_)); }

  /// The one way out of a run: the state reported, the event time, the counts.
  void finish(double t_event, double t_state, const State& s) {
    res_.t = t_state;
    for (int k = 0; k < M::nq; ++k) {
      res_.q(k) = s[static_cast<std::size_t>(k)];
      res_.qd(k) = s[static_cast<std::size_t>(M::nq + k)];
    }
    res_.t_event = t_event;
    res_.rhs_evaluations = ctx_.evaluations;
    finished_ = true;
  }
  void hold(double t, const State& s) {
    held_.full = true;
    held_.t = t;
    held_.x = s;
  }
  /// Gives the held sample to the observer; false (and the result filled) if the observer stops the run.
  bool release() {
    if (!held_.full) return true;
    held_.full = false;
    ++res_.observations;
    if (call_observer<Observer, M>(observe_, held_.t, held_.x, data_)) return true;
    res_.stopped_by_observer = true;
    res_.reason = "stopped by the observer";
    finish(held_.t, held_.t, held_.x);
    return false;
  }
  void stop(Status st, const char* reason, double t_event, int pivot, double t_good, const State& good) {
    if (held_.full && held_.t < t_event) release();  // before the event: confirmed (the run stops anyway)
    held_.full = false;
    res_.status = st;
    res_.reason = reason;
    res_.stopped_by_observer = false;
    res_.index = pivot;
    finish(t_event, t_good, good);
  }
  void end_of_run(double t, const State& s) {
    if (release()) finish(t, t, s);
  }

  /// Checks an accepted state (tb, xb) reached from (ta_good, x_good), resolves a dip of the pivot ratio between
  /// steps, then releases the held sample, which no later event can precede. False if the run must stop.
  template <class ZoomStep>
  bool check_accepted(double tb, const State& xb, double ta_good, const State& x_good, ZoomStep&& zoom_step) {
    if (ctx_.failed) {
      stop(ctx_.fail_status, stop_reason(ctx_.fail_status), ctx_.fail_t, ctx_.fail_index, ta_good, x_good);
      return false;
    }
    if (!all_finite(xb)) {
      stop(Status::non_finite_state, "non-finite state", tb, -1, ta_good, x_good);
      return false;
    }
    const FactorizationInfo info = ctx_.check(xb);
    res_.min_pivot_ratio = std::fmin(res_.min_pivot_ratio, info.min_pivot_ratio);
    if (!info.ok()) {
      stop(info.status, stop_reason(info.status), tb, info.index, ta_good, x_good);
      return false;
    }
    const double rb = info.min_pivot_ratio;
    if (opt_.resolve_pivot_dips && have_a_ && sm_.r < sa_.r && sm_.r < rb &&
        parabola_vertex_value(sa_.t, sa_.r, sm_.t, sm_.r, tb, rb) < 0.5 * sm_.r) {
      const DipResult<M> dip = resolve_dip<M>(ctx_, zoom_step, sa_.t, sa_.x, tb);
      res_.min_pivot_ratio = std::fmin(res_.min_pivot_ratio, dip.min_ratio);
      if (dip.status != Status::ok) {
        const char* why = dip.status == Status::singular_mass_matrix
                              ? "singular mass matrix between steps (pivot ratio minimum resolved below the tolerance)"
                              : stop_reason(dip.status);
        stop(dip.status, why, dip.t, dip.pivot_index, dip.t_before, dip.x_before);
        return false;
      }
    }
    sa_ = sm_;
    have_a_ = true;
    sm_ = Sample{tb, rb, xb};
    return release();
  }

  Data<M>& data_;
  Observer& observe_;
  const SimulationOptions& opt_;
  double t0_, t1_;
  SimulationResult<M>& res_;
  OdeContext<M> ctx_;
  const OdeRhs<M> rhs_{&ctx_};
  boost::numeric::odeint::runge_kutta_dopri5<State> zoom_stepper_;
  State x_{};
  Held held_;
  Sample sa_{}, sm_{};
  bool have_a_ = false, finished_ = false;
  std::size_t k_out_ = 1;
  double t_out_ = t0_ + opt_.dt;
};

}  // namespace detail

/// Integrate q̈ = D^-1 (τ − C q̇ − g) from (t0, q0, qd0) to t1 with the
/// method of `opt`, calling observe(t, q, qd, K + P) at every confirmed
/// output time; an observer returning bool stops the run by returning
/// false. Stops with a non-ok status at a singular or non-finite state (see
/// the file comment). `data` holds the parameters and is the workspace.
template <GeneratedModel M, class Observer = NoObserver>
SimulationResult<M> simulate(Data<M>& data, const Vector<M>& q0, const Vector<M>& qd0, const Vector<M>& tau,
                             double t0, double t1, Observer&& observe = {}, const SimulationOptions& opt = {}) {
  SimulationResult<M> res;
  res.t = t0;
  res.t_event = t0;
  res.q = q0;
  res.qd = qd0;
  if (const char* why = detail::invalid_simulation(t0, t1, opt)) {
    res.status = Status::invalid_argument;
    res.reason = why;
    return res;
  }
  detail::SimulationRun<M, std::remove_reference_t<Observer>> run(data, tau, observe, opt, t0, t1, res);
  if (!run.start(q0, qd0)) return res;
  if (opt.integrator == Integrator::euler || opt.integrator == Integrator::rk4)
    run.fixed_steps();
  else
    run.dopri5();
  return res;
}

}  // namespace tripodyn
