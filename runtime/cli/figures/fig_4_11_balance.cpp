// Thesis Fig. 4.11-4.16: the semi-simple two-leg stance (M = 1, knee masses
// mk = 0.5, leg C hip yaw frozen at 0) under a static-balance generator,
// the curve g_phi0(phi0, theta2c) = 0 that keeps the centre of mass over
// the A-B foot line (gamma = 0), solved exactly on the corrected model (the
// project's curve, not the thesis' printed eq. B.2). Fig. 4.11-4.13 start at
// rest, Fig. 4.14-4.16 with a positive rate. The curve is integrated in the
// chart of theta2c (analysis/regular_balance_curve.hpp), where it is
// regular through its folds: a moving tripod reaches the end of the band,
// phi0 turns back there while theta2c runs on, and the knee keeps turning.
// The tilt chart's run, which must stop at the fold, is drawn beside it.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "figures/figure_registry.hpp"
#include "figures/motion_page.hpp"
#include "figures/thesis_tilt_origin.hpp"
#include "phase_report.hpp"
#include "plot_output.hpp"
#include "semisimple.hpp"
#include "tripodyn/analysis/balance_fold_run.hpp"

namespace tripodyn::cli::figures {

// A named namespace, not an anonymous one: the figures compile as one unity
// unit (runtime/cli/CMakeLists.txt), where the files' helpers must not meet.
namespace fig_4_11_balance {

using M = tripodyn::models::semisimple;

struct Case {
  const char* prefix;  ///< of the phase portrait's files
  double rate0;  ///< dφ0/dt at t = 0
  const char* what;
};
constexpr Case at_rest{"fig_4_11", 0.0, "from rest"};
constexpr Case moving{"fig_4_14", 0.1, "initial rate +0.1 rad/s"};
constexpr double duration = 5.0;  // the thesis' 5 s (Fig. 4.9)
/// models/prototype.urdf: every hip pitch joint is limited to [-1.57, 1.57] rad.
constexpr double hip_pitch_limit = 1.57;

Vector<M> frozen_posture() {
  Vector<M> q;
  q << 0.0, 0.0, M_PI / 6;
  return q;
}

analysis::BalanceCurve<M> curve() {
  const M::Params p{};
  const Vector<M> q = frozen_posture();
  const analysis::ReducedDynamics<M> frozen(p, analysis::VirtualConstraint<M>::frozen(0, q));
  const double s0 = analysis::find_equilibria(frozen, -M_PI / 2, M_PI / 2).equilibria.at(0).s;
  return analysis::BalanceCurve<M>(p, 0, q, 2, s0, s0 - 1.5, s0 + 1.5);
}

/// φ0(0): 30 % into the domain (at its midpoint the knee is straight above or below the hip axis and the hip
/// needs no torque at rest, a special case).
double start_of(const analysis::BalanceCurve<M>& c) { return c.lower() + 0.3 * (c.upper() - c.lower()); }

analysis::BalanceFoldRun fold_run(const analysis::BalanceCurve<M>& c, double rate0, double dt = 1e-3) {
  return analysis::balance_fold_run<M>(M::Params{}, c, 0, 2, frozen_posture(), start_of(c), rate0, duration, dt);
}

/// The tilts the prototype's hip can hold: Ψ over θ2c ∈ [−limit, limit] (both branches of the band).
std::array<double, 2> reachable_band(const analysis::BalanceCurve<M>& c) {
  Vector<M> q = frozen_posture();
  q[0] = start_of(c);
  q[2] = c.value(q[0]);
  const analysis::RegularBalanceCurve<M> r(M::Params{}, 0, q, 2);
  std::array<double, 2> band{INFINITY, -INFINITY};
  for (int j = 0; j <= 3140; ++j) {
    const double s = r.tilt(-hip_pitch_limit + 2 * hip_pitch_limit * j / 3140);
    band = {std::min(band[0], s), std::max(band[1], s)};
  }
  return band;
}

/// The fold run's numbers, as `phase-portrait --constraint balance --json` prints them.
nlohmann::ordered_json run_numbers(const analysis::BalanceFoldRun& r) {
  nlohmann::ordered_json j;
  if (r.fold)
    j["fold"] = {{"t", r.fold->t}, {"phi0", r.fold->tilt}, {"theta2c", r.fold->coordinate},
                 {"theta2c_rate", r.fold->coordinate_rate}, {"kinetic_energy", r.fold->kinetic_energy}};
  j["max_abs_torque_theta2c"] = r.max_abs_torque;
  j["phi0_reverses"] = r.tilt_reverses;
  j["theta2c_end"] = r.samples.back().coordinate;
  return j;
}

/// Fig. 4.11: the tilt chart's phase portrait (every state at rest is an equilibrium), the start marked.
FigureOutput portrait_at_rest(const FigureContext& ctx) {
  const auto c = curve();
  const double s0 = start_of(c);
  PhaseRequest req;
  req.frozen = std::vector<double>{0.0, M_PI / 6};
  req.kind = ConstraintKind::balance;
  req.coordinate = "theta2c";
  req.out_dir = ctx.out_dir;
  req.prefix = std::string(at_rest.prefix) + "_balance_phase";
  req.rate_range = std::array<double, 2>{-0.3, 0.3};
  req.t_end = duration;
  req.starts = {{s0, 0.0}};  // at rest: it stays (every state at rest is an equilibrium); the moving runs are Fig. 4.14
  req.marks = {{s0, 0.0}};
  req.title =
      "Fig. 4.11, corrected model: static balance {/Symbol g} = 0 in the chart of {/Symbol f}_0 (to the folds), from rest";
  PhaseReport<M> rep(M::Params{}, M::passive_coordinates[0], req);
  FigureOutput o;
  o.numbers = rep.run();
  o.files = o.numbers["files"].get<std::vector<std::string>>();
  add_portrait_motion(o, M::name);
  o.summary = fmt::format("balance curve on phi0 in [{:.6f}, {:.6f}], max |gamma| {:.2g} N m; start ({:.6f}, 0) stays",
                          c.lower(), c.upper(), o.numbers["max_abs_gamma"].get<double>(), s0);
  return o;
}

/// Fig. 4.14: (φ0, φ̇0) of motions through the folds (closed curves: the tilt rocks between the band's ends).
FigureOutput portrait_moving(const FigureContext& ctx) {
  const auto c = curve();
  const double s0 = start_of(c);
  const auto band = reachable_band(c);
  CsvTable t{{"run", "t", "phi0", "phi0_rate", "theta2c"}, {}, {}, {}};
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  FigureOutput o;
  for (double v : {0.05, 0.1, 0.2}) {
    const auto r = fold_run(c, v, 2e-3);
    std::vector<double> times;
    std::vector<Vector<M>> qs;
    for (const auto& x : r.samples) {
      t.rows.push_back({v, x.t, x.tilt, x.tilt_rate, x.coordinate});
      Vector<M> q = frozen_posture();
      q[0] = x.tilt;
      q[2] = x.coordinate;
      times.push_back(x.t);
      qs.push_back(q);
    }
    t.block_ends.push_back(t.rows.size() - 1);
    runs.push_back({{"rate0", v}, {"numbers", run_numbers(r)}});
    o.pages.push_back(motion_page<M>(ctx.path("fig_4_14_balance_phase_rate" + file_number(v) + ".html"),
                                     fmt::format("Fig. 4.14: semisimple through the folds, start rate {:g} rad/s", v),
                                     M::Params{}, std::move(times), std::move(qs)));
  }
  const std::string csv = ctx.path("fig_4_14_balance_phase.csv"), png = ctx.path("fig_4_14_balance_phase.png");
  write_csv(csv, t);
  write_png(png, fmt::format(
      "set title \"Fig. 4.14, corrected model: static balance {{/Symbol g}} = 0 through its folds ({{/Symbol q}}_{{2c}} "
      "chart), from {{/Symbol f}}_0 = {:.3f}\"\n"
      "set xlabel '{{/Symbol f}}_0 (rad)'\nset ylabel 'd{{/Symbol f}}_0/dt (rad/s)'\nset grid\n"
      "set key outside bottom center horizontal\nset xrange [{}:{}]\n"
      "set object 1 rect from {},graph 0 to {},graph 1 fc rgb '#d8f0d8' fs solid 0.6 noborder behind\n"
      "$start << EOD\n{},0.1\nEOD\n"
      "plot {} using ($1==0.1?$3:1/0):4 with lines lw 2.5 lc 'blue' title 'run from the start, 5 s', "
      "{} using ($1!=0.1?$3:1/0):4 with lines lw 1.2 lc 'gray40' title 'start rate 0.05, 0.2 rad/s', "
      "$start using 1:2 with points pt 7 ps 2 lc 'magenta' title 'start', "
      "NaN with boxes fc rgb '#d8f0d8' fs solid title '|{{/Symbol q}}_{{2c}}| {{/Symbol \\243}} 1.57 (prototype.urdf)', "
      "'+' using ({}):(0) every ::0::0 with points pt 6 ps 2.5 lw 2 lc 'red' title 'folds', "
      "'+' using ({}):(0) every ::0::0 with points pt 6 ps 2.5 lw 2 lc 'red' notitle\n",
      s0, c.lower() - 0.02, c.upper() + 0.02, band[0], band[1], s0, gnuplot_file(csv), gnuplot_file(csv), c.lower(),
      c.upper()), 900, 650);
  o.files.insert(o.files.begin(), {csv, png});
  const double origin = thesis_tilt_origin();
  o.numbers = {{"start_phi0", s0}, {"duration", duration}, {"runs", runs}, {"hip_pitch_limit", hip_pitch_limit},
               {"reachable_phi0", {band[0], band[1]}}, {"domain", {c.lower(), c.upper()}},
               {"thesis_origin_phi0", origin},
               {"domain_from_thesis_origin", {c.lower() - origin, c.upper() - origin}},
               {"reachable_from_thesis_origin", {band[0] - origin, band[1] - origin}}};
  o.summary = fmt::format("runs through the folds for start rates 0.05, 0.1, 0.2 rad/s; |theta2c| <= {} holds phi0 in "
                          "[{:.4f}, {:.4f}]",
                          hip_pitch_limit, band[0], band[1]);
  return o;
}

/// φ0(t), θ2c(t) and the hip torques of the motion from the case's start (CSV shared by the two figures), and the
/// tilt chart's run of the same start (it stops at the fold).
struct Motion {
  CsvTable table{{"t", "phi0", "phi0_rate", "theta2c", "tau_theta1c", "tau_theta2c"}, {}, {}, {}};
  CsvTable tilt_chart{{"t", "phi0", "theta2c"}, {}, {}, {}};
  analysis::BalanceFoldRun run;
  double lower = 0, upper = 0, tilt_chart_stop = 0;
};

Motion motion(const Case& k) {
  const auto c = curve();
  Motion m;
  m.lower = c.lower();
  m.upper = c.upper();
  m.run = fold_run(c, k.rate0, 5e-3);
  // τ1c from the full model's hip yaw row on the chart's lifted state
  Vector<M> q = frozen_posture();
  q[0] = start_of(c);
  q[2] = c.value(q[0]);
  const analysis::RegularBalanceCurve<M> r(M::Params{}, 0, q, 2);
  const analysis::ReducedDynamics<M> rd(M::Params{}, r.constraint());
  for (const auto& x : m.run.samples) {
    const double sdd = rd.acceleration(x.coordinate, x.coordinate_rate);
    const Vector<M> tau = rd.torques(x.coordinate, x.coordinate_rate, sdd);
    m.table.rows.push_back({x.t, x.tilt, x.tilt_rate, x.coordinate, tau[1], tau[2]});
  }
  // the tilt chart's run up to 10 ms before the fold (its reduced inertia grows without bound there, its steps shrink)
  const analysis::ReducedDynamics<M> by_tilt(M::Params{}, c.constraint());
  analysis::TrajectoryOptions o;
  o.t_end = m.run.fold ? m.run.fold->t - 1e-2 : duration;
  o.dt = 5e-3;
  const auto tr = analysis::integrate_reduced(by_tilt, start_of(c), k.rate0, o);
  for (const auto& x : tr.samples) m.tilt_chart.rows.push_back({x.t, x.s, c.value(x.s)});
  m.tilt_chart_stop = tr.t_stop;
  return m;
}

std::string fold_text(const Motion& m) {
  if (!m.run.fold) return "no fold met: stays at rest";
  return fmt::format("fold at t = {:.4f} s (phi0 {:.6f}, theta2c rate {:.3f} rad/s, K {:.4f} J), phi0 {}",
                     m.run.fold->t, m.run.fold->tilt, m.run.fold->coordinate_rate, m.run.fold->kinetic_energy,
                     m.run.tilt_reverses ? "turns back" : "does not turn back");
}

std::string fold_line(const Motion& m) {
  return m.run.fold ? fmt::format("set arrow from {0},graph 0 to {0},graph 1 nohead dt 3 lw 1.5 lc 'gray30'\n",
                                  m.run.fold->t)
                    : std::string();
}
/// The fold line's entry in a plot's key.
std::string fold_key(const Motion& m) {
  return m.run.fold ? fmt::format(", NaN with lines dt 3 lw 1.5 lc 'gray30' title 'fold, t = {:.3f} s'", m.run.fold->t)
                    : std::string();
}

/// Fig. 4.12 / 4.15: φ0(t).
FigureOutput angle(const FigureContext& ctx, const Case& k, const char* fig) {
  const Motion m = motion(k);
  const std::string name = fmt::format("fig_{}_phi0", fig == std::string("4.12") ? "4_12" : "4_15");
  const std::string csv = ctx.path(name + ".csv"), png = ctx.path(name + ".png"), csv2 = ctx.path(name + "_tilt_chart.csv");
  write_csv(csv, m.table);
  write_csv(csv2, m.tilt_chart);
  write_png(png, fmt::format("set title \"Fig. {}, corrected model: {{/Symbol f}}_0(t) under static balance, {}\"\n"
                             "set xlabel 't (s)'\nset ylabel '{{/Symbol f}}_0 (rad)'\nset grid\n"
                             "set key outside bottom center horizontal\nset yrange [{}:{}]\n{}"
                             "plot {} using 1:2 with lines lw 2 lc 'blue' title '{{/Symbol q}}_{{2c}} chart (through the folds)', "
                             "{} using 1:2 with lines lw 3 dt 2 lc 'orange' title '{{/Symbol f}}_0 chart (stops at the fold)', "
                             "{} with lines dt 2 lc 'red' title 'band ends (folds)', {} with lines dt 2 lc 'red' notitle{}\n",
                             fig, k.what, m.lower - 0.02, m.upper + 0.02, fold_line(m), gnuplot_file(csv),
                             gnuplot_file(csv2), m.lower, m.upper, fold_key(m)));
  FigureOutput o;
  o.files = {csv, csv2, png};
  o.motions = {{M::name, csv}, {M::name, csv2}};  // theta1c stays at 0, the posture
  o.numbers = run_numbers(m.run);
  o.numbers["phi0_start"] = m.table.rows.front()[1];
  o.numbers["tilt_chart_stops_at"] = m.tilt_chart_stop;
  o.numbers["domain"] = {m.lower, m.upper};
  o.summary = fmt::format("phi0 from {:.6f}; {}", m.table.rows.front()[1], fold_text(m));
  return o;
}

/// Fig. 4.13 / 4.16: θ2c(t) and the torque the hip needs.
FigureOutput actuated(const FigureContext& ctx, const Case& k, const char* fig) {
  const Motion m = motion(k);
  const std::string name = fmt::format("fig_{}_theta2c", fig == std::string("4.13") ? "4_13" : "4_16");
  const std::string csv = ctx.path(name + ".csv"), png = ctx.path(name + ".png"), csv2 = ctx.path(name + "_tilt_chart.csv");
  write_csv(csv, m.table);
  write_csv(csv2, m.tilt_chart);
  // y ranges padded so that a constant (at rest) is drawn as a line, not as magnified round-off
  double th_lo = -hip_pitch_limit, th_hi = hip_pitch_limit, ta_lo = 0, ta_hi = 0;
  for (const auto& r : m.table.rows) {
    th_lo = std::min(th_lo, r[3]);
    th_hi = std::max(th_hi, r[3]);
    ta_lo = std::min({ta_lo, r[4], r[5]});
    ta_hi = std::max({ta_hi, r[4], r[5]});
  }
  const double th_pad = std::max(0.1, 0.05 * (th_hi - th_lo)), ta_pad = std::max(0.2, 0.05 * (ta_hi - ta_lo));
  write_png(png,
            fmt::format("set multiplot layout 2,1 title \"Fig. {}, corrected model: leg C hip pitch under static balance, "
                        "{}\"\n"
                        "set grid\nset xlabel 't (s)'\nset key outside right top vertical\nset rmargin at screen 0.70\n{}"
                        "set ylabel '{{/Symbol q}}_{{2c}} (rad)'\nset yrange [{}:{}]\n"
                        "plot {} using 1:4 with lines lw 2 lc 'blue' title '{{/Symbol q}}_{{2c}}, through the folds', "
                        "{} using 1:3 with lines lw 3 dt 2 lc 'orange' title '{{/Symbol f}}_0 chart (stops)', "
                        "{} with lines dt 4 lc 'dark-red' title 'prototype limits {{/Symbol \\261}}{}', {} with lines dt 4 "
                        "lc 'dark-red' notitle{}\n"
                        "set ylabel 'torque (N m)'\nset yrange [{}:{}]\n"
                        "plot {} using 1:6 with lines lw 2 lc 'dark-green' title '{{/Symbol t}}_{{2c}} (hip pitch)', "
                        "{} using 1:5 with lines lw 2 dt 2 lc 'black' title '{{/Symbol t}}_{{1c}} (hip yaw, held at 0)'\n"
                        "unset multiplot\n",
                        fig, k.what, fold_line(m), th_lo - th_pad, th_hi + th_pad, gnuplot_file(csv), gnuplot_file(csv2),
                        -hip_pitch_limit, hip_pitch_limit, hip_pitch_limit, fold_key(m), ta_lo - ta_pad, ta_hi + ta_pad,
                        gnuplot_file(csv), gnuplot_file(csv)),
            1000, 800);
  FigureOutput o;
  o.files = {csv, csv2, png};
  o.motions = {{M::name, csv}, {M::name, csv2}};  // theta1c stays at 0, the posture
  o.numbers = run_numbers(m.run);
  o.numbers["theta2c_start"] = m.table.rows.front()[3];
  o.summary = fmt::format("theta2c from {:.6f} to {:.4f} rad, peak |tau_2c| {:.4f} N m; {}", m.table.rows.front()[3],
                          m.table.rows.back()[3], m.run.max_abs_torque, fold_text(m));
  return o;
}

TRIPODYN_FIGURE(fig_4_11, {"4.11", "semisimple, static balance (exact curve), from rest: phase portrait",
                           [](const FigureContext& c) { return portrait_at_rest(c); }});
TRIPODYN_FIGURE(fig_4_12, {"4.12", "semisimple, static balance, from rest: phi0(t)",
                           [](const FigureContext& c) { return angle(c, at_rest, "4.12"); }});
TRIPODYN_FIGURE(fig_4_13, {"4.13", "semisimple, static balance, from rest: theta2c(t) and its torque",
                           [](const FigureContext& c) { return actuated(c, at_rest, "4.13"); }});
TRIPODYN_FIGURE(fig_4_14, {"4.14", "semisimple, static balance through its folds, positive initial rate: phase portrait",
                           [](const FigureContext& c) { return portrait_moving(c); }});
TRIPODYN_FIGURE(fig_4_15, {"4.15", "semisimple, static balance, positive initial rate: phi0(t)",
                           [](const FigureContext& c) { return angle(c, moving, "4.15"); }});
TRIPODYN_FIGURE(fig_4_16, {"4.16", "semisimple, static balance, positive initial rate: theta2c(t) and its torque",
                           [](const FigureContext& c) { return actuated(c, moving, "4.16"); }});

}  // namespace fig_4_11_balance

}  // namespace tripodyn::cli::figures
