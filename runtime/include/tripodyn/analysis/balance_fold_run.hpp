#pragma once
/// @file analysis/balance_fold_run.hpp
/// A motion on the static-balance curve integrated through its folds: the
/// reduced dynamics in the chart of the constrained coordinate c
/// (regular_balance_curve.hpp), from a start given as a tilt s0 on the
/// branch of the s-chart (balance_constraint.hpp) and a tilt rate ṡ0
/// (ċ0 = ṡ0 / Ψ′(c0)). Reports the first fold the motion meets (where the
/// tilt rate Ψ′(c) ċ changes sign: its time, tilt, ċ and kinetic energy), the
/// largest hip torque on the run, and whether the tilt turns back.
/// The fold's c is the root of Ψ′ between two samples (c is monotone
/// there), its time found by integrating from the sample before it to the
/// time at which c reaches it (bisection on the dense output's c(t)).

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "tripodyn/analysis/balance_constraint.hpp"
#include "tripodyn/analysis/phase_portrait.hpp"
#include "tripodyn/analysis/reduced_dynamics.hpp"
#include "tripodyn/analysis/regular_balance_curve.hpp"

namespace tripodyn::analysis {

/// One sample of the run: the tilt s, the coordinate c and their rates, and the coordinate's torque.
struct BalanceRunSample {
  double t, tilt, tilt_rate, coordinate, coordinate_rate, torque;
};

struct BalanceFold {
  double t = 0, tilt = 0, coordinate = 0, coordinate_rate = 0, kinetic_energy = 0;
};

struct BalanceFoldRun {
  std::vector<BalanceRunSample> samples;
  std::optional<BalanceFold> fold;  ///< the first fold met, if any
  double max_abs_torque = 0;         ///< of the constrained coordinate, over the samples
  bool tilt_reverses = false;        ///< the tilt rate changes sign on the run
  TrajectoryStop stop = TrajectoryStop::end_time;
  double t_stop = 0;
};

template <DifferentiableModel M>
BalanceFoldRun balance_fold_run(const typename M::Params& p, const BalanceCurve<M>& branch, int passive, int coordinate,
                                const Vector<M>& q_frozen, double s0, double sd0, double t_end, double dt) {
  Vector<M> q = q_frozen;
  q[passive] = s0;
  q[coordinate] = branch.value(s0);
  const RegularBalanceCurve<M> curve(p, passive, q, coordinate);
  const ReducedDynamics<M> rd(p, curve.constraint());
  const double c0 = q[coordinate], cd0 = sd0 / curve.tilt_slope(c0);
  TrajectoryOptions o;
  o.t_end = t_end;
  o.dt = dt;
  const Trajectory tr = integrate_reduced(rd, c0, cd0, o);
  BalanceFoldRun run;
  run.stop = tr.stop;
  run.t_stop = tr.t_stop;
  for (const auto& x : tr.samples) {
    const double tilt = curve.tilt(x.s), rate = curve.tilt_slope(x.s) * x.sd;
    const double tau = rd.torques(x.s, x.sd, x.sdd)[coordinate];
    run.samples.push_back({x.t, tilt, rate, x.s, x.sd, tau});
    run.max_abs_torque = std::max(run.max_abs_torque, std::fabs(tau));
  }
  const double rate0 = run.samples.front().tilt_rate;
  for (std::size_t i = 0; i + 1 < run.samples.size(); ++i) {
    const auto &a = run.samples[i], &b = run.samples[i + 1];
    if (rate0 != 0 && (b.tilt_rate > 0) != (rate0 > 0)) run.tilt_reverses = true;
    if (run.fold || a.tilt_rate == 0 || (a.tilt_rate > 0) == (b.tilt_rate > 0)) continue;
    // the fold's coordinate: Ψ′ = 0 between the two samples' c
    const auto slope = [&](double c) { return curve.tilt_slope(c); };
    const double c_lo = std::min(a.coordinate, b.coordinate), c_hi = std::max(a.coordinate, b.coordinate);
    const double cf = refine_root(slope, c_lo, c_hi, slope(c_lo), slope(c_hi));
    // its time: integrate from sample a, bisecting on the time at which c passes cf
    const auto c_at = [&](double tau) {
      TrajectoryOptions oi;
      oi.t_end = tau;
      oi.dt = tau;
      return integrate_reduced(rd, a.coordinate, a.coordinate_rate, oi).samples.back();
    };
    double lo = 0, hi = b.t - a.t;
    const double dir = b.coordinate > a.coordinate ? 1 : -1;
    for (int it = 0; it < 60 && hi - lo > 1e-13; ++it) {
      const double mid = 0.5 * (lo + hi);
      ((c_at(mid).s - cf) * dir < 0 ? lo : hi) = mid;
    }
    const auto x = c_at(0.5 * (lo + hi));
    BalanceFold f;
    f.t = a.t + 0.5 * (lo + hi);
    f.coordinate = x.s;
    f.coordinate_rate = x.sd;
    f.tilt = curve.tilt(x.s);
    f.kinetic_energy = rd.energy(x.s, x.sd) - rd.potential_energy(x.s);
    run.fold = f;
  }
  return run;
}

}  // namespace tripodyn::analysis
