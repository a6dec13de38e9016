#pragma once
/// @file register_schedule.hpp
/// The order in which an emitted function's statements are written.
///
/// The emitted code is one long straight-line block, and g++ allocates its
/// registers in the order the statements are written (its pre-allocation
/// scheduler is off on x86, and turning it on spills more). Written in the
/// order the expression graph is walked (depth-first, output by output) with
/// the outputs stored at the end, tripod15's mass matrix kept up to 94
/// temporaries alive at once and spent 424 of its 1 531 instructions on the
/// stack. This ordering is a greedy list schedule that keeps few values
/// alive: among the statements whose operands are all computed, it writes
/// next the one that adds the fewest live values (its own value, minus the
/// operands it uses for the last time); ties go to the earlier statement of
/// the depth-first order, so the result is deterministic. Only the order of
/// independent statements changes, never an operation, so every output
/// keeps its bits.

#include <vector>

namespace tripodyn::gen {

/// One statement of straight-line code: the statements whose values it reads
/// (indices into the same list, each earlier than it) and whether it
/// defines a value of its own (an output assignment does not).
struct ScheduledStatement {
  std::vector<int> operands;
  bool defines_value = true;
};

/// A permutation of 0..n-1 (n = statements.size()): every statement after its
/// operands, chosen to keep the number of live values low (see the file comment).
std::vector<int> register_pressure_order(const std::vector<ScheduledStatement>& statements);

}  // namespace tripodyn::gen
