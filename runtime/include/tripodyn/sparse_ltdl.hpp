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

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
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

/// Result of a factorisation.
struct FactorizationInfo {
  Status status = Status::ok;
  int pivot_index = -1;          ///< coordinate of the first (highest-index) failing pivot, -1 if ok
  double pivot = 0.0;            ///< value of that pivot
  double min_pivot_ratio = 0.0;  ///< min_k of d_k / H_kk and H_kk / H_kk(ref) over the pivots computed
  constexpr bool ok() const noexcept { return status == Status::ok; }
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

/// One step of the tree LTDL, fixed at compile time by the parent array.
struct LtdlStep {
  enum Kind : int { pivot, start_row, update, store } kind;
  int k, i, j;
};

template <std::size_t N>
constexpr int ltdl_step_count(const std::array<int, N>& parent) {
  int n = 0;
  for (int k = static_cast<int>(N) - 1; k >= 0; --k) {
    ++n;
    for (int i = parent[static_cast<std::size_t>(k)]; i != -1; i = parent[static_cast<std::size_t>(i)]) {
      n += 2;
      for (int j = i; j != -1; j = parent[static_cast<std::size_t>(j)]) ++n;
    }
  }
  return n;
}

/// Featherstone's LTDL (RBDA sec. 6.5) as a flat list of steps: for k from
/// the leaves down, the pivot d_k, then for each ancestor i of k the row
/// update over i's ancestors. No step touches an entry outside the tree's
/// ancestor pairs: the legs of a tripod never meet except through the base.
template <std::size_t N, std::size_t Count>
constexpr std::array<LtdlStep, Count> ltdl_steps(const std::array<int, N>& parent) {
  std::array<LtdlStep, Count> out{};
  std::size_t n = 0;
  for (int k = static_cast<int>(N) - 1; k >= 0; --k) {
    out[n++] = {LtdlStep::pivot, k, k, k};
    for (int i = parent[static_cast<std::size_t>(k)]; i != -1; i = parent[static_cast<std::size_t>(i)]) {
      out[n++] = {LtdlStep::start_row, k, i, i};
      for (int j = i; j != -1; j = parent[static_cast<std::size_t>(j)]) out[n++] = {LtdlStep::update, k, i, j};
      out[n++] = {LtdlStep::store, k, i, i};
    }
  }
  return out;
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

/// The coordinates [trunk, N) as `count` consecutive blocks of `length`
/// coordinates, each a copy of the first shifted by a multiple of `length`
/// (tripod15: a 6-coordinate floating base and three legs of 3, all hanging
/// from coordinate 5). The factorisation and the solve then run one unrolled
/// copy of a branch's steps in a loop over the branches instead of `count`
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

/// The repeated branches with the smallest trunk (the most steps shared),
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
/// nests n deep, while tripod15's factorisation alone has 461 steps.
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

}  // namespace detail

/// L^T D L factorisation of an N x N symmetric matrix H over a coordinate
/// tree (H = L^T diag(d) L, L unit lower triangular with the tree's sparsity:
/// no fill-in), for a parent array known at compile time (parent[k] < k, -1
/// for roots; H must be zero off the ancestor pairs; only its lower triangle
/// is read). The step list is expanded into straight-line code (no index
/// chasing), which is what makes tripod15's factorisation a few hundred
/// multiply-adds. Repeated branches (detail::RepeatedBranches: the legs of a
/// tripod) share one expansion, run in a loop over the branches. No
/// allocation; a pivot at or below the relative tolerance stops the
/// factorisation and is reported with its index.
template <int N, std::array<int, N> Parent>
class UnrolledLtdl {
 public:
  using MatrixType = Eigen::Matrix<double, N, N>;
  using VectorType = Eigen::Matrix<double, N, 1>;
  static_assert(is_topological(Parent), "the parent array must be topologically numbered (parent[k] < k)");

  /// How the coordinates split into a trunk and repeated branches.
  static constexpr detail::RepeatedBranches branches = detail::repeated_branches(Parent);

  FactorizationInfo factorize(const MatrixType& H, const PivotOptions& opt = {}) {
    for (int k = 0; k < N; ++k) {
      LD_(k, k) = H(k, k);
      diag_[k] = H(k, k);
    }
    copy_pairs<0, kTrunkPairs>(H, 0);
    for (int r = 0; r < branches.count; ++r) copy_branch_pairs(H, r * branches.length);
    info_ = FactorizationInfo{};
    info_.min_pivot_ratio = 1.0;
    tolerance_ = opt.relative_tolerance;
    reference_ = opt.reference_diagonal;
    max_inverse_ratio_ = 1.0;
    // The step list's order: the branches from the last one, then the trunk;
    // each stops at the first singular pivot.
    bool regular = true;
    for (int r = branches.count - 1; r >= 0 && regular; --r) regular = factorize_branch(r * branches.length);
    if (regular) detail::unrolled_while<kTrunkSteps>([&]<std::size_t S>() { return step<kBranchSteps + S>(0); });
    if (const double ratio = 1.0 / max_inverse_ratio_; ratio < info_.min_pivot_ratio) info_.min_pivot_ratio = ratio;
    return info_;
  }

  /// B := H^-1 B. One right-hand side (forward dynamics) runs the branch
  /// loop, whose small code keeps that hot path in L1i; several (A and B,
  /// the contact Schur complement) run the full expansion per column, with
  /// no loop or call overhead, its code amortised over the columns. Both
  /// give the same bits.
  template <class Derived>
  void solve_in_place(const Eigen::MatrixBase<Derived>& B_) const {
    auto& B = const_cast<Eigen::MatrixBase<Derived>&>(B_);  // Eigen's idiom for writable expressions
    if constexpr (Derived::ColsAtCompileTime == 1) {
      solve_column(B.col(0));
    } else {
      for (Eigen::Index c = 0; c < B.cols(); ++c) solve_column_expanded(B.col(c));
    }
  }
  VectorType solve(const VectorType& b) const {
    VectorType x = b;
    solve_in_place(x);
    return x;
  }
  MatrixType matrixL() const {
    MatrixType L = MatrixType::Identity();
    for (const auto& [k, i] : kPairList) L(k, i) = LD_(k, i);
    return L;
  }
  VectorType vectorD() const { return LD_.diagonal(); }
  const FactorizationInfo& info() const noexcept { return info_; }

 private:
  // The expanded steps and pairs are those of the trunk and the first branch
  // (kTree, a tree of kSize coordinates); the other branches reuse them with
  // their coordinates shifted (at()). Without repeated branches the trunk is
  // the whole tree.
  static constexpr int kTrunk = branches.trunk;
  static constexpr int kSize = kTrunk + branches.length;
  static constexpr std::array<int, kSize> kTree = detail::leading_parents<kSize>(Parent);
  static constexpr std::array<int, kTrunk> kTrunkTree = detail::leading_parents<kTrunk>(Parent);
  static constexpr int kSteps = detail::ltdl_step_count(kTree);
  static constexpr std::array<detail::LtdlStep, kSteps> kStepList = detail::ltdl_steps<kSize, kSteps>(kTree);
  static constexpr int kTrunkSteps = detail::ltdl_step_count(kTrunkTree);
  static constexpr int kBranchSteps = kSteps - kTrunkSteps;  // listed first: k from the leaves down
  static constexpr int kSubPairs = detail::ancestor_pair_count(kTree);
  static constexpr std::array<std::pair<int, int>, kSubPairs> kSubPairList = detail::ancestor_pairs<kSize, kSubPairs>(kTree);
  static constexpr int kTrunkPairs = detail::ancestor_pair_count(kTrunkTree);
  static constexpr int kBranchPairs = kSubPairs - kTrunkPairs;  // listed last: k ascending
  static constexpr int kPairs = detail::ancestor_pair_count(Parent);
  static constexpr std::array<std::pair<int, int>, kPairs> kPairList = detail::ancestor_pairs<N, kPairs>(Parent);
  static_assert(kTrunkSteps + branches.count * kBranchSteps == detail::ltdl_step_count(Parent),
                "the branches' steps and the trunk's must be the whole tree's");

  /// Coordinate X of kTree in the branch shifted by `shift` (trunk coordinates stay).
  template <int X>
  static int at([[maybe_unused]] int shift) noexcept {
    if constexpr (X >= kTrunk) {
      return X + shift;
    } else {
      return X;
    }
  }

  // The per-branch functions below are not inlined: the point is that their
  // steps exist once in the code, and g++ peels a loop of two branches
  // (tripod12) into two inlined copies, #pragma GCC unroll 1 or not.
  [[gnu::noinline]] bool factorize_branch(int shift) {
    return detail::unrolled_while<kBranchSteps>([&]<std::size_t S>() { return step<S>(shift); });
  }
  [[gnu::noinline]] void copy_branch_pairs(const MatrixType& H, int shift) { copy_pairs<kTrunkPairs, kBranchPairs>(H, shift); }
  template <class Col>
  [[gnu::noinline]] void transposed_sweep_branch(Col& b, int shift) const {
    transposed_sweep<kTrunkPairs, kBranchPairs>(b, shift);
  }
  template <class Col>
  [[gnu::noinline]] void forward_sweep_branch(Col& b, int shift) const {
    forward_sweep<kTrunkPairs, kBranchPairs>(b, shift);
  }

  template <std::size_t First, std::size_t Count>
  void copy_pairs(const MatrixType& H, int shift) {
    detail::unrolled_while<Count>([&]<std::size_t P>() {
      constexpr std::pair<int, int> ki = kSubPairList[First + P];
      const int k = at<ki.first>(shift), i = at<ki.second>(shift);
      LD_(k, i) = H(k, i);
      return true;
    });
  }

  template <std::size_t S>
  bool step(int shift) {
    constexpr detail::LtdlStep st = kStepList[S];
    const int k = at<st.k>(shift);
    if constexpr (st.kind == detail::LtdlStep::pivot) {
      const double dk = LD_(k, k), hkk = diag_[k];
      bool singular = !(dk > tolerance_ * hkk) || !(hkk > 0.0) || !std::isfinite(dk);
      if (reference_) {
        const double ref = reference_[k];
        if (ref > 0.0 && !(hkk / ref >= info_.min_pivot_ratio)) info_.min_pivot_ratio = hkk / ref;
        singular = singular || !(hkk > tolerance_ * ref);
      }
      if (singular) {
        const double ratio = hkk > 0.0 ? dk / hkk : 0.0;
        if (!(ratio >= info_.min_pivot_ratio)) info_.min_pivot_ratio = ratio;  // NaN-safe
        info_.status = Status::singular_mass_matrix;
        info_.pivot_index = k;
        info_.pivot = dk;
        return false;
      }
      inv_d_[k] = 1.0 / dk;
      // max of H_kk / d_k, so that the ratio d_k / H_kk costs no division per
      // pivot; a comparison, not std::fmax, which g++ calls in libm (spilling
      // every register) and which is not needed: both are finite here.
      const double inverse_ratio = hkk * inv_d_[k];
      if (inverse_ratio > max_inverse_ratio_) max_inverse_ratio_ = inverse_ratio;
    } else if constexpr (st.kind == detail::LtdlStep::start_row) {
      a_ = LD_(k, at<st.i>(shift)) * inv_d_[k];
    } else if constexpr (st.kind == detail::LtdlStep::update) {
      LD_(at<st.i>(shift), at<st.j>(shift)) -= a_ * LD_(k, at<st.j>(shift));
    } else {
      LD_(k, at<st.i>(shift)) = a_;
    }
    return true;
  }

  // L^T z = b from the last row up, then D, then L x = y from the first row
  // down, in the pair list's order (the branches after the trunk).
  template <class Col>
  void solve_column(Col&& b) const {
    for (int r = branches.count - 1; r >= 0; --r) transposed_sweep_branch(b, r * branches.length);
    transposed_sweep<0, kTrunkPairs>(b, 0);
    for (int i = 0; i < N; ++i) b(i) *= inv_d_[i];
    forward_sweep<0, kTrunkPairs>(b, 0);
    for (int r = 0; r < branches.count; ++r) forward_sweep_branch(b, r * branches.length);
  }
  // The same sweeps over the whole tree's pair list, fully expanded. Not
  // transposed_sweep over kPairList with shift 0: g++ does not inline sweeps
  // this long, and the shift left as an argument costs A and B 10 % more
  // instructions (measured).
  template <class Col>
  void solve_column_expanded(Col&& b) const {
    detail::unrolled_while<kPairs>([&]<std::size_t P>() {
      constexpr std::pair<int, int> ki = kPairList[kPairs - 1 - P];
      b(ki.second) -= LD_(ki.first, ki.second) * b(ki.first);
      return true;
    });
    for (int i = 0; i < N; ++i) b(i) *= inv_d_[i];
    detail::unrolled_while<kPairs>([&]<std::size_t P>() {
      constexpr std::pair<int, int> ki = kPairList[P];
      b(ki.first) -= LD_(ki.first, ki.second) * b(ki.second);
      return true;
    });
  }
  template <std::size_t First, std::size_t Count, class Col>
  void transposed_sweep(Col& b, int shift) const {
    detail::unrolled_while<Count>([&]<std::size_t P>() {
      constexpr std::pair<int, int> ki = kSubPairList[First + Count - 1 - P];
      const int k = at<ki.first>(shift), i = at<ki.second>(shift);
      b(i) -= LD_(k, i) * b(k);
      return true;
    });
  }
  template <std::size_t First, std::size_t Count, class Col>
  void forward_sweep(Col& b, int shift) const {
    detail::unrolled_while<Count>([&]<std::size_t P>() {
      constexpr std::pair<int, int> ki = kSubPairList[First + P];
      const int k = at<ki.first>(shift), i = at<ki.second>(shift);
      b(k) -= LD_(k, i) * b(i);
      return true;
    });
  }

  MatrixType LD_ = MatrixType::Zero();
  std::array<double, N> inv_d_{};
  std::array<double, N> diag_{};  ///< H_kk, for the unit-invariant pivot test
  double a_ = 0.0, tolerance_ = 0.0, max_inverse_ratio_ = 1.0;
  const double* reference_ = nullptr;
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
  template <class Derived>
  void solve_in_place(const Eigen::MatrixBase<Derived>& B) const {
    ltdl_.solve_in_place(B);
  }
  Vector<M> solve(const Vector<M>& b) const { return ltdl_.solve(b); }
  const UnrolledLtdl<M::nq, tree()>& ltdl() const noexcept { return ltdl_; }
  const FactorizationInfo& info() const noexcept { return ltdl_.info(); }

 private:
  UnrolledLtdl<M::nq, tree()> ltdl_;
};

}  // namespace tripodyn
