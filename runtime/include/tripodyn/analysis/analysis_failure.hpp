#pragma once
/// @file analysis/analysis_failure.hpp
/// The one exception of the analysis layer for a result it cannot give.

#include <stdexcept>

namespace tripodyn::analysis {

/// An analysis that could not produce its result (a search without a
/// bracket, an integration that stopped early): a runtime failure of the
/// inputs' physics, not a bug.
class AnalysisFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace tripodyn::analysis
