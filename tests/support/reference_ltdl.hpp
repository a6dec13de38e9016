#pragma once
// A reference L^T D L over a coordinate tree, for bit-for-bit comparisons
// (tests/runtime/test_sparse_ltdl.cpp, tests/runtime_models/test_emitted_factorization.cpp).

#include <Eigen/Core>

#include <algorithm>
#include <array>

namespace tripodyn::test {

// Featherstone's LTDL (RBDA Table 6.3) and its solves (Table 6.4) as plain
// loops over the parent array, written independently of the factorisations
// under test (the runtime's generic TreeLtdl, the models' emitted
// mass_matrix_factorize), which must reproduce it bit for bit. Where they
// associate differently from the tables, so does this:
//   * a = H_ki * (1 / H_kk);
//   * the coordinates from `trunk` on, in branches of `length`, fold into the
//     trunk's entries as Schur complements: a branch's products for a trunk
//     entry are summed (k descending) and subtracted once, when the loop
//     leaves the branch at its first coordinate (trunk = N: no branches);
//   * the L sweep takes each row's ancestors from the root down, where
//     Table 6.4 starts at the parent.
template <int N>
struct ReferenceLtdl {
  Eigen::Matrix<double, N, N> LD;
  Eigen::Matrix<double, N, 1> inv_d;
  std::array<int, N> parent;
  int failed = -1;  ///< the first coordinate whose pivot is not positive

  ReferenceLtdl(const Eigen::Matrix<double, N, N>& H, const std::array<int, N>& p, int trunk = N, int length = 1)
      : LD(H), parent(p) {
    Eigen::Matrix<double, N, N> branch_sum = Eigen::Matrix<double, N, N>::Zero();
    Eigen::Matrix<bool, N, N> summing = Eigen::Matrix<bool, N, N>::Constant(false);
    for (int k = N - 1; k >= 0; --k) {
      if (!(LD(k, k) > 0.0)) {
        failed = k;
        return;
      }
      inv_d(k) = 1.0 / LD(k, k);
      for (int i = parent[k]; i != -1; i = parent[i]) {
        const double a = LD(k, i) * inv_d(k);
        for (int j = i; j != -1; j = parent[j]) {
          const double product = a * LD(k, j);
          if (k >= trunk && i < trunk) {  // a branch's product for a trunk entry: into its sum
            branch_sum(i, j) = summing(i, j) ? branch_sum(i, j) + product : product;
            summing(i, j) = true;
          } else {
            LD(i, j) -= product;
          }
        }
        LD(k, i) = a;
      }
      if (k >= trunk && (k - trunk) % length == 0) {  // leaving the branch: its sums subtracted
        for (int i = 0; i < std::min(trunk, N); ++i)
          for (int j = 0; j <= i; ++j)
            if (summing(i, j)) LD(i, j) -= branch_sum(i, j);
        summing.setConstant(false);
      }
    }
  }
  Eigen::Matrix<double, N, 1> solve(Eigen::Matrix<double, N, 1> b) const { return finish_solve(half_solve(b)); }
  /// b := L^-T b, the first loop of Table 6.4.
  Eigen::Matrix<double, N, 1> half_solve(Eigen::Matrix<double, N, 1> b) const {
    for (int k = N - 1; k >= 0; --k)
      for (int i = parent[k]; i != -1; i = parent[i]) b(i) -= LD(k, i) * b(k);
    return b;
  }
  /// b := L^-1 diag(1/d) b, the rest of Table 6.4.
  Eigen::Matrix<double, N, 1> finish_solve(Eigen::Matrix<double, N, 1> b) const {
    for (int k = 0; k < N; ++k) b(k) *= inv_d(k);
    for (int k = 0; k < N; ++k) {
      std::array<int, N> ancestors;
      int n = 0;
      for (int i = parent[k]; i != -1; i = parent[i]) ancestors[n++] = i;
      while (n > 0) {
        const int i = ancestors[--n];  // the root's side first
        b(k) -= LD(k, i) * b(i);
      }
    }
    return b;
  }
};

}  // namespace tripodyn::test
