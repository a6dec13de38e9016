#pragma once
/// @file program.hpp
/// A straight-line program of named intermediates. The algorithms name each
/// intermediate vector component as it is formed, so that no expression ever
/// grows beyond a few terms: GiNaC flattens nested sums and distributes
/// numeric factors, which on an unrolled 15-DOF recursion would multiply the
/// size. Trivial values (numbers, symbols, a number times a symbol) are not
/// named, so that zeros, ones and constants fold across intermediates.

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

namespace tripodyn::gen {

class Program {
 public:
  /// What a temporary is, for the names of the emitted code: the tree node
  /// it belongs to ("A_thigh") and the quantity ("A_thigh_w_z").
  struct Label {
    std::string group, name;
  };

  /// Returns `e` itself when it is trivial, else a fresh symbol standing for it.
  GiNaC::ex define(const GiNaC::ex& e, Label label = {});

  struct Definition {
    GiNaC::symbol name;
    GiNaC::ex value;
    Label label;
  };
  const std::vector<Definition>& definitions() const { return defs_; }
  /// The definition of a temporary, or nullptr for an input symbol.
  const GiNaC::ex* definition_of(const GiNaC::symbol& s) const;
  /// The label of a temporary (empty for an unlabelled one or an input).
  const Label& label_of(const GiNaC::symbol& s) const;
  /// Position of a temporary in the program (definition order), or -1 for an input.
  long index_of(const GiNaC::symbol& s) const;
  bool is_temporary(const GiNaC::ex& e) const;

  /// Derivative of `e` with respect to an input symbol, by forward
  /// differentiation through the temporaries (chain rule). `input_rates` maps
  /// input symbols to their derivatives (e.g. s_k -> c_k, c_k -> -s_k, q_k -> 1).
  GiNaC::ex derivative(const GiNaC::ex& e, const std::string& wrt_key, const GiNaC::exmap& input_rates);

  /// `e` with every temporary replaced by its definition, recursively
  /// (the fully expanded expression the thesis' MATLAB code would hold).
  GiNaC::ex inline_all(const GiNaC::ex& e) const;

  /// Numeric value of `e` given values for the inputs, by substituting the
  /// definitions one by one with GiNaC and evalf().
  double evaluate(const GiNaC::ex& e, const GiNaC::exmap& input_values) const;

 private:
  std::vector<Definition> defs_;
  std::map<GiNaC::ex, std::size_t, GiNaC::ex_is_less> index_;  // temporary -> definition
  std::map<std::string, std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less>> derivative_cache_;
  mutable std::map<GiNaC::ex, GiNaC::ex, GiNaC::ex_is_less> inline_cache_;
};

}  // namespace tripodyn::gen
