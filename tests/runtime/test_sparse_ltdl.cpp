#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include "runtime_test_helpers.hpp"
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
  STATIC_REQUIRE(MassMatrixFactorization<T12>::sparse);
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
    const Vector<T12> x_ref = D.ldlt().solve(b);
    CHECK((x - x_ref).norm() <= 1e-12 * x_ref.norm());
    CHECK((D * x - b).norm() <= 1e-12 * b.norm());
    // The factors reproduce D and L keeps the tree's sparsity (no fill-in).
    const auto& ltdl = f.ltdl();
    const Matrix<T12> L = ltdl.matrixL();
    CHECK((L.transpose() * ltdl.vectorD().asDiagonal() * L - D).norm() <= 1e-12 * D.norm());
    // Dense (chain) factorisation of the same matrix gives the same solution.
    UnrolledLtdl<T12::nq, chain_parents<T12::nq>()> dense;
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
    UnrolledLtdl<8, parent> f;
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
  STATIC_REQUIRE(!MassMatrixFactorization<P2>::sparse);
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
  UnrolledLtdl<3, chain> g;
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
  UnrolledLtdl<2, chain_parents<2>()> f;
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
    UnrolledLtdl<3, chain_parents<3>()> g;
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

// Featherstone's LTDL (RBDA Table 6.3) and its solves (Table 6.4) as plain
// loops over the parent array, with the same operations in the same order as
// UnrolledLtdl, so that the unrolled code, with or without its loop over
// repeated branches, must reproduce it bit for bit. Where UnrolledLtdl
// associates differently from the tables, so does this:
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
  Eigen::Matrix<double, N, 1> solve(Eigen::Matrix<double, N, 1> b) const {
    for (int k = N - 1; k >= 0; --k)
      for (int i = parent[k]; i != -1; i = parent[i]) b(i) -= LD(k, i) * b(k);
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

/// trunk, length: the repeated branches (trunk = N: none), given here
/// rather than taken from detail::repeated_branches.
template <int N, std::array<int, N> Parent, bool Lanes>
void check_bit_identical_to_reference(std::mt19937& rng, int trunk, int length) {
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Matrix<double, N, N> H = random_tree_spd<N>(Parent, rng);
    const ReferenceLtdl<N> ref(H, Parent, trunk, length);
    REQUIRE(ref.failed == -1);
    UnrolledLtdl<N, Parent, Lanes> f;
    REQUIRE(f.factorize(H).ok());
    const Eigen::Matrix<double, N, N> L = f.matrixL();
    for (int k = 0; k < N; ++k) {
      CHECK(f.vectorD()(k) == ref.LD(k, k));
      for (int i = Parent[k]; i != -1; i = Parent[i]) CHECK(L(k, i) == ref.LD(k, i));
    }
    const Eigen::Matrix<double, N, 1> b = Eigen::Matrix<double, N, 1>::Random();
    CHECK((f.solve(b).array() == ref.solve(b).array()).all());
    // several right-hand sides take the fully expanded sweeps: the same bits
    Eigen::Matrix<double, N, 2> B;
    B.col(0) = b;
    B.col(1) = Eigen::Matrix<double, N, 1>::Random();
    const Eigen::Matrix<double, N, 1> b1 = B.col(1);
    f.solve_in_place(B);
    CHECK((B.col(0).array() == ref.solve(b).array()).all());
    CHECK((B.col(1).array() == ref.solve(b1).array()).all());
    CHECK((H * f.solve(b) - b).norm() <= 1e-10 * b.norm());
  }
}

constexpr std::array<int, 15> kTripod15{-1, 0, 1, 2, 3, 4, 5, 6, 7, 5, 9, 10, 5, 12, 13};
constexpr std::array<int, 12> kTripod12{-1, 0, 1, 2, 3, 4, 5, 6, 7, 5, 9, 10};
constexpr std::array<int, 7> kForkedBranches{-1, 0, 1, 1, 0, 4, 4};  // two copies of a fork hanging from 0
constexpr std::array<int, 6> kForestOfChains{-1, 0, -1, 2, -1, 4};   // three chains of two, no trunk
constexpr std::array<int, 5> kUnequalAttachments{-1, 0, 1, 0, 1};    // 3 hangs from 0, 4 from 1
constexpr std::array<int, 4> kChain = chain_parents<4>();

}  // namespace

TEST_CASE("repeated branches are found where the tree has them, and only there", "[ltdl]") {
  using detail::repeated_branches;
  STATIC_REQUIRE(repeated_branches(kTripod15).trunk == 6);  // floating base, three legs of 3 from coordinate 5
  STATIC_REQUIRE(repeated_branches(kTripod15).length == 3);
  STATIC_REQUIRE(repeated_branches(kTripod15).count == 3);
  STATIC_REQUIRE(repeated_branches(kTripod12).count == 2);
  STATIC_REQUIRE(repeated_branches(kTripod12).trunk == 6);
  STATIC_REQUIRE(repeated_branches(kTripod12).length == 3);
  STATIC_REQUIRE(repeated_branches(kForkedBranches).trunk == 1);
  STATIC_REQUIRE(repeated_branches(kForkedBranches).length == 3);
  STATIC_REQUIRE(repeated_branches(kForestOfChains).trunk == 0);
  STATIC_REQUIRE(repeated_branches(kForestOfChains).length == 2);
  STATIC_REQUIRE(repeated_branches(kForestOfChains).count == 3);
  // none: the whole tree is the trunk
  STATIC_REQUIRE(repeated_branches(kChain).count == 0);
  STATIC_REQUIRE(repeated_branches(kChain).trunk == 4);
  STATIC_REQUIRE(repeated_branches(kUnequalAttachments).count == 0);
  STATIC_REQUIRE(repeated_branches(kUnequalAttachments).trunk == 5);
  STATIC_REQUIRE(repeated_branches(std::array<int, 2>{-1, -1}).count == 2);  // two roots of one coordinate each
}

TEST_CASE("the L sweep visits each row's ancestors from the root down, every pair once", "[ltdl]") {
  constexpr auto pairs = detail::ancestor_pairs<15, detail::ancestor_pair_count(kTripod15)>(kTripod15);
  constexpr auto order = detail::root_first(pairs);
  std::array<int, pairs.size()> visits{};
  int previous_row = -1, previous_ancestor = -1;
  for (std::size_t p : order) {
    ++visits[p];
    const auto [k, i] = pairs[p];
    CHECK(k >= previous_row);  // rows in order
    if (k == previous_row) CHECK(i > previous_ancestor);  // farther (smaller index) ancestors first
    if (k != previous_row) CHECK(i == 0);  // a row starts at the root (tripod15 has one)
    previous_row = k;
    previous_ancestor = i;
  }
  for (int v : visits) CHECK(v == 1);
  // leg B's knee (coordinate 11): the base from the root, then leg B's hip yaw, and its hip pitch (the nearest) last
  std::vector<int> row11;
  for (std::size_t p : order)
    if (pairs[p].first == 11) row11.push_back(pairs[p].second);
  CHECK(row11 == std::vector<int>{0, 1, 2, 3, 4, 5, 9, 10});
}

TEST_CASE("the factorisation and solve equal Featherstone's loops bit for bit, with or without repeated branches",
          "[ltdl]") {
  // Lanes = true: side by side where this machine can (g++, AVX2); false:
  // the loop over the branches, on the same storage.
  std::mt19937 rng(21);
  for (const bool lanes : {true, false}) {
    INFO("lanes where supported: " << lanes);
    const auto check = [&]<int N, std::array<int, N> Parent>(int trunk, int length) {
      if (lanes) {
        check_bit_identical_to_reference<N, Parent, true>(rng, trunk, length);
      } else {
        check_bit_identical_to_reference<N, Parent, false>(rng, trunk, length);
      }
    };
    // the trunk and the branches' length, as the first test case pins them
    check.template operator()<15, kTripod15>(6, 3);
    check.template operator()<12, kTripod12>(6, 3);
    check.template operator()<7, kForkedBranches>(1, 3);
    check.template operator()<6, kForestOfChains>(0, 2);
    check.template operator()<5, kUnequalAttachments>(5, 1);
    check.template operator()<4, kChain>(4, 1);
  }
}

TEST_CASE("a singular pivot in any repeated branch is reported with its own coordinate", "[ltdl]") {
  // tripod15's tree with one leg made rank-deficient: its second coordinate
  // duplicates its first (equal rows and columns). Once the second is
  // eliminated the first's pivot vanishes, and the legs after it in the step
  // order (factorised earlier) are regular, so the report names the first.
  std::mt19937 rng(5);
  for (int leg = 0; leg < 3; ++leg) {
    Eigen::Matrix<double, 15, 15> H = random_tree_spd<15>(kTripod15, rng);
    const int hip = 6 + 3 * leg;
    H.row(hip + 1).head(hip + 1) = H.row(hip).head(hip + 1);  // rows hip and hip + 1 equal on the ancestors ...
    H.col(hip + 1).head(hip + 1) = H.col(hip).head(hip + 1);
    H(hip + 1, hip + 1) = H(hip, hip);
    H(hip, hip + 1) = H(hip + 1, hip) = H(hip, hip);
    H(hip + 2, hip + 1) = H(hip + 1, hip + 2) = H(hip + 2, hip);  // ... and on the descendant
    UnrolledLtdl<15, kTripod15> f;
    const FactorizationInfo info = f.factorize(H, PivotOptions{1e-10});
    INFO("leg " << leg);
    CHECK(info.status == Status::singular_mass_matrix);
    CHECK(info.index == hip);
    CHECK(std::abs(info.pivot) <= 1e-10 * H(hip, hip));
  }
}

TEST_CASE("a singular pivot in any of the repeated branches is reported as the loop over them reports it", "[ltdl]") {
  // tripod15's tree, factorised with its legs side by side (lanes, g++) or one
  // by one: a pivot that fails in any leg must give the index, the pivot and
  // the ratio of the first failing pivot in Featherstone's order (the last
  // coordinate first), and the ratio must count the pivots computed before it.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // (a leg's last coordinate cannot be singular this way: its H_kk is d_k)
  for (int singular : {13, 12, 10, 9, 7, 3}) {  // legs C, C, B, B, A, then the base
    Eigen::Matrix<double, 15, 15> L = Eigen::Matrix<double, 15, 15>::Identity();
    for (int k = 0; k < 15; ++k)
      for (int i = kTripod15[k]; i != -1; i = kTripod15[i]) L(k, i) = u(rng);
    Eigen::Matrix<double, 15, 1> d;
    for (int k = 0; k < 15; ++k) d(k) = 0.5 + std::abs(u(rng));
    d(singular) = 1e-15;  // d_k / H_kk far below the tolerance 1e-12
    const Eigen::Matrix<double, 15, 15> H = L.transpose() * d.asDiagonal() * L;
    UnrolledLtdl<15, kTripod15> f;
    const FactorizationInfo info = f.factorize(H);
    CHECK(info.status == Status::singular_mass_matrix);
    CHECK(info.index == singular);
    // the pivots, computed independently: Featherstone's loops stop at a
    // non-positive pivot only, so they run through this one
    const ReferenceLtdl<15> ref(H, kTripod15, 6, 3);
    CHECK(info.pivot == ref.LD(singular, singular));
    double expected_ratio = 1.0;
    for (int k = 14; k >= singular; --k) expected_ratio = std::min(expected_ratio, ref.LD(k, k) / H(k, k));
    CHECK(info.min_pivot_ratio == Approx(expected_ratio).epsilon(1e-9));
  }
  // A NaN in one leg's entries.
  Eigen::Matrix<double, 15, 15> H = random_tree_spd<15>(kTripod15, rng);
  H(10, 9) = H(9, 10) = std::numeric_limits<double>::quiet_NaN();
  UnrolledLtdl<15, kTripod15> f;
  CHECK_FALSE(f.factorize(H).ok());
}

TEST_CASE("the pivot ratios of the repeated branches count every leg, with and without a reference", "[ltdl]") {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::Matrix<double, 15, 15> H = random_tree_spd<15>(kTripod15, rng);
    const ReferenceLtdl<15> ref(H, kTripod15, 6, 3);
    double pivot_ratio = 1.0;
    for (int k = 0; k < 15; ++k) pivot_ratio = std::min(pivot_ratio, ref.LD(k, k) / H(k, k));
    UnrolledLtdl<15, kTripod15> f;
    CHECK(f.factorize(H).min_pivot_ratio == Approx(pivot_ratio).epsilon(1e-12));
    // against a reference diagonal: H_kk / H_kk(ref), smallest in leg B's knee
    std::array<double, 15> reference{};
    for (int k = 0; k < 15; ++k) reference[k] = H(k, k);
    reference[10] = H(10, 10) / 1e-3;
    const FactorizationInfo info = f.factorize(H, PivotOptions{1e-12, reference.data()});
    CHECK(info.ok());
    CHECK(info.min_pivot_ratio == Approx(std::min(pivot_ratio, 1e-3)).epsilon(1e-12));
    // ... and below the tolerance there: singular, at that coordinate
    reference[10] = H(10, 10) / 1e-13;
    const FactorizationInfo below = f.factorize(H, PivotOptions{1e-12, reference.data()});
    CHECK(below.status == Status::singular_mass_matrix);
    CHECK(below.index == 10);
  }
}

namespace {
// The layout of a generated model's mass_matrix_lanes (tripod15's: trunk 6,
// three legs of 3, four lanes), for the tests of factorize_from_lanes.
struct TestBranchLanes {
  int trunk, length, branches, width, size;
};
constexpr TestBranchLanes kTripod15Lanes{6, 3, 3, 4, 4 * 27};

// H's legs' rows packed as mass_matrix_lanes writes them: leg 0's entry
// (6 + x, j) and the other legs' in slot 9 x + j, lane r for leg r, lane 3
// repeating leg 0; every other double NaN (never read).
std::vector<double> pack_legs(const Eigen::Matrix<double, 15, 15>& H) {
  std::vector<double> lanes(kTripod15Lanes.size, std::numeric_limits<double>::quiet_NaN());
  for (int x = 0; x < 3; ++x)
    for (int j = 0; j <= 6 + x; ++j)
      for (int r = 0; r < 4; ++r) {
        const int leg = r < 3 ? r : 0, shift = 3 * leg;
        lanes[static_cast<std::size_t>(4 * (9 * x + j) + r)] = H(6 + shift + x, j < 6 ? j : j + shift);
      }
  return lanes;
}
bool ancestor_or_self(const std::array<int, 15>& parent, int a, int b) {
  for (int k = b; k != -1; k = parent[static_cast<std::size_t>(k)])
    if (k == a) return true;
  return false;
}
// H with the legs' rows (the lower triangle's, and all above the diagonal) NaN:
// what factorize_from_lanes gets beside the lanes.
Eigen::Matrix<double, 15, 15> trunk_rows_only(const Eigen::Matrix<double, 15, 15>& H) {
  Eigen::Matrix<double, 15, 15> T = Eigen::Matrix<double, 15, 15>::Constant(std::numeric_limits<double>::quiet_NaN());
  for (int j = 0; j < 6; ++j)
    for (int i = j; i < 6; ++i) T(i, j) = H(i, j);
  return T;
}
}  // namespace

TEST_CASE("the factorisation from the legs' lanes equals that of the whole matrix, bit for bit", "[ltdl]") {
  // tripod15's forward dynamics factorises D from mass_matrix_lanes: the
  // trunk's rows in D, the legs' rows as the lanes load them. The same
  // operations as from D itself, so the same L, d and solutions; where the
  // loop over the legs runs (no lanes compiled in, as with clang; no AVX2;
  // or a singular pivot: below), the legs' rows are first copied from the
  // lanes into H. The layout is the same on every compiler.
  using F = UnrolledLtdl<15, kTripod15>;
  STATIC_REQUIRE(F::reads_branch_lanes(kTripod15Lanes));
  STATIC_REQUIRE_FALSE(F::reads_branch_lanes(TestBranchLanes{6, 3, 3, 2, 2 * 27}));   // another width
  STATIC_REQUIRE_FALSE(F::reads_branch_lanes(TestBranchLanes{5, 3, 3, 4, 4 * 24}));   // another trunk
  STATIC_REQUIRE_FALSE(UnrolledLtdl<4, kChain>::reads_branch_lanes(kTripod15Lanes));  // no branches
  std::mt19937 rng(31);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix<double, 15, 15> H = random_tree_spd<15>(kTripod15, rng);
    const std::vector<double> lanes = pack_legs(H);
    F whole, from_lanes;
    Eigen::Matrix<double, 15, 15> T = trunk_rows_only(H);
    const FactorizationInfo a = whole.factorize(H), b = from_lanes.factorize_from_lanes(T, lanes.data());
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    CHECK(b.min_pivot_ratio == a.min_pivot_ratio);
    CHECK(from_lanes.matrixL() == whole.matrixL());
    CHECK(from_lanes.vectorD() == whole.vectorD());
    Eigen::Matrix<double, 15, 1> x = Eigen::Matrix<double, 15, 1>::Random(), y = x;
    whole.solve_in_place(x);
    from_lanes.solve_in_place(y);
    CHECK(x == y);
    // unpack_branch_lanes restores the legs' rows below the diagonal
    Eigen::Matrix<double, 15, 15> U = trunk_rows_only(H);
    F::unpack_branch_lanes(lanes.data(), U);
    for (int j = 0; j < 15; ++j)
      for (int i = j; i < 15; ++i)
        if (ancestor_or_self(kTripod15, j, i)) CHECK(U(i, j) == H(i, j));
  }
}

TEST_CASE("a singular pivot found from the legs' lanes is reported as from the whole matrix", "[ltdl]") {
  // The lanes find it; the loop over the legs, on the rows copied from the
  // lanes, then names the first in Featherstone's order, as from H.
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int singular : {13, 10, 7, 3}) {  // legs C, B, A, then the base
    Eigen::Matrix<double, 15, 15> L = Eigen::Matrix<double, 15, 15>::Identity();
    for (int k = 0; k < 15; ++k)
      for (int i = kTripod15[k]; i != -1; i = kTripod15[i]) L(k, i) = u(rng);
    Eigen::Matrix<double, 15, 1> d;
    for (int k = 0; k < 15; ++k) d(k) = 0.5 + std::abs(u(rng));
    d(singular) = 1e-15;
    const Eigen::Matrix<double, 15, 15> H = L.transpose() * d.asDiagonal() * L;
    const std::vector<double> lanes = pack_legs(H);
    Eigen::Matrix<double, 15, 15> T = trunk_rows_only(H);
    UnrolledLtdl<15, kTripod15> whole, from_lanes;
    const FactorizationInfo a = whole.factorize(H), b = from_lanes.factorize_from_lanes(T, lanes.data());
    INFO("singular coordinate " << singular);
    CHECK(b.status == Status::singular_mass_matrix);
    CHECK(b.index == a.index);
    CHECK(b.pivot == a.pivot);
    CHECK(b.min_pivot_ratio == a.min_pivot_ratio);
  }
}
