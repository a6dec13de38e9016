#pragma once
// The model's L^T D L factorisation of D(q) and its solve as straight-line
// code (Featherstone, "Rigid Body Dynamics Algorithms", 2008, §6.5, Tables
// 6.3 and 6.4, left-looking), fixed at generation time by the coordinate
// tree: the bodies of mass_matrix_factorize, mass_matrix_solve and its two
// halves (docs/generated-code.md). Internal to the generator (not installed): the
// operations follow from the parent array alone.

#include <string>
#include <vector>

#include "tripodyn/gen/derive.hpp"
#include "tripodyn/gen/expression_graph.hpp"

namespace tripodyn::gen::detail {

/// The coordinates after `trunk` as `count` consecutive copies of a branch of
/// `length` coordinates (tripod15: a base of 6, three legs of 3 hanging from
/// coordinate 5); count == 0: none (then trunk is every coordinate).
struct RepeatedBranches {
  int trunk = 0, length = 0, count = 0;
};
/// The repeated branches with the smallest trunk, then the shortest branch.
RepeatedBranches repeated_branches(const std::vector<int>& parent);

struct LtdlCode {
  std::vector<std::string> factorize;  ///< body of mass_matrix_factorize, after D is computed
  std::vector<std::string> solve;      ///< body of mass_matrix_solve
  /// Bodies of mass_matrix_half_solve (x := L^-T x: the L^T sweep of the
  /// solve) and mass_matrix_finish_solve (x := L^-1 diag(1/d) x: its D and
  /// L sweeps), the same statements as the solve's in the same order: the
  /// two in turn give its bits.
  std::vector<std::string> half_solve, finish_solve;
  std::vector<std::string> inverse_pivots;  ///< body of mass_matrix_inverse_pivots: inv_d[k] := 1 / d_k
  /// With width > 0: the body of tripodyn_factorize_branch_by_branch, the
  /// same factorisation one branch after another, which finds and reports
  /// the first singular pivot where the lanes found one.
  std::vector<std::string> branch_by_branch;
  int entries = 0;           ///< doubles of MassMatrixFactor::entries
  int width = 0;             ///< > 0: the repeated branches side by side in vectors of this many doubles
  bool reads_lanes = false;  ///< D's legs' rows read from mass_matrix_lanes' lanes
  /// The factorisation's and the solve's own arithmetic (an operation on a
  /// vector of the branches counts once).
  OperationCount factorize_count, solve_count, half_solve_count, finish_solve_count;
};

/// The code for a model of `nq` coordinates with these parents (every
/// coordinate's parent before it: parent[k] < k; otherwise pass the chain
/// k - 1, the dense L^T D L). The factorisation reads D's lower triangle
/// from `D`, column-major nq x nq; with a non-empty `lanes` layout, the
/// trunk's rows only, the legs' rows from `lanes` (mass_matrix_lanes).
LtdlCode ltdl_code(const std::vector<int>& parent, const BranchLaneLayout& lanes = {});

/// The code calls the helpers of tripodyn_factorization_support.hpp (the
/// pivot test and its outcome; the vector of the branches and its pivot
/// test), the same for every model. With width > 0, the two names it uses
/// for the branches' vector of `width` doubles, for the source's anonymous
/// namespace.
std::string ltdl_lane_types(int width);

}  // namespace tripodyn::gen::detail
