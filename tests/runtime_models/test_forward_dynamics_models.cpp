// Forward dynamics (runtime forward_dynamics.hpp, the models' emitted
// factorisation) on the five generated models: it must invert the generated
// inverse dynamics (recursive Newton-Euler, computed independently of D and
// h).
#include <catch2/catch.hpp>
#include <cstdio>

#include "runtime_models_support.hpp"
#include "tripodyn/forward_dynamics.hpp"

namespace test_forward_dynamics_models {

using namespace tripodyn;
using namespace tripodyn::rtm;

namespace {

/// Is a an ancestor of b (or b itself) in the tree `parent`?
template <std::size_t N>
bool is_ancestor_or_self(const std::array<int, N>& parent, int a, int b) {
  for (int k = b; k != -1; k = parent[static_cast<std::size_t>(k)])
    if (k == a) return true;
  return false;
}

}  // namespace

TEST_CASE("every generated model factorises D with its own emitted factorisation", "[forward_dynamics]") {
  STATIC_REQUIRE(MassMatrixFactorization<leg3>::emitted);
  STATIC_REQUIRE(MassMatrixFactorization<tripod15>::emitted);
  STATIC_REQUIRE(MassMatrixFactorization<tripod12>::emitted);
  STATIC_REQUIRE(MassMatrixFactorization<semisimple>::emitted);
  STATIC_REQUIRE(MassMatrixFactorization<pendulum2>::emitted);
  // From the model files: leg3, tripod15, tripod12 and semisimple are trees
  // numbered from the root; pendulum2 has q = (d, phi1) in the thesis' order,
  // d's joint hangs below phi1's (parent {1, -1}), so its factorisation is the dense one.
  STATIC_REQUIRE(leg3::has_tree_parents && tripod15::has_tree_parents && tripod12::has_tree_parents &&
                 semisimple::has_tree_parents);
  STATIC_REQUIRE_FALSE(pendulum2::has_tree_parents);
  // tripod15: a 6-coordinate base chain, then three 3-joint legs on q6.
  constexpr std::array<int, 15> t15{-1, 0, 1, 2, 3, 4, 5, 6, 7, 5, 9, 10, 5, 12, 13};
  CHECK(tripod15::parent == t15);
  // tripod12: leg A from the foot up to the hip yaw q6, legs B and C on q6.
  constexpr std::array<int, 12> t12{-1, 0, 1, 2, 3, 4, 5, 6, 7, 5, 9, 10};
  CHECK(tripod12::parent == t12);
}

TEMPLATE_TEST_CASE("forward dynamics inverts the generated inverse dynamics", "[forward_dynamics]", leg3, pendulum2,
                   tripod15, tripod12, semisimple) {
  using M = TestType;
  Rng r(1000 + M::nq);
  Data<M> data;
  double worst = 0.0, worst_ref = 0.0, worst_min_pivot = 1.0;
  for (int trial = 0; trial < 60; ++trial) {
    const Vector<M> q = random_q<M>(r), qd = r.vec<M>(-2.0, 2.0), qdd = r.vec<M>(-5.0, 5.0);
    const Eval<M> ev(q);
    const Vector<M> tau = ev.tau(qd, qdd);  // RNEA, generated
    const auto info = forward_dynamics<M>(data, q, qd, tau);
    REQUIRE(info.ok());
    worst_min_pivot = std::min(worst_min_pivot, info.min_pivot_ratio);
    const double err = (data.qdd - qdd).norm() / (1.0 + qdd.norm());
    worst = std::max(worst, err);
    CHECK(err <= 1e-9);

    // The model's factorisation computed D itself: data.D was not.
    const Matrix<M> D = ev.D();
    CHECK(data.evaluations.mass_matrix == 0);

    // Reference solve: Eigen's dense LDL^T of D.
    const Vector<M> qdd_ref = testing::ldlt_solve(D, tau - ev.h(qd));
    worst_ref = std::max(worst_ref, (qdd_ref - qdd).norm() / (1.0 + qdd.norm()));

    if constexpr (M::has_tree_parents) {
      // The tree premise of the sparse factorisation: D is exactly zero off the ancestor pairs.
      int zeros = 0;
      for (int i = 0; i < M::nq; ++i)
        for (int j = 0; j < i; ++j)
          if (!is_ancestor_or_self(M::parent, j, i)) {
            ++zeros;
            CHECK(D(i, j) == 0.0);
          }
      if constexpr (std::is_same_v<M, tripod15>) CHECK(zeros == 27);  // three pairs of legs, 3 x 3 entries each
      if constexpr (std::is_same_v<M, tripod12>) CHECK(zeros == 9);   // legs B and C
    }
  }
  std::printf(
      "%-10s: forward(inverse(qdd)) relative error max %.2e (Eigen LDLT reference %.2e), min pivot ratio %.2e\n",
      M::name, worst, worst_ref, worst_min_pivot);
}

TEST_CASE("forward dynamics reports the singular configurations of the generated models", "[forward_dynamics]") {
  // pendulum2 at d = 0: D = diag(m, m d^2); the phi1 pivot (index 1) fails.
  {
    Data<pendulum2> data;
    const auto info = forward_dynamics<pendulum2>(data, Vector<pendulum2>(0.0, 0.3), Vector<pendulum2>::Zero(), Vector<pendulum2>::Zero());
    CHECK(info.status == Status::singular_mass_matrix);
    CHECK(info.index == 1);
    CHECK(data.qdd.hasNaN());
  }
  // tripod12 at q2 = 0: foot yaw q1 and twist q3 turn about the same axis.
  {
    Rng r(5);
    Vector<tripod12> q = random_q<tripod12>(r);
    q(1) = 0.0;
    Data<tripod12> data;
    const auto info = forward_dynamics<tripod12>(data, q, Vector<tripod12>::Zero(), Vector<tripod12>::Zero());
    CHECK(info.status == Status::singular_mass_matrix);
    CHECK((info.index == 0 || info.index == 2));
    // Away from it, by 0.3 rad, D is regular.
    q(1) = 0.3;
    CHECK(forward_dynamics<tripod12>(data, q, Vector<tripod12>::Zero(), Vector<tripod12>::Zero()).ok());
  }
  // tripod15 at Euler pitch q5 = pi/2: yaw q4 and roll q6 share an axis.
  {
    Rng r(6);
    Vector<tripod15> q = random_q<tripod15>(r);
    q(4) = std::numbers::pi / 2;
    Data<tripod15> data;
    const auto info = forward_dynamics<tripod15>(data, q, Vector<tripod15>::Zero(), Vector<tripod15>::Zero());
    CHECK(info.status == Status::singular_mass_matrix);
  }
}

TEST_CASE("forward dynamics keeps its factorisation for q, and D is computed when asked for", "[forward_dynamics]") {
  // The generated models emit their factorisation, which computes D's lower
  // triangle itself: forward dynamics leaves D to whoever needs it.
  using M = tripod15;
  Rng r(77);
  const Vector<M> q = random_q<M>(r), qd = r.vec<M>(-2.0, 2.0), tau = r.vec<M>(-1.0, 1.0);
  Data<M> data;
  REQUIRE(forward_dynamics<M>(data, q, qd, tau).ok());
  CHECK(data.evaluations.mass_matrix == 0);
  CHECK(data.evaluations.factorizations == 1);
  const Vector<M> qdd = data.qdd;

  SECTION("another pivot tolerance refactorises") {
    REQUIRE(forward_dynamics<M>(data, q, qd, tau, PivotOptions{1e-6}).ok());
    CHECK(data.evaluations.factorizations == 2);
    CHECK(data.qdd == qdd);
  }
  SECTION("D asked for at the same q is computed then, the factorisation reused") {
    const FactorizationInfo info = factorize_mass_matrix(data, q);
    REQUIRE(info.ok());
    CHECK(data.evaluations.mass_matrix == 1);
    CHECK(data.evaluations.factorizations == 1);
    CHECK(data.D == Eval<M>(q).D());
  }
  SECTION("with D already computed for q, forward dynamics gives the same bits") {
    Data<M> with_d;
    compute_mass_matrix(with_d, q);
    REQUIRE(forward_dynamics<M>(with_d, q, qd, tau).ok());
    CHECK(with_d.evaluations.mass_matrix == 1);
    CHECK(with_d.qdd == qdd);
  }
  SECTION("a new q refactorises, at the new q") {
    Vector<M> q2 = q;
    q2(7) += 0.1;
    REQUIRE(forward_dynamics<M>(data, q2, qd, tau).ok());
    CHECK(data.evaluations.factorizations == 2);
    const Vector<M> b = r.vec<M>(-1.0, 1.0);
    CHECK((data.factor.solve(Eval<M>(q2).D() * b) - b).norm() <= 1e-9 * b.norm());
  }
}

}  // namespace test_forward_dynamics_models
