// mass_matrix_factorize's and mass_matrix_solve's bodies from the parent
// array (ltdl_code.hpp).
//
// Factorisation, left-looking: entry (i, j) of the tree (j = i or an
// ancestor of i) is
//
//     u_ij = H_ij − Σ_k l_ki u_kj   (k the descendants of i, descending),
//     d_i = u_ii,   l_ij = u_ij / d_i,
//
// Featherstone's LTDL (RBDA Table 6.3) with the loops turned around: each
// entry receives the subtractions of his loop in the same order, computed
// as one expression of locals instead of an entry of memory updated once
// per descendant. A repeated branch (a leg) folds into the trunk's entries
// as its Schur complement: each trunk entry loses Σ_k l_ki u_kj over the
// branch, summed first (k descending) and subtracted once, the last branch
// first; a trunk entry then waits for one subtraction a branch, not one a
// product. With two to four repeated branches, the branches run side by
// side, branch r in lane r of a vector (LaneFactorization), each branch's
// sums subtracted from the trunk's entries lane by lane, the last branch
// first: the same operations on every entry as one branch after the other
// (ScalarFactorization), so the same bits. Where the legs' rows of D come
// in lanes (tripod15's mass_matrix_lanes), they are loaded from there.
//
// Solve: L^T z = b from the last row up, D, then L x = y from the first row
// down, each row's ancestors from the root (the nearest ancestor's x is
// ready last, so the row waits for it by one multiply and one subtraction).
// Its halves, z = L^-T b and x = L^-1 diag(1/d) z, are emitted as functions
// too: b^T D^-1 c = (L^-T b)^T diag(1/d) (L^-T c), so a product such as the
// contact Schur complement J D^-1 J^T takes one half per column.

#include "ltdl_code.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace tripodyn::gen::detail {

namespace {

bool is_ancestor(const std::vector<int>& parent, int i, int k) {
  for (int a = parent[static_cast<std::size_t>(k)]; a != -1; a = parent[static_cast<std::size_t>(a)])
    if (a == i) return true;
  return false;
}

bool branches_repeat(const std::vector<int>& parent, int trunk, int length) {
  const int n = static_cast<int>(parent.size());
  if (length < 1 || trunk < 0 || (n - trunk) % length != 0 || (n - trunk) / length < 2) return false;
  for (int k = trunk + length; k < n; ++k) {
    const int shift = (k - trunk) / length * length;
    const int first = parent[static_cast<std::size_t>(k - shift)];  // the same coordinate in the first block
    // a parent inside the first block moves with the block; one in the trunk is shared
    if (parent[static_cast<std::size_t>(k)] != (first >= trunk ? first + shift : first)) return false;
  }
  return true;
}

/// (k, i) for every ancestor i of k, k ascending, each k's ancestors nearest first: the entries of L.
std::vector<std::pair<int, int>> ancestor_pairs(const std::vector<int>& parent) {
  std::vector<std::pair<int, int>> out;
  for (int k = 0; k < static_cast<int>(parent.size()); ++k)
    for (int i = parent[static_cast<std::size_t>(k)]; i != -1; i = parent[static_cast<std::size_t>(i)]) out.push_back({k, i});
  return out;
}

/// The pairs in the L sweep's order: each k's ancestors from the root down.
std::vector<std::pair<int, int>> root_first(const std::vector<std::pair<int, int>>& pairs) {
  std::vector<std::pair<int, int>> out;
  for (std::size_t start = 0, end = 0; start < pairs.size(); start = end) {
    while (end < pairs.size() && pairs[end].first == pairs[start].first) ++end;
    for (std::size_t p = end; p > start; --p) out.push_back(pairs[p - 1]);
  }
  return out;
}

/// A solve's statements in four parts: the locals loaded from x, the L^T
/// sweep, the D and L sweeps, the stores into x. mass_matrix_solve is all
/// four; mass_matrix_half_solve and mass_matrix_finish_solve each load and
/// store around one sweep: the same statements, in the same order, so the
/// two in turn give the solve's bits.
struct SolveParts {
  std::vector<std::string> prologue, lt, lt_trunk, dl, epilogue;
  /// With branches, one comment heads the trunk's three sweeps in the solve; each half has its own.
  std::string trunk_heading, half_trunk_heading, finish_trunk_heading;
  OperationCount lt_count, dl_count;

  void assemble(LtdlCode& code) const {
    const auto append = [](std::vector<std::string>& out, const std::vector<std::string>& part) {
      out.insert(out.end(), part.begin(), part.end());
    };
    const auto heading = [](std::vector<std::string>& out, const std::string& line) {
      if (!line.empty()) out.push_back(line);
    };
    append(code.solve, prologue);
    append(code.solve, lt);
    heading(code.solve, trunk_heading);
    for (const auto* part : {&lt_trunk, &dl, &epilogue}) append(code.solve, *part);
    append(code.half_solve, prologue);
    append(code.half_solve, lt);
    heading(code.half_solve, half_trunk_heading);
    for (const auto* part : {&lt_trunk, &epilogue}) append(code.half_solve, *part);
    append(code.finish_solve, prologue);
    heading(code.finish_solve, finish_trunk_heading);
    for (const auto* part : {&dl, &epilogue}) append(code.finish_solve, *part);
    code.half_solve_count = lt_count;
    code.finish_solve_count = dl_count;
    code.solve_count = lt_count;
    code.solve_count += dl_count;
  }
};

/// Writes the scalar factorisation: names of its locals, one statement a line.
class ScalarFactorization {
 public:
  /// Statements into `out`, the arithmetic counted into `count`.
  ScalarFactorization(const std::vector<int>& parent, const BranchLaneLayout& lanes, std::vector<std::string>& out,
                      OperationCount& count)
      : parent_(parent), nq_(static_cast<int>(parent.size())), lanes_(lanes), out_(out), count_(count) {
    pairs_ = ancestor_pairs(parent_);
    n_pairs_ = static_cast<int>(pairs_.size());
    inv_offset_ = n_pairs_;
  }

  /// The whole factorisation, branch after branch; f.entries: L pair by
  /// pair, then 1 / d (returns their number).
  int write() {
    out_.push_back("// f.entries: L's entries below the diagonal, pair by pair (k ascending, each k's ancestors nearest first), then 1 / d");
    const RepeatedBranches b = repeated_branches(parent_);
    trunk_ = b.count > 0 ? b.trunk : nq_;
    out_.push_back("tripodyn_pivot_test p{tolerance, reference};");
    for (int r = b.count - 1; r >= 0; --r) {
      const int lo = b.trunk + r * b.length, hi = lo + b.length;
      out_.push_back(fmt::format("// branch q[{}..{}]: its rows, then its sums into the trunk's entries", lo, hi - 1));
      rows(lo, hi, false);
      fold(lo, hi);
      store_pending();
    }
    trunk_rows(b.count > 0);
    return n_pairs_ + nq_;
  }
  /// The trunk [0, trunk) alone, after the branches were folded into the
  /// entries `folded` (declared as t_ij); 1 / d of trunk coordinate i into
  /// f.entries[inv_offset + i].
  void write_trunk(int trunk, const std::vector<std::pair<int, int>>& folded, int inv_offset) {
    trunk_ = trunk;
    folded_ = folded;
    inv_offset_ = inv_offset;
    trunk_rows(true);
  }

 private:
  static std::string u(int i, int j) { return i == j ? fmt::format("d{}", i) : fmt::format("u{}_{}", i, j); }
  static std::string l(int i, int j) { return fmt::format("l{}_{}", i, j); }
  static std::string inv(int i) { return fmt::format("inv_d{}", i); }
  static std::string t(int i, int j) { return fmt::format("t{}_{}", i, j); }
  /// D's entry (i, j), j <= i: in D, or in a leg's lane.
  std::string h(int i, int j) const {
    if (!lanes_.empty() && i >= lanes_.trunk) {
      const int index = lanes_.lane_index(i, j);
      if (index < 0) throw std::logic_error("ltdl_code: the factorisation reads an entry between two legs");
      return fmt::format("lanes[{}]", index);
    }
    return fmt::format("D[{}]", i + nq_ * j);
  }

  void trunk_rows(bool after_branches) {
    if (after_branches) out_.push_back(fmt::format("// the trunk q[0..{}], every branch folded in", trunk_ - 1));
    rows(0, trunk_, true);
    store_pending();
    out_.push_back("return tripodyn_regular(p, f);");
  }

  /// Rows hi - 1 down to lo (descendants among [lo, hi) only); the trunk's
  /// entries start from what the branches folded into them.
  void rows(int lo, int hi, bool trunk) {
    OperationCount& c = count_;
    for (int i = hi - 1; i >= lo; --i) {
      for (int j = i; j != -1; j = parent_[static_cast<std::size_t>(j)]) {
        std::string expr = trunk && folded(i, j) ? t(i, j) : h(i, j);
        for (int k = hi - 1; k > i; --k)
          if (is_ancestor(parent_, i, k)) {
            expr += " - " + l(k, i) + " * " + u(k, j);
            ++c.adds;
            ++c.muls;
          }
        out_.push_back("const double " + u(i, j) + " = " + expr + ";");
      }
      out_.push_back(fmt::format("double {};", inv(i)));
      out_.push_back(fmt::format("if (!tripodyn_pivot_passes(p, {0}, {1}, {2}, {3})) return tripodyn_singular(p, {0}, {1}, {2}, f);",
                                            i, u(i, i), h(i, i), inv(i)));
      c.divs += 1;  // 1 / d_i
      c.muls += 2;  // the test's tolerance H_ii and H_ii / d_i
      pending_.push_back(fmt::format("f.entries[{}] = {};", inv_offset_ + i, inv(i)));
      for (int j = parent_[static_cast<std::size_t>(i)]; j != -1; j = parent_[static_cast<std::size_t>(j)]) {
        out_.push_back("const double " + l(i, j) + " = " + u(i, j) + " * " + inv(i) + ";");
        pending_.push_back(fmt::format("f.entries[{}] = {};  // L({},{})", pair_index(i, j), l(i, j), i, j));
        ++c.muls;
      }
    }
  }
  /// The branch [lo, hi) into the trunk's entries: each loses the sum of its
  /// products over the branch's descendants, summed first.
  void fold(int lo, int hi) {
    OperationCount& c = count_;
    for (int i = trunk_ - 1; i >= 0; --i)
      for (int j = i; j != -1; j = parent_[static_cast<std::size_t>(j)]) {
        std::string sum;
        for (int k = hi - 1; k >= lo; --k)
          if (is_ancestor(parent_, i, k)) {
            if (!sum.empty()) {
              sum += " + ";
              ++c.adds;
            }
            sum += l(k, i) + " * " + u(k, j);
            ++c.muls;
          }
        if (sum.empty()) continue;
        ++c.adds;
        if (folded(i, j)) {
          out_.push_back(t(i, j) + " -= " + sum + ";");
        } else {
          out_.push_back("double " + t(i, j) + " = " + h(i, j) + " - (" + sum + ");");
          folded_.push_back({i, j});
        }
      }
  }
  /// The piece's L and 1 / d into f, once it is factorised (stored as soon
  /// as each is known, they made tripod15's factorisation 2 636 instructions
  /// instead of 2 172).
  void store_pending() {
    if (pending_.empty()) return;
    out_.push_back("// into f: 1 / d and L of the rows above");
    out_.insert(out_.end(), pending_.begin(), pending_.end());
    pending_.clear();
  }
  int pair_index(int k, int i) const {
    return static_cast<int>(std::find(pairs_.begin(), pairs_.end(), std::pair<int, int>{k, i}) - pairs_.begin());
  }
  bool folded(int i, int j) const { return std::find(folded_.begin(), folded_.end(), std::pair<int, int>{i, j}) != folded_.end(); }

  const std::vector<int>& parent_;
  int nq_, trunk_ = 0;
  const BranchLaneLayout& lanes_;
  std::vector<std::string>& out_;
  OperationCount& count_;
  std::vector<std::pair<int, int>> pairs_;   ///< the entries of L, in f.entries' order
  int n_pairs_ = 0, inv_offset_ = 0;
  std::vector<std::string> pending_;  ///< stores into f of the piece at hand
  std::vector<std::pair<int, int>> folded_;  ///< trunk entries a branch has folded into (t_ij declared)
};

/// The repeated branches side by side, branch r in lane r of a vector of
/// `width` doubles (a lane beyond the branches repeats branch 0, so that it
/// computes nothing new and fails no pivot): their rows and pivots, their
/// sums into the trunk's entries (subtracted lane by lane, the last branch
/// first), then the trunk in plain doubles. The same operations on every
/// entry as ScalarFactorization's, so the same bits. Names are those of
/// branch 0's coordinates (d6: the vector of d6, d9, d12, d6).
class LaneFactorization {
 public:
  LaneFactorization(const std::vector<int>& parent, const RepeatedBranches& b, int width, const BranchLaneLayout& lanes,
                    LtdlCode& code)
      : parent_(parent), nq_(static_cast<int>(parent.size())), b_(b), width_(width), lanes_(lanes), code_(code) {
    pairs_ = ancestor_pairs(parent_);
    while (trunk_pairs_ < static_cast<int>(pairs_.size()) && pairs_[static_cast<std::size_t>(trunk_pairs_)].first < b_.trunk) ++trunk_pairs_;
    while (trunk_pairs_ + branch_pairs_ < static_cast<int>(pairs_.size()) &&
           pairs_[static_cast<std::size_t>(trunk_pairs_ + branch_pairs_)].first < b_.trunk + b_.length)
      ++branch_pairs_;
  }

  /// f.entries: the trunk's L pair by pair, its 1 / d, then a vector per
  /// pair of branch 0 (its L in every branch) and per coordinate of branch 0
  /// (1 / d). Returns their number.
  int write_factorization() {
    auto& out = code_.factorize;
    OperationCount& c = code_.factorize_count;
    out.push_back(fmt::format("// The {} branches side by side, branch r in lane r (named by branch 0's coordinates: d{} is d{}, d{}, ...;",
                              b_.count, b_.trunk, b_.trunk, b_.trunk + b_.length));
    out.push_back("// h: D's entries, u: the sums before the pivot's division, l: L)");
    out.push_back("tripodyn_pivot_test p{tolerance, reference};");
    out.push_back("tripodyn_lane_pivots pivots;");
    out.push_back("bool reference_singular = false;");
    const int first = b_.trunk, last = b_.trunk + b_.length - 1;
    for (int i = last; i >= first; --i) {
      for (int j = i; j != -1; j = parent_[static_cast<std::size_t>(j)]) {
        out.push_back(h(i, j));
        std::string expr = fmt::format("h{}_{}", i, j);
        for (int k = last; k > i; --k)
          if (is_ancestor(parent_, i, k)) {
            expr += " - " + l(k, i) + " * " + u(k, j);
            ++c.adds;
            ++c.muls;
          }
        out.push_back("const tripodyn_ltdl_lanes " + u(i, j) + " = " + expr + ";");
      }
      out.push_back(fmt::format("tripodyn_ltdl_lanes inv_d{0};", i));
      out.push_back(fmt::format("tripodyn_lane_pivot(pivots, tolerance, d{0}, h{0}_{0}, inv_d{0});", i));
      std::vector<std::string> coordinates;
      for (int r = 0; r < b_.count; ++r) coordinates.push_back(std::to_string(i + r * b_.length));
      out.push_back(fmt::format("if (reference) tripodyn_lane_reference(p, reference_singular, h{0}_{0}, {{{1}}});", i, fmt::join(coordinates, ", ")));
      c.divs += 1;
      c.muls += 2;
      for (int j = parent_[static_cast<std::size_t>(i)]; j != -1; j = parent_[static_cast<std::size_t>(j)]) {
        out.push_back("const tripodyn_ltdl_lanes " + l(i, j) + " = " + u(i, j) + " * inv_d" + std::to_string(i) + ";");
        ++c.muls;
      }
    }
    out.push_back("// a singular pivot in any branch: the branches one by one find the first and report it");
    out.push_back(std::string("if (reference_singular || tripodyn_lane_any(pivots.singular)) return tripodyn_factorize_branch_by_branch(D, ") +
                  (lanes_.empty() ? "" : "lanes, ") + "tolerance, reference, f);");
    out.push_back("tripodyn_lane_ratios(p, pivots);");
    out.push_back("// each trunk entry loses each branch's sum of products, the last branch first");
    std::vector<std::pair<int, int>> folded;
    for (int i = b_.trunk - 1; i >= 0; --i)
      for (int j = i; j != -1; j = parent_[static_cast<std::size_t>(j)]) {
        std::string sum;
        for (int k = last; k >= first; --k)
          if (is_ancestor(parent_, i, k)) {
            if (!sum.empty()) {
              sum += " + ";
              ++c.adds;
            }
            sum += l(k, i) + " * " + u(k, j);
            ++c.muls;
          }
        if (sum.empty()) continue;
        out.push_back(fmt::format("const tripodyn_ltdl_lanes s{}_{} = {};", i, j, sum));
        std::string entry = fmt::format("D[{}]", i + nq_ * j);
        for (int r = b_.count - 1; r >= 0; --r) entry += fmt::format(" - s{}_{}[{}]", i, j, r);
        c.adds += b_.count;
        out.push_back(fmt::format("const double t{}_{} = {};", i, j, entry));
        folded.push_back({i, j});
      }
    out.push_back("// into f: the branches' L and 1 / d, a vector per entry of branch 0");
    for (int q = 0; q < branch_pairs_; ++q) {
      const auto [k, i] = pairs_[static_cast<std::size_t>(trunk_pairs_ + q)];
      out.push_back(fmt::format("tripodyn_ltdl_store(f.entries + {}, {});  // L({},{})", pair_vector(q), l(k, i), k, i));
    }
    for (int x = 0; x < b_.length; ++x)
      out.push_back(fmt::format("tripodyn_ltdl_store(f.entries + {}, inv_d{});", inverse_vector(x), b_.trunk + x));
    ScalarFactorization(parent_, lanes_, out, c).write_trunk(b_.trunk, folded, trunk_pairs_);
    return inverse_vector(b_.length);
  }

  /// The solve with that layout: the branches' L^T sweeps in lanes, their
  /// products into the trunk subtracted lane by lane (the last branch
  /// first), the trunk's sweeps, then the branches' D and L sweeps in lanes.
  void write_solve() {
    SolveParts s;
    const int first = b_.trunk;
    s.prologue.push_back("const double* e = f.entries;  // the trunk's L and 1 / d, then the branches' as vectors");
    s.prologue.push_back(fmt::format("// x{} holds x[{}], x[{}], ...: coordinate {} of every branch", first, first, first + b_.length, first));
    for (int x = 0; x < b_.length; ++x) {
      std::vector<std::string> lanes;
      for (int r = 0; r < width_; ++r) lanes.push_back(fmt::format("x[{}]", first + x + (r < b_.count ? r : 0) * b_.length));
      s.prologue.push_back(fmt::format("tripodyn_ltdl_lanes x{} = {{{}}};", first + x, fmt::join(lanes, ", ")));
    }
    for (int i = 0; i < b_.trunk; ++i) s.prologue.push_back(fmt::format("double x{0} = x[{0}];", i));
    s.prologue.push_back("tripodyn_ltdl_lanes l;  // an entry of L in every branch");
    s.lt.push_back("// L^T z = b in the branches, from their last row up");
    for (int q = branch_pairs_ - 1; q >= 0; --q) {
      const auto [k, i] = pairs_[static_cast<std::size_t>(trunk_pairs_ + q)];
      const std::string L = fmt::format("tripodyn_ltdl_load(l, e + {});", pair_vector(q));
      if (i >= b_.trunk) {
        s.lt.push_back(fmt::format("{1}  x{0} = x{0} - l * x{2};", i, L, k));
      } else {
        s.lt.push_back(fmt::format("{2}  const tripodyn_ltdl_lanes p{0}_{1} = l * x{0};", k, i, L));
      }
      ++s.lt_count.adds;
      ++s.lt_count.muls;
    }
    s.lt.push_back("// their products into the trunk, lane by lane, the last branch first");
    for (int r = b_.count - 1; r >= 0; --r)
      for (int q = branch_pairs_ - 1; q >= 0; --q) {
        const auto [k, i] = pairs_[static_cast<std::size_t>(trunk_pairs_ + q)];
        if (i < b_.trunk) {
          s.lt.push_back(fmt::format("x{} -= p{}_{}[{}];", i, k, i, r));
          ++s.lt_count.adds;
        }
      }
    s.trunk_heading = "// the trunk: L^T, D, L";
    s.half_trunk_heading = "// the trunk: L^T";
    s.finish_trunk_heading = "// the trunk: D, L";
    for (int p = trunk_pairs_ - 1; p >= 0; --p) {
      const auto [k, i] = pairs_[static_cast<std::size_t>(p)];
      s.lt_trunk.push_back(fmt::format("x{} -= e[{}] * x{};", i, p, k));
    }
    s.lt_count.adds += trunk_pairs_;
    s.lt_count.muls += trunk_pairs_;
    for (int i = 0; i < b_.trunk; ++i) s.dl.push_back(fmt::format("x{0} *= e[{1}];", i, trunk_pairs_ + i));
    const std::vector<std::pair<int, int>> trunk_pairs(pairs_.begin(), pairs_.begin() + trunk_pairs_);
    for (const auto& [k, i] : root_first(trunk_pairs)) {
      const auto p = std::find(pairs_.begin(), pairs_.end(), std::pair<int, int>{k, i}) - pairs_.begin();
      s.dl.push_back(fmt::format("x{} -= e[{}] * x{};", k, p, i));
    }
    s.dl_count.adds += trunk_pairs_;
    s.dl_count.muls += trunk_pairs_ + b_.trunk;
    s.dl.push_back("// D and L x = y in the branches, each row's ancestors from the root");
    for (int x = 0; x < b_.length; ++x)
      s.dl.push_back(fmt::format("tripodyn_ltdl_load(l, e + {1});  x{0} = x{0} * l;", first + x, inverse_vector(x)));
    s.dl_count.muls += b_.length;
    const std::vector<std::pair<int, int>> branch_pairs(pairs_.begin() + trunk_pairs_, pairs_.begin() + trunk_pairs_ + branch_pairs_);
    for (const auto& [k, i] : root_first(branch_pairs)) {
      const int q = static_cast<int>(std::find(branch_pairs.begin(), branch_pairs.end(), std::pair<int, int>{k, i}) - branch_pairs.begin());
      s.dl.push_back(fmt::format("tripodyn_ltdl_load(l, e + {1});  x{0} = x{0} - l * x{2};", k, pair_vector(q), i));
      ++s.dl_count.adds;
      ++s.dl_count.muls;
    }
    for (int i = 0; i < b_.trunk; ++i) s.epilogue.push_back(fmt::format("x[{0}] = x{0};", i));
    for (int x = 0; x < b_.length; ++x)
      for (int r = 0; r < b_.count; ++r) s.epilogue.push_back(fmt::format("x[{}] = x{}[{}];", first + x + r * b_.length, first + x, r));
    s.assemble(code_);
    // 1 / d: the trunk's, then each branch coordinate's lanes
    auto& v = code_.inverse_pivots;
    v.push_back("const double* e = f.entries;");
    for (int i = 0; i < b_.trunk; ++i) v.push_back(fmt::format("inv_d[{}] = e[{}];", i, trunk_pairs_ + i));
    for (int x = 0; x < b_.length; ++x)
      for (int r = 0; r < b_.count; ++r)
        v.push_back(fmt::format("inv_d[{}] = e[{}];", first + x + r * b_.length, inverse_vector(x) + r));
  }

 private:
  static std::string u(int i, int j) { return i == j ? fmt::format("d{}", i) : fmt::format("u{}_{}", i, j); }
  static std::string l(int i, int j) { return fmt::format("l{}_{}", i, j); }
  /// h{i}_{j} := branch 0's entry (i, j), j <= i, of every branch: one
  /// load from the legs' lanes, or gathered from D.
  std::string h(int i, int j) const {
    if (!lanes_.empty())
      return fmt::format("tripodyn_ltdl_lanes h{0}_{1};  tripodyn_ltdl_load(h{0}_{1}, lanes + {2});", i, j, lanes_.lane_index(i, j));
    std::vector<std::string> entries;
    for (int r = 0; r < width_; ++r) {
      const int shift = (r < b_.count ? r : 0) * b_.length;
      entries.push_back(fmt::format("D[{}]", i + shift + nq_ * (j >= b_.trunk ? j + shift : j)));
    }
    return fmt::format("const tripodyn_ltdl_lanes h{}_{}{{{}}};", i, j, fmt::join(entries, ", "));
  }
  /// The branches' vectors start at a multiple of the width: with
  /// MassMatrixFactor::entries aligned to a vector, no load of one crosses
  /// a cache line.
  int lane_base() const { return (trunk_pairs_ + b_.trunk + width_ - 1) / width_ * width_; }
  int pair_vector(int q) const { return lane_base() + q * width_; }
  int inverse_vector(int x) const { return lane_base() + (branch_pairs_ + x) * width_; }

  const std::vector<int>& parent_;
  int nq_;
  RepeatedBranches b_;
  int width_;
  const BranchLaneLayout& lanes_;
  LtdlCode& code_;
  std::vector<std::pair<int, int>> pairs_;
  int trunk_pairs_ = 0, branch_pairs_ = 0;  ///< pairs_ of the trunk's k, then of branch 0's
};

void scalar_solve(const std::vector<int>& parent, LtdlCode& code) {
  const int nq = static_cast<int>(parent.size());
  const auto pairs = ancestor_pairs(parent);
  const auto n_pairs = static_cast<int>(pairs.size());
  SolveParts s;
  s.prologue.push_back("const double* e = f.entries;  // L pair by pair, then 1 / d");
  for (int k = 0; k < nq; ++k) s.prologue.push_back(fmt::format("double x{0} = x[{0}];", k));
  s.lt.push_back("// L^T z = b, from the last row up");
  for (int p = n_pairs - 1; p >= 0; --p)
    s.lt.push_back(fmt::format("x{} -= e[{}] * x{};", pairs[static_cast<std::size_t>(p)].second, p, pairs[static_cast<std::size_t>(p)].first));
  s.dl.push_back("// D y = z");
  for (int k = 0; k < nq; ++k) s.dl.push_back(fmt::format("x{0} *= e[{1}];", k, n_pairs + k));
  s.dl.push_back("// L x = y, from the first row down, each row's ancestors from the root");
  const auto order = root_first(pairs);
  for (const auto& [k, i] : order) {
    const auto p = std::find(pairs.begin(), pairs.end(), std::pair<int, int>{k, i}) - pairs.begin();
    s.dl.push_back(fmt::format("x{} -= e[{}] * x{};", k, p, i));
  }
  for (int k = 0; k < nq; ++k) s.epilogue.push_back(fmt::format("x[{0}] = x{0};", k));
  s.lt_count.adds = s.lt_count.muls = n_pairs;
  s.dl_count.adds = n_pairs;
  s.dl_count.muls = n_pairs + nq;
  s.assemble(code);
  code.inverse_pivots.push_back("const double* e = f.entries;");
  for (int k = 0; k < nq; ++k) code.inverse_pivots.push_back(fmt::format("inv_d[{}] = e[{}];", k, n_pairs + k));
}

}  // namespace

RepeatedBranches repeated_branches(const std::vector<int>& parent) {
  const int n = static_cast<int>(parent.size());
  for (int trunk = 0; trunk < n; ++trunk)
    for (int length = 1; length <= (n - trunk) / 2; ++length)
      if (branches_repeat(parent, trunk, length)) return {trunk, length, (n - trunk) / length};
  return {n, 0, 0};
}

LtdlCode ltdl_code(const std::vector<int>& parent, const BranchLaneLayout& lanes) {
  for (std::size_t k = 0; k < parent.size(); ++k)
    if (parent[k] < -1 || parent[k] >= static_cast<int>(k)) throw std::logic_error("ltdl_code: the parents are not topological");
  LtdlCode code;
  const RepeatedBranches b = repeated_branches(parent);
  // the layout of mass_matrix_lanes, where it is that of the repeated branches
  const bool from_lanes = !lanes.empty() && lanes.trunk == b.trunk && lanes.length == b.length && lanes.branches == b.count;
  const BranchLaneLayout input = from_lanes ? lanes : BranchLaneLayout{};
  code.reads_lanes = from_lanes;
  if (b.count >= 2 && b.count <= 4) {
    code.width = b.count == 2 ? 2 : 4;
    LaneFactorization f(parent, b, code.width, input, code);
    code.entries = f.write_factorization();
    f.write_solve();
    OperationCount ignored;  // the fallback's arithmetic: what the lanes do, one branch at a time
    ScalarFactorization(parent, input, code.branch_by_branch, ignored).write();
  } else {
    code.entries = ScalarFactorization(parent, input, code.factorize, code.factorize_count).write();
    scalar_solve(parent, code);
  }
  return code;
}

std::string ltdl_lane_types(int width) {
  return fmt::format(
      "// The repeated branches side by side: {0} doubles, branch r in lane r (tripodyn_factorization_support.hpp).\n"
      "using tripodyn_ltdl_lanes = tripodyn_ltdl_vector<{0}>;\n"
      "using tripodyn_lane_pivots = tripodyn_lane_pivots_of<tripodyn_ltdl_lanes>;\n",
      width);
}

}  // namespace tripodyn::gen::detail
