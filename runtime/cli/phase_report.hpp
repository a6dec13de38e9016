#pragma once
/// @file phase_report.hpp
/// `tripodyn phase-portrait` as the CLI and `tripodyn reproduce` run it: the
/// study of analysis/phase_portrait_study.hpp (the constraint, equilibria,
/// level sets of the integral of motion, trajectories and their torques)
/// as JSON, the CSV tables and the PNG of a thesis-style phase portrait.
/// Requests are checked completely before anything is written (UsageError).

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis_requests.hpp"
#include "cli_common.hpp"
#include "plot_output.hpp"
#include "tripodyn/analysis/balance_fold_run.hpp"
#include "tripodyn/analysis/phase_portrait_study.hpp"

namespace tripodyn::cli {


nlohmann::ordered_json eigenvalues_json(const analysis::Equilibrium& e);

template <GeneratedModel M>
class PhaseReport {
 public:
  using Vec = Vector<M>;
  using Study = analysis::PhasePortraitStudy<M>;

  /// `given` is the constraint of ConstraintKind::given (and must be absent otherwise).
  PhaseReport(const typename M::Params& p, int passive, PhaseRequest req,
              std::optional<analysis::VirtualConstraint<M>> given = std::nullopt)
      : req_(std::move(req)), study_(make_study(p, passive, req_, std::move(given))) {
    if (req_.out_dir && req_.prefix.empty()) req_.prefix = std::string(M::name) + "_phase";
  }

  nlohmann::ordered_json run() {
    using namespace analysis;
    nlohmann::ordered_json out;
    out["model"] = M::name;
    out["passive"] = passive_name();
    out["constraint"] = constraint_json();
    out["range"] = {lower(), upper()};
    const EquilibriumScan scan = study_.equilibria();
    if (req_.kind == ConstraintKind::balance) out.update(balance_json());
    out["equilibria"] = nlohmann::ordered_json::array();
    for (const auto& e : scan.equilibria)
      out["equilibria"].push_back({{"s", e.s},
                                   {"type", to_string(e.type)},
                                   {"eigenvalues", eigenvalues_json(e)},
                                   {"alpha", e.alpha},
                                   {"gamma_prime", e.gamma_prime}});
    out["singular"] = scan.singular;  // alpha = 0
    if (req_.centre_gains) {
      out["centre_interval_report"] = centre_report(*study_.s_star());
      out["centre_interval"] = out["centre_interval_report"]["interval"];
      out["ends"] = out["centre_interval_report"]["ends"];
    }
    if (req_.solve_k3) {
      nlohmann::ordered_json sols = nlohmann::ordered_json::array();
      for (const auto& s : study_.k3_solutions())
        sols.push_back({{"k3", s.k3}, {"end_speed_squared", s.residual}, {"min_speed_squared_inside", s.min_speed_squared},
                        {"valid", s.valid}});
      out["k3"] = study_.k3() ? nlohmann::ordered_json(*study_.k3()) : nlohmann::ordered_json();
      out["k3_roots"] = sols;
    }
    if (req_.out_dir) out["files"] = write_files(scan);
    return out;
  }

  /// The balance curve's run through its first fold (the motion of Fig. 4.14-4.16): from 30 % into the band at
  /// a tilt rate of +0.1 for 5 s, integrated in the chart of the coordinate (analysis/balance_fold_run.hpp).
  static constexpr double fold_run_start = 0.3, fold_run_rate = 0.1, fold_run_duration = 5.0;
  nlohmann::ordered_json fold_run_json() const {
    nlohmann::ordered_json j;
    if constexpr (DifferentiableModel<M>) {
      const auto& curve = *study_.balance();
      const double s0 = curve.lower() + fold_run_start * (curve.upper() - curve.lower());
      const auto run = analysis::balance_fold_run<M>(study_.params(), curve, study_.passive(), study_.coordinate(),
                                                     study_.posture(), s0, fold_run_rate, fold_run_duration, 1e-3);
      const std::string c = M::coordinate_names[static_cast<std::size_t>(study_.coordinate())];
      j["fold_run"] = {{"start", {s0, fold_run_rate}}, {"duration", fold_run_duration}, {"stop", analysis::to_string(run.stop)}};
      j["fold"] = run.fold ? nlohmann::ordered_json{{"t", run.fold->t},
                                                    {passive_name(), run.fold->tilt},
                                                    {c, run.fold->coordinate},
                                                    {c + "_rate", run.fold->coordinate_rate},
                                                    {"kinetic_energy", run.fold->kinetic_energy}}
                           : nlohmann::ordered_json();
      j["max_abs_torque_" + c] = run.max_abs_torque;
      j[passive_name() + "_reverses"] = run.tilt_reverses;
    }
    return j;
  }

  std::string passive_name() const { return study_.passive_name(); }
  const analysis::VirtualConstraint<M>& constraint() const { return study_.constraint(); }
  const Study& study() const { return study_; }
  double lower() const { return study_.lower(); }
  double upper() const { return study_.upper(); }
  double peak_torque() const { return peak_torque_; }
  const nlohmann::ordered_json& trajectories() const { return trajectories_; }

 private:
  /// The study, its errors as the CLI's: a bad request is a usage error, one without an answer a runtime failure.
  static Study make_study(const typename M::Params& p, int passive, const PhaseRequest& req,
                          std::optional<analysis::VirtualConstraint<M>> given) {
    try {
      return Study(p, passive, req, std::move(given));
    } catch (const analysis::PhaseStudyError& e) {
      throw UsageError(e.what());
    } catch (const analysis::AnalysisFailure& e) {
      throw RuntimeFailure(e.what());
    }
  }

  static nlohmann::ordered_json json_number(double x) {
    return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json();
  }

  nlohmann::ordered_json constraint_json() const {
    const Vec& q = study_.posture();
    const int coordinate = study_.coordinate();
    nlohmann::ordered_json c;
    c["kind"] = analysis::to_string(req_.kind);
    c["frozen"] = nlohmann::ordered_json::object();
    for (int i = 0; i < M::nq; ++i)
      if (i != study_.passive() && i != coordinate) c["frozen"][M::coordinate_names[static_cast<std::size_t>(i)]] = q[i];
    if (coordinate >= 0) c["coordinate"] = M::coordinate_names[static_cast<std::size_t>(coordinate)];
    if (req_.kind == ConstraintKind::linear) {
      c["gain"] = req_.gain;
      c["s_star"] = *study_.s_star();
      c["value_at_s_star"] = q[coordinate];
    }
    if (req_.kind == ConstraintKind::polynomial) {
      c["coefficients"] = req_.coefficients;
      c["s_ref"] = req_.s_ref;
    }
    if (req_.kind == ConstraintKind::lagrange) {
      c["from"] = *req_.from;
      c["to"] = *req_.to;
      c["k3"] = study_.k3() ? nlohmann::ordered_json(*study_.k3()) : nlohmann::ordered_json();
    }
    c["domain"] = {json_number(constraint().lower()), json_number(constraint().upper())};
    return c;
  }

  /// Under the balance curve: every state at rest is an equilibrium; the curve's ends; the run through the fold.
  nlohmann::ordered_json balance_json() const {
    nlohmann::ordered_json out;
    out["every_rest_state_is_equilibrium"] = true;
    out["max_abs_gamma"] = study_.max_abs_gamma();
    nlohmann::ordered_json ends;
    for (double s : {constraint().lower(), constraint().upper()}) {
      Vec q, dq, ddq;
      const double s_in = s + (s == constraint().lower() ? 1e-6 : -1e-6);
      constraint().evaluate(s_in, q, dq, ddq);
      ends.push_back({{"s", s}, {"coordinate_value", q[study_.coordinate()]}, {"slope_1e-6_inside", dq[study_.coordinate()]}});
    }
    out["balance_ends"] = ends;
    if constexpr (DifferentiableModel<M>) out.update(fold_run_json());
    return out;
  }

  nlohmann::ordered_json centre_report(double s_star) const {
    using namespace analysis;
    const CentreGains g = centre_gains<M>(study_.params(), study_.passive(), study_.posture(), study_.coordinate(), s_star);
    nlohmann::ordered_json r;
    r["alpha_at_s_star"] = {{"k0", g.alpha0}, {"per_gain", g.alpha1}};
    r["gamma_prime_at_s_star"] = {{"k0", g.gp0}, {"per_gain", g.gp1}};
    r["bounded"] = g.bounded;
    r["interval"] = {json_number(g.lo), json_number(g.hi)};
    const auto end = [&](double k) {
      nlohmann::ordered_json e;
      e["gain"] = json_number(k);
      if (k == g.k_gamma)
        e["what"] =
            "gamma'(s*) = 0: the linearisation z'' + (gamma'/alpha) z = 0 has a double zero eigenvalue (degenerate; "
            "theorem B.1 decides nothing); past it gamma' changes sign, gamma'/alpha < 0 and the equilibrium is a "
            "saddle again";
      else
        e["what"] =
            "alpha(s*) = 0: the reduced inertia vanishes, the eigenvalues +-i sqrt(gamma'/alpha) grow without bound and "
            "s'' is undefined at s* (infinite torque); past it alpha changes sign and the equilibrium is a saddle";
      return e;
    };
    r["ends"] = {{"lo", end(g.lo)}, {"hi", end(g.hi)}};
    // inside the interval: frequency and the distance to the nearest alpha = 0 (the centre's usable neighbourhood)
    nlohmann::ordered_json samples = nlohmann::ordered_json::array();
    if (g.any && std::isfinite(g.lo) && std::isfinite(g.hi) && g.bounded) {
      const double near_alpha = std::isfinite(g.k_alpha) ? g.k_alpha : g.lo;
      for (double f : {1.05, 1.5, 2.0, 5.0, 20.0}) {
        double k = near_alpha * f;
        if (!(k > g.lo && k < g.hi)) continue;
        const ReducedDynamics<M> rk(study_.params(), VirtualConstraint<M>::linear(study_.passive(), study_.posture(), study_.coordinate(), k, s_star));
        const EquilibriumScan sc = find_equilibria(rk, s_star - 0.5, s_star + 0.5, 2001);
        double nearest = INFINITY;
        for (double s : sc.singular) nearest = std::min(nearest, std::fabs(s - s_star));
        const Equilibrium e = equilibrium_at(rk, s_star, sc.k_tolerance);
        samples.push_back({{"gain", k},
                           {"type", to_string(e.type)},
                           {"omega", e.type == EquilibriumType::centre ? std::sqrt(e.k) : 0.0},
                           {"alpha", e.alpha},
                           {"nearest_alpha_zero", json_number(nearest)},
                           {"coordinate_swing_over_that_distance", json_number(std::fabs(k) * nearest)}});
      }
    }
    r["inside"] = samples;
    // static balance: which tilts can the coordinate hold at all (any value in [-pi, pi])
    const auto ranges = static_balance_ranges<M>(study_.params(), study_.passive(), study_.posture(), study_.coordinate(), s_star - 1.0, s_star + 1.0, -M_PI, M_PI);
    nlohmann::ordered_json rj = nlohmann::ordered_json::array();
    for (const auto& [a, b] : ranges) rj.push_back({a, b});
    r["static_balance_ranges"] = rj;
    return r;
  }

  /// The rate axis: given, else from the level sets (1.25 times their largest rate), else ±3.
  std::array<double, 2> rate_axis(const analysis::LevelSets& levels) const {
    if (req_.rate_range) return *req_.rate_range;
    if (levels.rate_max > 0) return {-1.25 * levels.rate_max, 1.25 * levels.rate_max};
    return {-3.0, 3.0};
  }

  CsvTable level_table(const analysis::LevelSets& levels) const {
    const std::string s = passive_name();
    CsvTable t{{"level", s, s + "_rate_plus", s + "_rate_minus"}, {}, levels.block_ends, {}};
    for (const auto& p : levels.points) t.rows.push_back({static_cast<double>(p.level), p.s, p.rate, -p.rate});
    return t;
  }

  /// The vector field with normalised arrows: one length in plot units (a fraction of each axis), in data units.
  CsvTable field_table(const analysis::CoefficientTable& table, const std::array<double, 2>& rate) const {
    const std::string s_name = passive_name();
    analysis::VectorField field;
    analysis::vector_field(table, rate[0], rate[1], static_cast<std::size_t>(req_.grid_sd), field);
    CsvTable f{{s_name, s_name + "_rate", s_name + "_accel", "arrow_ds", "arrow_drate"}, {}, {}, {}};
    const double sx = upper() - lower(), sy = rate[1] - rate[0], len = 0.6 / std::min(req_.grid_s, req_.grid_sd);
    for (std::size_t i = 0; i < field.s.size(); ++i)
      for (std::size_t j = 0; j < field.sd.size(); ++j) {
        const double a = field.sdd[i * field.sd.size() + j], v = field.sd[j];
        const double u = v / sx, w = a / sy, n = std::hypot(u, w);
        const bool moves = n > 1e-9;  // at rest with gamma = 0 (round-off only) there is no direction to draw
        f.rows.push_back({field.s[i], v, a, moves ? len * u / n * sx : 0, moves ? len * w / n * sy : 0});
      }
    return f;
  }

  /// Trajectories through the starts (forward and backward: the whole curve) and the torques forward. The
  /// trajectories' table also has every other coordinate, Φ(s) of the constraint, so that `tripodyn view` draws
  /// the whole motion.
  void trajectory_tables(const std::vector<std::array<double, 2>>& starts, const std::array<double, 2>& rate,
                         CsvTable& traj, CsvTable& torques) {
    const std::string s_name = passive_name();
    traj = CsvTable{{"trajectory", "t", s_name, s_name + "_rate", s_name + "_accel"}, {}, {}, {}};
    const int passive = study_.passive();
    for (int i = 0; i < M::nq; ++i)
      if (i != passive) traj.columns.push_back(M::coordinate_names[static_cast<std::size_t>(i)]);
    const auto traj_row = [&](double id, const auto& x) {
      std::vector<double> row{id, x.t, x.s, x.rate, x.accel};
      Vec q, dq, ddq;
      study_.constraint().evaluate(x.s, q, dq, ddq);
      for (int i = 0; i < M::nq; ++i)
        if (i != passive) row.push_back(q[i]);
      return row;
    };
    std::vector<std::string> cols{"trajectory", "t", s_name};
    for (int i = 0; i < M::nq; ++i) cols.push_back("tau_" + std::string(M::coordinate_names[static_cast<std::size_t>(i)]));
    torques = CsvTable{cols, {}, {}, {}};
    peak_torque_ = 0;
    trajectories_ = nlohmann::ordered_json::array();
    for (std::size_t k = 0; k < starts.size(); ++k) {
      const auto tr = study_.trajectory(starts[k], rate[0], rate[1]);
      const double id = static_cast<double>(k);
      for (const auto* run : {&tr.forward, &tr.backward}) {
        for (const auto& x : *run) traj.rows.push_back(traj_row(id, x));
        if (!traj.rows.empty()) traj.block_ends.push_back(traj.rows.size() - 1);
        if (run != &tr.forward) continue;
        for (std::size_t i = 0; i < tr.forward.size(); ++i) {
          std::vector<double> row{id, tr.forward[i].t, tr.forward[i].s};
          for (int j = 0; j < M::nq; ++j) row.push_back(tr.torques[i][j]);
          torques.rows.push_back(std::move(row));
        }
        if (!torques.rows.empty()) torques.block_ends.push_back(torques.rows.size() - 1);
      }
      peak_torque_ = std::max(peak_torque_, tr.peak_actuated_torque);
      trajectories_.push_back({{"start", starts[k]}, {"stop", analysis::to_string(tr.stop)}, {"t_stop", tr.t_stop}});
    }
  }

  nlohmann::ordered_json write_files(const analysis::EquilibriumScan& scan) {
    using namespace analysis;
    const std::string base = *req_.out_dir + "/" + req_.prefix;
    std::vector<std::array<double, 2>> starts;
    try {
      starts = study_.starts(scan);
    } catch (const PhaseStudyError& e) {
      throw UsageError(e.what());
    }
    const LevelSets levels = study_.level_sets(starts, scan);
    const std::array<double, 2> rate = rate_axis(levels);
    const CoefficientTable table = tabulate(study_.reduced(), lower(), upper(), static_cast<std::size_t>(req_.grid_s));
    CsvTable coeffs{{passive_name(), "alpha", "beta", "gamma"}, {}, {}, {}};
    for (std::size_t i = 0; i < table.size(); ++i) coeffs.rows.push_back({table.s[i], table.alpha[i], table.beta[i], table.gamma[i]});
    CsvTable traj, torques;
    trajectory_tables(starts, rate, traj, torques);
    CsvTable eq{{passive_name(), passive_name() + "_rate", "kind"}, {}, {}, {}};
    for (const auto& e : scan.equilibria)
      eq.rows.push_back({e.s, 0.0, e.type == EquilibriumType::centre ? 1.0 : e.type == EquilibriumType::saddle ? -1.0 : 0.0});

    const PortraitFiles f{base + ".png", base + "_field.csv", base + "_coefficients.csv", base + "_trajectories.csv",
                          base + "_torques.csv", base + "_level_sets.csv", base + "_equilibria.csv"};
    write_csv(f.field, field_table(table, rate));
    write_csv(f.coefficients, coeffs);
    write_csv(f.trajectories, traj);
    write_csv(f.torques, torques);
    write_csv(f.level_sets, level_table(levels));
    write_csv(f.equilibria, eq);
    write_png(f.png, plot_script(f, scan, rate));
    nlohmann::ordered_json files = nlohmann::ordered_json::array();
    for (const auto& s : {f.png, f.field, f.coefficients, f.trajectories, f.torques, f.level_sets, f.equilibria})
      files.push_back(s);
    return files;
  }

  struct PortraitFiles {
    std::string png, field, coefficients, trajectories, torques, level_sets, equilibria;
  };

  /// The gnuplot script: arrows, trajectories, level sets, equilibria of the kinds present, α = 0 lines, marks.
  std::string plot_script(const PortraitFiles& f, const analysis::EquilibriumScan& scan,
                          const std::array<double, 2>& rate) const {
    using analysis::EquilibriumType;
    std::string singular_lines;
    for (double s : scan.singular)
      singular_lines += fmt::format("set arrow from {0},{1} to {0},{2} nohead dt 3 lw 2 lc 'red'\n", s, rate[0], rate[1]);
    const std::string title = req_.title.empty() ? default_title() : req_.title;
    std::string markers;  // only for the kinds of equilibrium present (the key lists nothing absent)
    const auto has = [&](EquilibriumType t) {
      for (const auto& e : scan.equilibria)
        if (e.type == t) return true;
      return false;
    };
    const std::string eq = gnuplot_file(f.equilibria);
    if (has(EquilibriumType::saddle)) markers += fmt::format(", {} using 1:($3<0?$2:1/0) with points pt 7 ps 1.6 lc 'red' title 'saddle'", eq);
    if (has(EquilibriumType::centre))
      markers += fmt::format(", {} using 1:($3>0?$2:1/0) with points pt 6 ps 1.8 lw 2 lc 'dark-green' title 'centre'", eq);
    if (has(EquilibriumType::degenerate))
      markers += fmt::format(", {} using 1:($3==0?$2:1/0) with points pt 4 ps 1.6 lc 'orange' title 'degenerate'", eq);
    if (!scan.singular.empty()) markers += ", NaN with lines dt 3 lw 2 lc 'red' title '{/Symbol a} = 0 (singular)'";
    std::string mark_block;  // the marked start states, as a gnuplot datablock
    if (!req_.marks.empty()) {
      mark_block = "$marks << EOD\n";
      for (const auto& m : req_.marks) mark_block += fmt::format("{},{}\n", m[0], m[1]);
      mark_block += "EOD\n";
      markers += ", $marks using 1:2 with points pt 7 ps 2 lc 'magenta' title 'start'";
    }
    const std::string s_sym = gnuplot_symbol(passive_name());
    return mark_block + fmt::format(
        "set title {}\n"
        "set xlabel {}\nset ylabel {}\nset grid\nset key outside bottom center horizontal\n"
        "set xrange [{}:{}]\nset yrange [{}:{}]\n{}"
        "plot {} using 1:2:4:5 with vectors head size screen 0.006,20 lc 'gray60' title 'normalised arrows', "
        "{} using 3:4 with lines lw 1.5 lc 'blue' title 'trajectories (dopri5)', "
        "{} using 2:3 with lines dt 2 lw 1 lc 'black' title 'level sets of I (quadrature)', "
        "{} using 2:4 with lines dt 2 lw 1 lc 'black' notitle{}\n",
        gnuplot_string(title), gnuplot_string(s_sym + " (rad)"), gnuplot_string("d" + s_sym + "/dt (rad/s)"), lower(),
        upper(), rate[0], rate[1], singular_lines, gnuplot_file(f.field), gnuplot_file(f.trajectories),
        gnuplot_file(f.level_sets), gnuplot_file(f.level_sets), markers);
  }

  std::string default_title() const {
    std::string frozen;
    for (int i = 0; i < M::nq; ++i)
      if (i != study_.passive() && i != study_.coordinate())
        frozen += fmt::format("{}{} = {}", frozen.empty() ? "" : ", ",
                              gnuplot_symbol(M::coordinate_names[static_cast<std::size_t>(i)]), gnuplot_angle(study_.posture()[i]));
    const std::string s_sym = gnuplot_symbol(study_.passive_name());
    switch (req_.kind) {
      case ConstraintKind::frozen:
        return fmt::format("Phase portrait of the {} dynamics, actuated coordinates frozen ({})", M::name, frozen);
      case ConstraintKind::linear:
        return fmt::format("{}: {} = {} + {:.4g} ({} - {}*), {}", M::name, gnuplot_symbol(req_.coordinate),
                           gnuplot_angle(study_.posture()[study_.coordinate()]), req_.gain, s_sym, s_sym, frozen);
      case ConstraintKind::polynomial:
        return fmt::format("{}: {} polynomial in {}, {}", M::name, gnuplot_symbol(req_.coordinate), s_sym, frozen);
      case ConstraintKind::lagrange:
        return fmt::format("{}: Lagrange motion generator (eq. 3.112), {} from {:.4g} to {:.4g}, k_3 = {:.6g}", M::name,
                           gnuplot_symbol(req_.coordinate), (*req_.from)[1], (*req_.to)[1], study_.k3().value_or(NAN));
      case ConstraintKind::balance:
        return fmt::format("{}: static-balance motion generator (App. B.2), {} = {}({}) keeps {} = 0, {}", M::name,
                           gnuplot_symbol(req_.coordinate), "{/Symbol Y}", s_sym, "{/Symbol g}", frozen);
      case ConstraintKind::given:
        return fmt::format("{}: {} = f({}) given by the caller, {}", M::name, gnuplot_symbol(req_.coordinate), s_sym, frozen);
    }
    return M::name;
  }

  PhaseRequest req_;  // before study_: the study is built from it
  Study study_;
  double peak_torque_ = 0;
  nlohmann::ordered_json trajectories_ = nlohmann::ordered_json::array();
};

inline nlohmann::ordered_json eigenvalues_json(const analysis::Equilibrium& e) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const auto& l : e.eigenvalues) {
    if (l.imag() == 0.0)
      a.push_back(l.real());
    else
      a.push_back({l.real(), l.imag()});
  }
  return a;
}

}  // namespace tripodyn::cli
