#pragma once
/// @file sparse_ltdl.hpp
/// The pivot test and outcome of a mass-matrix factorisation, and the
/// generic L^T D L over a coordinate tree (Featherstone, "Rigid Body
/// Dynamics Algorithms", 2008, §6.5, Tables 6.3 and 6.4): the fallback for a
/// model that does not emit its own factorisation (a hand-written one).
/// tripodyn-gen emits each model's as straight-line code,
/// M::mass_matrix_factorize and M::mass_matrix_solve (docs/generated-code.md),
/// with the same pivot test; mass_matrix_factorization.hpp picks one.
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
/// loops are the dense L^T D L, which is the one used for models whose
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

#include <array>
#include <cmath>
#include <cstddef>

#include <Eigen/Core>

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

/// L^T D L of an N x N symmetric matrix H over the coordinate tree `Parent`
/// (parent[k] < k, -1 for roots; H zero off the ancestor pairs; only its
/// lower triangle is read): Table 6.3's loops, with a_ki = H_ki (1 / d_k),
/// and Table 6.4's solve, each row's ancestors from the root down in the L
/// sweep. No allocation; the first pivot at or below the relative tolerance
/// stops the factorisation and is reported with its coordinate.
template <int N, std::array<int, N> Parent>
class TreeLtdl {
 public:
  using MatrixType = Eigen::Matrix<double, N, N>;
  using VectorType = Eigen::Matrix<double, N, 1>;
  static_assert(is_topological(Parent), "the parent array must be topologically numbered (parent[k] < k)");

  FactorizationInfo factorize(const MatrixType& H, const PivotOptions& opt = {}) {
    info_ = FactorizationInfo{};
    info_.min_pivot_ratio = 1.0;
    double max_inverse_ratio = 1.0;  // of H_kk / d_k: no division a pivot
    LD_ = H.template triangularView<Eigen::Lower>();
    for (int k = N - 1; k >= 0; --k) {
      const double dk = LD_(k, k), hkk = H(k, k);
      bool singular = !(dk > opt.relative_tolerance * hkk) || !(hkk > 0.0) || !std::isfinite(dk);
      if (const double* ref = opt.reference_diagonal) {
        if (ref[k] > 0.0 && !(hkk / ref[k] >= info_.min_pivot_ratio)) info_.min_pivot_ratio = hkk / ref[k];
        singular = singular || !(hkk > opt.relative_tolerance * ref[k]);
      }
      if (singular) {
        const double ratio = hkk > 0.0 ? dk / hkk : 0.0;
        if (!(ratio >= info_.min_pivot_ratio)) info_.min_pivot_ratio = ratio;  // NaN-safe
        info_.status = Status::singular_mass_matrix;
        info_.index = k;
        info_.pivot = dk;
        break;
      }
      inv_d_(k) = 1.0 / dk;
      if (hkk * inv_d_(k) > max_inverse_ratio) max_inverse_ratio = hkk * inv_d_(k);
      for (int i = Parent[k]; i != -1; i = Parent[i]) {
        const double a = LD_(k, i) * inv_d_(k);
        for (int j = i; j != -1; j = Parent[j]) LD_(i, j) -= a * LD_(k, j);
        LD_(k, i) = a;
      }
    }
    if (1.0 / max_inverse_ratio < info_.min_pivot_ratio) info_.min_pivot_ratio = 1.0 / max_inverse_ratio;
    return info_;
  }

  /// B := H^-1 B, column by column: half_solve_in_place, then finish_solve_in_place.
  template <class Derived>
  void solve_in_place(const Eigen::MatrixBase<Derived>& B) const {
    half_solve_in_place(B);
    finish_solve_in_place(B);
  }
  /// B := L^-T B (the L^T sweep of the solve), column by column.
  template <class Derived>
  void half_solve_in_place(const Eigen::MatrixBase<Derived>& B_) const {
    auto& B = const_cast<Eigen::MatrixBase<Derived>&>(B_);  // Eigen's idiom for writable expressions
    for (Eigen::Index c = 0; c < B.cols(); ++c)
      for (int k = N - 1; k >= 0; --k)
        for (int i = Parent[k]; i != -1; i = Parent[i]) B(i, c) -= LD_(k, i) * B(k, c);
  }
  /// B := L^-1 diag(1/d) B (the solve's D and L sweeps), column by column.
  template <class Derived>
  void finish_solve_in_place(const Eigen::MatrixBase<Derived>& B_) const {
    auto& B = const_cast<Eigen::MatrixBase<Derived>&>(B_);  // Eigen's idiom for writable expressions
    for (Eigen::Index c = 0; c < B.cols(); ++c) {
      for (int k = 0; k < N; ++k) B(k, c) *= inv_d_(k);
      for (int k = 0; k < N; ++k) {
        std::array<int, N> ancestors{};
        int n = 0;
        for (int i = Parent[k]; i != -1; i = Parent[i]) ancestors[static_cast<std::size_t>(n++)] = i;
        while (n > 0) {
          const int i = ancestors[static_cast<std::size_t>(--n)];  // the root's side first
          B(k, c) -= LD_(k, i) * B(i, c);
        }
      }
    }
  }
  /// 1 / d_k of the last successful factorisation.
  const VectorType& inverse_pivots() const noexcept { return inv_d_; }
  VectorType solve(const VectorType& b) const {
    VectorType x = b;
    solve_in_place(x);
    return x;
  }
  /// L (unit lower triangular) and d of the last successful factorisation.
  MatrixType matrixL() const {
    MatrixType L = LD_.template triangularView<Eigen::StrictlyLower>();
    L.diagonal().setOnes();
    return L;
  }
  VectorType vectorD() const { return LD_.diagonal(); }
  const FactorizationInfo& info() const noexcept { return info_; }

 private:
  MatrixType LD_ = MatrixType::Zero();  ///< L below the diagonal, d on it
  VectorType inv_d_ = VectorType::Zero();
  FactorizationInfo info_{};
};

}  // namespace tripodyn
