// PivotedLdlt (pivoted_ldlt.hpp), the factorisation of the contact Schur complement: its solve against
// a full-pivot LU (and A A^-1 = I), its pivots against Eigen's LDLT (the same
// diagonal pivoting), and a rank-deficient matrix's last pivot 0.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "tripodyn/pivoted_ldlt.hpp"

namespace {

using Ldlt9 = tripodyn::PivotedLdlt<9>;

/// A symmetric positive semi-definite n x n matrix of rank r (B Bᵀ, B n x r), entries of sizes 1e-3 to 1.
Eigen::MatrixXd ldlt_test_gram(int n, int r, unsigned seed) {
  std::srand(seed);
  Eigen::MatrixXd B = Eigen::MatrixXd::Random(n, r);
  for (int i = 0; i < n; ++i) B.row(i) *= std::pow(10.0, -3.0 * i / n);
  return B * B.transpose();
}

/// A^-1, column by column from the factorisation's solve.
Eigen::MatrixXd ldlt_test_inverse(const Ldlt9& f, int n) {
  Eigen::MatrixXd X(n, n);
  for (int c = 0; c < n; ++c) {
    const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, c);
    Eigen::VectorXd x(n);
    f.solve(e, x);
    X.col(c) = x;
  }
  return X;
}

}  // namespace

TEST_CASE("PivotedLdlt solves A x = b as a full-pivot LU does", "[ldlt]") {
  for (int n : {1, 3, 6, 9}) {
    const Eigen::MatrixXd A = ldlt_test_gram(n, n, 7u + static_cast<unsigned>(n));
    Ldlt9 f;
    f.compute(A);
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
    Eigen::VectorXd x(n);
    f.solve(b, x);
    const Eigen::VectorXd ref = A.fullPivLu().solve(b);
    CHECK((x - ref).norm() <= 1e-9 * ref.norm());
    CHECK((A * x - b).norm() <= 1e-12 * (A.norm() * x.norm() + b.norm()));
    const Eigen::MatrixXd Ainv = ldlt_test_inverse(f, n);
    CHECK((A * Ainv - Eigen::MatrixXd::Identity(n, n)).norm() <= 1e-8);
  }
}

TEST_CASE("PivotedLdlt pivots as Eigen's LDLT: the same diagonal D and transpositions", "[ldlt]") {
  for (int n : {2, 6, 9}) {
    const Eigen::MatrixXd A = ldlt_test_gram(n, n, 19u + static_cast<unsigned>(n));
    Ldlt9 f;
    f.compute(A);
    const Eigen::LDLT<Eigen::MatrixXd> ref(A);
    for (int k = 0; k < n; ++k) {
      CHECK(f.transposition(k) == ref.transpositionsP().coeff(k));
      CHECK(f.vectorD()(k) == Approx(ref.vectorD()(k)).epsilon(1e-12));
    }
  }
}

TEST_CASE("PivotedLdlt: a rank-deficient matrix ends in pivots at rounding level", "[ldlt]") {
  const Eigen::MatrixXd A = ldlt_test_gram(9, 7, 5u);
  Ldlt9 f;
  f.compute(A);
  const auto& d = f.vectorD();
  const double dmax = d.cwiseAbs().maxCoeff();
  CHECK(std::abs(d(7)) <= 1e-12 * dmax);
  CHECK(std::abs(d(8)) <= 1e-12 * dmax);
  CHECK(std::abs(d(6)) > 1e-9 * dmax);
}
