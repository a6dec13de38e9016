#pragma once
// A long emitted function as a chain of parts (split_function.cpp).
// Internal to the generator (not installed).

#include <sstream>
#include <string>
#include <vector>

#include "emit_plan.hpp"

namespace tripodyn::gen::detail {

/// Writes the plain-double function `f` (its definition's parameters
/// `params`, as parameters_used_by gives them) as parts of at most
/// `limits.per_part()` statements, each its own function, and the function
/// itself as their calls, when it has more than `limits.split_above`
/// statements and no vector of lanes; returns false, writing nothing,
/// otherwise. Every statement is the same, in the same order: the bits of
/// every output are those of the function in one piece.
bool write_split_function(std::ostringstream& out, const std::string& scope, const FunctionSpec& f,
                          const std::vector<std::string>& params, const ExpressionGraph::Emitted& code, const SplitLimits& limits);

}  // namespace tripodyn::gen::detail
