// Packs of an expression graph for legs in lanes (see lane_plan.hpp).

#include "tripodyn/gen/lane_plan.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>

namespace tripodyn::gen {

namespace {
using Op = ExpressionGraph::Op;

/// Vectors have + - * / but no calls, square roots or fractional powers.
bool vector_operation(const ExpressionGraph& g, int id) {
  const auto& n = g.node(id);
  const auto integer_power = [](double p) { return std::floor(p) == p && std::fabs(p) < 64; };
  if (n.op == Op::Call) return false;
  if (n.op == Op::Pow) return integer_power(n.value);
  if (n.op == Op::Mul)
    for (int a : n.args)
      if (g.node(a).op == Op::Pow && !integer_power(g.node(a).value)) return false;
  return true;
}
}  // namespace

LanePlan plan_lanes(const ExpressionGraph& g, int lanes) {
  LanePlan plan;
  const std::size_t n = g.size();
  if (lanes < 2 || lanes > 4) return plan;
  // the leg inputs by (role, lane)
  std::map<std::pair<std::string, int>, int> input_of;
  for (std::size_t i = 0; i < n; ++i)
    if (g.node(static_cast<int>(i)).op == Op::Input && g.node(static_cast<int>(i)).lane >= 0)
      input_of[{g.node(static_cast<int>(i)).role, g.node(static_cast<int>(i)).lane}] = static_cast<int>(i);
  // shift(node): the same node one leg on; operands come before the nodes
  // that use them, so one pass in id order sees every operand's shift first
  std::vector<int> shift(n, -1);
  std::vector<unsigned> legs(n, 0);  // bit l: depends on leg l's inputs
  for (std::size_t i = 0; i < n; ++i) {
    const auto& node = g.node(static_cast<int>(i));
    if (node.op == Op::Input && node.lane >= 0) {
      legs[i] = 1u << node.lane;
      auto it = input_of.find({node.role, (node.lane + 1) % lanes});
      shift[i] = it == input_of.end() ? -1 : it->second;
      continue;
    }
    ExpressionGraph::Node shifted = node;
    bool complete = true;
    for (std::size_t k = 0; k < node.args.size(); ++k) {
      const auto a = static_cast<std::size_t>(node.args[k]);
      legs[i] |= legs[a];
      complete = complete && shift[a] >= 0;
      shifted.args[k] = shift[a];
    }
    if (legs[i] == 0) {
      shift[i] = static_cast<int>(i);
    } else if (complete) {
      shift[i] = g.find(std::move(shifted));
    }
  }
  plan.rep.assign(n, -1);
  plan.lane.assign(n, -1);
  plan.members.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (legs[i] != 1u) continue;  // packs start at a node of leg 0 alone
    std::vector<int> members{static_cast<int>(i)};
    for (int l = 1; l < lanes && members.back() >= 0; ++l) members.push_back(shift[static_cast<std::size_t>(members.back())]);
    if (members.back() < 0 || shift[static_cast<std::size_t>(members.back())] != static_cast<int>(i)) continue;
    bool distinct_legs = true;
    for (int l = 0; l < lanes; ++l) distinct_legs = distinct_legs && legs[static_cast<std::size_t>(members[static_cast<std::size_t>(l)])] == (1u << l);
    if (!distinct_legs) continue;
    if (!g.parameter_only(static_cast<int>(i)) && !vector_operation(g, static_cast<int>(i))) return LanePlan{};
    for (int l = 0; l < lanes; ++l) {
      plan.rep[static_cast<std::size_t>(members[static_cast<std::size_t>(l)])] = static_cast<int>(i);
      plan.lane[static_cast<std::size_t>(members[static_cast<std::size_t>(l)])] = l;
    }
    plan.members[i] = std::move(members);
  }
  plan.lanes = lanes;
  plan.width = lanes <= 2 ? 2 : 4;
  plan.type = fmt::format("tripodyn_lanes{}", plan.width);
  return plan;
}

std::string lane_type_definition(const LanePlan& plan) {
  return fmt::format(R"(// The legs' lanes: {0} doubles, one leg each. GCC and Clang compute it as one
// vector (two SSE2 or one AVX2 register); elsewhere a struct does the same
// arithmetic lane by lane, in the same order.
#if defined(__GNUC__)
typedef double {1} __attribute__((vector_size({2})));
/// The lanes into p[0 .. {0}), one store.
inline void tripodyn_store_lanes(double* p, const {1}& v) {{ __builtin_memcpy(p, &v, sizeof v); }}
#else
struct {1} {{
  double v[{0}];
  double operator[](int i) const {{ return v[i]; }}
}};
#define TRIPODYN_LANES_OP(op) \
  inline {1} operator op({1} a, {1} b) {{ \
    for (int i = 0; i < {0}; ++i) a.v[i] = a.v[i] op b.v[i]; \
    return a; \
  }} \
  inline {1} operator op({1} a, double b) {{ \
    for (int i = 0; i < {0}; ++i) a.v[i] = a.v[i] op b; \
    return a; \
  }} \
  inline {1} operator op(double a, {1} b) {{ \
    for (int i = 0; i < {0}; ++i) b.v[i] = a op b.v[i]; \
    return b; \
  }}
TRIPODYN_LANES_OP(+)
TRIPODYN_LANES_OP(-)
TRIPODYN_LANES_OP(*)
TRIPODYN_LANES_OP(/)
#undef TRIPODYN_LANES_OP
inline {1} operator-({1} a) {{
  for (int i = 0; i < {0}; ++i) a.v[i] = -a.v[i];
  return a;
}}
inline void tripodyn_store_lanes(double* p, const {1}& v) {{
  for (int i = 0; i < {0}; ++i) p[i] = v.v[i];
}}
#endif
)",
                     plan.width, plan.type, plan.width * 8);
}

}  // namespace tripodyn::gen
