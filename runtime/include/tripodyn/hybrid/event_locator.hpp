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
/// crossed state. The earliest of the crossings is the event; an armed
/// guard that is below 0 there although it was not at tb (it crossed and
/// came back within the step) is located in turn, so the event is the
/// first crossing of all that the dense output shows at those times.

#include <boost/math/tools/toms748_solve.hpp>

#include <cmath>
#include <cstdint>

#include "tripodyn/hybrid/guards.hpp"
#include "tripodyn/model_concept.hpp"

namespace tripodyn {

/// A located crossing: the guard (GuardLayout index) and its time, or none.
struct GuardCrossing {
  int guard = -1;
  double t = 0.0;
  int iterations = 0;  ///< guard evaluations of the root finder
  bool found() const noexcept { return guard >= 0; }
};

namespace detail {

/// The crossing of guard j in [ta, tb] (g_j(ta) >= 0 > g_j(tb)): the
/// bracket's upper end after TOMS 748. guards_at(t, g) fills every guard at t.
template <GeneratedModel M, class GuardsAt>
double refine_crossing(GuardsAt& guards_at, int j, double ta, double ga, double tb, double gb, double tol,
                       int& iterations) {
  if (!(ta < tb) || ga == 0.0) return ta;
  GuardValues<M> g{};
  const auto f = [&](double t) {
    guards_at(t, g);
    const double v = g[static_cast<std::size_t>(j)];
    return std::isnan(v) ? -1.0 : v;  // an undefined state counts as crossed: the bracket closes on it
  };
  const auto narrow = [tol](double a, double b) { return std::abs(b - a) <= tol; };
  std::uintmax_t max_iter = 200;
  const auto bracket = boost::math::tools::toms748_solve(f, ta, tb, ga, gb, narrow, max_iter);
  iterations += static_cast<int>(max_iter);
  return bracket.second;  // g_j(second) < 0, or == 0 where the finder hit the root exactly
}

}  // namespace detail

/// The first crossing in (ta, tb] of an armed guard: ga, gb the guards at
/// the step's ends, guards_at(t, g) the guards on the dense output at t.
template <GeneratedModel M, class GuardsAt>
GuardCrossing locate_crossing(GuardsAt&& guards_at, double ta, const GuardValues<M>& ga, double tb,
                              const GuardValues<M>& gb, const GuardArming<M>& armed, double tol) {
  GuardCrossing c;
  double t_end = tb;
  GuardValues<M> g_end = gb;
  for (int round = 0; round < GuardLayout<M>::size; ++round) {
    int first = -1;
    double t_first = t_end;
    for (int j = 0; j < GuardLayout<M>::size; ++j) {
      const auto u = static_cast<std::size_t>(j);
      if (!armed[u] || !(g_end[u] < 0.0) || !(ga[u] >= 0.0)) continue;
      const double tj = detail::refine_crossing<M>(guards_at, j, ta, ga[u], t_end, g_end[u], tol, c.iterations);
      if (first < 0 || tj < t_first) {
        first = j;
        t_first = tj;
      }
    }
    if (first < 0) return c;  // nothing crossed before t_end (or, in the first round, before tb)
    if (c.found() && first == c.guard && t_first >= c.t) return c;
    c.guard = first;
    c.t = t_first;
    // another guard below 0 at the crossing that was not at t_end: it crossed earlier
    guards_at(c.t, g_end);
    bool earlier = false;
    for (int j = 0; j < GuardLayout<M>::size; ++j) {
      const auto u = static_cast<std::size_t>(j);
      earlier |= j != c.guard && armed[u] && g_end[u] < 0.0 && ga[u] >= 0.0;
    }
    if (!earlier) return c;
    t_end = c.t;
  }
  return c;
}

}  // namespace tripodyn
