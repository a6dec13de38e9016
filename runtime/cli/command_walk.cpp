// tripodyn walk tripod15 --steps N [--from-gait | --q0 .. [--qd0 ..]] [--perturb EPS [--perturb-direction D,..]]
//               [--feedback | --travel L [--travel-direction RAD]] [--dt DT] [--friction MU] [--min-height H] [--plot FILE.png] [--param ..].. --out FILE.csv
//               [--json]
//
// N kick-and-swing steps of tripod15 in the hybrid simulator (runtime
// gait/walk.hpp, docs/gait.md): the kick leg C, A, B, C, .. in turn (the
// gait's relabelling), the world frame kept. --from-gait --travel L starts on
// the travelling gait (gait/travelling_gait.hpp) and walks its three steps'
// parameters in turn. Writes FILE.csv (one row per
// output time: t, step, mode, q, q̇, q̈, τ and the feet's forces; walk_csv.hpp)
// and FILE_events.csv (one row per event with its state and impulses) next
// to it, both moved into place together (OutputSet) once complete, with the
// plot if asked for. A walk that stops (fall, slip, Zeno, a step that is not
// lift-off then touchdown of the kick foot) keeps its rows, says why on
// stderr and exits 3. This file reads and checks the options; walk_run.cpp
// runs the walk and writes it. The last line of stdout is the JSON with --json:
//   {"model", "steps", "steps_walked", "walked", "status", "reason", "t_end", "platform_start", "platform_end",
//    "distance_m", "rows", "events", "files", "start", ["perturbation"], ["section_deviation"], ["feedback"],
//    ["travel"]}

#include <fmt/format.h>
#include <sys/stat.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <limits>
#include <optional>

#include "cli_common.hpp"
#include "gait_report.hpp"
#include "model_registry.hpp"
#include "walk_run.hpp"

namespace tripodyn::cli {

namespace {

using W = WalkModel;

constexpr double max_walk_steps = 1e6;
/// A step of the gait lasts 0.45 s; the output bound assumes at most this.
constexpr double nominal_step_time = 0.5;
/// A walk row's longest length: 4 nq + 3 n_contacts numbers of at most 25 characters, and t, step, mode.
constexpr double walk_row_bytes = (4.0 * W::nq + 3.0 * W::n_contacts + 2.0) * 25.0 + 40.0;

/// The platform coordinates a perturbation can name, in the order of q̇'s first six.
constexpr std::array<const char*, 6> platform_rates{"x", "y", "z", "yaw", "pitch", "roll"};

class WalkCommand final : public Command {
 public:
  explicit WalkCommand(CLI::App& parent) {
    app_ = parent.add_subcommand("walk", "Walk N kick-and-swing steps in the hybrid simulator and write the run");
    app_->footer(
        "Rows: t,step,mode,<q>,qd_<q>,qdd_<q>,tau_<q>,F_<foot>_x/y/z at each step's start and every --dt after it\n"
        "(mode: the stance feet joined by '+'; a free foot's force is 0). FILE_events.csv: one row per event with its\n"
        "q, qd before and after and the impulses. --perturb EPS adds EPS times the largest |rate| of each named platform\n"
        "coordinate over the unperturbed first step to the start's rate (the legs' rates keep the feet at rest).\n"
        "Exit 3 (rows kept) if the walk stops: fall, slip, Zeno, a step that is not lift-off then touchdown.");
    app_->add_option("model", model_, "Model (tripod15)")->type_name("MODEL")->required();
    app_->add_option("--steps", steps_, "Steps to walk")->type_name("N")->required();
    from_gait_opt_ = app_->add_flag("--from-gait", from_gait_, "Start on the periodic gait's section state (Newton)");
    q0_opt_ = app_->add_option("--q0", q0_, "Start configuration, three feet on the ground (default: the stance posture)")
                  ->type_name("V1,V2,..");
    qd0_opt_ = app_->add_option("--qd0", qd0_, "Start velocities, feet at rest (default zeros)")->type_name("V1,V2,..");
    q0_opt_->excludes(from_gait_opt_);
    qd0_opt_->excludes(from_gait_opt_);
    app_->add_option("--perturb", perturb_, "Relative size of the start's velocity perturbation (0.05: 5 %)")
        ->type_name("EPS")
        ->capture_default_str();
    app_->add_option("--perturb-direction", direction_, "Platform rates perturbed: x,y,z,yaw,pitch,roll (a '-' turns one)")
        ->type_name("NAME,..")
        ->capture_default_str();
    app_->add_flag("--feedback", feedback_,
                   "Correct each step's kick, landing tilt and step length from the section state (needs --from-gait)");
    travel_opt_ = app_->add_option("--travel", travel_,
                                   "With --from-gait: the travelling gait advancing this much a step, m (a cycle of three "
                                   "steps, their parameters walked in turn)")
                      ->type_name("L");
    app_->add_option("--travel-direction", travel_direction_, "Its direction in the first step's frame, rad")
        ->type_name("RAD")
        ->needs(travel_opt_)
        ->capture_default_str();
    app_->add_option("--dt", dt_, "Output interval within a step, s")->type_name("DT")->capture_default_str();
    app_->add_option("--friction", friction_, "Friction coefficient mu ('inf': no slip check)")
        ->type_name("MU")
        ->capture_default_str();
    min_height_opt_ = app_->add_option("--min-height", min_height_,
                                       "A platform below this height is a fall, m (default: half the stance height, 0.3)")
                          ->type_name("H");
    app_->add_option("--plot", plot_, "Also draw the platform's path and tilt into this PNG (same folder as --out)")
        ->type_name("FILE.png");
    add_parameter_option(*app_, params_);
    app_->add_option("--out", out_, "Output CSV (the events go to <stem>_events.csv beside it)")
        ->type_name("FILE.csv")
        ->required();
    app_->add_flag("--json", json_, "Print a summary as JSON (last line of stdout)");
  }
  CLI::App* app() const override { return app_; }

  int run() override {
    const Model& m = find_model(model_);
    if (m.name() != "tripod15")
      throw UsageError(fmt::format("walk: the kick-and-swing gait is built for tripod15, not {}", m.name()));
    (void)parse_parameters(m, params_);  // tripod15 has none settable: any --param is an error that names them
    WalkRequest req = request(m);
    if (options_only()) return exit_ok;
    return run_walk(m, req);
  }

 private:
  WalkRequest request(const Model& m) const {
    WalkRequest r;
    r.from_gait = from_gait_;
    r.feedback = feedback_;
    r.json = json_;
    const double n = parse_number(steps_, "--steps");
    if (!(n >= 1.0 && n <= max_walk_steps && n == std::floor(n)))
      throw UsageError(fmt::format("--steps: must be a whole number in [1, {:g}], got {}", max_walk_steps, steps_));
    r.steps = static_cast<int>(n);
    r.options.dt = parse_number(dt_, "--dt");
    if (!(r.options.dt >= 1e-5 && r.options.dt <= 1.0))
      throw UsageError(fmt::format("--dt: the output interval must be in [1e-5, 1] s, got {}", dt_));
    if (const double bytes = r.steps * (nominal_step_time / r.options.dt + 2.0) * walk_row_bytes;
        bytes > walk_max_output_bytes)
      throw UsageError(fmt::format("--steps/--dt: {} steps of about {} s at {} s would write up to {:.3g} GB (the limit is "
                                   "{:.3g} GB); use a larger --dt or fewer steps",
                                   r.steps, nominal_step_time, dt_, bytes / 1e9, walk_max_output_bytes / 1e9));
    r.options.friction = friction_ == "inf" ? std::numeric_limits<double>::infinity() : parse_number(friction_, "--friction");
    if (!(r.options.friction >= 0.0)) throw UsageError(fmt::format("--friction: must be >= 0 or 'inf', got {}", friction_));
    if (min_height_opt_->count() > 0) {
      r.options.min_height = parse_number(min_height_, "--min-height");
      if (!(r.options.min_height > 0.0 && r.options.min_height < 1.5))
        throw UsageError(fmt::format("--min-height: must be in (0, 1.5) m, got {}", min_height_));
    }
    if (q0_opt_->count() > 0) r.q0 = m.parse_coordinates(q0_, "--q0");
    if (qd0_opt_->count() > 0) {
      if (!r.q0) throw UsageError("--qd0: give --q0 with it (the default start is at rest)");
      r.qd0 = m.parse_coordinates(qd0_, "--qd0");
    }
    if (feedback_ && !from_gait_)
      throw UsageError("--feedback: needs --from-gait (the correction is about the gait's fixed point)");
    if (travel_opt_->count() > 0) {
      if (!from_gait_) throw UsageError("--travel: needs --from-gait (the walk starts on the travelling gait's orbit)");
      if (feedback_)
        throw UsageError("--travel: not with --feedback (the correction is designed about a period-1 gait; the "
                         "travelling gait is stable open-loop)");
      const TravelArguments t = parse_travel(travel_, travel_direction_);
      r.travel = t.step_length;
      r.travel_direction = t.direction;
    }
    r.perturb = parse_number(perturb_, "--perturb");
    if (!(std::abs(r.perturb) <= 1.0))
      throw UsageError(fmt::format("--perturb: the relative size must be in [-1, 1], got {}", perturb_));
    for (const std::string& name : parse_names(direction_, "--perturb-direction")) {
      const bool minus = name.front() == '-';
      const std::string base = minus ? name.substr(1) : name;
      const auto it = std::find(platform_rates.begin(), platform_rates.end(), base);
      if (it == platform_rates.end())
        throw UsageError(fmt::format("--perturb-direction: unknown '{}' (expected some of x, y, z, yaw, pitch, roll, each "
                                     "with an optional '-')",
                                     name));
      const auto i = static_cast<std::size_t>(it - platform_rates.begin());
      if (r.direction[i] != 0.0) throw UsageError(fmt::format("--perturb-direction: '{}' is named twice", base));
      r.direction[i] = minus ? -1.0 : 1.0;
    }
    split_output(r);
    return r;
  }

  /// --out's folder and the names of the events table and the plot in it.
  void split_output(WalkRequest& r) const {
    const auto slash = out_.rfind('/');
    r.dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : out_.substr(0, slash));
    r.csv = slash == std::string::npos ? out_ : out_.substr(slash + 1);
    if (r.csv.empty() || r.csv == "." || r.csv == "..") throw UsageError(fmt::format("--out: '{}' names no file", out_));
    const auto dot = r.csv.rfind('.');
    const std::string stem = dot == std::string::npos || dot == 0 ? r.csv : r.csv.substr(0, dot);
    r.events = stem + "_events.csv";
    struct stat st {};
    if (::stat(r.dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
      throw UsageError(fmt::format("--out: the folder '{}' does not exist", r.dir));
    if (!plot_.empty()) {
      const auto ps = plot_.rfind('/');
      const std::string pdir = ps == std::string::npos ? "." : (ps == 0 ? "/" : plot_.substr(0, ps));
      r.png = ps == std::string::npos ? plot_ : plot_.substr(ps + 1);
      if (pdir != r.dir) throw UsageError(fmt::format("--plot: '{}' must be in --out's folder '{}'", plot_, r.dir));
      if (r.png.size() < 5 || r.png.substr(r.png.size() - 4) != ".png")
        throw UsageError(fmt::format("--plot: '{}' must name a .png file", plot_));
    }
    if (r.events == r.csv || r.png == r.csv || r.png == r.events)
      throw UsageError(fmt::format("--out/--plot: the walk, its events and the plot need three different names"));
  }

  CLI::App* app_ = nullptr;
  CLI::Option *from_gait_opt_ = nullptr, *q0_opt_ = nullptr, *qd0_opt_ = nullptr, *min_height_opt_ = nullptr;
  CLI::Option* travel_opt_ = nullptr;
  std::string model_, steps_, q0_, qd0_, out_, plot_, travel_;
  std::string travel_direction_ = fmt::format("{}", gait::travel_direction_least_side);
  std::string perturb_ = "0", direction_ = "pitch", dt_ = "0.005", friction_ = "inf", min_height_;
  bool from_gait_ = false, feedback_ = false, json_ = false;
  std::vector<std::string> params_;
};

}  // namespace

std::unique_ptr<Command> make_walk_command(CLI::App& parent) { return std::make_unique<WalkCommand>(parent); }

}  // namespace tripodyn::cli
