// A `tripodyn` built without the gait's runs (-DTRIPODYN_CLI_GAIT_RUNS=OFF:
// the sanitized build, whose tests and fuzzers run none of them): `gait` and
// `walk` read and check their options as in the full program, then stop here
// with exit 2 instead of searching or walking (`reproduce`'s gait figures
// fail with the same message), and neither gait_search.cpp, walk_run.cpp
// nor the gait's libraries are compiled.

#include "cli_common.hpp"
#include "gait_report.hpp"
#include "walk_run.hpp"

namespace tripodyn::cli {

namespace {

/// The message follows "tripodyn gait: error: " (or walk's): the command is named there.
[[noreturn]] void no_gait_runs() {
  throw UsageError(
      "this tripodyn was built without the gait's runs (TRIPODYN_CLI_GAIT_RUNS=OFF); build with "
      "-DTRIPODYN_CLI_GAIT_RUNS=ON");
}

}  // namespace

GaitReport compute_gait_report(const GaitRequest&) { no_gait_runs(); }

int run_walk(const Model&, WalkRequest&) { no_gait_runs(); }

}  // namespace tripodyn::cli
