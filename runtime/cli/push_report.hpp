#pragma once
/// @file push_report.hpp
/// The two-leg-stance push (runtime analysis/push.hpp) as the CLI and
/// `tripodyn reproduce` report it: trajectories for a list of forces with
/// the thesis' Euler and with dopri5, the critical pushes, the eq. 2.24
/// error bound, and the CSV/PNG of thesis Fig. 4.9 (φ1(t)) and Fig. 4.10
/// (phase portrait).

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis_requests.hpp"
#include "cli_common.hpp"
#include "plot_output.hpp"
#include "tripodyn/analysis/push.hpp"

namespace tripodyn::cli {

namespace push_detail {

/// The frozen posture: the request's actuated values, the passive coordinate 0.
template <GeneratedModel M>
Vector<M> frozen_posture(int passive, const PushRequest& req) {
  Vector<M> q = Vector<M>::Zero();
  for (int i = 0, j = 0; i < M::nq; ++i)
    if (i != passive) q[i] = req.frozen[static_cast<std::size_t>(j++)];
  return q;
}

/// The upright to push toward: the saddle nearest to s0 within π of it (else the first equilibrium there).
template <GeneratedModel M>
double upright_equilibrium(const analysis::ReducedDynamics<M>& rd, int passive, double s0) {
  using namespace tripodyn::analysis;
  const char* name = M::coordinate_names[static_cast<std::size_t>(passive)];
  if (alpha_vanishes(rd, s0, s0))
    throw UsageError(fmt::format("push: at the frozen values the mass matrix is singular in {} (alpha = 0); give "
                                 "other values of the actuated coordinates",
                                 name));
  const EquilibriumScan scan = find_equilibria(rd, s0 - M_PI, s0 + M_PI, 4001);
  if (scan.equilibria.empty())
    throw UsageError(fmt::format("push: at these frozen values {} has no equilibrium within pi of --phi0 {} (no upright "
                                 "to push toward); give other values",
                                 name, s0));
  double s_up = scan.equilibria.front().s;
  for (const auto& e : scan.equilibria)
    if (e.type == EquilibriumType::saddle && std::fabs(e.s - s0) < std::fabs(s_up - s0)) s_up = e.s;
  return s_up;
}

/// The critical pushes of the thesis' Euler and of dopri5.
template <GeneratedModel M>
nlohmann::ordered_json critical_json(const analysis::PushedPendulum<M>& pp) {
  const analysis::CriticalPush ce = pp.critical_euler(1.0, 1e-9), ca = pp.critical_accurate(1.0, 1e-9);
  nlohmann::ordered_json out;
  out["f_star"] = {{"euler", ce.f_star}, {"dopri5", ca.f_star}};
  out["bracket"] = {{"euler", {ce.bracket_lo, ce.bracket_hi}}, {"dopri5", {ca.bracket_lo, ca.bracket_hi}}};
  out["initial_bracket"] = {{"euler", {ce.initial_lo, ce.initial_hi}}, {"dopri5", {ca.initial_lo, ca.initial_hi}}};
  out["iterations"] = {{"euler", ce.iterations}, {"dopri5", ca.iterations}};
  out["energy_residual_at_f_star"] = ca.residual;
  return out;
}

/// One force: whether each integrator tips over and when, and the eq. 2.24 bound against the measured error.
template <GeneratedModel M>
nlohmann::ordered_json force_json(const analysis::PushedPendulum<M>& pp, const PushRequest& req, double f,
                                  const analysis::EulerRun& e, const analysis::Trajectory& a) {
  std::optional<double> t_cross;
  for (const auto& x : a.samples)
    if (pp.crossed(x.s)) {
      t_cross = x.t;
      break;
    }
  const analysis::EulerErrorBound b1 = pp.euler_error(f, req.duration), b2 = pp.euler_error(f, req.h * req.steps);
  nlohmann::ordered_json j;
  j["f"] = f;
  j["euler_crosses"] = e.crosses;
  j["euler_t_cross"] = e.crosses ? nlohmann::ordered_json(e.first_cross * req.h) : nlohmann::ordered_json();
  j["dopri5_crosses"] = t_cross.has_value();
  j["dopri5_t_cross"] = t_cross ? nlohmann::ordered_json(*t_cross) : nlohmann::ordered_json();
  j["dopri5_stop"] = analysis::to_string(a.stop);
  j["euler_error"] = nlohmann::ordered_json::array();
  for (const auto* b : {&b1, &b2})
    j["euler_error"].push_back({{"t", b->t},
                                {"bound_eq_2_24", b->bound},
                                {"measured_state", b->measured},
                                {"measured_angle", b->measured_angle},
                                {"state_at_t", b->state_at_t},
                                {"angle_at_t", b->angle_at_t},
                                {"C", b->C},
                                {"D", b->D}});
  return j;
}

/// One row per Euler time; dopri5 sampled at the same times (empty cells after a run stopped).
inline CsvTable trajectory_table(const std::string& name, const PushRequest& req,
                                 const std::vector<analysis::EulerRun>& eulers,
                                 const std::vector<analysis::Trajectory>& accurates) {
  CsvTable traj{{"t"}, {}, {}, "the run stopped before this time (dopri5_stop in the JSON says why)"};
  for (double f : req.forces) {
    traj.columns.push_back(fmt::format("{}_euler_f{}", name, f));
    traj.columns.push_back(fmt::format("{}_rate_euler_f{}", name, f));
    traj.columns.push_back(fmt::format("{}_dopri5_f{}", name, f));
    traj.columns.push_back(fmt::format("{}_rate_dopri5_f{}", name, f));
  }
  for (int k = 0; k <= req.steps; ++k) {
    std::vector<double> row{k * req.h};
    const auto ku = static_cast<std::size_t>(k);
    for (std::size_t i = 0; i < req.forces.size(); ++i) {
      const auto& e = eulers[i];
      const auto& a = accurates[i].samples;
      row.push_back(ku < e.s.size() ? e.s[ku] : NAN);
      row.push_back(ku < e.sd.size() ? e.sd[ku] : NAN);
      row.push_back(ku < a.size() ? a[ku].s : NAN);
      row.push_back(ku < a.size() ? a[ku].sd : NAN);
    }
    traj.rows.push_back(std::move(row));
  }
  return traj;
}

/// The free (post-push) vector field, normalised arrows as in Fig. 4.10: of one length on the screen (the plot area
/// is about 780 x 540 pixels for the 2 pi x 12 axes), the arrow in data units.
template <GeneratedModel M>
CsvTable field_table(const analysis::ReducedDynamics<M>& rd, const std::string& name, double s_up) {
  CsvTable field{{name, name + "_rate", "d" + name, "d" + name + "_rate"}, {}, {}, {}};
  const double px_per_rad = 780 / (2 * M_PI), px_per_rate = 540 / 12.0, arrow_px = 22;
  for (int i = 0; i <= 24; ++i)
    for (int j = 0; j <= 20; ++j) {
      const double s = -M_PI + 2 * M_PI * i / 24.0 + s_up, sd = -6 + 12.0 * j / 20.0;
      const double a = rd.acceleration(s, sd);
      const double u = sd * px_per_rad, w = a * px_per_rate, n = std::hypot(u, w);
      field.rows.push_back({s, sd, n > 0 ? arrow_px * u / n / px_per_rad : 0, n > 0 ? arrow_px * w / n / px_per_rate : 0});
    }
  return field;
}

/// Fig. 4.9 (φ1(t)) and Fig. 4.10 (the phase portrait) from the trajectory CSV; returns the files written.
inline std::vector<std::string> write_plots(const PushRequest& req, const std::string& csv, const std::string& field_csv,
                                            const std::string& frozen_text, double s_up) {
  std::string curves_t, curves_p;
  for (std::size_t i = 0; i < req.forces.size(); ++i) {
    const int ce = 2 + 4 * static_cast<int>(i), ca = ce + 2;
    curves_t += fmt::format("{}{} using 1:{} with lines lw 2 lc {} title 'f_p = {} N (Euler)', {} using 1:{} with lines dt 2 lw 1.5 lc {} title 'dopri5'",
                            i ? ", " : "", gnuplot_file(csv), ce, i + 1, req.forces[i], gnuplot_file(csv), ca, i + 1);
    curves_p += fmt::format(", {} using {}:{} with lines lw 2 lc {} title 'f_p = {} N (Euler)', {} using {}:{} with lines dt 2 lw 1.5 lc {} notitle",
                            gnuplot_file(csv), ce, ce + 1, i + 1, req.forces[i], gnuplot_file(csv), ca, ca + 1, i + 1);
  }
  std::vector<std::string> files;
  const std::string base = *req.out_dir + "/" + req.prefix;
  if (req.plot_angle) {
    files.push_back(base + "_angle.png");
    write_png(files.back(), fmt::format(
        "set title {}\n"
        "set xlabel 'time (seconds)'\nset ylabel 'Angle: {{/Symbol f}}_1 (rad)'\nset grid\nset key top left\n"
        "set xrange [0:{}]\nset yrange [-pi:pi]\n"
        "set ytics ('-{{/Symbol p}}' -pi, '-{{/Symbol p}}/2' -pi/2, '-{{/Symbol p}}/4' -pi/4, '0' 0, '{{/Symbol p}}/4' pi/4, '{{/Symbol p}}/2' pi/2, '{{/Symbol p}}' pi)\n"
        "plot {}, 0 lc 'black' notitle\n",
        gnuplot_string(fmt::format("Angle {{/Symbol f}}_1 for a perpendicular push f_p of {} s ({}, h = {:g}, {} steps)",
                                   req.duration, frozen_text, req.h, req.steps)),
        req.h * req.steps, curves_t));
  }
  if (req.plot_phase) {
    files.push_back(field_csv);
    files.push_back(base + "_phase_portrait.png");
    write_png(files.back(), fmt::format(
        "set title {}\n"
        "set xlabel '{{/Symbol f}}_1 (rad)'\nset ylabel 'd{{/Symbol f}}_1/dt (rad/s)'\nset grid\nset key bottom left\n"
        "set xrange [{}:{}]\nset yrange [-6:6]\n"
        "plot {} using 1:2:3:4 with vectors head size 0.05,20 lc 'gray60' notitle{}\n",
        gnuplot_string(fmt::format("Phase portrait of the simple dynamics, normalised arrows (after the push), push of {} s",
                                   req.duration)),
        s_up - M_PI, s_up + M_PI, gnuplot_file(field_csv), curves_p));
  }
  return files;
}

}  // namespace push_detail

/// The push of `req` on M with its passive coordinate `passive`: JSON, and the CSV and PNGs if req.out_dir is set;
/// `dopri5_runs`, if given, gets the accurate run of each force (in req.forces' order).
template <GeneratedModel M>
nlohmann::ordered_json run_push(const typename M::Params& params, int passive, const PushRequest& req,
                                std::vector<analysis::Trajectory>* dopri5_runs = nullptr) {
  using namespace tripodyn::analysis;
  const Vector<M> q = push_detail::frozen_posture<M>(passive, req);
  const ReducedDynamics<M> rd(params, VirtualConstraint<M>::frozen(passive, q));
  const double s_up = push_detail::upright_equilibrium(rd, passive, req.s0);
  std::string frozen_text;
  for (int i = 0; i < M::nq; ++i)
    if (i != passive) frozen_text += fmt::format("{}{} = {:g}", frozen_text.empty() ? "" : ", ", M::coordinate_names[static_cast<std::size_t>(i)], q[i]);
  PushSetup su;
  su.s0 = req.s0;
  su.sd0 = req.sd0;
  su.duration = req.duration;
  su.h = req.h;
  su.steps = req.steps;
  su.s_upright = s_up;
  const PushedPendulum<M> pp(rd, req.contact, su);

  nlohmann::ordered_json out;
  out["model"] = M::name;
  out["passive"] = M::coordinate_names[static_cast<std::size_t>(passive)];
  out["s_upright"] = s_up;
  if (req.critical) out.update(push_detail::critical_json(pp));
  std::vector<EulerRun> eulers;
  std::vector<Trajectory> accurates;
  out["forces"] = nlohmann::ordered_json::array();
  for (double f : req.forces) {
    eulers.push_back(pp.euler(f));
    accurates.push_back(pp.accurate(f, req.h * req.steps, req.h));
    out["forces"].push_back(push_detail::force_json(pp, req, f, eulers.back(), accurates.back()));
  }
  if (dopri5_runs) *dopri5_runs = accurates;
  if (!req.out_dir) return out;
  const std::string name = M::coordinate_names[static_cast<std::size_t>(passive)];
  const std::string base = *req.out_dir + "/" + req.prefix, csv = base + "_trajectories.csv", field_csv = base + "_field.csv";
  write_csv(csv, push_detail::trajectory_table(name, req, eulers, accurates));
  if (req.plot_phase) write_csv(field_csv, push_detail::field_table(rd, name, s_up));
  out["files"] = {csv};
  for (const auto& f : push_detail::write_plots(req, csv, field_csv, frozen_text, s_up)) out["files"].push_back(f);
  return out;
}

}  // namespace tripodyn::cli
