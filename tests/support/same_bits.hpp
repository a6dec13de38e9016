#pragma once
// Bitwise equality of two Eigen matrices (NaN equals NaN), for the tests
// that require a result unchanged to the last bit (reuse, the algorithm
// entry points against the emitted functions).

#include <Eigen/Core>
#include <cmath>

namespace tripodyn::test {

template <class A, class B>
bool same_bits(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Eigen::Index j = 0; j < a.cols(); ++j)
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      const double x = a(i, j), y = b(i, j);
      if (!(x == y || (std::isnan(x) && std::isnan(y)))) return false;
    }
  return true;
}

}  // namespace tripodyn::test
