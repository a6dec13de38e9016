// tripodyn gait tripod15 [--prototype] [--param NAME=VALUE].. [--gait NAME=VALUE].. [--dt DT] [--out DIR]
//                        [--prefix NAME] [--travel L [--travel-direction RAD]]
//                        [--jacobian variational|differences] [--json]
//
// The periodic kick-and-swing gait (runtime tripodyn/gait/, docs/gait.md):
// the fixed point of the step's return map by Newton shooting, its Floquet
// multipliers, and the feasibility numbers along the orbit (normal forces,
// friction ratio, joint limits of models/prototype.urdf, torques against
// thesis Table 3.10's motors, energy per step, cost of transport). tripod15
// itself (baked), or tripod15_rt (the same robot with runtime masses and
// lengths) with --prototype (models/prototype.urdf's numbers) or --param.
// --travel L: the travelling gait instead, a period-3 orbit advancing L a
// step (gait/travelling_gait.hpp; its base step is travel_base_parameters(),
// which --gait changes). --jacobian: how Newton's Jacobian and the
// multipliers' DP are computed (the variational equations, the default, or
// central differences of the return map). --out writes the CSV of one step (the travelling
// gait's three) and three plots (gait_files.cpp). The
// last line of stdout is the JSON with --json (gait_report.hpp lists its
// fields). Exit 3 if no fixed point is found (the JSON says periodic false).

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "cli_common.hpp"
#include "gait_report.hpp"
#include "model_registry.hpp"

namespace tripodyn::cli {

namespace {

struct StepParameterName {
  const char* name;
  double gait::StepParameters::*member;
};
/// The step's parameters --gait sets (gait/kick_and_swing_step.hpp documents each).
constexpr StepParameterName step_parameter_names[] = {
    {"kp", &gait::StepParameters::kp},           {"kd", &gait::StepParameters::kd},
    {"kp_land", &gait::StepParameters::kp_land}, {"kd_land", &gait::StepParameters::kd_land},
    {"push", &gait::StepParameters::push},       {"push_time", &gait::StepParameters::push_time},
    {"pull", &gait::StepParameters::pull},       {"phi_land", &gait::StepParameters::phi_land},
    {"k_x", &gait::StepParameters::k_x},         {"k_z", &gait::StepParameters::k_z},
    {"kp_swing", &gait::StepParameters::kp_swing}, {"kd_swing", &gait::StepParameters::kd_swing},
    {"kick_start", &gait::StepParameters::kick_start},
};

/// NAME=VALUE items (repeated or comma-separated) as (name, value text) pairs.
std::vector<std::pair<std::string, std::string>> name_values(const std::vector<std::string>& items, const char* option) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const std::string& item : items)
    for (const std::string& one : parse_names(item, option)) {
      const auto eq = one.find('=');
      if (eq == std::string::npos || eq == 0)
        throw UsageError(fmt::format("{}: expected NAME=VALUE, got '{}'", option, one));
      out.emplace_back(one.substr(0, eq), one.substr(eq + 1));
    }
  return out;
}

class GaitCommand final : public Command {
 public:
  explicit GaitCommand(CLI::App& parent) {
    app_ = parent.add_subcommand("gait", "Periodic kick-and-swing gait: fixed point, Floquet multipliers, feasibility");
    app_->footer(
        "tripod15 as generated, or with --prototype / --param the same robot with runtime masses and lengths\n"
        "(tripod15_rt: M, m1, m2, m3, d1, d2, d3). --prototype: models/prototype.urdf (M = 3 kg, links 0.04/0.2/0.2 m).\n"
        "--gait sets the step: kp kd kp_land kd_land push push_time pull phi_land k_x k_z kp_swing kd_swing kick_start.\n"
        "--travel L: the travelling gait (a period-3 orbit, L m a step; its base step is the friction gait's).\n"
        "Example: tripodyn gait tripod15 --prototype --param M=1.5 --out gait --json");
    app_->add_option("model", model_, "Model name (tripod15)")->type_name("MODEL")->required();
    app_->add_flag("--prototype", prototype_, "The prototype's masses and lengths (models/prototype.urdf)");
    add_parameter_option(*app_, params_);
    app_->add_option("--gait", gait_, "Step parameter NAME=VALUE (repeatable)")->type_name("NAME=VALUE")->allow_extra_args(false);
    travel_opt_ = app_->add_option("--travel", travel_,
                                   "The travelling gait instead: a period-3 orbit advancing this much a step, m")
                      ->type_name("L");
    app_->add_option("--travel-direction", travel_direction_,
                     "Its direction in the first step's frame (kick leg C along +x), rad")
        ->type_name("RAD")
        ->needs(travel_opt_)
        ->capture_default_str();
    app_->add_option("--jacobian", jacobian_,
                     "Newton's Jacobian and the multipliers' DP: variational (equations) or differences (central)")
        ->type_name("variational|differences")
        ->capture_default_str();
    app_->add_option("--dt", dt_, "Output interval of the orbit's samples, s")->type_name("DT")->capture_default_str();
    app_->add_option("--out", out_, "Write PREFIX.csv and three PNG plots of one step into this folder")->type_name("DIR");
    app_->add_option("--prefix", prefix_, "File name prefix in --out")->type_name("NAME")->capture_default_str();
    app_->add_flag("--json", json_, "Print the results as JSON (last line of stdout)");
  }
  CLI::App* app() const override { return app_; }

  int run() override {
    const GaitRequest req = request();
    if (options_only()) return exit_ok;
    const GaitReport r = compute_gait_report(req);
    if (!r.found) throw RuntimeFailure(fmt::format("gait: no step from the last Newton iterate: {}", r.failure));
    std::cout << gait_summary(r);
    if (!out_.empty())
      for (const std::string& f : write_gait_files(r, out_, prefix_)) std::cout << "wrote " << f << "\n";
    if (json_) std::cout << gait_json(r).dump() << "\n";
    return r.periodic ? exit_ok : exit_runtime;
  }

 private:
  GaitRequest request() const {
    const Model& m = find_model(model_);  // an unknown name: the registry's message, exit 2
    if (m.name() != "tripod15")
      throw UsageError(fmt::format("gait: the kick-and-swing gait is tripod15's (three legs A, B, C on a floating "
                                   "platform); model {} is not tripod15",
                                   m.name()));
    GaitRequest req;
    req.step = travel_opt_->count() > 0 ? gait::travel_base_parameters() : gait::gait_parameters();
    if (travel_opt_->count() > 0) {
      const TravelArguments t = parse_travel(travel_, travel_direction_);
      req.travel = t.step_length;
      req.travel_direction = t.direction;
    }
    req.jacobian = parse_jacobian(jacobian_);
    req.dt = parse_number(dt_, "--dt");
    if (!(req.dt >= 1e-5 && req.dt <= 1e-2)) throw UsageError(fmt::format("--dt: in [1e-5, 1e-2] s, got {}", dt_));
    req.runtime_model = prototype_ || !params_.empty();
    if (prototype_) req.params = prototype_params();
    for (const auto& [name, text] : name_values(params_, "--param")) set_model_parameter(req.params, name, text);
    for (const auto& [name, text] : name_values(gait_, "--gait")) set_step_parameter(req.step, name, text);
    req.robot = robot_name(req);
    return req;
  }

  static void set_model_parameter(models::tripod15_rt::Params& p, const std::string& name, const std::string& text) {
    using R = models::tripod15_rt;
    for (std::size_t i = 0; i < R::param_names.size(); ++i) {
      if (name != R::param_names[i]) continue;
      const double v = parse_number(text, "--param " + name);
      if (!(v > 0.0 && v <= 1e3))
        throw UsageError(fmt::format("--param {}: a mass (kg) or a length (m) in (0, 1000], got {}", name, text));
      p.*R::param_members[i] = v;
      return;
    }
    std::vector<std::string> names(R::param_names.begin(), R::param_names.end());
    throw UsageError(fmt::format("--param {}: not a runtime parameter of the gait's model (tripod15 with runtime masses "
                                 "and lengths: {}; g, r and t are baked)",
                                 name, join(names)));
  }

  static void set_step_parameter(gait::StepParameters& s, const std::string& name, const std::string& text) {
    for (const auto& p : step_parameter_names) {
      if (name != p.name) continue;
      const double v = parse_number(text, "--gait " + name);
      if (name == "phi_land" && !(v > 0.0 && v < 0.5))
        throw UsageError(fmt::format("--gait phi_land: the touchdown tilt in (0, 0.5) rad, got {}", text));
      if (name != "push" && name != "pull" && name != "phi_land" && !(v >= 0.0 && v <= 1e6))
        throw UsageError(fmt::format("--gait {}: in [0, 1e6], got {}", name, text));
      if ((name == "push" || name == "pull") && !(std::fabs(v) <= 1e4))
        throw UsageError(fmt::format("--gait {}: |torque| <= 1e4 N m, got {}", name, text));
      s.*p.member = v;
      return;
    }
    std::vector<std::string> names;
    for (const auto& p : step_parameter_names) names.emplace_back(p.name);
    throw UsageError(fmt::format("--gait {}: not a step parameter (one of {})", name, join(names)));
  }

  std::string robot_name(const GaitRequest& req) const {
    if (!req.runtime_model) return "tripod15";
    const auto& p = req.params;
    return fmt::format("{} (M = {:g} kg, legs {:g}/{:g}/{:g} kg, links {:g}/{:g}/{:g} m)",
                       prototype_ ? "the prototype" : "tripod15", p.M, p.m1, p.m2, p.m3, p.d1, p.d2, p.d3);
  }

  CLI::App* app_ = nullptr;
  CLI::Option* travel_opt_ = nullptr;
  std::string model_, dt_ = "1e-3", out_, prefix_ = "gait", travel_, jacobian_ = "variational",
      travel_direction_ = fmt::format("{}", gait::travel_direction_least_side);
  std::vector<std::string> params_, gait_;
  bool prototype_ = false, json_ = false;
};

}  // namespace

std::unique_ptr<Command> make_gait_command(CLI::App& parent) { return std::make_unique<GaitCommand>(parent); }

}  // namespace tripodyn::cli
