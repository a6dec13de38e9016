#pragma once
/// @file analysis_requests.hpp
/// What `tripodyn push` and `tripodyn phase-portrait` (and the figures of
/// `reproduce`) ask a model for: the requests the Model interface's push()
/// and phase_portrait() take (model_registry.hpp), run by push_report.hpp
/// and phase_report.hpp.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "tripodyn/analysis/phase_study_request.hpp"

namespace tripodyn::cli {

using analysis::ConstraintKind;

struct PushRequest {
  std::vector<double> frozen;  ///< values of the actuated coordinates (model order, passive skipped)
  double s0 = 0.0, sd0 = 0.0, duration = 0.5, h = 5e-4;
  int steps = 10000;
  int contact = 0;
  std::vector<double> forces{8.7, 8.8, 8.9, 8.95};
  bool critical = false;
  std::optional<std::string> out_dir;  ///< CSV + PNG there if set
  std::string prefix = "push";         ///< file names: <prefix>_trajectories.csv, ...
  bool plot_angle = true, plot_phase = true;  ///< Fig. 4.9 (φ1(t)) and Fig. 4.10 (phase portrait)
};

/// What to compute (the study's request) and what to write.
struct PhaseRequest : analysis::PhaseStudyRequest {
  std::vector<std::array<double, 2>> marks;  ///< states drawn as 'start' points on the portrait
  std::optional<std::string> out_dir;
  std::string prefix;  ///< file names (default <model>_phase)
  std::string title;   ///< plot title (default: says what the constraint is)
};

}  // namespace tripodyn::cli
