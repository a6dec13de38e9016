#pragma once
/// @file header_comment.hpp
/// Parses the comment block that starts every generated header (format:
/// generator/src/emit_cpp.cpp; documented in docs/generated-code.md): the
/// model description, the coordinates' and contacts' documentation, and every
/// parameter of the model file with its value and whether it is `runtime`
/// (a field of Params) or `baked` (folded into the code). It is the only
/// place where a generated model names its baked parameters.

#include <string>
#include <string_view>
#include <vector>

#include "model_registry.hpp"

namespace tripodyn::cli {

struct HeaderInfo {
  std::string description;
  std::vector<NamedItem> coordinates;
  std::vector<ParameterInfo> parameters;  ///< runtime and baked, in the model file's order
  std::vector<NamedItem> contacts;
};

HeaderInfo parse_header_comment(std::string_view text);

}  // namespace tripodyn::cli
