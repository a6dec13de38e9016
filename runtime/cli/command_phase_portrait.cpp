// tripodyn phase-portrait MODEL [--frozen V,..] [--constraint frozen|linear|polynomial|lagrange|balance]
//     [--coordinate NAME] [--gain K] [--through-equilibrium | --s-star S] [--centre-gains]
//     [--coefficients c0,c1,.. [--s-ref S]] [--from S_A,Q_A --to S_B,Q_B (--k3 K | --solve-k3)]
//     [--range LO,HI] [--rate-range LO,HI] [--grid NS,NSD] [--start S,SD].. [--t T]
//     [--out-dir DIR] [--prefix NAME] [--title TEXT] [--param ..].. [--json]
//
// The phase portrait of the model's one passive coordinate s under a
// virtual constraint (runtime analysis/phase_portrait.hpp): the actuated
// coordinates frozen (at --frozen, in model order, default the model's
// posture) or one of them following a linear, polynomial or Lagrange
// (eq. 3.112) function of s, or keeping the model statically balanced
// (balance: gamma = 0, the thesis' App. B.2 generator; its domain is printed,
// a --range or --start outside it is bad input). Prints the equilibria with type and
// eigenvalues; --centre-gains the gains of the linear constraint through the
// frozen equilibrium for which it is a centre; --solve-k3 the Lagrange
// curvature for a rest-to-rest motion. --out-dir writes CSV (vector field,
// alpha/beta/gamma, trajectories, level sets of the integral of motion,
// torques) and a PNG; nothing is written on bad input (exit 2).
// Last stdout line with --json: {"model", "passive", "constraint", "range",
// "equilibria": [{"s", "type", "eigenvalues", ...}], "singular", ["centre_interval", "ends"], ...};
// with --constraint balance also the run of Fig. 4.14-4.16 through the curve's
// fold (from 30 % into the band at a tilt rate of +0.1 for 5 s, in the chart
// of the coordinate, where the curve is regular): "fold_run", "fold": {"t",
// passive, coordinate, coordinate_rate, "kinetic_energy"},
// "max_abs_torque_<coordinate>", "<passive>_reverses".

#include <fmt/format.h>
#include <sys/stat.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>

#include "cli_common.hpp"
#include "model_registry.hpp"

namespace tripodyn::cli {

namespace {

std::array<double, 2> pair_of(const std::string& text, const char* what) {
  const auto v = parse_numbers(text, what);
  if (v.size() != 2) throw UsageError(fmt::format("{}: expected two numbers A,B, got {}", what, v.size()));
  return {v[0], v[1]};
}

class PhasePortraitCommand final : public Command {
 public:
  explicit PhasePortraitCommand(CLI::App& parent) {
    app_ = parent.add_subcommand("phase-portrait",
                                 "Phase portrait of the passive coordinate under a virtual constraint (thesis 2.8, 3.2.5)");
    app_->footer(
        "Examples:\n"
        "  tripodyn phase-portrait semisimple --frozen 0,0.5235987755982988 --json\n"
        "  tripodyn phase-portrait semisimple --constraint linear --coordinate theta2c --through-equilibrium "
        "--centre-gains --json\n"
        "  tripodyn phase-portrait semisimple --frozen 0,0 --constraint lagrange --coordinate theta2c --from -0.5,1 --to -0.33,2.5 "
        "--solve-k3 --out-dir out\n"
        "  tripodyn phase-portrait semisimple --constraint balance --coordinate theta2c --json");
    app_->add_option("model", model_, "Model name (one passive coordinate)")->type_name("MODEL")->required();
    frozen_opt_ = app_->add_option("--frozen", frozen_, "Values of the actuated coordinates, model order (default: the model's posture)")
                      ->type_name("V1,V2,..");
    app_->add_option("--constraint", kind_,
                     "frozen | linear | polynomial | lagrange | balance (static balance, gamma = 0: thesis App. B.2; "
                     "the JSON adds the run of Fig. 4.14-4.16 through the fold: start 30 % into the band at tilt rate "
                     "+0.1, 5 s)")->type_name("KIND")->capture_default_str();
    app_->add_option("--coordinate", coordinate_, "The actuated coordinate the constraint moves")->type_name("NAME");
    app_->add_option("--gain", gain_, "linear: q_c = q_c0 + K (s - s*)")->type_name("K")->capture_default_str();
    app_->add_flag("--through-equilibrium", through_, "linear: s* = the frozen posture's equilibrium");
    s_star_opt_ = app_->add_option("--s-star", s_star_, "linear: the pivot s*")->type_name("S");
    app_->add_flag("--centre-gains", centre_, "linear: the gains K for which the equilibrium is a centre, and its ends");
    app_->add_option("--coefficients", coefficients_, "polynomial: q_c = sum c_k (s - s_ref)^k")->type_name("c0,c1,..");
    app_->add_option("--s-ref", s_ref_, "polynomial: s_ref")->type_name("S")->capture_default_str();
    app_->add_option("--from", from_, "lagrange: start (s_a, q_a)")->type_name("S,Q");
    app_->add_option("--to", to_, "lagrange: end (s_b, q_b)")->type_name("S,Q");
    app_->add_option("--k3", k3_, "lagrange: curvature k3")->type_name("K");
    app_->add_flag("--solve-k3", solve_k3_, "lagrange: find k3 for a motion from rest at s_a to rest at s_b");
    app_->add_option("--range", range_, "s range of the portrait (default: +-0.4 around the frozen equilibrium)")->type_name("LO,HI");
    app_->add_option("--rate-range", rate_range_, "ds/dt range (default -3,3)")->type_name("LO,HI");
    app_->add_option("--grid", grid_, "Vector-field grid NS,NSD")->type_name("NS,NSD")->capture_default_str();
    app_->add_option("--start", starts_, "Trajectory start S,SD (repeatable; default: around the equilibria)")->type_name("S,SD");
    app_->add_option("--t", t_, "Trajectory duration, s")->type_name("T")->capture_default_str();
    app_->add_option("--out-dir", out_dir_, "Write CSV and PNG into this folder")->type_name("DIR");
    app_->add_option("--prefix", prefix_, "File name prefix (default MODEL_phase)")->type_name("NAME");
    app_->add_option("--title", title_, "Plot title (gnuplot enhanced text: _{..} subscript, {/Symbol f} phi)")->type_name("TEXT");
    add_parameter_option(*app_, params_);
    app_->add_flag("--json", json_, "Print the results as JSON (last line of stdout)");
  }
  CLI::App* app() const override { return app_; }

  int run() override {
    const Model& m = find_model(model_);
    const ParameterValues pv = parse_parameters(m, params_);
    PhaseRequest req;
    if (frozen_opt_->count()) req.frozen = parse_numbers(frozen_, "--frozen");
    if (kind_ == "frozen") req.kind = ConstraintKind::frozen;
    else if (kind_ == "linear") req.kind = ConstraintKind::linear;
    else if (kind_ == "polynomial") req.kind = ConstraintKind::polynomial;
    else if (kind_ == "lagrange") req.kind = ConstraintKind::lagrange;
    else if (kind_ == "balance") req.kind = ConstraintKind::balance;
    else throw UsageError(fmt::format("--constraint: unknown kind '{}' (frozen, linear, polynomial, lagrange, balance)", kind_));
    req.coordinate = coordinate_;
    req.gain = parse_number(gain_, "--gain");
    // beyond it the coordinate's angle moves by more than 1e6 rad a radian of s: its sines are round-off
    if (!(std::fabs(req.gain) <= 1e6))
      throw UsageError(fmt::format("--gain: |{}| is beyond 1e6 (the constrained angle would move by more than 1e6 rad "
                                   "for a radian of the passive one, beyond what double precision evaluates)",
                                   gain_));
    req.through_equilibrium = through_;
    if (s_star_opt_->count()) req.s_star = parse_number(s_star_, "--s-star");
    req.centre_gains = centre_;
    if (!coefficients_.empty()) req.coefficients = parse_numbers(coefficients_, "--coefficients");
    req.s_ref = parse_number(s_ref_, "--s-ref");
    if (!from_.empty()) req.from = pair_of(from_, "--from");
    if (!to_.empty()) req.to = pair_of(to_, "--to");
    if (!k3_.empty()) req.k3 = parse_number(k3_, "--k3");
    req.solve_k3 = solve_k3_;
    if (!range_.empty()) req.range = pair_of(range_, "--range");
    if (!rate_range_.empty()) req.rate_range = pair_of(rate_range_, "--rate-range");
    const auto g = pair_of(grid_, "--grid");
    // bounded before the conversion to int, which is undefined beyond its range
    if (g[0] != std::floor(g[0]) || g[1] != std::floor(g[1]) || !(std::fabs(g[0]) <= 1e6 && std::fabs(g[1]) <= 1e6))
      throw UsageError(fmt::format("--grid: whole numbers NS,NSD, each in [2, 2000], got {}", grid_));
    req.grid_s = static_cast<int>(g[0]);
    req.grid_sd = static_cast<int>(g[1]);
    for (const auto& s : starts_) req.starts.push_back(pair_of(s, "--start"));
    req.t_end = parse_number(t_, "--t");
    if (kind_ != "lagrange" && (!from_.empty() || !to_.empty() || !k3_.empty() || solve_k3_))
      throw UsageError("--from/--to/--k3/--solve-k3 belong to --constraint lagrange");
    if (kind_ != "linear" && (through_ || s_star_opt_->count() || centre_))
      throw UsageError("--through-equilibrium/--s-star/--centre-gains belong to --constraint linear");
    if (!out_dir_.empty()) {
      struct stat st {};
      if (::stat(out_dir_.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
        throw UsageError(fmt::format("--out-dir: '{}' is not an existing folder", out_dir_));
      req.out_dir = out_dir_;
    }
    req.prefix = prefix_;
    req.title = title_;
    if (options_only()) {  // the request checked as the run checks it, nothing computed beyond that
      m.phase_portrait(pv, req, true);
      return exit_ok;
    }
    const nlohmann::ordered_json r = m.phase_portrait(pv, req);  // a failed search or integration: exit 3
    print_text(r);
    if (json_) std::cout << r.dump() << "\n";
    return exit_ok;
  }

 private:
  static void print_text(const nlohmann::ordered_json& r) {
    std::cout << fmt::format("{}: passive {}, constraint {}, range [{:.6g}, {:.6g}]\n", r["model"].get<std::string>(),
                             r["passive"].get<std::string>(), r["constraint"]["kind"].get<std::string>(),
                             r["range"][0].get<double>(), r["range"][1].get<double>());
    for (const auto& e : r["equilibria"])
      std::cout << fmt::format("equilibrium {} = {:.10g}: {}, eigenvalues {}\n", r["passive"].get<std::string>(),
                               e["s"].get<double>(), e["type"].get<std::string>(), e["eigenvalues"].dump());
    for (const auto& s : r["singular"]) std::cout << fmt::format("alpha = 0 (singular) at {:.10g}\n", s.get<double>());
    if (r.contains("centre_interval"))
      std::cout << fmt::format("centre for gains in {}\n  low end: {}\n  high end: {}\n", r["centre_interval"].dump(),
                               r["ends"]["lo"]["what"].get<std::string>(), r["ends"]["hi"]["what"].get<std::string>());
    if (r.contains("balance_ends"))
      std::cout << fmt::format("balance curve: domain {}, every state at rest is an equilibrium (max |gamma| {:.3g})\n",
                               r["constraint"]["domain"].dump(), r["max_abs_gamma"].get<double>());
    if (r.contains("fold") && !r["fold"].is_null())
      std::cout << fmt::format("through the fold: from {} for {} s, fold at t = {:.6g} s, kinetic energy {:.6g} J there\n",
                               r["fold_run"]["start"].dump(), r["fold_run"]["duration"].get<double>(),
                               r["fold"]["t"].get<double>(), r["fold"]["kinetic_energy"].get<double>());
    if (r.contains("k3")) std::cout << fmt::format("k3 = {}\n", r["k3"].dump());
    if (r.contains("files"))
      for (const auto& f : r["files"]) std::cout << "wrote " << f.get<std::string>() << "\n";
  }

  CLI::App* app_ = nullptr;
  CLI::Option *frozen_opt_ = nullptr, *s_star_opt_ = nullptr;
  std::string model_, frozen_, kind_ = "frozen", coordinate_, gain_ = "0", s_star_, coefficients_, s_ref_ = "0", from_,
                               to_, k3_, range_, rate_range_, grid_ = "41,31", t_ = "3", out_dir_, prefix_, title_;
  std::vector<std::string> starts_, params_;
  bool through_ = false, centre_ = false, solve_k3_ = false, json_ = false;
};

}  // namespace

std::unique_ptr<Command> make_phase_portrait_command(CLI::App& parent) {
  return std::make_unique<PhasePortraitCommand>(parent);
}

}  // namespace tripodyn::cli
