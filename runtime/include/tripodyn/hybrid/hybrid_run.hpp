#pragma once
/// @file hybrid/hybrid_run.hpp
/// One run of simulate_hybrid (hybrid/simulate_hybrid.hpp): the state and
/// mode, the guards at the start of the current step and which are armed,
/// the flows between events, the events and their resets, and every way
/// out (stop(), end_of_run()).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <tuple>
#include <type_traits>

#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <boost/numeric/odeint/util/odeint_error.hpp>

#include "tripodyn/data.hpp"
#include "tripodyn/energy.hpp"
#include "tripodyn/hybrid/event.hpp"
#include "tripodyn/hybrid/event_locator.hpp"
#include "tripodyn/hybrid/flow.hpp"
#include "tripodyn/hybrid/guards.hpp"
#include "tripodyn/hybrid/hybrid_options.hpp"
#include "tripodyn/hybrid/reset.hpp"
#include "tripodyn/impact.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/ode_system.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn::detail {

/// The stop status and message of a guard whose event ends the run.
template <GeneratedModel M>
constexpr Status stop_status(int guard) noexcept {
  using L = GuardLayout<M>;
  if (guard == L::mass_pivots) return Status::singular_mass_matrix;
  if (guard == L::contact_pivots) return Status::singular_contact_constraints;
  switch (guard_event<M>(guard, Mode<M>{}).kind) {
    case EventKind::slip: return Status::slip;
    case EventKind::joint_limit: return Status::joint_limit;
    case EventKind::torque_limit: return Status::torque_limit;
    case EventKind::fall: return Status::fall;
    default: return Status::ok;
  }
}
template <GeneratedModel M>
constexpr const char* stop_message(int guard) noexcept {
  using L = GuardLayout<M>;
  if (guard == L::mass_pivots) return "singular mass matrix (a pivot ratio of D reached relative_pivot_tolerance)";
  if (guard == L::contact_pivots)
    return "singular contact constraints (a pivot ratio of J D^-1 J^T reached relative_rank_tolerance)";
  switch (guard_event<M>(guard, Mode<M>{}).kind) {
    case EventKind::slip: return "a stance foot slips: |lambda_t| > mu lambda_n (sliding is not modelled)";
    case EventKind::joint_limit: return "a coordinate reached its limit (q_min or q_max)";
    case EventKind::torque_limit: return "the controller's torque reached its limit (tau_max)";
    case EventKind::fall: return "fall: no foot on the ground for max_flight_time, or the platform below min_height";
    default: return "";
  }
}

template <GeneratedModel M, class Controller, class Observer>
class HybridRun {
 public:
  using State = OdeState<M>;
  using Layout = GuardLayout<M>;

  HybridRun(Data<M>& data, Controller& control, Observer& observe, const HybridOptions<M>& opt, double t0,
            double t1, HybridResult<M>& res)
      : data_(data), observe_(observe), opt_(opt), t0_(t0), t1_(t1), res_(res) {
    ctx_.data = &data;
    ctx_.control = &control;
    ctx_.options = &opt;
    ctx_.constraints.mass.relative_tolerance = opt.relative_pivot_tolerance;
    ctx_.constraints.relative_rank_tolerance = opt.relative_rank_tolerance;
  }
  HybridRun(const HybridRun&) = delete;  // rhs_ points into ctx_
  HybridRun& operator=(const HybridRun&) = delete;

  /// The initial state checked, its mode resolved and observed; false if the run stops there.
  bool start(const Vector<M>& q0, const Vector<M>& qd0, Mode<M> mode0) {
    compute_mass_matrix(data_, q0);  // D_kk at the initial state: the reference a vanishing inertia is measured by
    for (int k = 0; k < M::nq; ++k) ctx_.reference_diagonal[static_cast<std::size_t>(k)] = data_.D(k, k);
    ctx_.constraints.mass.reference_diagonal = ctx_.reference_diagonal.data();
    x_ = join_state<M>(q0, qd0);
    t_ = last_sample_ = t0_;
    ctx_.mode = mode0;
    if (!all_finite(x_)) return stop(Status::non_finite_state, "non-finite initial state", t0_, -1);
    if (const int k = misplaced_foot(q0, qd0, mode0); k >= 0)
      return stop(Status::invalid_argument,
                  "initial state: a foot of mode0 is not on the ground at rest, or a free foot is below the ground",
                  t0_, k);
    // a free foot at the ground moving down lands at once (its guard, armed only above the ground, would not)
    if (const int k = landing_foot(q0, qd0, mode0); k >= 0) {
      if (!touchdown(t0_, x_, k)) return false;
    } else if (!begin_flow(t0_, x_, mode0)) {
      return false;
    }
    return observe(t0_, x_);
  }

  /// A free foot within initial_contact_tolerance of the ground moving down, or -1.
  int landing_foot(const Vector<M>& q0, const Vector<M>& qd0, Mode<M> mode0) {
    for (int k = 0; k < M::n_contacts; ++k)
      if (!mode0.contains(k) && contact_position(data_, q0, k).z() <= opt_.initial_contact_tolerance &&
          contact_jacobian(data_, q0, k).row(2).dot(qd0) < -opt_.velocity_tolerance)
        return k;
    return -1;
  }

  /// A foot of mode0 off the ground or moving (beyond initial_contact_tolerance), or a free foot below
  /// the ground by more than that: its index, else -1. The guards would not see either.
  int misplaced_foot(const Vector<M>& q0, const Vector<M>& qd0, Mode<M> mode0) {
    const double tol = opt_.initial_contact_tolerance;
    for (int k = 0; k < M::n_contacts; ++k) {
      const double z = contact_position(data_, q0, k).z();
      if (!mode0.contains(k) && z < -tol) return k;
      if (mode0.contains(k) && !(std::abs(z) <= tol && (contact_jacobian(data_, q0, k) * qd0).norm() <= tol)) return k;
    }
    return -1;
  }

  /// Flows and events until t1 or a stop.
  void run() {
    namespace odeint = boost::numeric::odeint;
    auto dense = odeint::make_dense_output(opt_.abs_tol, opt_.rel_tol, opt_.max_step,
                                           odeint::runge_kutta_dopri5<State>());
    const double span = t1_ - t0_;
    double h = std::min(opt_.dt, span > 0.0 ? span : opt_.dt);
    if (opt_.max_step > 0.0) h = std::min(h, opt_.max_step);
    dense.initialize(x_, t_, h);
    try {
      while (!finished_) {
        if (t_ >= t1_) {
          end_of_run();
          return;
        }
        if (res_.steps >= opt_.max_steps) {
          stop(Status::step_budget_exhausted, "step budget exhausted: max_steps steps before the end time", t_, -1);
          return;
        }
        flow_step(dense);
      }
    } catch (const odeint::odeint_error&) {
      stop(Status::integration_failed, "dopri5 found no acceptable step size", t_, -1);
    }
  }

 private:
  /// One accepted step of the current flow, its samples, and the first event in it (if any).
  template <class Dense>
  void flow_step(Dense& dense) {
    const double ts = next_switch();
    if (ts - t_eps() - t_ > 0.0 && t_ + dense.current_time_step() > ts - t_eps()) {  // end this step short of it
      if (!(resume_step_ > 0.0)) resume_step_ = dense.current_time_step();
      dense.initialize(x_, t_, ts - t_eps() - t_);
    }
    const State x_old = dense.current_state();
    ctx_.stage_minima.reset();
    auto [ta, tb_raw] = dense.do_step(rhs_);
    ++res_.steps;
    // a trial step into a state where the dynamics is not defined: retried shorter from the last good state
    for (int retry = 0; retry < 40 && (ctx_.failed || !all_finite(dense.current_state())) &&
                        tb_raw - ta > t_eps() && res_.steps < opt_.max_steps;
         ++retry) {
      ctx_.failed = false;
      dense.initialize(x_old, ta, (tb_raw - ta) / 8);
      std::tie(ta, tb_raw) = dense.do_step(rhs_);
      ++res_.steps;
    }
    if (ctx_.failed || !all_finite(dense.current_state())) {
      const Status st = ctx_.failed ? ctx_.fail_status : Status::non_finite_state;
      stop(st, "singular or non-finite state in the flow (the state reported is the last good one)", t_,
           ctx_.fail_index);
      return;
    }
    const double tb = std::min(tb_raw, t1_);
    State xb = dense.current_state();
    if (tb < tb_raw) dense.calc_state(tb, xb);
    GuardValues<M> gb{};
    const auto guards_at = [&](double t, GuardValues<M>& g) {
      State x;
      dense.calc_state(t, x);
      guards_of(t, x, g);
    };
    guards_of(tb, xb, gb, true);
    GuardValues<M> gm{};
    const double tm = 0.5 * (ta + tb);
    if (midpoint_needs_dynamics(gb)) {
      guards_at(tm, gm);
    } else {
      State xm;
      dense.calc_state(tm, xm);
      kinematic_midpoint(tm, xm, gb, gm);
    }
    const StepGuards<M> sg{ta, tm, tb, ga_, gm, gb};
    const GuardCrossing c = locate_crossing<M>(guards_at, sg, armed_, opt_.event_time_tolerance);
    if (!samples_until(dense, c.found() ? c.t : tb)) return;
    if (!c.found()) {
      t_ = tb;
      x_ = xb;
      ga_ = gb;
      arm_guards<M>(gb, ctx_.mode, opt_, armed_);
      if (ts - t_ <= 1.5 * t_eps()) cross_switch(dense, ts);
      return;
    }
    State xe;
    dense.calc_state(c.t, xe);
    resume_step_ = 0.0;
    // the new flow starts with a short step, so that a foot leaving the ground is seen above it (and its
    // touchdown guard armed) at an accepted state before it can come back; dopri5 lengthens the steps at once
    if (event(c, xe)) dense.initialize(x_, t_, std::min(tb_raw - ta, opt_.restart_step));
  }

  /// Whether the guards at a step's midpoint need the constrained dynamics there (a solve): a slip or a
  /// torque limit is checked, or a guard that takes it (a stance foot's normal force, a pivot ratio) is
  /// armed and, at the step's ends or at any of its stages (the flow's evaluations in it: dopri5's six,
  /// those of rejected tries too), not above half its larger value at the ends. Else such a guard stays
  /// above half its value all along the step: it has no crossing there for the midpoint to hint at.
  bool midpoint_needs_dynamics(const GuardValues<M>& gb) const {
    if (midpoint_always_solves_) return true;
    for (int i = 0; i < M::n_contacts + 2; ++i) {
      const auto u = static_cast<std::size_t>(DynamicGuardMinima<M>::guard(i));
      const double stage = ctx_.stage_minima.value[static_cast<std::size_t>(i)];
      if (!armed_[u] || !std::isfinite(stage)) continue;
      if (!(std::fmin(std::fmin(ga_[u], gb[u]), stage) > 0.5 * std::fmax(ga_[u], gb[u]))) return true;
    }
    return false;
  }

  /// The midpoint's guards without a solve (midpoint_needs_dynamics false): those of t and q at (tm, xm), the
  /// others the mean of the step's ends (no dip for the locator to search: they stay far from 0).
  void kinematic_midpoint(double tm, const State& xm, const GuardValues<M>& gb, GuardValues<M>& gm) {
    for (std::size_t j = 0; j < gm.size(); ++j) gm[j] = 0.5 * (ga_[j] + gb[j]);  // ∞ stays ∞
    Vector<M> q, qd;
    split_state<M>(xm, q, qd);
    evaluate_kinematic_guards<M>(data_, tm, q, ctx_.mode, t_flight_, opt_, gm);
  }

  /// The first of opt.switch_times after the current time (+infinity: none).
  double next_switch() const {
    double ts = HybridOptions<M>::inf;
    for (const double s : opt_.switch_times)
      if (s > t_ + 0.5 * t_eps() && s < ts) ts = s;
    return ts;
  }

  /// At a switch time ts (the current time within the run's tolerance before it): the state carried to
  /// ts by one Euler step of the law before it, the guards at ts under the law after it (an armed guard
  /// that the jump takes below 0, e.g. a normal force, fires at ts), the integration restarted at ts.
  template <class Dense>
  void cross_switch(Dense& dense, double ts) {
    const double h = resume_step_ > 0.0 ? resume_step_ : dense.current_time_step();
    resume_step_ = 0.0;
    State dx{};
    rhs_(x_, dx, t_);
    if (ctx_.failed) {
      stop(ctx_.fail_status, "singular or non-finite state in the flow (the state reported is the last good one)", t_,
           ctx_.fail_index);
      return;
    }
    for (std::size_t i = 0; i < x_.size(); ++i) x_[i] += (ts - t_) * dx[i];
    t_ = ts;
    GuardValues<M> g{};
    guards_of(ts, x_, g);
    GuardCrossing c;
    c.t = ts;
    for (int j = 0; j < Layout::size && !c.found(); ++j)  // feet first: a lift-off, not the slip it implies
      if (armed_[static_cast<std::size_t>(j)] && !(g[static_cast<std::size_t>(j)] >= 0.0)) c.guard = j;
    if (!c.found()) {
      ga_ = g;
      arm_guards<M>(g, ctx_.mode, opt_, armed_);
      dense.initialize(x_, t_, h);
      return;
    }
    if (!samples_until(dense, ts)) return;
    if (event(c, x_)) dense.initialize(x_, t_, std::min(h, opt_.restart_step));
  }

  /// The guards at (t, x) in the current mode (NaN where the dynamics is not defined); reuse: the flow's
  /// last evaluation where it was at (t, x) (the step's end).
  void guards_of(double t, const State& x, GuardValues<M>& g, bool reuse = false) {
    Vector<M> q, qd;
    split_state<M>(x, q, qd);
    ++res_.guard_evaluations;
    const ConstrainedDynamicsResult cd = reuse ? ctx_.evaluate_or_reuse(t, x, q, qd) : ctx_.evaluate(t, q, qd);
    evaluate_guards<M>(data_, t, q, ctx_.tau, ctx_.mode, t_flight_, cd, opt_, g);
  }

  /// The event of crossing c at the state xe; false if the run stops.
  bool event(const GuardCrossing& c, const State& xe) {
    const GuardEvent<M> ge = guard_event<M>(c.guard, ctx_.mode);
    if (ge.kind == EventKind::touchdown) return touchdown(c.t, xe, ge.index);
    Mode<M> after = ctx_.mode;
    if (ge.kind == EventKind::lift_off) after.erase(ge.index);
    if (!log(plain_event(c.t, xe, ge.kind, ge.index, after))) return false;
    if (ge.kind == EventKind::lift_off) return begin_flow(c.t, xe, after);
    x_ = xe;
    int index = ge.index;
    if (ge.kind == EventKind::singular) {  // the failing pivot's coordinate, or contact, as the algorithms report it
      Vector<M> q, qd;
      split_state<M>(xe, q, qd);
      index = ctx_.evaluate(c.t, q, qd).index;
    }
    return stop(stop_status<M>(c.guard), stop_message<M>(c.guard), c.t, index);
  }

  /// An event without a jump: q̇⁻ = q̇⁺, the kinetic energy unchanged.
  HybridEvent<M> plain_event(double t, const State& x, EventKind kind, int index, Mode<M> after) {
    HybridEvent<M> e;
    e.t = t;
    e.kind = kind;
    e.foot = index;
    e.before = ctx_.mode;
    e.after = after;
    split_state<M>(x, e.q, e.qd_before);
    e.qd_after = e.qd_before;
    e.kinetic_energy_before = e.kinetic_energy_after = kinetic_energy(data_, e.q, e.qd_before);
    for (auto& v : e.impulse) v.setZero();
    return e;
  }

  /// Touchdown of `foot` at (t, xe): the impact, its log entry, the Zeno check, the new flow.
  bool touchdown(double t, const State& xe, int foot) {
    x_ = xe;
    HybridEvent<M> e = plain_event(t, xe, EventKind::touchdown, foot, ctx_.mode);
    const Mode<M> candidates = touchdown_candidates<M>(data_, e.q, ctx_.mode, foot, opt_);
    const ImpactResult<M> r = resolve_impact<M>(data_, e.q, e.qd_before, candidates, impact_options(opt_, ctx_.constraints));
    if (!r.ok()) return stop(r.status, "the impact at a touchdown has no solution", t, r.index);
    e.after = r.contacts_after;
    e.impulse_set = r.active;
    e.table_3_8_row = r.outcome.row;
    e.qd_after = r.qd_plus;
    e.kinetic_energy_before = r.kinetic_energy_before;
    e.kinetic_energy_after = r.kinetic_energy_after;
    e.impulse = r.impulse;
    if (!log(e)) return false;
    x_ = join_state<M>(e.q, e.qd_after);
    if (zeno(t)) return stop(Status::zeno_sequence, "Zeno sequence: zeno_impacts touchdowns within zeno_window", t, foot);
    return begin_flow(t, x_, e.after);
  }

  /// The last zeno_impacts touchdown times in a ring; true if they span at most zeno_window.
  bool zeno(double t) {
    const auto n = static_cast<std::size_t>(opt_.zeno_impacts);
    touchdowns_[touchdown_count_ % n] = t;
    ++touchdown_count_;
    return touchdown_count_ >= n && t - touchdowns_[touchdown_count_ % n] <= opt_.zeno_window;
  }

  /// A flow that starts at (t, x) with the candidate feet C: the mode resolved (its
  /// lift-offs logged), the guards evaluated and armed. false if the run stops.
  bool begin_flow(double t, const State& x, Mode<M> C) {
    t_ = t;
    x_ = x;
    Vector<M> q, qd;
    split_state<M>(x, q, qd);
    ctx_.mode = C;
    const SettledMode<M> s = settle_mode<M>(ctx_, t, q, qd, C, opt_.force_tolerance);
    if (!s.ok()) {
      ctx_.mode = C;
      return stop(s.status, "no consistent mode (no set of feet that all push)", t, s.index);
    }
    for (int k : C - s.mode) {  // feet that pull lift off at once
      ctx_.mode = C;
      C.erase(k);
      if (!log(plain_event(t, x, EventKind::lift_off, k, C))) return false;
    }
    ctx_.mode = s.mode;
    if (ctx_.mode.empty()) t_flight_ = t;
    const ConstrainedDynamicsResult cd = ctx_.evaluate(t, q, qd);
    if (!cd.ok()) return stop(cd.status, "singular state at a mode change", t, cd.index);
    evaluate_guards<M>(data_, t, q, ctx_.tau, ctx_.mode, t_flight_, cd, opt_, ga_);
    ++res_.guard_evaluations;
    if (const int j = violated_stop_guard<M>(ga_); j >= 0) {
      const GuardEvent<M> ge = guard_event<M>(j, ctx_.mode);
      if (!log(plain_event(t, x, ge.kind, ge.index, ctx_.mode))) return false;
      return stop(stop_status<M>(j), stop_message<M>(j), t, ge.index);
    }
    armed_.fill(false);
    arm_guards<M>(ga_, ctx_.mode, opt_, armed_);
    return true;
  }

  /// Appends e to the log; false (and the run stopped) past max_events.
  bool log(const HybridEvent<M>& e) {
    if (res_.events.size() >= opt_.max_events || !res_.events.push(e))
      return stop(Status::event_budget_exhausted, "event budget exhausted: more events than max_events", e.t, -1);
    return true;
  }

  /// Observer calls at the output times up to t_until (within the current step).
  template <class Dense>
  bool samples_until(Dense& dense, double t_until) {
    State xo;
    while (t_out_ <= t_until + t_eps() && t_out_ <= t1_ + t_eps()) {
      const double t = std::min(t_out_, t1_);
      dense.calc_state(t, xo);
      if (!observe(t, xo)) return false;
      last_sample_ = t;
      t_out_ = t0_ + static_cast<double>(++k_out_) * opt_.dt;
    }
    return true;
  }

  bool observe(double t, const State& x) {
    ++res_.observations;
    Vector<M> q, qd;
    split_state<M>(x, q, qd);
    using R = std::invoke_result_t<Observer&, double, const Vector<M>&, const Vector<M>&, Mode<M>>;
    if constexpr (std::is_convertible_v<R, bool>) {
      if (!static_cast<bool>(observe_(t, q, qd, ctx_.mode))) {
        x_ = x;
        stop(Status::ok, "stopped by the observer", t, -1);
        res_.stopped_by_observer = true;
        return false;
      }
    } else {
      observe_(t, q, qd, ctx_.mode);
    }
    return true;
  }

  void end_of_run() {
    if (t1_ - last_sample_ > t_eps() && !observe(t1_, x_)) return;
    finish(t1_);
  }
  bool stop(Status st, const char* reason, double t, int index) {
    res_.status = st;
    res_.reason = reason;
    res_.index = index;
    finish(t);
    return false;
  }
  void finish(double t) {
    res_.t = t;
    split_state<M>(x_, res_.q, res_.qd);
    res_.mode = ctx_.mode;
    res_.rhs_evaluations = ctx_.evaluations;
    finished_ = true;
  }
  double t_eps() const { return 1e-12 * std::max(1.0, std::abs(t1_)); }

  Data<M>& data_;
  Observer& observe_;
  const HybridOptions<M>& opt_;
  double t0_, t1_;
  HybridResult<M>& res_;
  FlowContext<M, Controller> ctx_;
  const FlowRhs<M, Controller> rhs_{&ctx_};
  State x_{};
  double t_ = 0.0, t_flight_ = 0.0, last_sample_ = 0.0;
  double resume_step_ = 0.0;  // dopri5's proposed step when one was first ended short of a switch time (0: none)
  // a slip or a torque limit is checked: every midpoint takes the dynamics (midpoint_needs_dynamics)
  const bool midpoint_always_solves_ =
      std::isfinite(opt_.friction) || (opt_.tau_max.array() < HybridOptions<M>::inf).any();
  GuardValues<M> ga_{};
  GuardArming<M> armed_{};
  std::array<double, 64> touchdowns_{};
  std::size_t touchdown_count_ = 0;
  bool finished_ = false;
  std::size_t k_out_ = 1;
  double t_out_ = t0_ + opt_.dt;
};

}  // namespace tripodyn::detail
