// tripodyn push MODEL --<coordinate> VALUE.. --phi0 S0 [--phid0 V0] [--duration T] [--forces F1,F2,..]
//               [--critical] [--h H] [--steps N] [--contact NAME] [--out-dir DIR] [--param ..].. [--json]
//
// The two-leg-stance push of thesis §3.2.4 (runtime analysis/push.hpp): the
// model's one passive coordinate starts at S0 (thesis φ0 = φ1(0)) with the
// actuated coordinates frozen at the values given by name (pendulum2:
// --d 0.9); a force of magnitude F at the contact, perpendicular to the rod
// and toward upright, acts for 0 <= t < T. For each force: the thesis'
// explicit Euler (Algorithm 1, step H, N steps) and dopri5 (tolerance
// 1e-12), whether each crosses the upright within N H seconds, and the eq.
// 2.24 Euler error bound beside the measured error. --critical adds the
// critical push f* of both (bracketed root searches to 1e-9 N). --out-dir
// writes push_trajectories.csv, push_field.csv and the PNGs of thesis
// Fig. 4.9 / 4.10. The last line of stdout is the JSON with --json:
//   {"model", "passive", "s_upright", "f_star": {"euler", "dopri5"}, "bracket", ..., "forces": [...], "files"}

#include <fmt/format.h>
#include <sys/stat.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>

#include "cli_common.hpp"
#include "model_registry.hpp"

namespace tripodyn::cli {

namespace {

constexpr double max_samples = 4e6;          ///< (steps + 1) x forces kept in memory: about 0.6 GB, 10 s
constexpr double max_critical_steps = 1e6;   ///< --critical: about 40 Euler passes of this many steps
constexpr std::size_t max_forces = 64;
constexpr double max_angle = 1e6;            ///< |--phi0|, rad

class PushCommand final : public Command {
 public:
  explicit PushCommand(CLI::App& parent) {
    app_ = parent.add_subcommand("push", "Two-leg-stance push (thesis 3.2.4): Euler vs dopri5, critical push f*");
    app_->footer(
        "The actuated coordinates are frozen at values given by name, e.g. pendulum2 --d 0.9.\n"
        "Example: tripodyn push pendulum2 --d 0.9 --phi0 0.7853981633974483 --duration 0.5 --critical --json");
    app_->allow_extras();
    app_->add_option("model", model_, "Model name (one passive coordinate)")->type_name("MODEL")->required();
    app_->add_option("--phi0", s0_, "Initial value of the passive coordinate (thesis phi0 = phi1(0)), rad")
        ->type_name("NUM")
        ->required();
    app_->add_option("--phid0", sd0_, "Initial rate of the passive coordinate")->type_name("NUM")->capture_default_str();
    app_->add_option("--duration", duration_, "The push acts for 0 <= t < T, s")->type_name("T")->capture_default_str();
    app_->add_option("--forces", forces_, "Push magnitudes for the trajectories, N")->type_name("F1,F2,..")->capture_default_str();
    app_->add_flag("--critical", critical_, "Find the critical push f* (Euler and dopri5)");
    app_->add_option("--h", h_, "Euler step, s")->type_name("H")->capture_default_str();
    app_->add_option("--steps", steps_, "Euler steps (also sets the time span N H)")->type_name("N")->capture_default_str();
    app_->add_option("--contact", contact_, "Contact the push acts at (default: the model's first)")->type_name("NAME");
    app_->add_option("--out-dir", out_dir_, "Write CSV and PNG (Fig. 4.9, 4.10) into this folder")->type_name("DIR");
    add_parameter_option(*app_, params_);
    app_->add_flag("--json", json_, "Print the results as JSON (last line of stdout)");
  }
  CLI::App* app() const override { return app_; }

  int run() override {
    const Model& m = find_model(model_);
    const ParameterValues pv = parse_parameters(m, params_);
    const int passive = m.single_passive_coordinate("push");
    if (m.contacts().empty()) throw UsageError(fmt::format("push: model {} has no contact for the push to act at", m.name()));
    const PushRequest req = request(m, passive);
    if (options_only()) return exit_ok;
    const nlohmann::ordered_json r = m.push(pv, req);  // a failed search or integration: exit 3
    print_text(r);
    if (json_) std::cout << r.dump() << "\n";
    return exit_ok;
  }

 private:
  /// The values of the model's actuated coordinates, by name, from the arguments CLI11 left over (--NAME VALUE).
  std::vector<double> frozen_values(const Model& m, int passive) const {
    // the frozen values, by coordinate name, from the extra arguments
    std::vector<double> values;
    std::vector<std::optional<double>> frozen(static_cast<std::size_t>(m.nq()));
    const std::vector<std::string> extra = app_->remaining();
    for (std::size_t i = 0; i < extra.size(); ++i) {
      std::string key = extra[i], value;
      if (key.rfind("--", 0) != 0) throw UsageError(fmt::format("push: unexpected argument '{}'", key));
      key = key.substr(2);
      if (const auto eq = key.find('='); eq != std::string::npos) {
        value = key.substr(eq + 1);
        key = key.substr(0, eq);
      } else if (i + 1 < extra.size()) {
        value = extra[++i];
      } else {
        throw UsageError(fmt::format("push: --{} needs a value", key));
      }
      const int k = m.find_coordinate(key);
      if (k < 0)
        throw UsageError(fmt::format("push: unknown option --{} (coordinates of {}: {}; see tripodyn push --help)", key,
                                     m.name(), join(m.coordinate_names())));
      if (k == passive)
        throw UsageError(fmt::format("push: --{}: {} is the passive coordinate; its initial value is --phi0", key, key));
      frozen[static_cast<std::size_t>(k)] = parse_number(value, "--" + key);
    }
    for (int k = 0; k < m.nq(); ++k) {
      if (k == passive) continue;
      const auto& v = frozen[static_cast<std::size_t>(k)];
      if (!v)
        throw UsageError(fmt::format("push: give the frozen value of every actuated coordinate of {}: missing --{} VALUE",
                                     m.name(), m.coordinates()[static_cast<std::size_t>(k)].name));
      values.push_back(*v);
    }
    return values;
  }

  /// The push the options ask for, every bound checked (the memory and time it implies, refused up front).
  PushRequest request(const Model& m, int passive) const {
    PushRequest req;
    req.frozen = frozen_values(m, passive);
    req.s0 = parse_number(s0_, "--phi0");
    req.sd0 = parse_number(sd0_, "--phid0");
    req.duration = parse_number(duration_, "--duration");
    req.h = parse_number(h_, "--h");
    req.forces = parse_numbers(forces_, "--forces");
    req.critical = critical_;
    if (!(req.duration >= 0.0)) throw UsageError("--duration: must be >= 0");
    if (!(req.h > 0.0)) throw UsageError("--h: must be > 0");
    const double steps = parse_number(steps_, "--steps");
    if (!(steps >= 1 && steps <= 1e7 && steps == std::floor(steps)))
      throw UsageError(fmt::format("--steps: a whole number in [1, 1e7], got {}", steps_));
    req.steps = static_cast<int>(steps);
    if (!(std::fabs(req.s0) <= max_angle))
      throw UsageError(fmt::format("--phi0: |{}| rad is beyond {:g} rad (an angle: the equilibrium search within pi of "
                                   "it needs its digits)",
                                   s0_, max_angle));
    if (req.forces.size() > max_forces)
      throw UsageError(fmt::format("--forces: {} forces, at most {}", req.forces.size(), max_forces));
    // every force keeps an Euler run and a dopri5 run of N + 1 samples (about 150 bytes a sample)
    if (const double samples = (steps + 1.0) * static_cast<double>(req.forces.size()); samples > max_samples)
      throw UsageError(fmt::format("--steps/--forces: {} steps x {} forces = {:.3g} samples, about {:.2g} GB of "
                                   "memory; at most {:g} samples (fewer --steps or --forces)",
                                   steps_, req.forces.size(), samples, samples * 150 / 1e9, max_samples));
    // each of the two critical-push searches runs about 40 Euler passes of N steps
    if (critical_ && steps > max_critical_steps)
      throw UsageError(fmt::format("--critical: {} steps would run about 40 Euler passes of {} steps each; at most "
                                   "{:g} steps with --critical",
                                   steps_, steps_, max_critical_steps));
    for (double f : req.forces)
      if (!(f >= 0.0)) throw UsageError(fmt::format("--forces: push magnitudes must be >= 0, got {}", f));
    if (!contact_.empty()) {
      req.contact = m.find_contact(contact_);
      if (req.contact < 0) throw UsageError(fmt::format("--contact: model {} has no contact '{}'", m.name(), contact_));
    }
    if (!out_dir_.empty()) {
      struct stat st {};
      if (::stat(out_dir_.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
        throw UsageError(fmt::format("--out-dir: '{}' is not an existing folder", out_dir_));
      req.out_dir = out_dir_;
    }
    return req;
  }

  static void print_text(const nlohmann::ordered_json& r) {
    std::cout << fmt::format("push on {} ({} from upright at {:.10g})\n", r["model"].get<std::string>(),
                             r["passive"].get<std::string>(), r["s_upright"].get<double>());
    if (r.contains("f_star"))
      std::cout << fmt::format("critical push f*: Euler (Algorithm 1) {:.9f} N, dopri5 {:.9f} N\n",
                               r["f_star"]["euler"].get<double>(), r["f_star"]["dopri5"].get<double>());
    for (const auto& f : r["forces"]) {
      std::cout << fmt::format("f = {:g} N: Euler {}, dopri5 {}", f["f"].get<double>(),
                               f["euler_crosses"].get<bool>() ? "crosses upright" : "falls back",
                               f["dopri5_crosses"].get<bool>() ? "crosses upright" : "falls back");
      for (const auto& e : f["euler_error"])
        std::cout << fmt::format("; t = {:g} s: eq. 2.24 bound {:.3g}, Euler angle error {:.3g} rad (max so far {:.3g}), "
                                 "state error max {:.3g}",
                                 e["t"].get<double>(), e["bound_eq_2_24"].get<double>(), e["angle_at_t"].get<double>(),
                                 e["measured_angle"].get<double>(), e["measured_state"].get<double>());
      std::cout << "\n";
    }
    if (r.contains("files"))
      for (const auto& f : r["files"]) std::cout << "wrote " << f.get<std::string>() << "\n";
  }

  CLI::App* app_ = nullptr;
  std::string model_, s0_, sd0_ = "0", duration_ = "0.5", forces_ = "8.7,8.8,8.9,8.95", h_ = "5e-4", steps_ = "10000",
                       contact_, out_dir_;
  std::vector<std::string> params_;
  bool critical_ = false, json_ = false;
};

}  // namespace

std::unique_ptr<Command> make_push_command(CLI::App& parent) { return std::make_unique<PushCommand>(parent); }

}  // namespace tripodyn::cli
