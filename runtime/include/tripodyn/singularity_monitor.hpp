#pragma once
/// @file singularity_monitor.hpp
/// Finding a singular configuration passed between two accepted states of
/// simulate (simulate.hpp): the pivot ratio r (the smallest of d_k / D_kk
/// and D_kk / D_kk(t0), sparse_ltdl.hpp) of the positive semi-definite D
/// touches zero at a singular configuration
/// and rises again; a local minimum of r that the parabola through the last
/// three states does not resolve is zoomed into by re-integrating the
/// interval with 16 times smaller steps (up to 10 levels).

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "tripodyn/model_concept.hpp"
#include "tripodyn/ode_system.hpp"
#include "tripodyn/mass_matrix_factorization.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn::detail {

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
  int pivot_index = -1;  ///< coordinate of the failing pivot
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
        piv = ctx.fail_index;
      } else if (!all_finite(xs[i])) {
        st = Status::non_finite_state;
      } else if (info = ctx.check(xs[i]); !info.ok()) {
        st = info.status;
        piv = info.index;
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

}  // namespace tripodyn::detail
