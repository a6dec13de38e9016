#pragma once
/// @file walk_run.hpp
/// What `tripodyn walk` runs once its options are read and checked
/// (command_walk.cpp): the start (the gait's section state, --q0/--qd0 or the
/// stance posture; perturbed), the walk in the hybrid simulator, its two
/// tables (walk_csv.hpp), the plot and the JSON (walk_run.cpp).

#include <array>
#include <optional>
#include <string>

#include "model_registry.hpp"
#include "tripod15_gait.hpp"

namespace tripodyn::cli {

using WalkModel = models::tripod15;

/// The walk's two tables together stop the run beyond this many bytes.
inline constexpr double walk_max_output_bytes = 1024.0 * 1024.0 * 1024.0;  // 1 GiB

/// A walk, its options checked.
struct WalkRequest {
  int steps = 0;
  gait::WalkOptions<WalkModel> options{};
  std::optional<Vector<WalkModel>> q0, qd0;
  double perturb = 0.0;
  double travel = 0.0, travel_direction = 0.0;  ///< --travel (0: the period-1 gait)
  std::array<double, 6> direction{};  ///< sign per platform rate (0: not perturbed)
  std::string dir, csv, events, png;  ///< the output folder and file names in it
  bool from_gait = false;             ///< --from-gait
  bool feedback = false;              ///< --feedback
  bool json = false;                  ///< --json
};

/// Walks and writes the tables (and the plot), prints the summary (and the JSON); the command's exit code.
int run_walk(const Model& m, WalkRequest& req);

}  // namespace tripodyn::cli
