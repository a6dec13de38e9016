#pragma once
/// @file analysis/push.hpp
/// The two-leg-stance push of thesis §3.2.4 (eq. 3.93–3.96, Algorithm 1,
/// Fig. 4.9–4.10) on any model with one passive coordinate s and the others
/// frozen (for pendulum2: the rod length d frozen, s = φ1 from upright).
///
/// Maths. A force of magnitude f acts at a contact point (pendulum2: the
/// mass) perpendicular to the rod, i.e. along ∂p/∂s, toward upright, for
/// 0 ≤ t < T. Its generalized force on s is u = −σ f ‖∂p/∂s‖ (σ = the side
/// s0 starts on), so the reduced equation is α s̈ + β ṡ² + γ = u(t, s).
/// For pendulum2: m d² φ̈ − m g d sin φ = −f d, i.e. φ̈ = (g/d) sin φ − f/(m d)
/// (eq. 3.94 with the push toward upright).
///
/// Critical push f*: the pendulum comes to rest exactly at the upright
/// equilibrium s_up. After the push the energy E = K + P is conserved, and
/// the motion creeps onto s_up iff E(T) = P(s_up) while moving toward it:
///   * accurate: the root of margin(f) = E(T; f) − P(s_up), with the state at
///     T from dopri5 (tolerance 1e-12), bracketed and refined by TOMS 748 to
///     |bracket| ≤ 1e-9 N;
///   * Euler (the thesis' Algorithm 1: h = 5e-4, 10 000 steps, push on the
///     steps with t_k = k h < T): the smallest f whose iterate crosses to the
///     other side of s_up within the steps, by bisection of that yes/no
///     predicate on a bracket [no, yes] to 1e-9 N.
///
/// Euler error bound (thesis eq. 2.24, theorem 13.17): for x = (s, ṡ),
/// |ε_k| ≤ h D/(2C) (e^{C t_k} − 1), C = max ‖∂f/∂x‖₂ (Lipschitz constant),
/// D = max ‖ẍ‖, both taken along the accurate solution (the theorem wants
/// them over a region containing both solutions, so this is the bound's
/// smallest honest value). The push switching off at T makes f
/// discontinuous in t; the bound is applied as if it were not.

#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "tripodyn/analysis/phase_portrait.hpp"

namespace tripodyn::analysis {

struct PushSetup {
  double s0 = 0.0, sd0 = 0.0;  ///< initial passive coordinate and rate
  double duration = 0.5;      ///< the push acts for 0 <= t < duration
  double s_upright = 0.0;     ///< the equilibrium the push aims at
  // explicit Euler (Algorithm 1)
  double h = 5e-4;
  int steps = 10000;
  // dopri5
  double abs_tol = 1e-12, rel_tol = 1e-12;
};

/// One Euler run: states at t_k = k h, k = 0..steps.
struct EulerRun {
  std::vector<double> t, s, sd;
  bool crosses = false;  ///< some s_k on the other side of s_upright
  int first_cross = -1;  ///< k of the first such state
};

struct CriticalPush {
  double f_star = 0.0;
  double bracket_lo = 0.0, bracket_hi = 0.0;  ///< final bracket
  double initial_lo = 0.0, initial_hi = 0.0;  ///< bracket found before refining
  int iterations = 0;
  double residual = 0.0;  ///< margin(f*) (accurate), 0 for Euler
};

struct EulerErrorBound {
  double C = 0.0, D = 0.0;  ///< Lipschitz constant and max ‖ẍ‖ along the accurate solution
  double t = 0.0;           ///< at t_k = t
  double bound = 0.0;       ///< h D/(2C)(e^{C t} − 1)
  double measured = 0.0;    ///< max_{t_k ≤ t} ‖x_k − x(t_k)‖₂
  double measured_angle = 0.0;  ///< max_{t_k ≤ t} |s_k − s(t_k)|
  double state_at_t = 0.0;      ///< ‖x_K − x(t_K)‖₂ at the last t_K ≤ t (mixes rad and rad/s)
  double angle_at_t = 0.0;      ///< |s_K − s(t_K)| there: the angle error the thesis' statement is about
};

template <GeneratedModel M>
class PushedPendulum {
 public:
  using Vec = Vector<M>;

  /// rd: frozen constraint; contact: the point the push acts at.
  PushedPendulum(const ReducedDynamics<M>& rd, int contact, PushSetup setup)
      : rd_(rd), contact_(contact), setup_(setup), side_(setup.s0 >= setup.s_upright ? 1.0 : -1.0) {
    if (contact < 0 || contact >= M::n_contacts) throw std::invalid_argument("push: no such contact");
    if (!(setup.duration >= 0.0) || !(setup.h > 0.0) || setup.steps < 1)
      throw std::invalid_argument("push: duration >= 0, h > 0 and steps >= 1 required");
  }
  const PushSetup& setup() const noexcept { return setup_; }

  /// ‖∂p/∂s‖ of the push point: the lever arm of a force perpendicular to the rod.
  double lever(double s) const { return rd_.contact_lever(contact_, s); }
  /// Generalized force of the push of magnitude f on s at time t.
  double push(double f, double t, double s) const {
    return t < setup_.duration ? -side_ * f * lever(s) : 0.0;
  }
  /// s on the far side of the upright equilibrium.
  bool crossed(double s) const { return side_ * (s - setup_.s_upright) < 0.0; }

  /// Algorithm 1: s̈_k = f(s_k, ṡ_k, t_k); ṡ_{k+1} = ṡ_k + s̈_k h; s_{k+1} = s_k + ṡ_k h.
  EulerRun euler(double f, bool keep = true) const {
    EulerRun r;
    const std::size_t n = static_cast<std::size_t>(setup_.steps) + 1;
    if (keep) {
      r.t.reserve(n);
      r.s.reserve(n);
      r.sd.reserve(n);
    }
    const int push_steps = static_cast<int>(std::ceil(setup_.duration / setup_.h - 1e-9));
    double s = setup_.s0, sd = setup_.sd0;
    for (int k = 0;; ++k) {
      const double t = k * setup_.h;
      if (keep) {
        r.t.push_back(t);
        r.s.push_back(s);
        r.sd.push_back(sd);
      }
      if (!r.crosses && crossed(s)) {
        r.crosses = true;
        r.first_cross = k;
        if (!keep) break;
      }
      if (k == setup_.steps) break;
      const double u = k < push_steps ? -side_ * f * lever(s) : 0.0;
      const double sdd = rd_.acceleration(s, sd, u);
      const double s_next = s + sd * setup_.h;
      sd += sdd * setup_.h;
      s = s_next;
      if (!std::isfinite(s) || !std::isfinite(sd)) break;
    }
    return r;
  }

  /// dopri5 from t = 0 to t_end, sampled every dt, the push phase and the free phase integrated separately.
  Trajectory accurate(double f, double t_end, double dt) const {
    TrajectoryOptions o;
    o.abs_tol = setup_.abs_tol;
    o.rel_tol = setup_.rel_tol;
    o.dt = dt;
    const double T = std::min(setup_.duration, t_end);
    Trajectory a;
    if (T > 0) {
      o.t_end = T;
      a = integrate_reduced(rd_, setup_.s0, setup_.sd0, o, [&](double, double s, double) { return -side_ * f * lever(s); });
      if (a.stop != TrajectoryStop::end_time || T >= t_end) return a;
    } else {
      a.samples.push_back({0.0, setup_.s0, setup_.sd0, rd_.acceleration(setup_.s0, setup_.sd0)});
    }
    const TrajectorySample end = a.samples.back();
    o.t_end = t_end - T;
    Trajectory b = integrate_reduced(rd_, end.s, end.sd, o, NoForce{}, NeverStop{}, T);
    a.samples.insert(a.samples.end(), b.samples.begin() + 1, b.samples.end());
    a.stop = b.stop;
    a.t_stop = b.t_stop;
    a.steps += b.steps;
    return a;
  }

  /// State (s, ṡ) at the end of the push, dopri5.
  std::array<double, 2> state_after_push(double f) const {
    const Trajectory a = accurate(f, setup_.duration, setup_.duration);
    if (a.stop != TrajectoryStop::end_time) throw AnalysisFailure(std::string("push: ") + to_string(a.stop));
    return {a.samples.back().s, a.samples.back().sd};
  }

  /// E(T; f) − P(s_up): negative, the pendulum falls back; positive, it tips over.
  double margin(double f) const {
    const auto x = state_after_push(f);
    return rd_.energy(x[0], x[1]) - rd_.potential_energy(setup_.s_upright);
  }

  /// Accurate f*: root of margin on a bracket [0, f_hi], f_hi doubled from `f_guess` until margin > 0.
  CriticalPush critical_accurate(double f_guess = 1.0, double tolerance = 1e-9) const {
    CriticalPush c;
    double lo = 0.0, hi = f_guess;
    double m_lo = margin(lo), m_hi = margin(hi);
    if (!(m_lo < 0)) throw AnalysisFailure("push: the pendulum does not fall back without a push (margin(0) >= 0)");
    for (int i = 0; i < 60 && !(m_hi > 0); ++i) {
      lo = hi;
      m_lo = m_hi;
      hi *= 2.0;
      m_hi = margin(hi);
    }
    if (!(m_hi > 0)) throw AnalysisFailure("push: no force up to 2^60 N tips the pendulum over");
    c.initial_lo = lo;
    c.initial_hi = hi;
    std::uintmax_t it = 100;
    const auto r = boost::math::tools::toms748_solve(
        [&](double f) { return margin(f); }, lo, hi, m_lo, m_hi,
        [tolerance](double a, double b) { return std::fabs(b - a) <= tolerance; }, it);
    c.bracket_lo = r.first;
    c.bracket_hi = r.second;
    c.f_star = 0.5 * (r.first + r.second);
    c.iterations = static_cast<int>(it);
    c.residual = margin(c.f_star);
    return c;
  }

  /// Euler f*: smallest f whose Euler iterate crosses, bracket [no, yes] refined by bisection.
  CriticalPush critical_euler(double f_guess = 1.0, double tolerance = 1e-9) const {
    CriticalPush c;
    double lo = 0.0, hi = f_guess;
    if (euler(lo, false).crosses) throw AnalysisFailure("push: the Euler iterate crosses without a push");
    for (int i = 0; i < 60 && !euler(hi, false).crosses; ++i) {
      lo = hi;
      hi *= 2.0;
    }
    if (!euler(hi, false).crosses) throw AnalysisFailure("push: no force up to 2^60 N makes the Euler iterate cross");
    c.initial_lo = lo;
    c.initial_hi = hi;
    while (hi - lo > tolerance) {
      const double mid = 0.5 * (lo + hi);
      (euler(mid, false).crosses ? hi : lo) = mid;
      ++c.iterations;
    }
    c.bracket_lo = lo;
    c.bracket_hi = hi;
    c.f_star = hi;
    return c;
  }

  /// Eq. 2.24 at t = t_check for push f, against the measured Euler error.
  EulerErrorBound euler_error(double f, double t_check) const {
    EulerErrorBound b;
    b.t = t_check;
    const EulerRun e = euler(f);
    const int K = std::min(setup_.steps, static_cast<int>(std::floor(t_check / setup_.h + 1e-9)));
    const Trajectory a = accurate(f, K * setup_.h, setup_.h);
    const std::size_t n = std::min(a.samples.size(), static_cast<std::size_t>(K) + 1);
    const double eps = 1e-6;
    for (std::size_t k = 0; k < n; ++k) {
      const TrajectorySample& x = a.samples[k];
      const double u = push(f, x.t, x.s);
      const double a_s = (rd_.acceleration(x.s + eps, x.sd, push(f, x.t, x.s + eps)) -
                          rd_.acceleration(x.s - eps, x.sd, push(f, x.t, x.s - eps))) / (2 * eps);
      const double a_sd = (rd_.acceleration(x.s, x.sd + eps, u) - rd_.acceleration(x.s, x.sd - eps, u)) / (2 * eps);
      // ‖[[0, 1], [a_s, a_sd]]‖₂ = the largest singular value
      const double fro2 = 1 + a_s * a_s + a_sd * a_sd, det = a_s;  // |det| = |0*a_sd - 1*a_s|
      const double sigma = std::sqrt(0.5 * (fro2 + std::sqrt(std::max(0.0, fro2 * fro2 - 4 * det * det))));
      b.C = std::max(b.C, sigma);
      const double jerk = a_s * x.sd + a_sd * x.sdd;  // d s̈/dt along the motion
      b.D = std::max(b.D, std::hypot(x.sdd, jerk));
      if (k < e.s.size()) {
        b.measured = std::max(b.measured, std::hypot(e.s[k] - x.s, e.sd[k] - x.sd));
        b.measured_angle = std::max(b.measured_angle, std::fabs(e.s[k] - x.s));
        b.state_at_t = std::hypot(e.s[k] - x.s, e.sd[k] - x.sd);
        b.angle_at_t = std::fabs(e.s[k] - x.s);
      }
    }
    b.bound = setup_.h * b.D / (2 * b.C) * std::expm1(b.C * t_check);
    return b;
  }

 private:
  const ReducedDynamics<M>& rd_;
  int contact_;
  PushSetup setup_;
  double side_;
};

}  // namespace tripodyn::analysis
