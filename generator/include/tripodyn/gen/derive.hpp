#pragma once
/// @file derive.hpp
/// Model -> the symbolic functions to emit: mass matrix (CRBA), Coriolis
/// matrix (Christoffel), C qd, gravity, nonlinear effects and inverse
/// dynamics (RNE), energies, contact terms. One Program holds them all, so
/// the kinematics they share are formed once.

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "tripodyn/gen/algorithms.hpp"
#include "tripodyn/gen/model_spec.hpp"
#include "tripodyn/gen/program.hpp"
#include "tripodyn/gen/symbolic_tree.hpp"

namespace tripodyn::gen {

struct FunctionSpec {
  std::string name;                 ///< "mass_matrix"
  std::string doc;                  ///< one line, for the header
  bool returns_scalar = false;      ///< double f(...) instead of void f(..., out)
  std::vector<std::string> params;  ///< C++ parameter list, in order
  std::vector<std::pair<std::string, GiNaC::ex>> outputs;  ///< "D[3]" -> expression
};

struct DerivedModel {
  ModelSpec spec;
  SymbolicTree tree;
  Program program;
  std::vector<FunctionSpec> functions;
  std::vector<std::pair<std::string, double>> stage_seconds;

  const FunctionSpec& function(const std::string& name) const;
};

/// `progress(stage, seconds)` is called as each stage finishes.
using Progress = std::function<void(const std::string&, double)>;

DerivedModel derive(const ModelSpec& spec, const Progress& progress = {});

}  // namespace tripodyn::gen
