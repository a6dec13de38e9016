#pragma once
/// @file model_parser.hpp
/// Model file (YAML, docs/model-format.md) -> ModelSpec. Every mistake is
/// reported with its place in the file; nothing is thrown.

#include <optional>
#include <string>
#include <vector>

#include "tripodyn/gen/diagnostics.hpp"
#include "tripodyn/gen/model_spec.hpp"

namespace tripodyn::gen {

struct ParseResult {
  std::optional<ModelSpec> model;  ///< set if and only if diagnostics is empty
  Diagnostics diagnostics;
};

/// Parses and validates a model file. `display_name` is the name used in
/// diagnostics and in the generated header (defaults to `path`).
/// `overrides` replace the values of parameters (runtime or baked) as if
/// the file said them; an unknown name or a bad value is a diagnostic.
ParseResult parse_model_file(const std::string& path, const std::string& display_name = "",
                             const std::vector<ParameterOverride>& overrides = {});

/// The same from text already in memory (tests, tools).
ParseResult parse_model_text(const std::string& text, const std::string& display_name,
                             const std::vector<ParameterOverride>& overrides = {});

}  // namespace tripodyn::gen
