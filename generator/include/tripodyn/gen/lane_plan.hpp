#pragma once
/// @file lane_plan.hpp
/// Which nodes of an expression graph are computed as vectors, one leg a lane
/// (leg_lanes.hpp, docs/legs-as-lanes.md). The inputs of leg l carry lane l
/// and a role that is the same in every leg; shifting every input to the next
/// leg (leg A's q7 -> leg B's q10 -> leg C's q13 -> q7) maps a node of one leg
/// to the same node of the next. A node of leg 0 whose shifts are all in the
/// graph is packed: the vector {n, shift(n), shift^2(n), ...} is computed
/// with n's operations once. Nodes of no leg, or of several (the base's rows,
/// which add the legs' contributions), stay doubles and read a packed node's
/// value as one lane of its vector.

#include <string>
#include <vector>

#include "tripodyn/gen/expression_graph.hpp"

namespace tripodyn::gen {

struct LanePlan {
  int lanes = 0;      ///< legs; 0: nothing packed
  int width = 0;      ///< doubles per vector (2 or 4; an unused lane repeats lane 0)
  std::string type;   ///< the vector type's name in the emitted code
  std::vector<int> rep;   ///< node -> the leg-0 node of its pack, or -1
  std::vector<int> lane;  ///< node -> its lane in that pack
  std::vector<std::vector<int>> members;  ///< leg-0 node -> the pack's node per lane (empty for others)

  /// The pack's leg-0 node, or -1 for a node computed as a double.
  int pack_of(int id) const { return id < static_cast<int>(rep.size()) ? rep[static_cast<std::size_t>(id)] : -1; }
  bool is_vector(int id) const { return pack_of(id) == id; }
};

/// The packs of `graph` for `lanes` legs (every node added so far). Nothing is
/// packed (lanes = 0) when a packed node would need an operation vectors do
/// not have (a function call, a square root).
LanePlan plan_lanes(const ExpressionGraph& graph, int lanes);

/// The emitted definition of the vector type `plan.type`: GCC's vector
/// extension where the compiler has it, else a small struct with the same
/// operators.
std::string lane_type_definition(const LanePlan& plan);

}  // namespace tripodyn::gen
