#pragma once
/// @file expression_graph.hpp
/// The generator's own expression DAG: the program's GiNaC expressions with
/// every temporary inlined, hash-consed (common-subexpression elimination:
/// one node per distinct subexpression), constants folded, and a canonical
/// operand order of its own. GiNaC orders the terms of sums and products by
/// hash and memory address, which change from run to run; nothing of that
/// order reaches the emitted code: emission walks this graph in an order
/// fixed by structural hashes.

#include <ginac/ginac.h>

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "tripodyn/gen/program.hpp"

namespace tripodyn::gen {

struct OperationCount {
  long adds = 0, muls = 0, divs = 0, trig = 0, sqrts = 0, other = 0;
  long flops() const { return adds + muls + divs; }
  OperationCount& operator+=(const OperationCount& o);
  std::string summary() const;  ///< "123 add, 45 mul, 0 div, 0 sin/cos, 0 sqrt"
};

/// What an input symbol of the graph stands for.
enum class InputKind : std::uint8_t {
  State,             ///< q, qd, qdd, sin/cos of q: changes every call
  RuntimeParameter,  ///< a field of Params: changes when the user sets it
  BakedParameter,    ///< a constexpr of the model: fixed at generation time
  BakedLiteral,      ///< a number written as its text, never folded (a leg's mount sine, leg_lanes.hpp)
};

struct GraphInput {
  GraphInput(std::string text_ = {}, InputKind kind_ = InputKind::State, std::string role_ = {}, int lane_ = -1)
      : text(std::move(text_)), kind(kind_), role(std::move(role_)), lane(lane_) {}
  std::string text;  ///< State: its C++ spelling ("q[0]", "t.s[3]"); parameters: the name
  InputKind kind = InputKind::State;
  /// Legs in lanes (leg_lanes.hpp): the input's lane (its leg) and its role in
  /// the leg, the same for every lane ("q[0]" of the leg). The role, not the
  /// text, enters the structural hash, so that the legs' expressions sort
  /// their operands alike. lane -1: not a leg's input.
  std::string role;
  int lane = -1;
};

class ConstantPool;

class ExpressionGraph {
 public:
  enum class Op : std::uint8_t { Constant, Input, Add, Mul, Pow, Call };
  /// Dependency bits of a node: on the state, on runtime parameters, on baked ones.
  static constexpr std::uint8_t kState = 1, kRuntime = 2, kBaked = 4;
  struct Node {
    Op op = Op::Constant;
    double value = 0;       ///< Constant; Pow: the exponent
    std::string text;       ///< Input: its text; Call: function name
    InputKind input = InputKind::State;
    std::vector<int> args;  ///< canonical order
    std::uint64_t hash = 0;
    std::uint8_t deps = 0;
    std::string role;  ///< Input: see GraphInput
    int lane = -1;     ///< Input: see GraphInput
  };

  ExpressionGraph(const Program& program, std::map<GiNaC::ex, GraphInput, GiNaC::ex_is_less> inputs);

  /// The node of an expression (temporaries of the program are inlined).
  int add(const GiNaC::ex& e);

  const Node& node(int id) const { return nodes_[static_cast<std::size_t>(id)]; }
  std::size_t size() const { return nodes_.size(); }
  /// Depends on parameters and numbers only (not a bare number): hoisted out of the per-call code.
  bool parameter_only(int id) const {
    const Node& n = node(id);
    return n.op != Op::Constant && !(n.deps & kState);
  }

  /// The node with this operation and these operands (in any order), or -1.
  int find(Node n) const;

  /// Value of a parameter-only node, given the parameters' values by name
  /// (the default of a Constants field).
  double evaluate(int id, const std::map<std::string, double>& parameters) const;

  /// How emit() spells what it writes.
  struct EmitContext {
    /// Per-call code: every parameter-only term becomes a reference into the
    /// pool. Null: the code that computes the constants (parameters spelled
    /// `p.name` and `baked::name`).
    ConstantPool* pool = nullptr;
    std::string temp_prefix = "x";           ///< names of the CSE temporaries
    std::string temp_decl = "const double ";  ///< their declaration
    /// Tree-node group -> one-line comment written before its first temporary.
    const std::map<std::string, std::string>* group_comments = nullptr;
    /// A comment for each output ("D(7,7)"), parallel to the outputs; empty: none.
    const std::vector<std::string>* output_comments = nullptr;
    /// Legs in lanes (lane_plan.hpp): the packed nodes are computed as vectors
    /// of the lanes; null: every node is a double.
    const struct LanePlan* lanes = nullptr;
    /// >= 0 (with lanes): the outputs from this index on come in groups of
    /// the lanes' width, lane r of a group the same entry of leg r; a group
    /// whose values are one vector's lanes is written as that vector, by
    /// tripodyn_store_lanes(target, vector) (FunctionSpec::lane_groups_from).
    int lane_groups_from = -1;
    /// The type of a vector of the lanes; empty: LanePlan::type.
    std::string vector_type = {};
    /// Non-empty: an output whose value is a double (a number or a
    /// parameter-only term) is written through it ("as_number<T>(0.0)"),
    /// for code on another number type.
    std::string from_double = {};
    /// The temporaries named after what they are (ConstantPool's names after
    /// temp_prefix), not numbered: the baked terms' code, whose temporaries
    /// are constants of the source file.
    bool terms_named = false;
  };
  /// The program label of a node (the first temporary that produced it), or nullptr.
  const Program::Label* label(int id) const {
    auto it = labels_.find(id);
    return it == labels_.end() ? nullptr : &it->second.second;
  }
  /// Straight-line C++ for `outputs` (target text -> node): `const double xN = ...;`
  /// for every shared or long subexpression and the assignments, in an order
  /// that keeps few values alive (register_schedule.hpp).
  struct Emitted {
    std::vector<std::string> lines;
    OperationCount count;  ///< an operation on a vector of lanes counts once
    int vector_statements = 0;  ///< temporaries that hold lanes
  };
  Emitted emit(const std::vector<std::pair<std::string, int>>& outputs, const EmitContext& ctx) const;

 private:
  class Writer;  ///< emit()'s walk (src/emit/graph_writer.cpp)
  const Program& program_;
  std::map<GiNaC::ex, GraphInput, GiNaC::ex_is_less> inputs_;
  std::vector<Node> nodes_;
  std::unordered_map<std::string, int> interned_;
  std::map<GiNaC::ex, int, GiNaC::ex_is_less> memo_;
  std::unordered_map<int, std::pair<long, Program::Label>> labels_;  ///< node -> (definition index, label)

  int intern(Node n);
  int add_symbol(const GiNaC::symbol& sym);
  int add_power(const GiNaC::ex& e);
  int add_call(const GiNaC::ex& e);
  static std::string key_of(const Node& n);  ///< the hash-consing key (operands in canonical order)
  int constant(double v);
  std::pair<double, int> split(int id) const;
  struct Term {
    double number;
    int parameters, state;  ///< -1: none
  };
  Term split_term(int id) const;
  int make_product(std::vector<int> factors);
  /// (coefficient, magnitude) terms in canonical order, equal magnitudes combined, zeros dropped
  std::vector<std::pair<double, int>> combined_terms(std::vector<std::pair<double, int>> parts) const;
  int make_sum(std::vector<int> terms);
  bool less(int a, int b) const;  ///< canonical order: structural hash, then structure
  int compare(int a, int b) const;
};

/// The parameter-only terms the per-call code refers to, each with a name:
/// runtime ones become fields of the model's Constants (`k.d2_half`), baked
/// ones constexpr values of the source file (`k_d2_half`); a bare parameter is
/// spelled `k.d2` or `baked::d2`. A name says what the term is: a derived
/// parameter's or a tree node's name, else the term written out when it is
/// short (`d1_g_m1_half` for d1 m1 g / 2, `m2_plus_m3`), else `c` and six
/// hex digits of its structure. None depends on a parameter's value or on
/// the rest of the model; a clash (the same term in two graphs) takes `_2`.
///
/// One pool may serve several graphs of one program (the plain functions' and
/// the legs-in-lanes functions', emit_plan.hpp): an entry is a node of one graph.
class ConstantPool {
 public:
  /// Optional readable names for nodes (a derived parameter's name).
  void name_node(const ExpressionGraph& g, int id, const std::string& name) { preferred_.emplace(std::pair{&g, id}, name); }
  /// A name no entry may take (a parameter's: a field of Constants too).
  void reserve(const std::string& name) { used_names_.insert(name); }
  /// What parameter-only node `id` of `g` is, as a name (see above), before any clash.
  static std::string term_name(const ExpressionGraph& g, int id);
  /// The spelling of parameter-only node `id` of `g` in per-call code.
  std::string reference(const ExpressionGraph& g, int id);

  struct Entry {
    const ExpressionGraph* graph;
    int node;
    std::string name;  ///< without prefix
  };
  const std::vector<Entry>& runtime() const { return runtime_; }  ///< fields of Constants
  const std::vector<Entry>& baked() const { return baked_; }      ///< constexpr in the source

 private:
  std::map<std::pair<const ExpressionGraph*, int>, std::string> preferred_;
  std::map<std::pair<const ExpressionGraph*, int>, std::string> spelled_;
  std::vector<Entry> runtime_, baked_;
  std::set<std::string> used_names_;
};

/// Shortest text that reads back as exactly `v`, always with a '.' or exponent.
std::string format_double(double v);

}  // namespace tripodyn::gen
