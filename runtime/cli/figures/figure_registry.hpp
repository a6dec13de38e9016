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

namespace tripodyn::cli::figures {

/// Where a figure writes.
struct FigureContext {
  std::string out_dir;  ///< existing folder, no trailing slash
  /// out_dir/name.
  std::string path(std::string_view name) const;
};

/// What a figure produced.
struct FigureOutput {
  std::vector<std::string> files;  ///< paths written, CSV first
  std::string summary;             ///< one line: the figure's key numbers
  nlohmann::ordered_json numbers = nlohmann::ordered_json::object();  ///< the same, machine-readable
  /// The motions among `files`, (model, CSV): reproduce writes a viewer page beside each (<CSV stem>.html, `tripodyn view`).
  std::vector<std::pair<std::string, std::string>> motions = {};
};

struct Figure {
  std::string id;       ///< thesis figure number, "4.9"; variants "4.9b"
  std::string caption;  ///< what it shows
  std::function<FigureOutput(const FigureContext&)> make;
};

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
