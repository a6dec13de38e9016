#pragma once
/// @file diagnostics.hpp
/// Errors as values: every stage returns its result or a list of
/// diagnostics printed as `file:line:column: message` by the outer layer.

#include <string>
#include <vector>

namespace tripodyn::gen {

struct Diagnostic {
  std::string file;
  int line = 0;
  int column = 0;
  std::string message;
  bool warning = false;  ///< a warning: the input is used as it is
  /// `file:line:column: error: message` or `... warning: ...` (GCC style, so editors can jump to it)
  std::string format() const;
};

using Diagnostics = std::vector<Diagnostic>;

}  // namespace tripodyn::gen
