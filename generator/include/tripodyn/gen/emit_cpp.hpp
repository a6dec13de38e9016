#pragma once
/// @file emit_cpp.hpp
/// DerivedModel -> the text of `<model>.hpp` and `<model>.cpp`
/// (docs/generated-code.md). Deterministic: the same model file gives the
/// same bytes on every run.

#include <map>
#include <string>

#include "tripodyn/gen/derive.hpp"
#include "tripodyn/gen/expression_graph.hpp"

namespace tripodyn::gen {

inline constexpr const char* kGeneratorVersion = "tripodyn-gen 0.1.0";

struct EmittedModel {
  std::string header_name, source_name;  ///< file names, no directory
  std::string header, source;
  /// With `templated`: `<model>_templated.hpp`, every function as a template
  /// over its number type (for tests and benchmarks; it includes the header).
  std::string templated_name, templated;
  std::map<std::string, OperationCount> counts;  ///< per function
};

/// When the source writes a function as a chain of parts: one of more than
/// `split_above` statements, in parts of at most a tenth of that (g++ -O3
/// takes time and memory superlinear in one function's length;
/// docs/build-time.md). No bundled model has a function that long.
struct SplitLimits {
  int split_above = 5000;
  int per_part() const { return split_above / 10 > 1 ? split_above / 10 : 1; }
};

/// `model_file_label` is how the header names the model file (a path relative
/// to the repository, never an absolute one, so that output is the same anywhere).
/// `progress` is told the time of the CSE and emission stages.
EmittedModel emit_cpp(const DerivedModel& model, const std::string& model_file_label, const Progress& progress = {},
                      bool templated = false, const SplitLimits& split = {});

}  // namespace tripodyn::gen
