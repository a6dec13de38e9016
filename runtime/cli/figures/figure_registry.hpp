#pragma once
/// @file figure_registry.hpp
/// The figures `tripodyn reproduce` regenerates. A figure is one registered
/// entry: a function in its own file under runtime/cli/figures/ that writes
/// its CSV and PNG into the output folder and returns the numbers it found.
/// Registration is static, so adding a figure is adding a file:
///
///     // runtime/cli/figures/fig_4_01_cop_distance.cpp
///     namespace tripodyn::cli::figures {
///     namespace {
///     FigureOutput make(const FigureContext& ctx) { ...; return out; }
///     }  // namespace
///     TRIPODYN_FIGURE(fig_4_01, {"4.1", "distance from the back foot to the CoP", make});
///     }  // namespace tripodyn::cli::figures
///
/// Every figure file is compiled into the tripodyn executable (a glob in
/// runtime/cli/CMakeLists.txt), which keeps the registrars from being dropped.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <string_view>
#include <vector>

#include "tripodyn/viewer/page.hpp"

namespace tripodyn::cli::figures {

/// Where a figure writes.
struct FigureContext {
  std::string out_dir;  ///< existing folder, no trailing slash
  /// out_dir/name.
  std::string path(std::string_view name) const;
};

/// The rows of a viewer page reproduce writes (every k-th and the last, as `tripodyn view --max-rows`): a few MB a
/// page; `tripodyn view --max-rows` makes a finer one from a figure's CSV.
inline constexpr std::size_t page_rows = 500;

/// A viewer page a figure computes itself: reproduce writes page_html(scene(), title) to `html`.
struct MotionPage {
  std::string html;
  std::string title;
  std::function<viewer::Scene()> scene;
};

/// What a figure produced.
struct FigureOutput {
  std::vector<std::string> files;  ///< paths written, CSV first
  std::string summary;             ///< one line: the figure's key numbers
  nlohmann::ordered_json numbers = nlohmann::ordered_json::object();  ///< the same, machine-readable
  /// The motions among `files`, (model, CSV): reproduce writes a viewer page beside each (<CSV stem>.html, `tripodyn view`;
  /// a phase portrait's trajectories: the first).
  std::vector<std::pair<std::string, std::string>> motions = {};
  /// Viewer pages of motions that a CSV does not hold as a model's coordinates (figures/motion_page.hpp).
  std::vector<MotionPage> pages = {};
};

struct Figure {
  std::string id;       ///< thesis figure number, "4.9"; variants "4.9b"
  std::string caption;  ///< what it shows
  std::function<FigureOutput(const FigureContext&)> make;
};

/// The trajectories of a phase portrait among o.files (<prefix>_trajectories.csv, every coordinate) as a motion of
/// `model`: its page shows the first trajectory (`tripodyn view --trajectory N` the others).
void add_portrait_motion(FigureOutput& o, const std::string& model);

/// Adds a figure; returns true (for static registration).
bool register_figure(Figure f);

/// Every registered figure, in thesis order (3.12 < 4.1 < 4.9 < 4.10).
std::vector<const Figure*> registered_figures();

}  // namespace tripodyn::cli::figures

#define TRIPODYN_FIGURE_CONCAT2(a, b) a##b
#define TRIPODYN_FIGURE_CONCAT(a, b) TRIPODYN_FIGURE_CONCAT2(a, b)
/// Registers a figure at static-initialisation time: TRIPODYN_FIGURE(unique_name, Figure{...}).
#define TRIPODYN_FIGURE(name, ...)                                                \
  [[maybe_unused]] static const bool TRIPODYN_FIGURE_CONCAT(registered_, name) = \
      ::tripodyn::cli::figures::register_figure(::tripodyn::cli::figures::Figure __VA_ARGS__)
