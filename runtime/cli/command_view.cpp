// tripodyn view MODEL TRAJECTORY.csv --out motion.html [--trajectory N] [--max-rows N] [--param NAME=VALUE]..
//
// Writes one self-contained HTML page that animates the model along the
// trajectory (viewer/viewer_page.hpp): every row's frame poses and foot
// positions are computed here, from the generated frame_transforms and
// contact_position, and stored in the page as JSON beside three.js. The
// CSV's columns named after coordinates are read (simulate, phase-portrait
// trajectories, torques three-leg); the other coordinates stay at the model's posture. The page
// is written to a temporary and renamed; bad input writes nothing, exit 2.

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "cli_common.hpp"
#include "model_registry.hpp"
#include "viewer/motion_csv.hpp"
#include "viewer/viewer_page.hpp"

namespace tripodyn::cli {

namespace {

class ViewCommand final : public Command {
 public:
  explicit ViewCommand(CLI::App& parent) {
    app_ = parent.add_subcommand("view", "Write a self-contained HTML page animating the model along a trajectory CSV");
    app_->footer(
        "The CSV's columns named after the model's coordinates are read (simulate and a phase-portrait\n"
        "trajectory write them all); the others stay at the model's posture. The page holds\n"
        "three.js (MIT licence) and every row's poses: open it in any browser, nothing is fetched.");
    app_->add_option("model", model_, "Model name (see tripodyn list)")->type_name("MODEL")->required();
    app_->add_option("csv", csv_, "Trajectory CSV (tripodyn simulate --out, phase-portrait ..._trajectories.csv)")
        ->type_name("FILE")
        ->required();
    app_->add_option("--trajectory", trajectory_, "With a 'trajectory' column: which one to show")
        ->type_name("N")
        ->capture_default_str();
    app_->add_option("--max-rows", max_rows_, "At most this many rows in the page (every k-th row kept, and the last)")
        ->type_name("N")
        ->capture_default_str();
    add_parameter_option(*app_, params_);
    app_->add_option("--out", out_, "Output HTML file")->type_name("FILE")->required();
  }
  CLI::App* app() const override { return app_; }

  int run() override {
    const Model& m = find_model(model_);
    const ParameterValues p = parse_parameters(m, params_);
    if (max_rows_ < 2) throw UsageError(fmt::format("--max-rows: at least 2, got {}", max_rows_));
    Motion motion = read_motion_csv(csv_, m, m.posture(), trajectory_);
    const std::size_t rows = motion.t.size();
    thin_motion(motion, static_cast<std::size_t>(max_rows_));
    if (options_only()) return exit_ok;
    const std::string page = viewer_page(m, p, motion, csv_);
    AtomicFile file(out_);
    file.write(page);
    file.commit();
    std::cout << fmt::format("wrote {} ({} rows", out_, motion.t.size());
    if (rows != motion.t.size()) std::cout << fmt::format(" of {}", rows);
    std::cout << fmt::format(", t {} .. {} s", motion.t.front(), motion.t.back());
    if (!motion.missing.empty()) std::cout << fmt::format("; held at the posture: {}", join(motion.missing));
    std::cout << ")\n";
    return exit_ok;
  }

 private:
  CLI::App* app_ = nullptr;
  std::string model_, csv_, out_;
  int trajectory_ = 0;
  long max_rows_ = 2000;
  std::vector<std::string> params_;
};

}  // namespace

std::unique_ptr<Command> make_view_command(CLI::App& parent) { return std::make_unique<ViewCommand>(parent); }

}  // namespace tripodyn::cli
