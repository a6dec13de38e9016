#pragma once
/// @file pivoted_ldlt.hpp
/// P A Pᵀ = L D Lᵀ with diagonal pivoting (at step k the largest remaining
/// |diagonal| is moved to k), for the small symmetric positive semi-definite
/// matrices of the contact Schur complement (contact_schur.hpp): the same
/// algorithm as Eigen's LDLT (left-looking, unblocked; a column of L is
/// multiplied by its pivot's reciprocal where Eigen divides by the pivot,
/// one division a pivot instead of one an entry), written on
/// fixed-capacity storage with plain loops — Eigen's dynamic-size LDLT and
/// its triangular solves cost more in index bookkeeping than the 9 x 9
/// arithmetic. No allocation: at most Max rows.

#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Core>

namespace tripodyn {

template <int Max>
class PivotedLdlt {
 public:
  using Column = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, Max, 1>;

  /// Factorises A (n x n, n <= Max, symmetric: its lower triangle is read).
  template <class Square>
  void compute(const Eigen::MatrixBase<Square>& A) {
    n_ = static_cast<int>(A.rows());
    for (int j = 0; j < n_; ++j)
      for (int i = j; i < n_; ++i) m_[i][j] = A(i, j);
    d_.resize(n_);
    for (int k = 0; k < n_; ++k) {
      int p = k;  // the largest remaining |diagonal|, the first of equals
      for (int i = k + 1; i < n_; ++i)
        if (std::abs(m_[i][i]) > std::abs(m_[p][p])) p = i;
      transpositions_[k] = p;
      if (p != k) swap_symmetric(k, p);
      double t[Max];  // L(k, j) d_j
      double dk = m_[k][k];
      for (int j = 0; j < k; ++j) {
        t[j] = m_[k][j] * d_(j);
        dk -= m_[k][j] * t[j];
      }
      d_(k) = dk;
      const bool valid = std::abs(dk) > std::numeric_limits<double>::min();
      inv_d_[k] = valid ? 1.0 / dk : 0.0;  // one division a pivot: the column below is multiplied by it
      const double scale = valid ? inv_d_[k] : 1.0;
      for (int i = k + 1; i < n_; ++i) {
        double a = m_[i][k];
        for (int j = 0; j < k; ++j) a -= m_[i][j] * t[j];
        m_[i][k] = a * scale;
      }
    }
    for (int i = 0; i < n_; ++i) perm_[i] = i;  // row i of P A is row perm_[i] of A
    for (int k = 0; k < n_; ++k) std::swap(perm_[k], perm_[transpositions_[k]]);
  }

  /// x = A^-1 b (pivots of modulus below the smallest normal double are taken as 0, as Eigen's LDLT does).
  template <class Rhs, class Out>
  void solve(const Eigen::MatrixBase<Rhs>& b, Eigen::MatrixBase<Out>& x) const {
    with_size([&]<int N>() { solve_n<N>(b, x); });
  }

  const Column& vectorD() const noexcept { return d_; }  ///< D's diagonal, in pivot order
  /// Step k swapped rows and columns k and transposition(k) (>= k).
  int transposition(int k) const noexcept { return transpositions_[k]; }

 private:
  /// f.template operator()<n_>(): the loops with the size a constant, unrolled, y in registers.
  template <class F, int... I>
  void with_size(F&& f, std::integer_sequence<int, I...>) const {
    (void)((n_ == I + 1 ? (f.template operator()<I + 1>(), true) : false) || ...);
  }
  template <class F>
  void with_size(F&& f) const {
    with_size(f, std::make_integer_sequence<int, Max>{});
  }

  template <int N, class Rhs, class Out>
  void solve_n(const Eigen::MatrixBase<Rhs>& b, Eigen::MatrixBase<Out>& x) const {
    double y[N];
    for (int i = 0; i < N; ++i) y[i] = b(perm_[i]);  // P b
    // L⁻¹ and L⁻ᵀ column by column: each y[j], once final, is taken out of every row still to do, so the
    // rows' subtractions run side by side instead of one row's after another's
    for (int j = 0; j < N; ++j)  // L⁻¹ (each row's subtractions in the order of j, as row by row)
      for (int i = j + 1; i < N; ++i) y[i] -= m_[i][j] * y[j];
    for (int i = 0; i < N; ++i) y[i] *= inv_d_[i];
    for (int j = N - 1; j >= 0; --j)  // L⁻ᵀ
      for (int i = 0; i < j; ++i) y[i] -= m_[j][i] * y[j];
    for (int i = 0; i < N; ++i) x(perm_[i]) = y[i];  // Pᵀ
  }

  /// Rows and columns k < p of the lower triangle swapped: the rows of L computed so far (columns < k),
  /// and the part not yet factorised (still A's entries, permuted).
  void swap_symmetric(int k, int p) {
    for (int j = 0; j < k; ++j) std::swap(m_[k][j], m_[p][j]);
    std::swap(m_[k][k], m_[p][p]);
    for (int i = k + 1; i < p; ++i) std::swap(m_[i][k], m_[p][i]);
    for (int i = p + 1; i < n_; ++i) std::swap(m_[i][k], m_[i][p]);
  }

  double m_[Max][Max] = {};  // lower triangle: L below the diagonal (unit diagonal implied), A's entries still to do
  Column d_;
  double inv_d_[Max] = {};  // 1 / d_k, 0 for a pivot taken as 0
  int transpositions_[Max] = {};
  int perm_[Max] = {};  // the transpositions composed
  int n_ = 0;
};

}  // namespace tripodyn
