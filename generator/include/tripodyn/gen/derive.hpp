#pragma once
/// @file derive.hpp
/// Model -> the symbolic functions to emit: mass matrix (CRBA), Coriolis
/// matrix (Christoffel), C qd, gravity, nonlinear effects and inverse
/// dynamics (RNE), energies, contact terms. One Program holds them all, so
/// the kinematics they share are formed once.

#include <functional>
#include <map>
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
  /// Emitted with the repeated legs (DerivedModel::legs) in the lanes of one vector.
  bool legs_in_lanes = false;
  /// Non-empty: the body is a call of this function and copies of its
  /// results, so that the expressions are emitted once: a copy of the lower
  /// triangle above the diagonal (mass_matrix from mass_matrix_lower), or,
  /// from a function with lane groups, of the lanes into the matrix
  /// (mass_matrix_lower from mass_matrix_lanes). `outputs` still lists every
  /// entry, for the tests.
  std::string mirrors = "";
  /// >= 0: the outputs from this index on come in groups of a lane vector's
  /// width, lane r of a group the same entry of leg r (an unused lane repeats
  /// leg 0), each group written as one vector where its lanes are one
  /// (mass_matrix_lanes).
  int lane_groups_from = -1;
  /// A comment per output ("D(7,7)"); empty: from the targets' names.
  std::vector<std::string> output_comments = {};
  /// Called by the generated code alone (a private member of the model's
  /// struct): mass_matrix_lanes, whose layout mass_matrix_factorize reads.
  bool internal = false;
};

/// How mass_matrix_lanes lays out the legs' rows of D: the coordinates are
/// the trunk's 0 .. trunk - 1, then each leg's, leg l's x-th at
/// trunk + l length + x (the repeated branches of the factorisation,
/// generator/src/emit/ltdl_code.cpp, which reads them so). Entry (trunk + x, j), j <= trunk + x, of leg 0 and the
/// same entry of every other leg fill slot x (trunk + length) + j: `width`
/// doubles, leg l in lane l, an unused lane repeating leg 0.
struct BranchLaneLayout {
  int trunk = 0, length = 0, branches = 0, width = 0;
  bool empty() const { return branches == 0; }
  int slots() const { return length * (trunk + length); }
  int slot(int x, int j) const { return x * (trunk + length) + j; }
  /// The index in mass_matrix_lanes' `lanes` of D's entry (i, j), i in a
  /// leg's rows, j <= i; -1 where (i, j) joins two legs (not held there).
  int lane_index(int i, int j) const {
    const int leg = (i - trunk) / length, x = (i - trunk) % length, first = trunk + leg * length;
    if (j >= trunk && (j < first || j >= first + length)) return -1;
    return width * slot(x, j < trunk ? j : j - leg * length) + leg;
  }
};

struct DerivedModel {
  ModelSpec spec;
  SymbolicTree tree;
  Program program;
  std::vector<FunctionSpec> functions;
  /// Repeated legs, computed in lanes (leg_lanes.hpp). The functions emitted
  /// with lanes are derived on lane_tree, `tree` with the legs' mounts turned
  /// by the symbols legs.mount_sin/cos (the same inputs besides); the others,
  /// a contact's terms, on `tree`. One program holds both.
  LegLanes legs;
  SymbolicTree lane_tree;
  /// The layout of mass_matrix_lanes (empty: the function is not emitted).
  BranchLaneLayout branch_lanes;
  std::vector<std::pair<std::string, double>> stage_seconds;

  const FunctionSpec& function(const std::string& name) const;
  /// The mounts' sines and cosines by symbol (none without repeated legs):
  /// inputs, beside the state and the parameters, of the program's expressions.
  std::map<GiNaC::ex, double, GiNaC::ex_is_less> mount_values() const;
};

/// `progress(stage, seconds)` is called as each stage finishes.
using Progress = std::function<void(const std::string&, double)>;

struct DeriveOptions {
  /// Repeated legs (leg_lanes.hpp) computed once, in the lanes of a vector, in
  /// the functions where that pays (derive.cpp). false: every function plain double.
  bool legs_in_lanes = true;
};

DerivedModel derive(const ModelSpec& spec, const Progress& progress = {}, const DeriveOptions& options = {});

}  // namespace tripodyn::gen
