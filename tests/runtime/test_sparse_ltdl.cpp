#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include "reference_ltdl.hpp"
#include "runtime_test_helpers.hpp"
#include "tripodyn/mass_matrix_factorization.hpp"
#include "tripodyn/sparse_ltdl.hpp"

using namespace tripodyn;
using namespace tripodyn::testing;
using T12 = telescopic_tripod12;

namespace {

// A random SPD matrix with exactly the sparsity of a tree: H = L^T diag L with
// L over the tree (so no fill-in), or a dense SPD matrix.
template <int N>
Eigen::Matrix<double, N, N> random_tree_spd(const std::array<int, N>& parent, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix<double, N, N> L = Eigen::Matrix<double, N, N>::Identity();
  for (int k = 0; k < N; ++k)
    for (int i = parent[k]; i != -1; i = parent[i]) L(k, i) = u(rng);
  Eigen::Matrix<double, N, 1> d;
  for (int k = 0; k < N; ++k) d(k) = 0.5 + std::abs(u(rng));
  return L.transpose() * d.asDiagonal() * L;
}

}  // namespace

TEST_CASE("tree LTDL solve equals the dense LDLT solve on the tripod mass matrix", "[ltdl]") {
  STATIC_REQUIRE(!MassMatrixFactorization<T12>::emitted);  // hand-written: the generic factorisation
  StateSampler<T12> s(5);
  const T12::Params p{};
  for (int trial = 0; trial < 10; ++trial) {
    const Vector<T12> q = s.q(), b = s.qd();
    const Matrix<T12> D = mass_matrix_at<T12>(p, q);
    // The tree sparsity the factorisation relies on: D_ij = 0 unless one is an ancestor of the other.
    for (int i = 0; i < T12::nq; ++i)
      for (int j = 0; j < i; ++j) {
        bool related = false;
        for (int a = T12::parent[i]; a != -1; a = T12::parent[a]) related |= a == j;
        if (!related) CHECK(D(i, j) == 0.0);
      }
    MassMatrixFactorization<T12> f;
    const FactorizationInfo info = f.factorize(D);
    REQUIRE(info.ok());
    CHECK(info.index == -1);
    CHECK(info.min_pivot_ratio > 0.0);
    const Vector<T12> x = f.solve(b);
    const Vector<T12> x_ref = ldlt_solve(D, b);
    CHECK((x - x_ref).norm() <= 1e-12 * x_ref.norm());
    CHECK((D * x - b).norm() <= 1e-12 * b.norm());
    // The factors reproduce D and L keeps the tree's sparsity (no fill-in).
    TreeLtdl<T12::nq, T12::parent> ltdl;
    REQUIRE(ltdl.factorize(D).ok());
    const Matrix<T12> L = ltdl.matrixL();
    CHECK((L.transpose() * ltdl.vectorD().asDiagonal() * L - D).norm() <= 1e-12 * D.norm());
    for (int i = 0; i < T12::nq; ++i)
      for (int j = 0; j < i; ++j) {
        bool related = false;
        for (int a = T12::parent[i]; a != -1; a = T12::parent[a]) related |= a == j;
        if (!related) CHECK(L(i, j) == 0.0);
      }
    // Dense (chain) factorisation of the same matrix gives the same solution.
    TreeLtdl<T12::nq, chain_parents<T12::nq>()> dense;
    REQUIRE(dense.factorize(D).ok());
    CHECK((dense.solve(b) - x_ref).norm() <= 1e-12 * x_ref.norm());
  }
}

TEST_CASE("tree LTDL on random tree-sparse SPD matrices, many right-hand sides", "[ltdl]") {
  std::mt19937 rng(7);
  constexpr std::array<int, 8> parent{-1, 0, 1, 1, 3, 0, 5, -1};  // a forest
  STATIC_REQUIRE(is_topological(parent));
  STATIC_REQUIRE(!is_topological(std::array<int, 2>{1, -1}));
  for (int trial = 0; trial < 20; ++trial) {
    const auto H = random_tree_spd<8>(parent, rng);
    TreeLtdl<8, parent> f;
    REQUIRE(f.factorize(H).ok());
    const Eigen::Matrix<double, 8, 3> B = Eigen::Matrix<double, 8, 3>::Random();
    Eigen::Matrix<double, 8, 3> X = B;
    f.solve_in_place(X);
    CHECK((H * X - B).norm() <= 1e-10 * B.norm());
    Eigen::Matrix<double, 8, 3> Y = B;
    f.solve_in_place(Y.leftCols(2));  // block expressions
    CHECK((Y.leftCols(2) - X.leftCols(2)).norm() <= 1e-14 * X.norm());
    CHECK((Y.col(2) - B.col(2)).norm() == 0.0);
  }
}

TEST_CASE("non-topological model uses the dense factorisation", "[ltdl]") {
  using P2 = closed_form_pendulum2;
  STATIC_REQUIRE(!P2::has_tree_parents);
  STATIC_REQUIRE(MassMatrixFactorization<P2>::tree() == chain_parents<2>());
  MassMatrixFactorization<P2> f;
  const Matrix<P2> D = mass_matrix_at<P2>(P2::Params{}, Vector<P2>(0.7, 0.2));
  REQUIRE(f.factorize(D).ok());
  CHECK(f.solve(Vector<P2>(1.0, 1.0)).isApprox(Vector<P2>(1.0, 1.0 / 0.49)));
}

TEST_CASE("singular and indefinite mass matrices are reported with the pivot index", "[ltdl]") {
  using P2 = closed_form_pendulum2;
  MassMatrixFactorization<P2> f;
  // Pendulum at d = 0: D = diag(m, 0), the phi1 pivot (index 1) vanishes.
  FactorizationInfo info = f.factorize(mass_matrix_at<P2>(P2::Params{}, Vector<P2>(0.0, 0.3)));
  CHECK(info.status == Status::singular_mass_matrix);
  CHECK(info.index == 1);
  CHECK(info.pivot == 0.0);
  // A short rod, d = 1e-5: D = diag(1, 1e-10) is regular on its own (kg beside
  // kg m^2: a small H_11 may be a unit), but against a reference diagonal
  // (simulate passes D's at the initial state, here d = 1: diag(1, 1)) the
  // angle's inertia has fallen to 1e-10 of its value.
  const Matrix<P2> short_rod = mass_matrix_at<P2>(P2::Params{}, Vector<P2>(1e-5, 0.3));
  CHECK(f.factorize(short_rod, PivotOptions{1e-9}).ok());
  const std::array<double, 2> at_d_one{1.0, 1.0};
  CHECK(f.factorize(short_rod, PivotOptions{1e-12, at_d_one.data()}).ok());
  info = f.factorize(short_rod, PivotOptions{1e-9, at_d_one.data()});
  CHECK(info.status == Status::singular_mass_matrix);
  CHECK(info.index == 1);
  CHECK(info.min_pivot_ratio == Approx(1e-10));

  // Tree: a rank-deficient 3x3 and an indefinite one.
  constexpr std::array<int, 3> chain{-1, 0, 1};
  Eigen::Matrix3d H;
  H << 1, 1, 0, 1, 1, 0, 0, 0, 2;  // rows 0 and 1 equal
  TreeLtdl<3, chain> g;
  info = g.factorize(H);
  CHECK(info.status == Status::singular_mass_matrix);
  CHECK(info.index == 0);
  H << 1, 2, 0, 2, 1, 0, 0, 0, 2;
  info = g.factorize(H);
  CHECK(info.status == Status::singular_mass_matrix);
  CHECK(info.pivot < 0.0);
  H(2, 2) = std::numeric_limits<double>::quiet_NaN();
  CHECK(!g.factorize(H).ok());
}

TEST_CASE("the pivot test does not depend on the units of the coordinates", "[ltdl]") {
  // pendulum2 at rod length d = 20000 m: D = diag(m, m d^2) = diag(1, 4e8) is
  // perfectly regular, although its entries differ by 8 orders (kg beside kg m^2).
  TreeLtdl<2, chain_parents<2>()> f;
  Eigen::Matrix2d D = Eigen::Vector2d(1.0, 4e8).asDiagonal();
  const PivotOptions tight{1e-8};
  FactorizationInfo info = f.factorize(D, tight);
  CHECK(info.ok());
  CHECK(info.min_pivot_ratio == 1.0);
  // Rescaling coordinate 1 (S D S, S = diag(1, s)) changes nothing, for any s ...
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix3d A = Eigen::Matrix3d::NullaryExpr([&] { return u(rng); });
    const Eigen::Matrix3d H = A * A.transpose() + 0.1 * Eigen::Matrix3d::Identity();
    TreeLtdl<3, chain_parents<3>()> g;
    const double r0 = g.factorize(H).min_pivot_ratio;
    const Eigen::Vector3d s(std::pow(10.0, 6 * u(rng)), std::pow(10.0, 6 * u(rng)), std::pow(10.0, 6 * u(rng)));
    const double r1 = g.factorize(s.asDiagonal() * H * s.asDiagonal()).min_pivot_ratio;
    CHECK(r1 == Approx(r0).epsilon(1e-9));
  }
  // ... and a truly singular matrix is found at any scale: rank one in coordinates (0, 1).
  for (double s : {1e-6, 1.0, 1e6}) {
    Eigen::Matrix2d R;
    R << 1.0, s, s, s * s * (1.0 + 1e-12);
    CHECK_FALSE(f.factorize(R, tight).ok());
  }
  // A diagonal entry that vanishes against its value at a reference configuration
  // (simulate passes D_kk at the initial state): pendulum2 with the rod at 1e-5 m after 1 m.
  const double reference[2] = {1.0, 1.0};
  D = Eigen::Vector2d(1.0, 1e-10).asDiagonal();
  CHECK(f.factorize(D, tight).ok());  // regular in itself
  PivotOptions against_start = tight;
  against_start.reference_diagonal = reference;
  info = f.factorize(D, against_start);
  CHECK_FALSE(info.ok());
  CHECK(info.index == 1);
}

namespace {

constexpr std::array<int, 15> kTripod15{-1, 0, 1, 2, 3, 4, 5, 6, 7, 5, 9, 10, 5, 12, 13};
constexpr std::array<int, 7> kForkedBranches{-1, 0, 1, 1, 0, 4, 4};  // two copies of a fork hanging from 0
constexpr std::array<int, 6> kForestOfChains{-1, 0, -1, 2, -1, 4};   // three chains of two, no trunk
constexpr std::array<int, 5> kUnequalAttachments{-1, 0, 1, 0, 1};    // 3 hangs from 0, 4 from 1
constexpr std::array<int, 4> kChain = chain_parents<4>();

template <int N, std::array<int, N> Parent>
void check_bit_identical_to_reference(std::mt19937& rng) {
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Matrix<double, N, N> H = random_tree_spd<N>(Parent, rng);
    const tripodyn::test::ReferenceLtdl<N> ref(H, Parent);
    REQUIRE(ref.failed == -1);
    TreeLtdl<N, Parent> f;
    REQUIRE(f.factorize(H).ok());
    const Eigen::Matrix<double, N, N> L = f.matrixL();
    for (int k = 0; k < N; ++k) {
      CHECK(f.vectorD()(k) == ref.LD(k, k));
      for (int i = Parent[k]; i != -1; i = Parent[i]) CHECK(L(k, i) == ref.LD(k, i));
    }
    const Eigen::Matrix<double, N, 1> b = Eigen::Matrix<double, N, 1>::Random();
    CHECK((f.solve(b).array() == ref.solve(b).array()).all());
    Eigen::Matrix<double, N, 2> B;  // several right-hand sides: column by column, the same bits
    B.col(0) = b;
    B.col(1) = Eigen::Matrix<double, N, 1>::Random();
    const Eigen::Matrix<double, N, 1> b1 = B.col(1);
    f.solve_in_place(B);
    CHECK((B.col(0).array() == ref.solve(b).array()).all());
    CHECK((B.col(1).array() == ref.solve(b1).array()).all());
    CHECK((H * f.solve(b) - b).norm() <= 1e-10 * b.norm());
    // the halves: L^-T, then L^-1 diag(1/d), each Table 6.4's loops, in turn the solve's bits
    Eigen::Matrix<double, N, 1> z = b;
    f.half_solve_in_place(z);
    CHECK((z.array() == ref.half_solve(b).array()).all());
    CHECK((f.inverse_pivots().array() == ref.inv_d.array()).all());
    CHECK((L.transpose() * z - b).norm() <= 1e-12 * (1.0 + b.norm()) * (1.0 + L.norm()) * (1.0 + z.norm()));
    f.finish_solve_in_place(z);
    CHECK((z.array() == f.solve(b).array()).all());
  }
}

}  // namespace

TEST_CASE("the generic factorisation, solve and its halves equal Featherstone's loops bit for bit", "[ltdl]") {
  std::mt19937 rng(21);
  check_bit_identical_to_reference<15, kTripod15>(rng);
  check_bit_identical_to_reference<7, kForkedBranches>(rng);
  check_bit_identical_to_reference<6, kForestOfChains>(rng);
  check_bit_identical_to_reference<5, kUnequalAttachments>(rng);
  check_bit_identical_to_reference<4, kChain>(rng);
}

TEST_CASE("a singular pivot is reported with its coordinate, the first from the last coordinate down", "[ltdl]") {
  // tripod15's tree with one leg made rank-deficient: its second coordinate
  // duplicates its first (equal rows and columns). Once the second is
  // eliminated the first's pivot vanishes, and the legs after it (factorised
  // earlier) are regular, so the report names the first.
  std::mt19937 rng(5);
  for (int leg = 0; leg < 3; ++leg) {
    Eigen::Matrix<double, 15, 15> H = random_tree_spd<15>(kTripod15, rng);
    const int hip = 6 + 3 * leg;
    H.row(hip + 1).head(hip + 1) = H.row(hip).head(hip + 1);  // rows hip and hip + 1 equal on the ancestors ...
    H.col(hip + 1).head(hip + 1) = H.col(hip).head(hip + 1);
    H(hip + 1, hip + 1) = H(hip, hip);
    H(hip, hip + 1) = H(hip + 1, hip) = H(hip, hip);
    H(hip + 2, hip + 1) = H(hip + 1, hip + 2) = H(hip + 2, hip);  // ... and on the descendant
    TreeLtdl<15, kTripod15> f;
    const FactorizationInfo info = f.factorize(H, PivotOptions{1e-10});
    INFO("leg " << leg);
    CHECK(info.status == Status::singular_mass_matrix);
    CHECK(info.index == hip);
    CHECK(std::abs(info.pivot) <= 1e-10 * H(hip, hip));
  }
}
