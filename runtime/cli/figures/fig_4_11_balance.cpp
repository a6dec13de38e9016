// Thesis Fig. 4.11-4.16: the semi-simple two-leg stance (M = 1, knee masses
// mk = 0.5, leg C hip yaw frozen at 0) under the thesis' App. B.2 motion
// generator, the static-balance curve θ2c = Ψ(φ0) that keeps the centre of
// mass over the A-B foot line (γ ≡ 0). Fig. 4.11-4.13 start at rest, Fig.
// 4.14-4.16 with a positive rate: the phase portrait, φ0(t), and θ2c(t) with
// the hip torque it needs. On the corrected model γ ≡ 0 makes every state at
// rest an equilibrium and ṡ never changes sign: a motion at rest stays there,
// a moving one runs on to the end of the curve's domain.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "figures/figure_registry.hpp"
#include "phase_report.hpp"
#include "plot_output.hpp"
#include "semisimple.hpp"

namespace tripodyn::cli::figures {

namespace {

using M = tripodyn::models::semisimple;

struct Case {
  const char* prefix;  ///< of the phase portrait's files
  double rate0;  ///< dφ0/dt at t = 0
  const char* what;
};
constexpr Case at_rest{"fig_4_11", 0.0, "from rest"};
constexpr Case moving{"fig_4_14", 0.1, "initial rate +0.1 rad/s"};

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

/// Fig. 4.11 / 4.14: the phase portrait under the balance curve.
FigureOutput portrait(const FigureContext& ctx, const Case& k, const char* fig) {
  const auto c = curve();
  const double s0 = start_of(c);
  PhaseRequest req;
  req.frozen = std::vector<double>{0.0, M_PI / 6};
  req.kind = ConstraintKind::balance;
  req.coordinate = "theta2c";
  req.out_dir = ctx.out_dir;
  req.prefix = std::string(k.prefix) + "_balance_phase";
  req.rate_range = std::array<double, 2>{-0.3, 0.3};
  req.t_end = 5.0;
  req.starts = {{s0, k.rate0}};
  for (double v : {-0.2, -0.1, -0.05, 0.05, 0.1, 0.2})
    if (v != k.rate0) req.starts.push_back({s0, v});
  for (double f : {0.15, 0.3, 0.7, 0.85}) req.starts.push_back({c.lower() + f * (c.upper() - c.lower()), 0.0});
  req.title = fmt::format("Fig. {}, corrected model: static-balance generator (App. B.2), m = 0.5, {} ({{/Symbol g}} = 0)",
                          fig, k.what);
  PhaseReport<M> rep(M::Params{}, M::passive_coordinates[0], req);
  FigureOutput o;
  o.numbers = rep.run();
  o.files = o.numbers["files"].get<std::vector<std::string>>();
  o.summary = fmt::format("balance curve on phi0 in [{:.6f}, {:.6f}], max |gamma| {:.2g} N m; start ({:.6f}, {:g})",
                          c.lower(), c.upper(), o.numbers["max_abs_gamma"].get<double>(), s0, k.rate0);
  return o;
}

/// φ0(t), θ2c(t) and the hip torques of the motion from the case's start (CSV shared by the two figures).
struct Motion {
  CsvTable table{{"t", "phi0", "phi0_rate", "theta2c", "tau_theta1c", "tau_theta2c"}, {}, {}};
  analysis::TrajectoryStop stop = analysis::TrajectoryStop::end_time;
  double t_stop = 0, s_end = 0, theta_start = 0, theta_end = 0, peak_tau = 0;
  double lower = 0, upper = 0;
};

Motion motion(const Case& k) {
  const auto c = curve();
  const analysis::ReducedDynamics<M> rd(M::Params{}, c.constraint());
  analysis::TrajectoryOptions o;
  o.t_end = 5.0;  // the thesis' 5 s (Fig. 4.9)
  o.dt = 5e-3;
  const double s0 = start_of(c);
  const analysis::Trajectory tr = analysis::integrate_reduced(rd, s0, k.rate0, o);
  Motion m;
  m.lower = c.lower();
  m.upper = c.upper();
  m.stop = tr.stop;
  m.t_stop = tr.t_stop;
  for (const auto& x : tr.samples) {
    Vector<M> q, dq, ddq;
    rd.constraint().evaluate(x.s, q, dq, ddq);
    const Vector<M> tau = rd.torques(x.s, x.sd, x.sdd);
    m.table.rows.push_back({x.t, x.s, x.sd, q[2], tau[1], tau[2]});
    m.peak_tau = std::max(m.peak_tau, std::fabs(tau[2]));
  }
  m.s_end = tr.samples.back().s;
  m.theta_start = m.table.rows.front()[3];
  m.theta_end = m.table.rows.back()[3];
  return m;
}

std::string stop_text(const Motion& m) {
  return m.stop == analysis::TrajectoryStop::end_time
             ? std::string("runs the full 5 s")
             : fmt::format("{} at t = {:.4f} s", analysis::to_string(m.stop), m.t_stop);
}

/// Fig. 4.12 / 4.15: φ0(t).
FigureOutput angle(const FigureContext& ctx, const Case& k, const char* fig) {
  const Motion m = motion(k);
  const std::string name = fmt::format("fig_{}_phi0", fig == std::string("4.12") ? "4_12" : "4_15");
  const std::string csv = ctx.path(name + ".csv"), png = ctx.path(name + ".png");
  write_csv(csv, m.table);
  write_png(png, fmt::format("set title \"Fig. {}, corrected model: {{/Symbol f}}_0(t) under the static-balance generator, {}\"\n"
                             "set xlabel 't (s)'\nset ylabel '{{/Symbol f}}_0 (rad)'\nset grid\nset key top left\n"
                             "set yrange [{}:{}]\n"
                             "plot {} using 1:2 with lines lw 2 lc 'blue' title '{{/Symbol f}}_0 (dopri5)', "
                             "{} with lines dt 2 lc 'red' title 'domain ends of the balance curve', {} with lines dt 2 lc 'red' notitle\n",
                             fig, k.what, m.lower - 0.02, m.upper + 0.02, gnuplot_quote(csv), m.lower, m.upper));
  FigureOutput o;
  o.files = {csv, png};
  o.numbers = {{"phi0_start", m.table.rows.front()[1]}, {"phi0_end", m.s_end}, {"stop", analysis::to_string(m.stop)},
               {"t_stop", m.t_stop}, {"domain", {m.lower, m.upper}}};
  o.summary = fmt::format("phi0 from {:.6f} to {:.6f} rad; {}", m.table.rows.front()[1], m.s_end, stop_text(m));
  return o;
}

/// Fig. 4.13 / 4.16: θ2c(t) and the torque the hip needs.
FigureOutput actuated(const FigureContext& ctx, const Case& k, const char* fig) {
  const Motion m = motion(k);
  const std::string name = fmt::format("fig_{}_theta2c", fig == std::string("4.13") ? "4_13" : "4_16");
  const std::string csv = ctx.path(name + ".csv"), png = ctx.path(name + ".png");
  write_csv(csv, m.table);
  // y ranges padded so that a constant (at rest) is drawn as a line, not as magnified round-off
  double th_lo = INFINITY, th_hi = -INFINITY, ta_lo = 0, ta_hi = 0;
  for (const auto& r : m.table.rows) {
    th_lo = std::min(th_lo, r[3]);
    th_hi = std::max(th_hi, r[3]);
    ta_lo = std::min({ta_lo, r[4], r[5]});
    ta_hi = std::max({ta_hi, r[4], r[5]});
  }
  const double th_pad = std::max(0.1, 0.1 * (th_hi - th_lo)), ta_pad = std::max(0.2, 0.1 * (ta_hi - ta_lo));
  write_png(png,
            fmt::format("set multiplot layout 2,1 title \"Fig. {}, corrected model: leg C hip pitch under the static-balance "
                        "generator, {}\"\n"
                        "set grid\nset xlabel 't (s)'\nset key top right\n"
                        "set ylabel '{{/Symbol q}}_{{2c}} (rad)'\nset yrange [{}:{}]\n"
                        "plot {} using 1:4 with lines lw 2 lc 'blue' title '{{/Symbol q}}_{{2c}} = {{/Symbol Y}}({{/Symbol f}}_0(t))'\n"
                        "set ylabel 'torque (N m)'\nset key bottom right\nset yrange [{}:{}]\n"
                        "plot {} using 1:6 with lines lw 2 lc 'dark-green' title '{{/Symbol t}}_{{2c}} (hip pitch)', "
                        "{} using 1:5 with lines lw 2 dt 2 lc 'black' title '{{/Symbol t}}_{{1c}} (hip yaw, held at 0)'\n"
                        "unset multiplot\n",
                        fig, k.what, th_lo - th_pad, th_hi + th_pad, gnuplot_quote(csv), ta_lo - ta_pad, ta_hi + ta_pad,
                        gnuplot_quote(csv), gnuplot_quote(csv)),
            900, 800);
  FigureOutput o;
  o.files = {csv, png};
  o.numbers = {{"theta2c_start", m.theta_start}, {"theta2c_end", m.theta_end}, {"peak_abs_tau_theta2c", m.peak_tau},
               {"stop", analysis::to_string(m.stop)}, {"t_stop", m.t_stop}};
  o.summary = fmt::format("theta2c from {:.6f} to {:.6f} rad, peak |tau_2c| {:.4f} N m; {}", m.theta_start, m.theta_end,
                          m.peak_tau, stop_text(m));
  return o;
}

}  // namespace

TRIPODYN_FIGURE(fig_4_11, {"4.11", "semisimple, static-balance generator (App. B.2), from rest: phase portrait",
                           [](const FigureContext& c) { return portrait(c, at_rest, "4.11"); }});
TRIPODYN_FIGURE(fig_4_12, {"4.12", "semisimple, static-balance generator, from rest: phi0(t)",
                           [](const FigureContext& c) { return angle(c, at_rest, "4.12"); }});
TRIPODYN_FIGURE(fig_4_13, {"4.13", "semisimple, static-balance generator, from rest: theta2c(t) and its torque",
                           [](const FigureContext& c) { return actuated(c, at_rest, "4.13"); }});
TRIPODYN_FIGURE(fig_4_14, {"4.14", "semisimple, static-balance generator, positive initial rate: phase portrait",
                           [](const FigureContext& c) { return portrait(c, moving, "4.14"); }});
TRIPODYN_FIGURE(fig_4_15, {"4.15", "semisimple, static-balance generator, positive initial rate: phi0(t)",
                           [](const FigureContext& c) { return angle(c, moving, "4.15"); }});
TRIPODYN_FIGURE(fig_4_16, {"4.16", "semisimple, static-balance generator, positive initial rate: theta2c(t) and its torque",
                           [](const FigureContext& c) { return actuated(c, moving, "4.16"); }});

}  // namespace tripodyn::cli::figures
