#pragma once
/// @file hybrid/event_locator.hpp
/// The first guard crossing within an integrator step, located on the
/// step's dense output.
///
/// Over an accepted step [ta, tb], dopri5's dense output x(t) is a
/// polynomial of the step (order 4, the error of the step's own order
/// within the tolerances), so a guard g_j(x(t)) is a smooth function of t
/// there. A guard that is armed and below 0 at tb crossed in (ta, tb]; its
/// crossing is bracketed by [ta, tb] and refined by Boost.Math's TOMS 748
/// (Alefeld, Potra, Shi: bracketing, superlinear) until the bracket is
/// event_time_tolerance wide. The event time reported is the bracket's
/// upper end, where the guard is already below 0, so the reset sees the
/// crossed state. The earliest of the crossings is the event.
///
/// A guard can cross and come back within one step (a singular
/// configuration passed through, a foot grazing the ground). Two tests
/// find such dips: the guards are also evaluated at the step's midpoint tm
/// (below 0 there: the crossing is in [ta, tm]), and where the parabola
/// through (ta, tm, tb) is convex with its vertex inside the step and below
/// half the sampled minimum, the guard's minimum on the step is found by
/// Brent's method (Boost.Math brent_find_minima) and, if it is below 0,
/// the crossing before it is located. Last, an armed guard that is below 0
/// at the event found although its samples were not is located in turn.
/// A dip the three samples do not hint at is not seen: max_step bounds it.

#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/toms748_solve.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "tripodyn/hybrid/guards.hpp"
#include "tripodyn/model_concept.hpp"

namespace tripodyn {

/// A located crossing: the guard (GuardLayout index) and its time, or none.
struct GuardCrossing {
  int guard = -1;
  double t = 0.0;
  int iterations = 0;  ///< guard evaluations of the root finder and the minimiser
  bool found() const noexcept { return guard >= 0; }
};

/// The guards at a step's start, midpoint and end.
template <GeneratedModel M>
struct StepGuards {
  double ta, tm, tb;
  const GuardValues<M>& ga;
  const GuardValues<M>& gm;
  const GuardValues<M>& gb;
};

namespace detail {

/// Guard j on the dense output, an undefined state (NaN) counted as crossed.
template <GeneratedModel M, class GuardsAt>
double guard_at(GuardsAt& guards_at, int j, double t) {
  GuardValues<M> g{};
  guards_at(t, g);
  const double v = g[static_cast<std::size_t>(j)];
  return std::isnan(v) ? -1.0 : v;
}

/// The crossing of guard j in [ta, tb] (g_j(ta) >= 0 > g_j(tb)): the
/// bracket's upper end after TOMS 748. guards_at(t, g) fills every guard at t.
template <GeneratedModel M, class GuardsAt>
double refine_crossing(GuardsAt& guards_at, int j, double ta, double ga, double tb, double gb, double tol,
                       int& iterations) {
  if (!(ta < tb) || ga == 0.0) return ta;
  const auto f = [&](double t) { return guard_at<M>(guards_at, j, t); };
  const auto narrow = [tol](double a, double b) { return std::abs(b - a) <= tol; };
  std::uintmax_t max_iter = 200;
  const auto bracket = boost::math::tools::toms748_solve(f, ta, tb, ga, gb, narrow, max_iter);
  iterations += static_cast<int>(max_iter);
  return bracket.second;  // g_j(second) < 0, or == 0 where the finder hit the root exactly
}

/// Where guard j is below 0 within the step, if the samples show or hint it:
/// t_hi with g_hi < 0 and no crossing of j is missed in [ta, t_hi] but the
/// one to find. false if j does not cross.
template <GeneratedModel M, class GuardsAt>
bool crossing_bracket(GuardsAt& guards_at, int j, const StepGuards<M>& s, double& t_hi, double& g_hi,
                      int& iterations) {
  const auto u = static_cast<std::size_t>(j);
  const double ga = s.ga[u], gm = s.gm[u], gb = s.gb[u];
  if (!(ga >= 0.0)) return false;
  if (!(gm >= 0.0)) {  // below 0 (or undefined) at the midpoint
    t_hi = s.tm;
    g_hi = std::isnan(gm) ? -1.0 : gm;
    return true;
  }
  if (!(gb >= 0.0)) {
    t_hi = s.tb;
    g_hi = std::isnan(gb) ? -1.0 : gb;
    return true;
  }
  // a convex dip between the samples: the parabola's vertex inside the step, below half their minimum
  const double h = 0.5 * (s.tb - s.ta), curvature = (ga - 2 * gm + gb) / (h * h), slope = (gb - ga) / (2 * h);
  if (!(curvature > 0.0)) return false;
  const double t_vertex = s.tm - slope / curvature;
  const double g_vertex = gm - 0.5 * slope * slope / curvature;
  if (!(t_vertex > s.ta && t_vertex < s.tb && g_vertex < 0.5 * std::min(ga, std::min(gm, gb)))) return false;
  const auto f = [&](double t) { return guard_at<M>(guards_at, j, t); };
  std::uintmax_t max_iter = 100;
  const auto [t_min, g_min] = boost::math::tools::brent_find_minima(f, s.ta, s.tb, 40, max_iter);
  iterations += static_cast<int>(max_iter);
  if (!(g_min < 0.0)) return false;
  t_hi = t_min;
  g_hi = g_min;
  return true;
}

}  // namespace detail

/// A slip of stance foot k found where k's normal force is below the lift-off threshold too (its
/// lift-off guard < 0 at the slip's time) is a lift-off: the slip guard μ λ_z − ‖λ_t‖ is negative
/// wherever λ_z is, so a normal force that jumps below 0 (a torque switched at once) crosses both at
/// the same instant, and a foot that leaves the ground does not slide. The lift-off's time is located
/// in turn (it is not later).
template <GeneratedModel M, class GuardsAt>
GuardCrossing lift_off_before_slip(GuardsAt& guards_at, const StepGuards<M>& s, const GuardArming<M>& armed, double tol,
                                   GuardCrossing c) {
  using L = GuardLayout<M>;
  if (!(c.guard >= L::slip(0) && c.guard < L::slip(0) + L::nc)) return c;
  const int k = c.guard - L::slip(0);
  const auto u = static_cast<std::size_t>(L::contact(k));
  GuardValues<M> g{};
  guards_at(c.t, g);
  if (!armed[u] || !(s.ga[u] >= 0.0) || !(g[u] < 0.0)) return c;
  c.t = detail::refine_crossing<M>(guards_at, L::contact(k), s.ta, s.ga[u], c.t, g[u], tol, c.iterations);
  c.guard = L::contact(k);
  return c;
}

/// The first crossing in (ta, tb] of an armed guard: s the guards at the
/// step's start, midpoint and end, guards_at(t, g) the guards on the dense
/// output at t.
template <GeneratedModel M, class GuardsAt>
GuardCrossing locate_crossing(GuardsAt&& guards_at, const StepGuards<M>& s, const GuardArming<M>& armed,
                              double tol) {
  GuardCrossing c;
  c.t = s.tb;
  for (int j = 0; j < GuardLayout<M>::size; ++j) {
    double t_hi = 0.0, g_hi = 0.0;
    if (!armed[static_cast<std::size_t>(j)] ||
        !detail::crossing_bracket<M>(guards_at, j, s, t_hi, g_hi, c.iterations))
      continue;
    if (c.found() && t_hi > c.t) {  // only a crossing before the one found already matters
      t_hi = c.t;
      g_hi = detail::guard_at<M>(guards_at, j, c.t);
      if (!(g_hi < 0.0)) continue;
    }
    const double tj = detail::refine_crossing<M>(guards_at, j, s.ta, s.ga[static_cast<std::size_t>(j)], t_hi, g_hi,
                                                 tol, c.iterations);
    if (!c.found() || tj < c.t) {
      c.guard = j;
      c.t = tj;
    }
  }
  if (!c.found()) return c;
  // an armed guard below 0 at the crossing although its samples were not: it crossed earlier
  GuardValues<M> g{};
  const double t_found = c.t;
  guards_at(t_found, g);
  for (int j = 0; j < GuardLayout<M>::size; ++j) {
    const auto u = static_cast<std::size_t>(j);
    if (j == c.guard || !armed[u] || !(s.ga[u] >= 0.0) || !(g[u] < 0.0)) continue;
    const double tj = detail::refine_crossing<M>(guards_at, j, s.ta, s.ga[u], t_found, g[u], tol, c.iterations);
    if (tj < c.t) {
      c.guard = j;
      c.t = tj;
    }
  }
  return lift_off_before_slip<M>(guards_at, s, armed, tol, c);
}

}  // namespace tripodyn
