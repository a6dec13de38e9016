#pragma once
/// @file derive.hpp
/// Model -> the symbolic functions to emit: mass matrix (CRBA), Coriolis
/// matrix (Christoffel), C qd, gravity, nonlinear effects and inverse
/// dynamics (RNE), energies, contact terms. One Program holds them all, so
/// the kinematics they share are formed once.

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tripodyn/gen/algorithms.hpp"
#include "tripodyn/gen/leg_lanes.hpp"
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
  /// Derived on DerivedModel::lanes (repeated legs computed in lanes), not on the model's program.
  bool legs_in_lanes = false;
};

/// The functions emitted with the legs in lanes, derived again on the tree
/// whose mounts turn by symbols (leg_lanes.hpp).
struct LaneDerivation {
  LegLanes legs;
  SymbolicTree tree;
  Program program;
};

struct DerivedModel {
  ModelSpec spec;
  SymbolicTree tree;
  Program program;
  std::vector<FunctionSpec> functions;
  std::optional<LaneDerivation> lanes;  ///< when the model has repeated legs
  std::vector<std::pair<std::string, double>> stage_seconds;

  const FunctionSpec& function(const std::string& name) const;
  /// The program whose temporaries f's outputs name.
  const Program& program_of(const FunctionSpec& f) const { return f.legs_in_lanes ? lanes->program : program; }
};

/// `progress(stage, seconds)` is called as each stage finishes.
using Progress = std::function<void(const std::string&, double)>;

struct DeriveOptions {
  /// Repeated legs (leg_lanes.hpp) computed once, in the lanes of a vector, where
  /// that pays: today inverse_dynamics_derivatives. false: every function plain double.
  bool legs_in_lanes = true;
};

DerivedModel derive(const ModelSpec& spec, const Progress& progress = {}, const DeriveOptions& options = {});

}  // namespace tripodyn::gen
