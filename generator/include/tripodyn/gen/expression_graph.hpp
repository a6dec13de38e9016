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

class ExpressionGraph {
 public:
  enum class Op : std::uint8_t { Constant, Input, Add, Mul, Pow, Call };
  struct Node {
    Op op = Op::Constant;
    double value = 0;       ///< Constant; Pow: the exponent
    std::string text;       ///< Input: its C++ spelling; Call: function name
    std::vector<int> args;  ///< canonical order
    std::uint64_t hash = 0;
  };

  /// `inputs` gives the C++ spelling of every input symbol ("q[0]", "p.d2").
  ExpressionGraph(const Program& program, std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> inputs);

  /// The node of an expression (temporaries of the program are inlined).
  int add(const GiNaC::ex& e);

  const Node& node(int id) const { return nodes_[static_cast<std::size_t>(id)]; }
  std::size_t size() const { return nodes_.size(); }

  /// Straight-line C++ for `outputs` (target text -> node): `const double xN = ...;`
  /// for every shared or long subexpression, then the assignments.
  struct Emitted {
    std::vector<std::string> lines;
    OperationCount count;
  };
  Emitted emit(const std::vector<std::pair<std::string, int>>& outputs) const;

 private:
  const Program& program_;
  std::map<GiNaC::ex, std::string, GiNaC::ex_is_less> inputs_;
  std::vector<Node> nodes_;
  std::unordered_map<std::string, int> interned_;
  std::map<GiNaC::ex, int, GiNaC::ex_is_less> memo_;

  int intern(Node n);
  int constant(double v);
  std::pair<double, int> split(int id) const;
  int make_product(std::vector<int> factors);
  int make_sum(std::vector<int> terms);
  bool less(int a, int b) const;  ///< canonical order: structural hash, then structure
  int compare(int a, int b) const;
};

/// Shortest text that reads back as exactly `v`, always with a '.' or exponent.
std::string format_double(double v);

}  // namespace tripodyn::gen
