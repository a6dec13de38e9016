#pragma once
/// @file analysis/phase_portrait.hpp
/// The phase portrait of the scalar robot equation α(s) s̈ + β(s) ṡ² + γ(s) = 0
/// (reduced_dynamics.hpp): the vector field (ṡ, s̈) on a grid, trajectories,
/// equilibria with their type, and the points where α vanishes.
///
/// Vector field. s̈ = −(β ṡ² + γ)/α needs α, β, γ only at the grid's s
/// values: CoefficientTable evaluates the model once per s (n_s generated
/// calls), and the n_s × n_ṡ field is then two multiply-adds and a division
/// per point.
///
/// Equilibria (ṡ = 0, γ(s) = 0, α(s) ≠ 0). With k = (γ/α)′(s*) = γ′(s*)/α(s*)
/// (γ(s*) = 0), the linearisation is z̈ + k z = 0 (thesis eq. B.1; the β ṡ²
/// term is second order), its Jacobian [[0, 1], [−k, 0]] has eigenvalues
/// ±√(−k):
///   * k > 0: ±i√k, a centre of the linearisation, hence of the nonlinear
///     equation (theorem B.1);
///   * k < 0: ±√(−k) real, a saddle (hyperbolic: Hartman–Grobman);
///   * k = 0 (|k| below a tolerance relative to the scale of γ/α): degenerate,
///     the linearisation decides nothing.
/// γ′ = (∂g/∂q Φ′)_s from the emitted gravity derivative
/// (ReducedDynamics::gamma_prime). Roots of γ are bracketed by a
/// sign scan and refined with TOMS 748 (Boost.Math) to machine precision.
///
/// Trajectories: controlled Dormand–Prince 5(4) (Boost.Odeint, dense output)
/// on (s, ṡ), sampled every dt; a run stops where s leaves the constraint's
/// domain, α changes sign (the reduced dynamics is singular there), the
/// state is not finite, or a caller's stop predicate says so.

#include <algorithm>
#include <array>
#include <boost/math/tools/roots.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "tripodyn/analysis/analysis_failure.hpp"
#include "tripodyn/analysis/reduced_dynamics.hpp"

namespace tripodyn::analysis {

/// α, β, γ at n uniformly spaced s in [lower, upper].
struct CoefficientTable {
  std::vector<double> s, alpha, beta, gamma;
  std::size_t size() const noexcept { return s.size(); }
};

template <GeneratedModel M>
CoefficientTable tabulate(const ReducedDynamics<M>& rd, double lower, double upper, std::size_t n) {
  CoefficientTable t;
  t.s.resize(n);
  t.alpha.resize(n);
  t.beta.resize(n);
  t.gamma.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = n == 1 ? lower : lower + (upper - lower) * static_cast<double>(i) / static_cast<double>(n - 1);
    const ReducedCoefficients c = rd.coefficients(s);
    t.s[i] = s;
    t.alpha[i] = c.alpha;
    t.beta[i] = c.beta;
    t.gamma[i] = c.gamma;
  }
  return t;
}

/// Whether α(s) vanishes at every one of n points of [lower, upper] (|α| at
/// most 1e-12 of the largest |D_ij| there): the reduced equation has no
/// inertia, e.g. a frozen posture at which D is singular in s (pendulum2
/// with the rod length frozen at 0).
template <GeneratedModel M>
bool alpha_vanishes(const ReducedDynamics<M>& rd, double lower, double upper, int n = 21) {
  for (int i = 0; i < n; ++i) {
    const double s = n == 1 ? lower : lower + (upper - lower) * i / (n - 1);
    const double alpha = rd.coefficients(s).alpha;  // leaves D(Φ(s)) in rd.data()
    if (!(std::fabs(alpha) <= 1e-12 * std::max(1.0, rd.data().D.cwiseAbs().maxCoeff()))) return false;
  }
  return true;
}

/// s̈ on the grid table.s × sd: sdd[i * sd.size() + j] at (s_i, ṡ_j).
struct VectorField {
  std::vector<double> s, sd, sdd;
};

/// Fills `field` (sized once; no allocation when called again with the same sizes).
inline void vector_field(const CoefficientTable& t, double sd_lower, double sd_upper, std::size_t n_sd,
                         VectorField& field) {
  field.s = t.s;
  field.sd.resize(n_sd);
  field.sdd.resize(t.size() * n_sd);
  for (std::size_t j = 0; j < n_sd; ++j)
    field.sd[j] =
        n_sd == 1 ? sd_lower : sd_lower + (sd_upper - sd_lower) * static_cast<double>(j) / static_cast<double>(n_sd - 1);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double inv_alpha = 1.0 / t.alpha[i], b = t.beta[i] * inv_alpha, g = t.gamma[i] * inv_alpha;
    double* row = field.sdd.data() + i * n_sd;
    for (std::size_t j = 0; j < n_sd; ++j) row[j] = -(b * field.sd[j] * field.sd[j] + g);
  }
}

// ---------------------------------------------------------------------------
// Equilibria
// ---------------------------------------------------------------------------

enum class EquilibriumType { centre, saddle, degenerate };

constexpr const char* to_string(EquilibriumType t) noexcept {
  switch (t) {
    case EquilibriumType::centre: return "centre";
    case EquilibriumType::saddle: return "saddle";
    case EquilibriumType::degenerate: return "degenerate";
  }
  return "unknown";
}

struct Equilibrium {
  double s = 0.0;
  EquilibriumType type = EquilibriumType::degenerate;
  double alpha = 0.0;        ///< α(s*)
  double gamma_prime = 0.0;  ///< γ′(s*)
  double k = 0.0;            ///< (γ/α)′(s*) = γ′/α: z̈ + k z = 0
  std::array<std::complex<double>, 2> eigenvalues{};  ///< of [[0, 1], [−k, 0]]: ±√(−k)
};

/// dγ/ds at s (ReducedDynamics::gamma_prime).
template <GeneratedModel M>
double gamma_derivative(const ReducedDynamics<M>& rd, double s) {
  return rd.gamma_prime(s);
}

/// Type from k = γ′/α; |k| <= k_tolerance is degenerate.
inline Equilibrium classify(double s, double alpha, double gamma_prime, double k_tolerance) {
  Equilibrium e;
  e.s = s;
  e.alpha = alpha;
  e.gamma_prime = gamma_prime;
  e.k = gamma_prime / alpha;
  if (std::fabs(e.k) <= k_tolerance) {
    e.type = EquilibriumType::degenerate;
    e.eigenvalues = {std::complex<double>(0.0, 0.0), std::complex<double>(0.0, 0.0)};
  } else if (e.k > 0) {
    e.type = EquilibriumType::centre;
    const double w = std::sqrt(e.k);
    e.eigenvalues = {std::complex<double>(0.0, w), std::complex<double>(0.0, -w)};
  } else {
    e.type = EquilibriumType::saddle;
    const double l = std::sqrt(-e.k);
    e.eigenvalues = {std::complex<double>(l, 0.0), std::complex<double>(-l, 0.0)};
  }
  return e;
}

/// The equilibrium at s (γ(s) = 0 assumed), classified. k_tolerance: see find_equilibria.
template <GeneratedModel M>
Equilibrium equilibrium_at(const ReducedDynamics<M>& rd, double s, double k_tolerance) {
  return classify(s, rd.coefficients(s).alpha, gamma_derivative(rd, s), k_tolerance);
}

/// What find_equilibria found on [lower, upper].
struct EquilibriumScan {
  std::vector<Equilibrium> equilibria;
  std::vector<double> singular;  ///< where α changes sign (s̈ undefined), refined
  double k_scale = 0.0;          ///< median |γ/α| / (upper − lower): the scale of k
  double k_tolerance = 0.0;      ///< 1e-8 k_scale: |k| at or below is degenerate
};

/// Root of a function with f(a), f(b) of opposite signs, to machine precision.
template <class F>
double refine_root(F&& f, double a, double b, double fa, double fb) {
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  std::uintmax_t iterations = 200;
  const auto r = boost::math::tools::toms748_solve(f, a, b, fa, fb, boost::math::tools::eps_tolerance<double>(52),
                                                   iterations);
  return 0.5 * (r.first + r.second);
}

/// Equilibria and singular points on [lower, upper] (inside the constraint's
/// domain), from a scan of n points: each sign change of γ (with α of one
/// sign across it) is an equilibrium, each sign change of α a singular point.
template <GeneratedModel M>
EquilibriumScan find_equilibria(const ReducedDynamics<M>& rd, double lower, double upper, std::size_t n = 2001) {
  EquilibriumScan out;
  const CoefficientTable t = tabulate(rd, lower, upper, n);
  // the scale of k: the median of |γ/α| over the range (robust to α passing near 0) per unit of s
  std::vector<double> ratios;
  for (std::size_t i = 0; i < n; ++i)
    if (t.alpha[i] != 0.0) ratios.push_back(std::fabs(t.gamma[i] / t.alpha[i]));
  double ratio = 0.0;
  if (!ratios.empty()) {
    std::nth_element(ratios.begin(), ratios.begin() + static_cast<std::ptrdiff_t>(ratios.size() / 2), ratios.end());
    ratio = ratios[ratios.size() / 2];
  }
  out.k_scale = ratio / (upper - lower);
  out.k_tolerance = 1e-8 * out.k_scale;
  const auto gamma = [&](double s) { return rd.coefficients(s).gamma; };
  const auto alpha = [&](double s) { return rd.coefficients(s).alpha; };
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double a = t.s[i], b = t.s[i + 1];
    if ((t.alpha[i] < 0) != (t.alpha[i + 1] < 0) || t.alpha[i] == 0.0) {
      out.singular.push_back(refine_root(alpha, a, b, t.alpha[i], t.alpha[i + 1]));
      continue;  // γ/α is not continuous across a singular point
    }
    const bool left_zero = t.gamma[i] == 0.0;
    if (left_zero || (t.gamma[i] < 0) != (t.gamma[i + 1] < 0)) {
      if (left_zero && i > 0 && t.gamma[i - 1] == 0.0) continue;  // counted already
      const double s = refine_root(gamma, a, b, t.gamma[i], t.gamma[i + 1]);
      if (!out.equilibria.empty() && std::fabs(out.equilibria.back().s - s) < 1e-12) continue;
      out.equilibria.push_back(equilibrium_at(rd, s, out.k_tolerance));
    }
  }
  if (t.gamma[n - 1] == 0.0 && (out.equilibria.empty() || out.equilibria.back().s != t.s[n - 1]))
    out.equilibria.push_back(equilibrium_at(rd, t.s[n - 1], out.k_tolerance));
  return out;
}

// ---------------------------------------------------------------------------
// Trajectories
// ---------------------------------------------------------------------------

struct TrajectoryOptions {
  double t_end = 5.0;
  double dt = 1e-3;  ///< output interval
  double abs_tol = 1e-12, rel_tol = 1e-12;
  double max_step = 0.0;  ///< 0: no limit
};

struct TrajectorySample {
  double t, s, sd, sdd;
};

enum class TrajectoryStop { end_time, left_domain, singular_alpha, non_finite, predicate };

constexpr const char* to_string(TrajectoryStop s) noexcept {
  switch (s) {
    case TrajectoryStop::end_time: return "reached the end time";
    case TrajectoryStop::left_domain: return "s left the constraint's domain";
    case TrajectoryStop::singular_alpha: return "alpha(s) changed sign (singular reduced dynamics)";
    case TrajectoryStop::non_finite: return "non-finite state";
    case TrajectoryStop::predicate: return "stopped by the caller's condition";
  }
  return "unknown";
}

struct Trajectory {
  std::vector<TrajectorySample> samples;  ///< every dt, and the last accepted state before a stop
  TrajectoryStop stop = TrajectoryStop::end_time;
  double t_stop = 0.0;
  std::size_t steps = 0;
};

struct NoForce {
  double operator()(double, double, double) const noexcept { return 0.0; }
};
struct NeverStop {
  bool operator()(double, double, double) const noexcept { return false; }
};

/// Integrates α s̈ + β ṡ² + γ = u(t, s, ṡ) from (s0, ṡ0) at t0. `stop(t, s, ṡ)`
/// is checked at every accepted step; the run ends at the first step where it holds.
template <GeneratedModel M, class Force = NoForce, class Stop = NeverStop>
Trajectory integrate_reduced(const ReducedDynamics<M>& rd, double s0, double sd0, const TrajectoryOptions& opt,
                             Force u = {}, Stop stop = {}, double t0 = 0.0) {
  namespace odeint = boost::numeric::odeint;
  using State = std::array<double, 2>;
  Trajectory out;
  const auto& c = rd.constraint();
  const auto rhs = [&](const State& x, State& dx, double t) {
    dx[0] = x[1];
    dx[1] = rd.acceleration(x[0], x[1], u(t, x[0], x[1]));  // the domain is checked at accepted steps
  };
  const auto sample = [&](double t, const State& x) {
    out.samples.push_back({t, x[0], x[1], rd.acceleration(x[0], x[1], u(t, x[0], x[1]))});
  };
  if (!c.contains(s0)) {
    out.stop = TrajectoryStop::left_domain;
    out.t_stop = t0;
    return out;
  }
  const double alpha0 = rd.coefficients(s0).alpha;
  auto stepper = opt.max_step > 0
                     ? odeint::make_dense_output(opt.abs_tol, opt.rel_tol, opt.max_step, odeint::runge_kutta_dopri5<State>())
                     : odeint::make_dense_output(opt.abs_tol, opt.rel_tol, odeint::runge_kutta_dopri5<State>());
  State x{s0, sd0};
  sample(t0, x);
  const double t1 = t0 + opt.t_end;
  stepper.initialize(x, t0, std::min(opt.dt, 1e-3));
  double next_out = t0 + opt.dt;
  std::size_t k_out = 1;
  while (stepper.current_time() < t1) {
    State prev = stepper.current_state();
    const double t_prev = stepper.current_time();
    stepper.do_step(rhs);
    ++out.steps;
    const State& now = stepper.current_state();
    const double t_now = stepper.current_time();
    TrajectoryStop why = TrajectoryStop::end_time;
    if (!std::isfinite(now[0]) || !std::isfinite(now[1])) why = TrajectoryStop::non_finite;
    else if (!c.contains(now[0])) why = TrajectoryStop::left_domain;
    else if ((rd.coefficients(now[0]).alpha > 0) != (alpha0 > 0)) why = TrajectoryStop::singular_alpha;
    else if (stop(t_now, now[0], now[1])) why = TrajectoryStop::predicate;
    if (why != TrajectoryStop::end_time && why != TrajectoryStop::predicate) {
      out.stop = why;
      out.t_stop = t_prev;
      if (out.samples.back().t < t_prev) sample(t_prev, prev);
      return out;
    }
    // outputs inside (t_prev, t_now]
    while (next_out <= std::min(t_now, t1) + 1e-12 * std::fabs(t1)) {
      State xo;
      stepper.calc_state(next_out, xo);
      sample(next_out, xo);
      ++k_out;
      next_out = t0 + static_cast<double>(k_out) * opt.dt;
    }
    if (why == TrajectoryStop::predicate) {
      if (out.samples.back().t < t_now) sample(t_now, now);
      out.stop = why;
      out.t_stop = t_now;
      return out;
    }
  }
  if (out.samples.back().t < t1 - 1e-12 * std::fabs(t1)) {
    State xo;
    stepper.calc_state(t1, xo);
    sample(t1, xo);
  }
  out.stop = TrajectoryStop::end_time;
  out.t_stop = t1;
  return out;
}

}  // namespace tripodyn::analysis
