#pragma once
/// @file sparse_ltdl.hpp
/// Sparse L^T D L factorisation of a mass matrix over its coordinate tree
/// (Featherstone, "Rigid Body Dynamics Algorithms", 2008, §6.5, Tables 6.3
/// and 6.4), with solve and pivot checks.
///
/// Maths. For a kinematic tree whose coordinates are numbered so that every
/// coordinate's parent has a smaller index (`parent[k] < k`, `-1` for a
/// root), the joint-space inertia matrix H = D(q) is zero at (i, j) unless i
/// is an ancestor of j or j an ancestor of i. The factorisation
///
///     H = L^T diag(d) L,   L unit lower triangular,
///
/// processed from the last coordinate to the first, creates no fill-in: L
/// has exactly the sparsity of H's lower triangle, so for a branched tree
/// (three legs coupling only through a floating base) it costs far less
/// than a dense Cholesky, and so does each solve. With the chain
/// `parent[k] = k - 1` (every coordinate the ancestor of the next) the same
/// loops are the dense L^T D L, which is the fallback used for models whose
/// coordinates are not topologically numbered (`M::has_tree_parents ==
/// false`). The thesis needs D^-1 wherever it writes the forward dynamics
/// q̈ = D^-1 (τ − C q̇ − g) of eq. 2.15.
///
/// Pivots. D is symmetric positive definite away from singular
/// configurations. The test is unit-invariant: scaling coordinate k (metres
/// to millimetres, a prismatic kg beside a revolute kg m^2) scales d_k and
/// H_kk alike, so each pivot is compared with its own diagonal entry, the
/// pivot of the Jacobi-scaled matrix diag(H)^-1/2 H diag(H)^-1/2:
///
///   * d_k <= tol * H_kk (NaN included): the coordinates are dependent
///     there (a coupling singularity, e.g. tripod12 at q2 = 0);
///   * H_kk <= 0: no inertia at all along coordinate k. A tiny positive
///     H_kk is not singular by itself (it may be a unit: kg m^2 of a short
///     link beside the kg of the base), so nothing compares it with the
///     other coordinates' entries;
///   * with a reference diagonal (simulate passes D's at the initial
///     state), H_kk <= tol * H_kk(ref): the inertia of coordinate k has
///     vanished against its own earlier value (pendulum2's rod angle at rod
///     length d = 0, where H_11 = m d^2).
///
/// The first failing pivot stops the factorisation and is reported with its
/// coordinate index. The smallest of the ratios d_k / H_kk and
/// H_kk / H_kk(ref) is reported as min_pivot_ratio, a conditioning measure
/// in the same unit-free sense (D = diag(1, 4e8) has ratio 1).
///
/// Order. The factorisation and the L^T sweep of a solve are Table 6.3's
/// and 6.4's operations in their order, with two differences of
/// association (the same operations, so the last bits only differ):
///
///   * A repeated branch (a leg) folds into the trunk's entries as its Schur
///     complement: each trunk entry (i, j) loses p_ij = Σ_k a_ki u_kj, the
///     branch's products summed first (k descending) and subtracted once,
///     where Table 6.3 subtracts them one by one. A trunk entry then waits
///     for one subtraction a branch instead of one a product (tripod15:
///     three instead of nine), and in lanes each branch's sum is one vector
///     operation (detail::fold_into_trunk).
///   * The L sweep (x_k -= L_ki x_i over the ancestors i of k) takes each
///     row's ancestors from the root down, not nearest first as Table 6.4
///     does: the nearest ancestor's x is ready last, so subtracting it last
///     leaves the row waiting for it by one multiply and one subtraction
///     only (detail::root_first).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

#include "tripodyn/model_concept.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

/// Options of the mass-matrix factorisation.
struct PivotOptions {
  /// A pivot d_k <= relative_tolerance * H_kk is singular (see the file comment).
  double relative_tolerance = 1e-12;
  /// Optional: H_kk of a reference configuration (nq values, kept alive by the
  /// caller); H_kk <= relative_tolerance * reference_diagonal[k] is singular.
  const double* reference_diagonal = nullptr;
};

/// Result of a factorisation: ok, or singular_mass_matrix with index the
/// coordinate of the first (highest-index) failing pivot.
struct FactorizationInfo : Outcome {
  double pivot = 0.0;            ///< value of the failing pivot
  double min_pivot_ratio = 0.0;  ///< min_k of d_k / H_kk and H_kk / H_kk(ref) over the pivots computed
};

/// parent[k] = k - 1: the dense L^T D L as a special case of the tree one.
template <int N>
constexpr std::array<int, N> chain_parents() noexcept {
  std::array<int, N> p{};
  for (int k = 0; k < N; ++k) p[static_cast<std::size_t>(k)] = k - 1;
  return p;
}

/// True when parent[k] < k and parent[k] >= -1 for every k.
template <std::size_t N>
constexpr bool is_topological(const std::array<int, N>& parent) noexcept {
  for (std::size_t k = 0; k < N; ++k)
    if (parent[k] < -1 || parent[k] >= static_cast<int>(k)) return false;
  return true;
}

namespace detail {

/// Whether i is a proper ancestor of k.
template <std::size_t N>
constexpr bool is_ancestor(const std::array<int, N>& parent, int i, int k) {
  for (int a = parent[static_cast<std::size_t>(k)]; a != -1; a = parent[static_cast<std::size_t>(a)])
    if (a == i) return true;
  return false;
}

/// One operation of the left-looking tree LTDL, fixed at compile time by the
/// parent array. Entry (i, j), j = i or an ancestor of i, is
///
///     u_ij = H_ij − Σ_k a_ki u_kj   (k the descendants of i, descending),
///     d_i = u_ii,   a_ij = u_ij / d_i,
///
/// which is Featherstone's LTDL (RBDA Table 6.3) with the loops turned
/// around: his loop subtracts a_ki u_kj from every entry (i, j) when it
/// reaches k, in descending k, so each entry receives the same subtractions
/// in the same order (except a repeated branch's fold into the trunk,
/// summed first: the file comment's "Order"). Computed this way,
/// each entry is a sum kept in one register, read from H once and written
/// once, instead of an entry of memory updated again for every descendant.
struct LtdlOp {
  enum Kind : int {
    from_h,      ///< sum := H_ij
    from_trunk,  ///< sum := the trunk's entry (i, j), into which branches were folded
    subtract,    ///< sum −= a_ki u_kj
    product,     ///< p := a_ki u_kj for the entry's first k, else p += a_ki u_kj (a fold)
    to_work,     ///< u_ij := sum
    to_trunk,    ///< the trunk's entry (i, j) := sum − p (a branch folded into it)
    pivot,       ///< check d_i = u_ii, 1 / d_i
    scale,       ///< a_ij := u_ij / d_i
  } kind;
  int i, j, k;
};

/// Rows hi - 1 down to lo of the tree (descendants counted among [lo, hi)
/// only), their sums started from `source`.
template <std::size_t N, class Emit>
constexpr void left_looking_rows(const std::array<int, N>& parent, int lo, int hi, LtdlOp::Kind source, Emit&& emit) {
  for (int i = hi - 1; i >= lo; --i) {
    for (int j = i; j != -1; j = parent[static_cast<std::size_t>(j)]) {
      emit(LtdlOp{source, i, j, -1});
      for (int k = hi - 1; k > i; --k)
        if (is_ancestor(parent, i, k)) emit(LtdlOp{LtdlOp::subtract, i, j, k});
      emit(LtdlOp{LtdlOp::to_work, i, j, -1});
    }
    emit(LtdlOp{LtdlOp::pivot, i, i, -1});
    for (int j = parent[static_cast<std::size_t>(i)]; j != -1; j = parent[static_cast<std::size_t>(j)])
      emit(LtdlOp{LtdlOp::scale, i, j, -1});
  }
}

/// The branch [lo, hi) folded into the trunk [0, lo): every trunk entry
/// (i, j) loses p_ij = Σ_k a_ki u_kj over the branch's descendants k of i,
/// summed in descending k and then subtracted once (the branch's Schur
/// complement; the file comment's "Order").
template <std::size_t N, class Emit>
constexpr void fold_into_trunk(const std::array<int, N>& parent, int lo, int hi, Emit&& emit) {
  for (int i = lo - 1; i >= 0; --i)
    for (int j = i; j != -1; j = parent[static_cast<std::size_t>(j)]) {
      bool started = false;
      for (int k = hi - 1; k >= lo; --k)
        if (is_ancestor(parent, i, k)) {
          if (!started) emit(LtdlOp{LtdlOp::from_trunk, i, j, -1});
          started = true;
          emit(LtdlOp{LtdlOp::product, i, j, k});
        }
      if (started) emit(LtdlOp{LtdlOp::to_trunk, i, j, -1});
    }
}

/// The operations of one piece: a branch, the coordinates [trunk, N), with
/// its fold into the trunk (branch == true), or the trunk [0, trunk).
template <std::size_t N, class Emit>
constexpr void ltdl_piece(const std::array<int, N>& parent, int trunk, bool branch, Emit&& emit) {
  if (branch) {
    left_looking_rows(parent, trunk, static_cast<int>(N), LtdlOp::from_h, emit);
    fold_into_trunk(parent, trunk, static_cast<int>(N), emit);
  } else {
    left_looking_rows(parent, 0, trunk, LtdlOp::from_trunk, emit);
  }
}
template <std::size_t N>
constexpr int ltdl_op_count(const std::array<int, N>& parent, int trunk, bool branch) {
  int n = 0;
  ltdl_piece(parent, trunk, branch, [&n](const LtdlOp&) { ++n; });
  return n;
}
template <std::size_t N, std::size_t Count>
constexpr std::array<LtdlOp, Count> ltdl_ops(const std::array<int, N>& parent, int trunk, bool branch) {
  std::array<LtdlOp, Count> out{};
  std::size_t n = 0;
  ltdl_piece(parent, trunk, branch, [&](const LtdlOp& op) { out[n++] = op; });
  return out;
}

/// Whether operation o (a product) is the first of its entry's fold, which
/// starts the sum p rather than adding to it.
template <std::size_t Count>
constexpr bool starts_fold_sum(const std::array<LtdlOp, Count>& ops, std::size_t o) {
  return ops[o - 1].kind == LtdlOp::from_trunk;
}

/// The index of the first operation of a kind (ops.size() if none).
template <std::size_t Count>
constexpr int first_of_kind(const std::array<LtdlOp, Count>& ops, LtdlOp::Kind kind) {
  for (std::size_t o = 0; o < Count; ++o)
    if (ops[o].kind == kind) return static_cast<int>(o);
  return static_cast<int>(Count);
}

template <std::size_t N>
constexpr int ancestor_pair_count(const std::array<int, N>& parent) {
  int n = 0;
  for (std::size_t k = 0; k < N; ++k)
    for (int i = parent[k]; i != -1; i = parent[static_cast<std::size_t>(i)]) ++n;
  return n;
}

/// (k, i) for every ancestor i of k, k ascending: the entries of L.
template <std::size_t N, std::size_t Count>
constexpr std::array<std::pair<int, int>, Count> ancestor_pairs(const std::array<int, N>& parent) {
  std::array<std::pair<int, int>, Count> out{};
  std::size_t n = 0;
  for (int k = 0; k < static_cast<int>(N); ++k)
    for (int i = parent[static_cast<std::size_t>(k)]; i != -1; i = parent[static_cast<std::size_t>(i)]) out[n++] = {k, i};
  return out;
}

/// The order in which the L sweep of a solve visits `pairs`, a list like
/// ancestor_pairs' (grouped by k, each k's ancestors nearest first): each
/// group reversed, so k's ancestors come from the root down and the
/// nearest last (why: the file comment's "Order").
template <std::size_t Count>
constexpr std::array<std::size_t, Count> root_first(const std::array<std::pair<int, int>, Count>& pairs) {
  std::array<std::size_t, Count> order{};
  for (std::size_t start = 0, end = 0; start < Count; start = end) {
    while (end < Count && pairs[end].first == pairs[start].first) ++end;
    for (std::size_t p = start; p < end; ++p) order[p] = start + end - 1 - p;
  }
  return order;
}

/// The coordinates [trunk, N) as `count` consecutive blocks of `length`
/// coordinates, each a copy of the first shifted by a multiple of `length`
/// (tripod15: a 6-coordinate floating base and three legs of 3, all hanging
/// from coordinate 5). The factorisation and the solve then run one unrolled
/// copy of a branch's operations in a loop over the branches instead of `count`
/// unrolled copies: the same operations in the same order (bit-identical
/// results), in less than half the code, which forward dynamics needs to
/// come near fitting the instruction cache. count == 0: no such structure
/// (then trunk == N: the whole tree is the trunk).
struct RepeatedBranches {
  int trunk = 0, length = 0, count = 0;
};

/// Whether [trunk, N) is made of copies of its first block of `length`.
template <std::size_t N>
constexpr bool branches_repeat(const std::array<int, N>& parent, int trunk, int length) {
  const int n = static_cast<int>(N);
  if (length < 1 || trunk < 0 || (n - trunk) % length != 0 || (n - trunk) / length < 2) return false;
  for (int k = trunk + length; k < n; ++k) {
    const int shift = (k - trunk) / length * length;
    const int first = parent[static_cast<std::size_t>(k - shift)];  // the same coordinate in the first block
    // a parent inside the first block moves with the block; one in the trunk is shared
    if (parent[static_cast<std::size_t>(k)] != (first >= trunk ? first + shift : first)) return false;
  }
  return true;
}

/// The repeated branches with the smallest trunk (the most operations shared),
/// then the shortest branch; {N, 0, 0} if there are none.
template <std::size_t N>
constexpr RepeatedBranches repeated_branches(const std::array<int, N>& parent) {
  const int n = static_cast<int>(N);
  for (int trunk = 0; trunk < n; ++trunk)
    for (int length = 1; length <= (n - trunk) / 2; ++length)
      if (branches_repeat(parent, trunk, length)) return {trunk, length, (n - trunk) / length};
  return {n, 0, 0};
}

/// parent[0 .. M): the trunk and the first branch (a tree of its own).
template <std::size_t M, std::size_t N>
constexpr std::array<int, M> leading_parents(const std::array<int, N>& parent) {
  std::array<int, M> out{};
  for (std::size_t k = 0; k < M; ++k) out[k] = parent[k];
  return out;
}

/// Fold expressions of at most this many terms: clang limits how deeply an
/// expression nests (-fbracket-depth, 256 by default) and a fold of n terms
/// nests n deep, while tripod15's factorisation has hundreds of operations.
inline constexpr std::size_t kUnrollChunk = 128;

template <std::size_t Begin, class F, std::size_t... I>
[[gnu::always_inline]] inline bool unrolled_chunk(F& f, std::index_sequence<I...>) {
  return (f.template operator()<Begin + I>() && ...);
}
template <std::size_t Count, class F, std::size_t... C>
[[gnu::always_inline]] inline bool unrolled_chunks(F& f, std::index_sequence<C...>) {
  return (unrolled_chunk<C * kUnrollChunk>(f, std::make_index_sequence<std::min(kUnrollChunk, Count - C * kUnrollChunk)>{}) &&
          ...);
}
/// Straight-line code: f.template operator()<I>() for I = 0, 1, ..., Count - 1
/// in order, while it returns true; false if one returned false.
template <std::size_t Count, class F>
[[gnu::always_inline]] inline bool unrolled_while(F&& f) {
  return unrolled_chunks<Count>(f, std::make_index_sequence<(Count + kUnrollChunk - 1) / kUnrollChunk>{});
}

/// The lanes in which the repeated branches are factorised and solved side
/// by side: W doubles in one vector of GCC's vector extension (W = 1: a
/// plain double, no lanes). g++ on x86-64 only, and there only on a
/// processor with AVX2 (asked once, when first needed): in SSE2's 128-bit
/// registers four lanes are two instructions each, and the lanes were
/// slower than the loop over the branches (287 against 187 ns for
/// tripod15's factorisation). Everywhere else the branches go one by one,
/// to the same bits.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define TRIPODYN_LTDL_LANES 1
#else
#define TRIPODYN_LTDL_LANES 0
#endif
template <int W>
struct LaneVector {
  using type = double;
};
#if TRIPODYN_LTDL_LANES
template <>
struct LaneVector<2> {
  typedef double type __attribute__((vector_size(16)));
};
template <>
struct LaneVector<4> {
  typedef double type __attribute__((vector_size(32)));
};
#endif

/// Whether the lanes can run here: AVX2, without FMA (g++'s "avx2" does not
/// enable it, so nothing is contracted and the bits are those of the loop).
inline bool lanes_supported() noexcept {
#if TRIPODYN_LTDL_LANES && defined(__AVX2__)
  return true;
#elif TRIPODYN_LTDL_LANES
  // __builtin_cpu_init: a static constructor of the program's may get here first
  static const bool avx2 = (__builtin_cpu_init(), __builtin_cpu_supports("avx2"));
  return avx2;
#else
  return false;
#endif
}
#if TRIPODYN_LTDL_LANES
#define TRIPODYN_LANES_TARGET __attribute__((target("avx2")))
#else
#define TRIPODYN_LANES_TARGET
#endif

}  // namespace detail

/// L^T D L factorisation of an N x N symmetric matrix H over a coordinate
/// tree (H = L^T diag(d) L, L unit lower triangular with the tree's sparsity:
/// no fill-in), for a parent array known at compile time (parent[k] < k, -1
/// for roots; H must be zero off the ancestor pairs; only its lower triangle
/// is read). The operations (detail::LtdlOp, left-looking) are expanded into
/// straight-line code (no index chasing), which is what makes tripod15's
/// factorisation a few hundred multiply-adds. Repeated branches (detail::RepeatedBranches: the legs of a
/// tripod) share one expansion: with g++ and two to four branches, the
/// branches run side by side, branch r in lane r of a vector (their rows,
/// their pivots and their sweeps are the same operations on other entries),
/// and each branch's fold into the trunk (its sums of products, in lanes) is
/// then subtracted lane by lane, the last branch first, so the results are
/// the same bits as one branch at a time; otherwise one expansion runs in a
/// loop over the branches. No
/// allocation; a pivot at or below the relative tolerance stops the
/// factorisation and is reported with its index.
///
/// Storage: L's entries packed in the order of the ancestor pairs (the
/// trunk's, then each branch's in turn; with lanes, the branches' entry q
/// as one vector, lane r for branch r), d by coordinate. Every expanded
/// piece (the trunk's rows, one branch's rows and their fold into the trunk,
/// a sweep) works on a local array that nothing else can see, with constant
/// indices, and writes its results once: the compiler then keeps the entries
/// in registers instead of storing and reloading each one (it cannot know
/// that a member it writes is not one it reads next), which had made the
/// factorisation (Featherstone's right-looking loops over members) eleven
/// instructions per multiply-add and the solve a chain of store-to-load
/// forwards.
/// LanesWhenSupported = false keeps the loop over the branches even where
/// the lanes could run (the tests compare the two).
template <int N, std::array<int, N> Parent, bool LanesWhenSupported = true>
class UnrolledLtdl {
 public:
  using MatrixType = Eigen::Matrix<double, N, N>;
  using VectorType = Eigen::Matrix<double, N, 1>;
  static_assert(is_topological(Parent), "the parent array must be topologically numbered (parent[k] < k)");

  /// How the coordinates split into a trunk and repeated branches.
  static constexpr detail::RepeatedBranches branches = detail::repeated_branches(Parent);

  FactorizationInfo factorize(const MatrixType& H, const PivotOptions& opt = {}) {
    return factorize_impl<false>(H, opt);
  }

  /// Whether factorize_from_lanes reads a model's branch lanes of this
  /// layout (the generated M::mass_matrix_lanes_layout): the same trunk,
  /// branches and vector width as this factorisation's. On every compiler:
  /// where the lanes are not compiled in (not g++ on x86-64), the branches'
  /// rows are unpacked and factorised by the loop.
  template <class Layout>
  static constexpr bool reads_branch_lanes(const Layout& layout) {
    return kBranchLanes && layout.trunk == kTrunk && layout.length == branches.length &&
           layout.branches == branches.count && layout.width == kLayoutWidth;
  }
  /// factorize(H) where H holds the trunk's rows only and `lanes` the
  /// branches' rows as the lanes read them (M::mass_matrix_lanes: leg 0's
  /// entry (kTrunk + x, j) and the other branches' in slot
  /// x (kTrunk + length) + j): vectors loaded, not gathered entry by entry.
  /// The same operations, so the same bits as factorize of the whole H.
  /// Where the loop over the branches runs instead (no lanes compiled in,
  /// no AVX2, or a singular pivot), it first copies the branches' rows from
  /// `lanes` into H.
  FactorizationInfo factorize_from_lanes(MatrixType& H, const double* lanes, const PivotOptions& opt = {}) {
    static_assert(kBranchLanes, "factorize_from_lanes: no two to four repeated branches here");
    lanes_in_ = lanes;
    return factorize_impl<true>(H, opt);
  }

 private:
  template <bool FromLanes>
  FactorizationInfo factorize_impl(std::conditional_t<FromLanes, MatrixType&, const MatrixType&> H,
                                   const PivotOptions& opt) {
    info_ = FactorizationInfo{};
    info_.min_pivot_ratio = 1.0;
    tolerance_ = opt.relative_tolerance;
    reference_ = opt.reference_diagonal;
    max_inverse_ratio_ = 1.0;
    // Coordinates from the last down (Featherstone's order): the branches
    // from the last one, then the trunk; the first singular pivot stops it.
    // In lanes, a singular pivot in any branch sends all of them through
    // the loop, which finds which one is first and reports what was
    // computed before it, exactly as without lanes.
    bool regular = false;
    if constexpr (kLanes)
      if (run_lanes()) regular = factorize_branches_in_lanes<FromLanes>(H);  // reads the trunk's entries from H itself
    if (!regular) {
      if constexpr (FromLanes) unpack_branch_lanes(lanes_in_, H);
      // The trunk's part of H, into which the branches fold one by one.
      copy_trunk_entries<false>(H);
      regular = true;
      for (int r = branches.count - 1; r >= 0 && regular; --r) regular = factorize_branch(H, r);
      if constexpr (kLanes) {  // for the solve in lanes (a singular pivot sent the lanes here)
        if (run_lanes()) {
          for (int x = 0; x < branches.length; ++x)
            for (int r = 0; r < kWidth; ++r) inv_d_lanes_[x][r] = inv_d_[kTrunk + lane_branch(r) * branches.length + x];
        }
      }
    }
    if (regular) factorize_trunk(H);
    if (const double ratio = 1.0 / max_inverse_ratio_; ratio < info_.min_pivot_ratio) info_.min_pivot_ratio = ratio;
    return info_;
  }
  /// Slot of entry (i, j) of branch 0 in the lanes of factorize_from_lanes.
  static constexpr std::size_t lane_slot(int i, int j) {
    return static_cast<std::size_t>(kLayoutWidth) * static_cast<std::size_t>((i - kTrunk) * (kTrunk + branches.length) + j);
  }

 public:
  /// The branches' rows of H (below the diagonal) from lanes as
  /// factorize_from_lanes reads them: for the loop over the branches, and
  /// for whoever wants the lower triangle itself.
  static void unpack_branch_lanes(const double* lanes, MatrixType& H) {
    for (int x = 0; x < branches.length; ++x)
      for (int j = 0; j <= kTrunk + x; ++j)
        for (int r = 0; r < branches.count; ++r) {
          const int shift = r * branches.length, i = kTrunk + x + shift, col = j < kTrunk ? j : j + shift;
          H(i, col) = lanes[lane_slot(kTrunk + x, j) + static_cast<std::size_t>(r)];
        }
  }

  /// B := H^-1 B. One right-hand side (forward dynamics) runs the branch
  /// loop, whose small code keeps that hot path in L1i; several (A and B,
  /// the contact Schur complement) run the full expansion per column, with
  /// no loop or call overhead, its code amortised over the columns. Both
  /// give the same bits.
  template <class Derived>
  void solve_in_place(const Eigen::MatrixBase<Derived>& B_) const {
    auto& B = const_cast<Eigen::MatrixBase<Derived>&>(B_);  // Eigen's idiom for writable expressions
    for (Eigen::Index c = 0; c < B.cols(); ++c) {
      std::array<double, N> x;
      for (int i = 0; i < N; ++i) x[i] = B(i, c);
      if constexpr (Derived::ColsAtCompileTime == 1) {
        if constexpr (kLanes) {
          if (run_lanes()) {
            solve_in_lanes(x);
          } else {
            solve_looped(x);
          }
        } else {
          solve_looped(x);
        }
      } else {
        solve_expanded(x);
      }
      for (int i = 0; i < N; ++i) B(i, c) = x[i];
    }
  }
  VectorType solve(const VectorType& b) const {
    VectorType x = b;
    solve_in_place(x);
    return x;
  }
  MatrixType matrixL() const {
    MatrixType L = MatrixType::Identity();
    for (std::size_t p = 0; p < kPairs; ++p) L(kPairList[p].first, kPairList[p].second) = L_[slot(p)];
    return L;
  }
  VectorType vectorD() const { return Eigen::Map<const VectorType>(d_.data()); }
  const FactorizationInfo& info() const noexcept { return info_; }

 private:
  // The expanded operations and pairs are those of the trunk and the first branch
  // (kTree, a tree of kSize coordinates); the other branches reuse them with
  // their coordinates shifted (at()). Without repeated branches the trunk is
  // the whole tree.
  static constexpr int kTrunk = branches.trunk;
  static constexpr int kSize = kTrunk + branches.length;
  static constexpr std::array<int, kSize> kTree = detail::leading_parents<kSize>(Parent);
  static constexpr std::array<int, kTrunk> kTrunkTree = detail::leading_parents<kTrunk>(Parent);
  static constexpr int kBranchOps = detail::ltdl_op_count(kTree, kTrunk, true);
  static constexpr std::array<detail::LtdlOp, kBranchOps> kBranchOpList = detail::ltdl_ops<kSize, kBranchOps>(kTree, kTrunk, true);
  static constexpr int kTrunkOps = detail::ltdl_op_count(kTree, kTrunk, false);
  static constexpr std::array<detail::LtdlOp, kTrunkOps> kTrunkOpList = detail::ltdl_ops<kSize, kTrunkOps>(kTree, kTrunk, false);
  static constexpr int kSubPairs = detail::ancestor_pair_count(kTree);
  static constexpr std::array<std::pair<int, int>, kSubPairs> kSubPairList = detail::ancestor_pairs<kSize, kSubPairs>(kTree);
  static constexpr int kTrunkPairs = detail::ancestor_pair_count(kTrunkTree);
  static constexpr int kBranchPairs = kSubPairs - kTrunkPairs;  // listed last: k ascending
  static constexpr int kPairs = detail::ancestor_pair_count(Parent);
  static constexpr std::array<std::pair<int, int>, kPairs> kPairList = detail::ancestor_pairs<N, kPairs>(Parent);
  /// The L sweeps' order of the pairs (detail::root_first).
  static constexpr std::array<std::size_t, kPairs> kPairsRootFirst = detail::root_first(kPairList);
  static constexpr std::array<std::size_t, kSubPairs> kSubPairsRootFirst = detail::root_first(kSubPairList);

  /// Lanes: two to four repeated branches, side by side (g++ only).
  /// Two to four repeated branches: a model's mass_matrix_lanes writes
  /// their rows in vectors of kLayoutWidth (generator: branch_lane_layout),
  /// on every compiler; factorize_from_lanes reads that layout.
  static constexpr bool kBranchLanes = branches.count >= 2 && branches.count <= 4;
  static constexpr int kLayoutWidth = !kBranchLanes ? 1 : branches.count == 2 ? 2 : 4;
  static constexpr bool kLanes = TRIPODYN_LTDL_LANES && kBranchLanes;
  static constexpr int kWidth = kLanes ? kLayoutWidth : 1;
  using Lanes = typename detail::LaneVector<kWidth>::type;
  /// The branch in lane r: a lane beyond the branches repeats branch 0
  /// (tripod15: lanes A, B, C, A), so that it computes nothing new, fails
  /// no pivot and changes no maximum.
  static constexpr int lane_branch(int r) noexcept { return r < branches.count ? r : 0; }
  static bool run_lanes() noexcept { return LanesWhenSupported && detail::lanes_supported(); }
  /// Where pair p of kPairList is kept in L_: at p, except that with lanes
  /// branch r's pair q (q-th of its own) is lane r of the q-th vector after
  /// the trunk's pairs (rounded up to whole vectors); so branch 0's pair is
  /// where its vector starts.
  static constexpr std::size_t kLaneBase = (kTrunkPairs + kWidth - 1) / kWidth * kWidth;
  static constexpr std::size_t kSlots = kLanes ? kLaneBase + std::size_t{kBranchPairs} * kWidth : kPairs;
  static constexpr std::size_t slot(std::size_t p) noexcept {
    if constexpr (kLanes) {  // (without lanes kBranchPairs may be 0)
      if (p >= static_cast<std::size_t>(kTrunkPairs)) {
        const std::size_t b = p - static_cast<std::size_t>(kTrunkPairs);
        return kLaneBase + b % kBranchPairs * kWidth + b / kBranchPairs;
      }
    }
    return p;
  }
  /// Coordinate X of kTree in the branch shifted by `shift` (trunk coordinates stay).
  template <int X>
  static int at([[maybe_unused]] int shift) noexcept {
    if constexpr (X >= kTrunk) {
      return X + shift;
    } else {
      return X;
    }
  }

  /// Where pair q of kSubPairList lives in L_ for branch r: the trunk's
  /// pairs once, branch r's after the r branches before it.
  template <std::size_t Q>
  static std::size_t stored([[maybe_unused]] int r) noexcept {
    if constexpr (Q >= static_cast<std::size_t>(kTrunkPairs)) {
      return Q + static_cast<std::size_t>(r * kBranchPairs);
    } else {
      return Q;
    }
  }
  /// That packing is kPairList's order (so the expanded solve indexes L_ by
  /// pair): branch r's pairs are the first branch's, shifted.
  static constexpr bool packing_is_pair_order() {
    for (int r = 0; r < branches.count; ++r)
      for (int q = kTrunkPairs; q < kSubPairs; ++q) {
        const auto [k, i] = kSubPairList[static_cast<std::size_t>(q)];
        const int s = r * branches.length;
        const auto expect = std::pair<int, int>{k >= kTrunk ? k + s : k, i >= kTrunk ? i + s : i};
        if (kPairList[static_cast<std::size_t>(q + r * kBranchPairs)] != expect) return false;
      }
    return kTrunkPairs + branches.count * kBranchPairs == kPairs;
  }
  static_assert(packing_is_pair_order(), "L_ must hold the pairs in kPairList's order");

  /// Index of pair (k, i) (i an ancestor of k) in kSubPairList.
  static constexpr std::size_t sub_pair(int k, int i) {
    for (std::size_t q = 0; q < kSubPairs; ++q)
      if (kSubPairList[q] == std::pair<int, int>{k, i}) return q;
    throw "not an ancestor pair";  // only ever evaluated at compile time: a compile error
  }

  /// The entries one expanded piece of the factorisation works on, in
  /// kTree's numbering (u: the sums before the division by the pivot; a: L);
  /// a local, so that they live in registers.
  struct Work {
    std::array<double, kSubPairs> u, a;
    std::array<double, kSize> d, inv_d;
    double product;  ///< a fold's sum of products for the entry at hand
  };

  /// Operation Op of a piece on branch r (r only shifts branch coordinates),
  /// or, with a LaneWork (Sum: Lanes), of the branches' rows on every
  /// branch at once, the pivots' findings kept in `lanes` (a LanePivots).
  template <const auto& Ops, std::size_t Op, bool FromLanes = false, class WorkType, class Sum,
            class Pivots = std::nullptr_t>
  [[gnu::always_inline]] bool run(const MatrixType& H, int r, WorkType& w, Sum& sum, Pivots* lanes = nullptr) {
    constexpr bool in_lanes = !std::is_same_v<WorkType, Work>;
    constexpr detail::LtdlOp op = Ops[Op];
    constexpr bool diagonal = op.i == op.j;
    constexpr std::size_t ij = diagonal ? 0 : sub_pair(op.i, op.j);  // (i, j) among the pairs
    const int shift = r * branches.length;
    if constexpr (op.kind == detail::LtdlOp::from_h && in_lanes && FromLanes) {
      load(sum, lanes_in_ + lane_slot(at<op.i>(0), at<op.j>(0)));
    } else if constexpr (op.kind == detail::LtdlOp::from_h && in_lanes) {
      gather(sum, [&](int b) { return H(at<op.i>(b * branches.length), at<op.j>(b * branches.length)); });
    } else if constexpr (op.kind == detail::LtdlOp::from_h) {
      sum = H(at<op.i>(shift), at<op.j>(shift));
    } else if constexpr (op.kind == detail::LtdlOp::from_trunk) {
      static_assert(!in_lanes, "the branches' rows read H, not the trunk");
      sum = diagonal ? d_[op.i] : L_[ij];
    } else if constexpr (op.kind == detail::LtdlOp::subtract) {
      constexpr std::size_t ki = sub_pair(op.k, op.i), kj = sub_pair(op.k, op.j);
      sum -= w.a[ki] * w.u[kj];
    } else if constexpr (op.kind == detail::LtdlOp::product) {
      static_assert(!in_lanes, "the folds are subtracted lane by lane (factorize_branches_in_lanes)");
      constexpr std::size_t ki = sub_pair(op.k, op.i), kj = sub_pair(op.k, op.j);
      if constexpr (detail::starts_fold_sum(Ops, Op)) {
        w.product = w.a[ki] * w.u[kj];
      } else {
        w.product += w.a[ki] * w.u[kj];
      }
    } else if constexpr (op.kind == detail::LtdlOp::to_work) {
      (diagonal ? w.d[op.i] : w.u[ij]) = sum;
    } else if constexpr (op.kind == detail::LtdlOp::to_trunk) {
      static_assert(!in_lanes, "the folds are subtracted lane by lane (factorize_branches_in_lanes)");
      (diagonal ? d_[op.i] : L_[ij]) = sum - w.product;
    } else if constexpr (op.kind == detail::LtdlOp::pivot && in_lanes) {
      pivot_in_lanes<op.i, FromLanes>(H, w, *lanes);
    } else if constexpr (op.kind == detail::LtdlOp::pivot) {
      const int k = at<op.i>(shift);
      return pivot(k, w.d[op.i], H(k, k), w.inv_d[op.i]);
    } else {
      w.a[ij] = w.u[ij] * w.inv_d[op.i];
    }
    return true;
  }

  /// The pivot test of the file comment on d_k, H_kk; 1 / d_k if it passes.
  [[gnu::always_inline]] bool pivot(int k, double dk, double hkk, double& inv_dk) {
    bool singular = !(dk > tolerance_ * hkk) || !(hkk > 0.0) || !std::isfinite(dk);
    if (reference_) {
      const double ref = reference_[k];
      if (ref > 0.0 && !(hkk / ref >= info_.min_pivot_ratio)) info_.min_pivot_ratio = hkk / ref;
      singular = singular || !(hkk > tolerance_ * ref);
    }
    if (singular) return report_singular(k, dk, hkk);
    inv_dk = 1.0 / dk;
    // max of H_kk / d_k, so that the ratio d_k / H_kk costs no division per
    // pivot; a comparison, not std::fmax, which g++ calls in libm (spilling
    // every register) and which is not needed: both are finite here.
    const double inverse_ratio = hkk * inv_dk;
    if (inverse_ratio > max_inverse_ratio_) max_inverse_ratio_ = inverse_ratio;
    return true;
  }

  /// The first singular pivot, reported (out of line: rare, and kept out of
  /// the registers of the expanded code around it).
  [[gnu::cold, gnu::noinline]] bool report_singular(int k, double dk, double hkk) {
    const double ratio = hkk > 0.0 ? dk / hkk : 0.0;
    if (!(ratio >= info_.min_pivot_ratio)) info_.min_pivot_ratio = ratio;  // NaN-safe
    info_.status = Status::singular_mass_matrix;
    info_.index = k;
    info_.pivot = dk;
    return false;
  }

  // Not inlined: the point is that a branch's operations exist once in the
  // code, and g++ peels a loop of two branches (tripod12) into two inlined
  // copies, #pragma GCC unroll 1 or not.
  /// Branch r's rows, then their fold into the trunk's entries.
  [[gnu::noinline]] bool factorize_branch(const MatrixType& H, int r) {
    const int shift = r * branches.length;
    Work w{};  // zeros: never read before written, but g++ cannot see that through the early exits
    double sum = 0.0;
    if (!detail::unrolled_while<kBranchOps>(
            [&]<std::size_t Op>() __attribute__((always_inline)) { return run<kBranchOpList, Op>(H, r, w, sum); }))
      return false;
    detail::unrolled_while<kBranchPairs>([&]<std::size_t P>() {
      L_[slot(stored<kTrunkPairs + P>(r))] = w.a[kTrunkPairs + P];
      return true;
    });
    detail::unrolled_while<branches.length>([&]<std::size_t X>() {
      d_[kTrunk + shift + X] = w.d[kTrunk + X];
      inv_d_[kTrunk + shift + X] = w.inv_d[kTrunk + X];
      return true;
    });
    return true;
  }
  /// Whether trunk entry (i, j) receives a fold (some branch coordinate
  /// has i as an ancestor).
  static constexpr bool folded(int i, int j) {
    for (const detail::LtdlOp& op : kBranchOpList)
      if (op.kind == detail::LtdlOp::from_trunk && op.i == i && op.j == j) return true;
    return false;
  }
  /// The trunk's entries of H into L_ and d_ (UnfoldedOnly: those that no
  /// fold writes).
  template <bool UnfoldedOnly>
  [[gnu::always_inline]] void copy_trunk_entries(const MatrixType& H) {
    detail::unrolled_while<kTrunkPairs>([&]<std::size_t P>() {
      constexpr auto ki = kPairList[P];
      if constexpr (!UnfoldedOnly || !folded(ki.first, ki.second)) L_[P] = H(ki.first, ki.second);
      return true;
    });
    if constexpr (UnfoldedOnly) {
      detail::unrolled_while<kTrunk>([&]<std::size_t K>() {
        if constexpr (!folded(K, K)) d_[K] = H(K, K);
        return true;
      });
    } else {
      for (int k = 0; k < kTrunk; ++k) d_[k] = H(k, k);  // a loop: unrolled, g++ no longer inlined leg3's factorize
    }
  }
  /// The trunk's rows, from its entries with every branch folded in. (One
  /// template for this and factorize_branch, the two differing only in
  /// their ranges, cost tripod15's factorisation 24 instructions more.)
  void factorize_trunk(const MatrixType& H) {
    Work w{};  // zeros: never read before written, but g++ cannot see that through the early exits
    double sum = 0.0;
    if (!detail::unrolled_while<kTrunkOps>(
            [&]<std::size_t Op>() __attribute__((always_inline)) { return run<kTrunkOpList, Op>(H, 0, w, sum); }))
      return;
    detail::unrolled_while<kTrunkPairs>([&]<std::size_t P>() {
      L_[P] = w.a[P];
      return true;
    });
    detail::unrolled_while<kTrunk>([&]<std::size_t X>() {
      d_[X] = w.d[X];
      inv_d_[X] = w.inv_d[X];
      return true;
    });
  }

  // ---- The repeated branches side by side (kLanes) ----

  /// v's lane r := f(the branch in lane r).
  template <class F, std::size_t... R>
  [[gnu::always_inline]] static void gather(Lanes& v, F&& f, std::index_sequence<R...>) {
    v = Lanes{f(lane_branch(static_cast<int>(R)))...};
  }
  template <class F>
  [[gnu::always_inline]] static void gather(Lanes& v, F&& f) {
    gather(v, f, std::make_index_sequence<kWidth>{});
  }
  [[gnu::always_inline]] static void load(Lanes& v, const double* p) { __builtin_memcpy(&v, p, sizeof v); }
  [[gnu::always_inline]] static void store(double* p, const Lanes& v) { __builtin_memcpy(p, &v, sizeof v); }

  /// The branches' entries of Work, one lane per branch.
  struct LaneWork {
    std::array<Lanes, kSubPairs> u, a;
    std::array<Lanes, kSize> d, inv_d;
  };
  using LaneMask = decltype(Lanes{} > Lanes{});
  /// What the pivots of the lanes found: a lane singular anywhere, the
  /// largest H_kk / d_k and the smallest H_kk / H_kk(ref).
  struct LanePivots {
    LaneMask singular{};
    Lanes max_inverse_ratio = Lanes{} + 1.0, min_reference_ratio = Lanes{} + 1.0;
  };

  /// pivot() on every lane: the same tests, remembered instead of stopping.
  template <int X, bool FromLanes>
  [[gnu::always_inline]] void pivot_in_lanes(const MatrixType& H, LaneWork& w, LanePivots& p) {
    Lanes hkk;
    if constexpr (FromLanes) {
      load(hkk, lanes_in_ + lane_slot(at<X>(0), at<X>(0)));
    } else {
      gather(hkk, [&](int r) { return H(at<X>(r * branches.length), at<X>(r * branches.length)); });
    }
    const Lanes dk = w.d[X];
    // dk - dk == 0: finite (NaN for an infinity or a NaN)
    p.singular |= ~(dk > tolerance_ * hkk) | ~(hkk > 0.0) | ~(dk - dk == 0.0);
    if (reference_) {
      Lanes ref;
      gather(ref, [&](int r) { return reference_[at<X>(r * branches.length)]; });
      p.singular |= ~(hkk > tolerance_ * ref);
      const Lanes ratio = hkk / ref;
      p.min_reference_ratio = ((ref > 0.0) & (ratio < p.min_reference_ratio)) ? ratio : p.min_reference_ratio;
    }
    w.inv_d[X] = 1.0 / dk;
    const Lanes inverse_ratio = hkk * w.inv_d[X];
    p.max_inverse_ratio = inverse_ratio > p.max_inverse_ratio ? inverse_ratio : p.max_inverse_ratio;
  }

  /// A branch's operations: its rows, then its fold into the trunk.
  static constexpr int kBranchRowOps = detail::first_of_kind(kBranchOpList, detail::LtdlOp::from_trunk);
  static constexpr int kFoldOps = kBranchOps - kBranchRowOps;

  /// Every branch's rows in lanes, then their folds into the trunk's
  /// entries: each entry's sum of products p = Σ_k a_ki u_kj in lanes (lane
  /// r: branch r's sum, the same operations as the loop's), subtracted from
  /// the last branch to the first, as the loop over the branches does. The
  /// trunk's entries come from H: all folds are subtracted here at once, so
  /// no copy of them is needed first (the loop's). False, with nothing
  /// written, if a pivot of any branch is singular.
  template <bool FromLanes>
  [[gnu::noinline]] TRIPODYN_LANES_TARGET bool factorize_branches_in_lanes(const MatrixType& H) {
    LaneWork w;
    Lanes sum{};
    LanePivots pivots{};
    detail::unrolled_while<kBranchRowOps>([&]<std::size_t Op>() __attribute__((always_inline)) {
      return run<kBranchOpList, Op, FromLanes>(H, 0, w, sum, &pivots);
    });
    bool singular = false;
    for (int r = 0; r < kWidth; ++r) singular |= pivots.singular[r] != 0;
    if (singular) return false;
    for (int r = 0; r < kWidth; ++r) {
      if (pivots.max_inverse_ratio[r] > max_inverse_ratio_) max_inverse_ratio_ = pivots.max_inverse_ratio[r];
      if (pivots.min_reference_ratio[r] < info_.min_pivot_ratio) info_.min_pivot_ratio = pivots.min_reference_ratio[r];
    }
    Lanes product{};
    detail::unrolled_while<kFoldOps>([&]<std::size_t F>() __attribute__((always_inline)) {
      constexpr detail::LtdlOp op = kBranchOpList[kBranchRowOps + F];
      constexpr bool diagonal = op.i == op.j;
      constexpr std::size_t ij = diagonal ? 0 : sub_pair(op.i, op.j);
      if constexpr (op.kind == detail::LtdlOp::product) {
        constexpr std::size_t ki = sub_pair(op.k, op.i), kj = sub_pair(op.k, op.j);
        if constexpr (detail::starts_fold_sum(kBranchOpList, kBranchRowOps + F)) {
          product = w.a[ki] * w.u[kj];
        } else {
          product += w.a[ki] * w.u[kj];
        }
      } else if constexpr (op.kind == detail::LtdlOp::to_trunk) {
        double entry = H(op.i, op.j);  // every branch's fold at once: from H, not from a copy of it
        detail::unrolled_while<branches.count>([&]<std::size_t R>() {
          entry -= product[branches.count - 1 - R];
          return true;
        });
        (diagonal ? d_[op.i] : L_[ij]) = entry;
      }
      return true;
    });
    copy_trunk_entries<true>(H);
    detail::unrolled_while<kBranchPairs>([&]<std::size_t P>() {
      store(&L_[slot(kTrunkPairs + P)], w.a[kTrunkPairs + P]);
      return true;
    });
    detail::unrolled_while<branches.length>([&]<std::size_t X>() {
      inv_d_lanes_[X] = w.inv_d[kTrunk + X];
      for (int r = 0; r < branches.count; ++r) {
        d_[kTrunk + r * branches.length + X] = w.d[kTrunk + X][r];
        inv_d_[kTrunk + r * branches.length + X] = w.inv_d[kTrunk + X][r];
      }
      return true;
    });
    return true;
  }

  /// solve_looped with the branches side by side: the branches' L^T sweeps
  /// in lanes, their products into the trunk subtracted lane by lane (the
  /// last branch first), the trunk's sweeps, then the branches' D and L
  /// sweeps in lanes. The same operations in the same order for every
  /// entry: the same bits.
  [[gnu::noinline]] TRIPODYN_LANES_TARGET void solve_in_lanes(std::array<double, N>& x) const {
    std::array<Lanes, branches.length> xb;  // coordinate X of branch r in lane r
    detail::unrolled_while<branches.length>([&]<std::size_t X>() {
      gather(xb[X], [&](int r) { return x[kTrunk + r * branches.length + X]; });
      return true;
    });
    std::array<double, kTrunk> xt;
    for (int i = 0; i < kTrunk; ++i) xt[i] = x[i];
    std::array<Lanes, kBranchPairs> products;  // L_ki x_k of the pairs whose i is in the trunk
    detail::unrolled_while<kBranchPairs>([&]<std::size_t P>() {
      constexpr std::size_t q = kSubPairs - 1 - P;
      constexpr std::pair<int, int> ki = kSubPairList[q];
      Lanes l;
      load(l, &L_[slot(q)]);
      if constexpr (ki.second >= kTrunk) {
        xb[ki.second - kTrunk] -= l * xb[ki.first - kTrunk];
      } else {
        products[q - kTrunkPairs] = l * xb[ki.first - kTrunk];
      }
      return true;
    });
    detail::unrolled_while<branches.count>([&]<std::size_t R>() {
      detail::unrolled_while<kBranchPairs>([&]<std::size_t P>() {
        constexpr std::size_t q = kSubPairs - 1 - P;
        constexpr std::pair<int, int> ki = kSubPairList[q];
        if constexpr (ki.second < kTrunk) xt[ki.second] -= products[q - kTrunkPairs][branches.count - 1 - R];
        return true;
      });
      return true;
    });
    sweep_trunk_entries(xt);
    for (int X = 0; X < branches.length; ++X) xb[X] *= inv_d_lanes_[X];
    detail::unrolled_while<kBranchPairs>([&]<std::size_t P>() {
      constexpr std::size_t q = kSubPairsRootFirst[kTrunkPairs + P];
      constexpr std::pair<int, int> ki = kSubPairList[q];
      Lanes l;
      load(l, &L_[slot(q)]);
      if constexpr (ki.second >= kTrunk) {
        xb[ki.first - kTrunk] -= l * xb[ki.second - kTrunk];
      } else {
        xb[ki.first - kTrunk] -= l * xt[ki.second];
      }
      return true;
    });
    for (int i = 0; i < kTrunk; ++i) x[i] = xt[i];
    detail::unrolled_while<branches.length>([&]<std::size_t X>() {
      for (int r = 0; r < branches.count; ++r) x[kTrunk + r * branches.length + X] = xb[X][r];
      return true;
    });
  }

  // L^T z = b from the last row up, then D, then L x = y from the first row
  // down, each row's ancestors from the root (kPairsRootFirst; the
  // branches after the trunk).
  void solve_looped(std::array<double, N>& x) const {
    for (int r = branches.count - 1; r >= 0; --r) sweep_branch<true>(x, r);
    sweep_trunk(x);
    for (int r = 0; r < branches.count; ++r) sweep_branch<false>(x, r);
  }
  /// One sweep over branch r's pairs (transposed: L^T, from its last pair),
  /// on a local copy of the coordinates it touches (the trunk's and its own).
  template <bool Transposed>
  [[gnu::noinline]] void sweep_branch(std::array<double, N>& x, int r) const {
    const int shift = r * branches.length;
    std::array<double, kSize> w;
    detail::unrolled_while<kSize>([&]<std::size_t X>() {
      w[X] = x[at<X>(shift)];
      return true;
    });
    detail::unrolled_while<kBranchPairs>([&]<std::size_t P>() {
      constexpr std::size_t q = Transposed ? kSubPairs - 1 - P : kSubPairsRootFirst[kTrunkPairs + P];
      constexpr std::pair<int, int> ki = kSubPairList[q];
      const double l = L_[slot(stored<q>(r))];
      if constexpr (Transposed) {
        w[ki.second] -= l * w[ki.first];
      } else {
        w[ki.first] -= l * w[ki.second];
      }
      return true;
    });
    detail::unrolled_while<kSize>([&]<std::size_t X>() {
      x[at<X>(shift)] = w[X];
      return true;
    });
  }
  /// The trunk's L^T sweep, D (the branches' part too: x is at hand here,
  /// and a loop of its own in solve_looped cost 13 instructions more) and
  /// the trunk's L sweep, between the branches' sweeps.
  void sweep_trunk(std::array<double, N>& x) const {
    std::array<double, kTrunk> w;
    for (int i = 0; i < kTrunk; ++i) w[i] = x[i];
    for (int i = kTrunk; i < N; ++i) x[i] *= inv_d_[i];
    sweep_trunk_entries(w);
    for (int i = 0; i < kTrunk; ++i) x[i] = w[i];
  }
  /// The trunk's L^T sweep, its D and its L sweep, on its entries alone.
  [[gnu::always_inline]] void sweep_trunk_entries(std::array<double, kTrunk>& w) const {
    detail::unrolled_while<kTrunkPairs>([&]<std::size_t P>() {
      constexpr std::pair<int, int> ki = kPairList[kTrunkPairs - 1 - P];
      w[ki.second] -= L_[kTrunkPairs - 1 - P] * w[ki.first];
      return true;
    });
    for (int i = 0; i < kTrunk; ++i) w[i] *= inv_d_[i];
    detail::unrolled_while<kTrunkPairs>([&]<std::size_t P>() {
      constexpr std::size_t p = kPairsRootFirst[P];
      constexpr std::pair<int, int> ki = kPairList[p];
      w[ki.first] -= L_[p] * w[ki.second];
      return true;
    });
  }
  // The same sweeps over the whole tree's pair list, fully expanded (x is a
  // local of solve_in_place's, so it stays in registers).
  void solve_expanded(std::array<double, N>& x) const {
    detail::unrolled_while<kPairs>([&]<std::size_t P>() {
      constexpr std::pair<int, int> ki = kPairList[kPairs - 1 - P];
      x[ki.second] -= L_[slot(kPairs - 1 - P)] * x[ki.first];
      return true;
    });
    for (int i = 0; i < N; ++i) x[i] *= inv_d_[i];
    detail::unrolled_while<kPairs>([&]<std::size_t P>() {
      constexpr std::size_t p = kPairsRootFirst[P];
      constexpr std::pair<int, int> ki = kPairList[p];
      x[ki.first] -= L_[slot(p)] * x[ki.second];
      return true;
    });
  }

  alignas(32) std::array<double, kSlots> L_{};  ///< L's entries below the diagonal, where slot() puts them
  std::array<Lanes, branches.length> inv_d_lanes_{};     ///< with lanes: 1 / d_k of the branches' coordinate x, lane r for branch r
  std::array<double, N> d_{};       ///< the pivots d_k
  std::array<double, N> inv_d_{};   ///< 1 / d_k
  double tolerance_ = 0.0, max_inverse_ratio_ = 1.0;
  const double* reference_ = nullptr;
  const double* lanes_in_ = nullptr;  ///< the branches' rows, read during factorize_from_lanes only
  FactorizationInfo info_{};
};

/// The factorisation of M's mass matrix: the tree LTDL over M::parent when
/// M::has_tree_parents, else the dense LTDL (chain parents); in both cases
/// unrolled at compile time (UnrolledLtdl).
template <GeneratedModel M>
class MassMatrixFactorization {
 public:
  static constexpr bool sparse = M::has_tree_parents;
  static_assert(!M::has_tree_parents || is_topological(M::parent),
                "M::has_tree_parents is true but M::parent is not topologically numbered (parent[k] < k)");

  /// The parent array the factorisation uses.
  static constexpr std::array<int, M::nq> tree() noexcept {
    if constexpr (M::has_tree_parents) {
      std::array<int, M::nq> p{};
      for (std::size_t k = 0; k < p.size(); ++k) p[k] = M::parent[k];
      return p;
    } else {
      return chain_parents<M::nq>();
    }
  }

  FactorizationInfo factorize(const Matrix<M>& D, const PivotOptions& opt = {}) { return ltdl_.factorize(D, opt); }
  /// UnrolledLtdl::factorize_from_lanes (the model's mass_matrix_lanes).
  FactorizationInfo factorize_from_lanes(Matrix<M>& D_trunk, const double* lanes, const PivotOptions& opt = {}) {
    return ltdl_.factorize_from_lanes(D_trunk, lanes, opt);
  }
  template <class Derived>
  void solve_in_place(const Eigen::MatrixBase<Derived>& B) const {
    ltdl_.solve_in_place(B);
  }
  Vector<M> solve(const Vector<M>& b) const { return ltdl_.solve(b); }
  using Ltdl = UnrolledLtdl<M::nq, tree()>;
  const Ltdl& ltdl() const noexcept { return ltdl_; }
  const FactorizationInfo& info() const noexcept { return ltdl_.info(); }

 private:
  UnrolledLtdl<M::nq, tree()> ltdl_;
};

}  // namespace tripodyn
