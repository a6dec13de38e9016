// The factorisation each generated model emits (M::mass_matrix_factorize,
// M::mass_matrix_solve and its halves; generator/src/emit/ltdl_code.cpp): its solve must
// equal Eigen's LDLT of the full D (computed from M::mass_matrix, an
// independent factorisation) and, bit for bit, Featherstone's loops in the
// same association (tests/support/reference_ltdl.hpp), and a singular pivot
// must be reported with the coordinate an independent Schur-complement
// computation finds.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "reference_ltdl.hpp"
#include "runtime_models_support.hpp"

namespace test_emitted_factorization {

using namespace tripodyn;
using namespace tripodyn::rtm;

namespace {

/// The pivots of H = L^T diag(d) L processed from the last coordinate down:
/// d_k is the Schur complement of the trailing block H[k+1.., k+1..] in
/// H[k.., k..]. Returns d_k for every k (the trailing blocks are
/// factorised by Eigen's LDLT, whatever the pivots before).
template <class M>
std::array<double, M::nq> pivots(const Matrix<M>& H) {
  const int n = M::nq;
  std::array<double, M::nq> ratio{};
  for (int k = n - 1; k >= 0; --k) {
    const int m = n - 1 - k;
    double dk = H(k, k);
    if (m > 0) {
      const Eigen::MatrixXd rest = H.bottomRightCorner(m, m);
      const Eigen::VectorXd b = H.block(k + 1, k, m, 1);
      dk -= b.dot(testing::ldlt_solve(rest, b).col(0));
    }
    ratio[static_cast<std::size_t>(k)] = dk;
  }
  return ratio;
}
/// d_k / H_kk for every k.
template <class M>
std::array<double, M::nq> pivot_ratios(const Matrix<M>& H) {
  auto ratio = pivots<M>(H);
  for (int k = 0; k < M::nq; ++k) ratio[static_cast<std::size_t>(k)] /= H(k, k);
  return ratio;
}
/// The first k (from nq - 1 down) with d_k <= tolerance H_kk, or -1; its d_k into `pivot`.
template <class M>
int first_singular_pivot(const Matrix<M>& H, double tolerance, double& pivot) {
  const auto d = pivots<M>(H);
  for (int k = M::nq - 1; k >= 0; --k)
    if (!(d[static_cast<std::size_t>(k)] > tolerance * H(k, k))) {
      pivot = d[static_cast<std::size_t>(k)];
      return k;
    }
  return -1;
}
/// The repeated branches the factorisation folds into the trunk (the trunk
/// and a branch's length; the trunk is every coordinate where there are none).
template <class M>
std::pair<int, int> repeated_branches() {
  if constexpr (std::is_same_v<M, tripod15> || std::is_same_v<M, tripod12>) {
    return {6, 3};  // a floating base of 6, legs of 3 hanging from its last coordinate
  } else {
    return {M::nq, 1};
  }
}
template <class M>
std::array<int, M::nq> factorised_tree() {
  std::array<int, M::nq> p{};
  for (int k = 0; k < M::nq; ++k) p[static_cast<std::size_t>(k)] = M::has_tree_parents ? M::parent[static_cast<std::size_t>(k)] : k - 1;
  return p;
}

}  // namespace

TEMPLATE_TEST_CASE("the emitted factorisation solves D x = b as Eigen's LDLT of the full D does", "[factorization]", leg3,
                   pendulum2, tripod15, tripod12, semisimple) {
  using M = TestType;
  Rng r(4000 + M::nq);
  for (int trial = 0; trial < 20; ++trial) {
    const Vector<M> q = random_q<M>(r);
    const Eval<M> ev(q);
    const Matrix<M> D = ev.D();
    typename M::MassMatrixFactor f;
    REQUIRE(M::mass_matrix_factorize(ev.t, q.data(), ev.consts, 1e-12, nullptr, f) == -1);
    CHECK(f.min_pivot_ratio > 0.0);
    CHECK(f.min_pivot_ratio <= 1.0);
    const Eigen::LDLT<Matrix<M>> ldlt(D);
    const auto [trunk, length] = repeated_branches<M>();
    const tripodyn::test::ReferenceLtdl<M::nq> reference(D, factorised_tree<M>(), trunk, length);
    REQUIRE(reference.failed == -1);
    double min_ratio = 1.0;
    for (int k = 0; k < M::nq; ++k) min_ratio = std::min(min_ratio, reference.LD(k, k) / D(k, k));
    CHECK(f.min_pivot_ratio == Approx(min_ratio).epsilon(1e-12));
    for (int rhs = 0; rhs < 3; ++rhs) {
      const Vector<M> b = r.vec<M>(-1.0, 1.0);
      Vector<M> x = b;
      M::mass_matrix_solve(f, x.data());
      const Vector<M> x_ref = ldlt.solve(b);
      CHECK((x - x_ref).norm() <= 1e-10 * x_ref.norm());
      CHECK((D * x - b).norm() <= 1e-12 * (D.norm() * x.norm()));
      CHECK((x.array() == reference.solve(b).array()).all());
    }
  }
}

TEMPLATE_TEST_CASE("the emitted solve's halves: L^-T, then L^-1 diag(1/d), the solve's bits and b^T D^-1 c in halves",
                   "[factorization]", leg3, pendulum2, tripod15, tripod12, semisimple) {
  using M = TestType;
  Rng r(4100 + M::nq);
  for (int trial = 0; trial < 20; ++trial) {
    const Vector<M> q = random_q<M>(r);
    const Eval<M> ev(q);
    const Matrix<M> D = ev.D();
    typename M::MassMatrixFactor f;
    REQUIRE(M::mass_matrix_factorize(ev.t, q.data(), ev.consts, 1e-12, nullptr, f) == -1);
    const auto [trunk, length] = repeated_branches<M>();
    const tripodyn::test::ReferenceLtdl<M::nq> reference(D, factorised_tree<M>(), trunk, length);
    REQUIRE(reference.failed == -1);
    Vector<M> inv_d;
    M::mass_matrix_inverse_pivots(f, inv_d.data());
    CHECK((inv_d.array() == reference.inv_d.array()).all());
    const Eigen::LDLT<Matrix<M>> ldlt(D);
    const Vector<M> b = r.vec<M>(-1.0, 1.0), c = r.vec<M>(-1.0, 1.0);
    Vector<M> zb = b, zc = c, x = b;
    M::mass_matrix_half_solve(f, zb.data());
    M::mass_matrix_half_solve(f, zc.data());
    CHECK((zb.array() == reference.half_solve(b).array()).all());
    // b^T D^-1 c = (L^-T b)^T diag(1/d) (L^-T c), D^-1 c from Eigen's LDLT of the full D
    const double expected = b.dot(ldlt.solve(c));
    CHECK(std::abs(zb.dot(inv_d.asDiagonal() * zc) - expected) <= 1e-12 * (1.0 + b.norm() * ldlt.solve(c).norm()));
    Vector<M> finished = zb;
    M::mass_matrix_finish_solve(f, finished.data());
    M::mass_matrix_solve(f, x.data());
    CHECK((finished.array() == x.array()).all());  // the halves in turn: the solve's bits
    CHECK((finished.array() == reference.finish_solve(zb).array()).all());
  }
}

TEST_CASE("the emitted factorisation reports a singular pivot with its coordinate", "[factorization]") {
  const auto check = []<class M>(const Eval<M>& ev, const Vector<M>& q, int expected_index) {
    const Matrix<M> D = ev.D();
    double expected_pivot = 0.0;
    REQUIRE(first_singular_pivot<M>(D, 1e-12, expected_pivot) == expected_index);
    typename M::MassMatrixFactor f;
    CHECK(M::mass_matrix_factorize(ev.t, q.data(), ev.consts, 1e-12, nullptr, f) == expected_index);
    CHECK(std::abs(f.pivot - expected_pivot) <= 1e-9 * D(expected_index, expected_index));
    CHECK(f.min_pivot_ratio <= 1e-12);
  };
  SECTION("pendulum2 at rod length d = 0: D = diag(m, m d^2), the angle's pivot") {
    const Vector<pendulum2> q(0.0, 0.3);
    check(Eval<pendulum2>(q), q, 1);
  }
  SECTION("tripod12 at q2 = 0: foot yaw q1 and twist q3 turn about one axis") {
    Rng r(5);
    Vector<tripod12> q = random_q<tripod12>(r);
    q(1) = 0.0;
    const Eval<tripod12> ev(q);
    double pivot = 0.0;
    const int index = first_singular_pivot<tripod12>(ev.D(), 1e-12, pivot);
    CHECK((index == 0 || index == 2));
    check(ev, q, index);
  }
  SECTION("tripod15 at Euler pitch q5 = pi/2: yaw q4 and roll q6 share an axis") {
    Rng r(6);
    Vector<tripod15> q = random_q<tripod15>(r);
    q(4) = std::numbers::pi / 2;
    const Eval<tripod15> ev(q);
    double pivot = 0.0;
    const int index = first_singular_pivot<tripod15>(ev.D(), 1e-12, pivot);
    CHECK(index >= 0);
    CHECK(index < 6);  // in the base, not in a leg
    check(ev, q, index);
  }
  SECTION("every coordinate whose pivot can come first, by the tolerance: the legs' (in lanes) and the base's") {
    // With a tolerance between d_k / D_kk and the ratios of the pivots
    // before it (k' > k), k is the first singular pivot.
    const auto sweep = []<class M>(const Eval<M>& ev, std::vector<int>& found) {
      const Vector<M>& q = ev.q;
      const auto ratio = pivot_ratios<M>(ev.D());
      double before = 2.0;  // above every ratio
      for (int k = M::nq - 1; k >= 0; --k) {
        const double r = ratio[static_cast<std::size_t>(k)];
        if (r < before * (1.0 - 1e-6)) {
          const double tolerance = std::sqrt(r * std::min(before, 1.0));  // between the two
          typename M::MassMatrixFactor f;
          INFO(M::name << " k = " << k << ", ratio " << r << ", tolerance " << tolerance);
          CHECK(M::mass_matrix_factorize(ev.t, q.data(), ev.consts, tolerance, nullptr, f) == k);
          CHECK(f.pivot == Approx(r * ev.D()(k, k)).epsilon(1e-9));
          found.push_back(k);
        }
        before = std::min(before, r);
      }
    };
    Rng r(31);
    std::vector<int> t15, t12;
    sweep(Eval<tripod15>(random_q<tripod15>(r)), t15);
    sweep(Eval<tripod12>(random_q<tripod12>(r)), t12);
    // the last coordinate of the last leg is d = D_kk (ratio 1) first; a coordinate of each leg can come first
    CHECK(std::any_of(t15.begin(), t15.end(), [](int k) { return k >= 12; }));
    CHECK(std::any_of(t15.begin(), t15.end(), [](int k) { return k < 6; }));
    CHECK(std::any_of(t12.begin(), t12.end(), [](int k) { return k >= 9; }));
  }
  SECTION("a reference diagonal: a pivot whose D_kk has fallen below tolerance reference[k]") {
    const Vector<pendulum2> q(0.5, 0.3);
    const Eval<pendulum2> ev(q);
    const Matrix<pendulum2> D = ev.D();
    const std::array<double, 2> reference{D(0, 0), D(1, 1) / 1e-3};  // the angle's inertia 1000 times what it was
    pendulum2::MassMatrixFactor f;
    CHECK(pendulum2::mass_matrix_factorize(ev.t, q.data(), ev.consts, 1e-2, reference.data(), f) == 1);
    CHECK(pendulum2::mass_matrix_factorize(ev.t, q.data(), ev.consts, 1e-4, reference.data(), f) == -1);
    CHECK(f.min_pivot_ratio == Approx(1e-3).epsilon(1e-12));
  }
}

}  // namespace test_emitted_factorization
