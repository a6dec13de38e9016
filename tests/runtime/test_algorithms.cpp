// The algorithm entry points (tripodyn.hpp) on the generated models: bit for
// bit the emitted statics with a Trig of q (Eval, which does not use Data),
// the physics identities between them, and the reuse of the sines and
// cosines of q, counted by Data::evaluations.
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "closed_form_pendulum2.hpp"
#include "runtime_models_support.hpp"
#include "tripodyn/tripodyn.hpp"
#include "same_bits.hpp"

namespace test_algorithms {

using namespace tripodyn;
using namespace tripodyn::rtm;

// The derivatives' results exist where the model emits the derivatives.
static_assert(DifferentiableModel<tripod15> && !DifferentiableModel<testing::closed_form_pendulum2>);
static_assert(std::is_same_v<decltype(Data<tripod15>::dtau_dq), Matrix<tripod15>>);
static_assert(std::is_same_v<decltype(Data<testing::closed_form_pendulum2>::dtau_dq), detail::Absent>);

namespace {

using tripodyn::test::same_bits;

template <class A, class B>
double rel_diff(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  return (a - b).norm() / std::max(1.0, b.norm());
}

/// The emitted statics the entry points wrap, called on Eval's own Trig.
template <class M>
struct Raw : Eval<M> {
  using Eval<M>::Eval;
  Matrix<M> C(const Vector<M>& qd) const {
    Matrix<M> m;
    M::coriolis_matrix(this->t, this->q.data(), qd.data(), this->consts, m.data());
    return m;
  }
  Vector<M> Cqd(const Vector<M>& qd) const {
    Vector<M> v;
    M::coriolis_vector(this->t, this->q.data(), qd.data(), this->consts, v.data());
    return v;
  }
  std::pair<Matrix<M>, Matrix<M>> dtau(const Vector<M>& qd, const Vector<M>& qdd) const {
    Matrix<M> a, b;
    M::inverse_dynamics_derivatives(this->t, this->q.data(), qd.data(), qdd.data(), this->consts, a.data(), b.data());
    return {a, b};
  }
  Matrix<M> dg() const {
    Matrix<M> m;
    M::gravity_derivative(this->t, this->q.data(), this->consts, m.data());
    return m;
  }
};

}  // namespace

TEMPLATE_TEST_CASE("the entry points give the emitted statics' bits", "[algorithms]", tripod15, leg3, pendulum2,
                   tripod12, semisimple) {
  using M = TestType;
  Rng rng(3);
  Data<M> data;
  for (int trial = 0; trial < 10; ++trial) {
    const Vector<M> q = random_q<M>(rng), qd = rng.vec<M>(-2, 2), qdd = rng.vec<M>(-3, 3);
    const Raw<M> raw(q);
    CHECK(same_bits(inverse_dynamics(data, q, qd, qdd), raw.tau(qd, qdd)));
    CHECK(same_bits(data.tau, raw.tau(qd, qdd)));
    CHECK(same_bits(mass_matrix(data, q), raw.D()));
    CHECK(same_bits(gravity(data, q), raw.g()));
    CHECK(same_bits(nonlinear_effects(data, q, qd), raw.h(qd)));
    CHECK(same_bits(coriolis_matrix(data, q, qd), raw.C(qd)));
    CHECK(same_bits(coriolis_times_velocity(data, q, qd), raw.Cqd(qd)));
    inverse_dynamics_derivatives(data, q, qd, qdd);
    const auto [dtau_dq, dtau_dqd] = raw.dtau(qd, qdd);
    CHECK(same_bits(data.dtau_dq, dtau_dq));
    CHECK(same_bits(data.dtau_dqd, dtau_dqd));
    CHECK(same_bits(gravity_derivative(data, q), raw.dg()));
    CHECK(kinetic_energy(data, q, qd) == raw.K(qd));
    CHECK(potential_energy(data, q) == raw.P());
    CHECK(mechanical_energy(data, q, qd) == raw.K(qd) + raw.P());
    for (int k = 0; k < M::n_contacts; ++k) {
      CHECK(same_bits(contact_jacobian(data, q, k), raw.J(k)));
      CHECK(same_bits(contact_jacobians(data, q).template middleRows<3>(3 * k), raw.J(k)));
      CHECK(same_bits(contact_position(data, q, k), raw.pos(k)));
      CHECK(same_bits(contact_jdot_qd(data, q, qd, k), raw.Jdot_qd(k, qd)));
    }
  }
  CHECK_THROWS_AS(contact_jacobian(data, Vector<M>::Zero().eval(), M::n_contacts), std::out_of_range);
  CHECK_THROWS_AS(contact_position(data, Vector<M>::Zero().eval(), -1), std::out_of_range);
}

TEMPLATE_TEST_CASE("the entry points satisfy the equations of motion", "[algorithms]", tripod15, leg3, pendulum2) {
  using M = TestType;
  Rng rng(5);
  Data<M> data;
  for (int trial = 0; trial < 10; ++trial) {
    const Vector<M> q = random_q<M>(rng), qd = rng.vec<M>(-2, 2), tau = rng.vec<M>(-5, 5);
    // inverse dynamics undoes forward dynamics: ID(q, q̇, FD(q, q̇, τ)) = τ
    REQUIRE(forward_dynamics(data, q, qd, tau).ok());
    const Vector<M> qdd = data.qdd;
    CHECK(rel_diff(inverse_dynamics(data, q, qd, qdd), tau) < 1e-10);
    // τ = D q̈ + C q̇ + g, h = C q̇ + g, K = ½ q̇ᵀ D q̇
    const Matrix<M> D = mass_matrix(data, q);
    const Vector<M> g = gravity(data, q), Cqd = coriolis_times_velocity(data, q, qd);
    CHECK(rel_diff(data.tau, D * qdd + Cqd + g) < 1e-10);
    CHECK(rel_diff(nonlinear_effects(data, q, qd), Cqd + g) < 1e-12);
    CHECK(rel_diff(coriolis_matrix(data, q, qd) * qd, Cqd) < 1e-12);
    CHECK(kinetic_energy(data, q, qd) == Approx(0.5 * qd.dot(D * qd)).epsilon(1e-12));
    // derivatives against central differences of the entry points themselves
    inverse_dynamics_derivatives(data, q, qd, qdd);
    const Matrix<M> dtau_dq = data.dtau_dq, dtau_dqd = data.dtau_dqd, dg_dq = gravity_derivative(data, q);
    const double e = 1e-6;
    for (int i = 0; i < M::nq; ++i) {
      const Vector<M> dq = Vector<M>::Unit(i) * e;
      // each call overwrites data.tau (data.g): copied, one call a statement
      const Vector<M> tq_plus = inverse_dynamics(data, (q + dq).eval(), qd, qdd);
      const Vector<M> tq = tq_plus - inverse_dynamics(data, (q - dq).eval(), qd, qdd);
      const Vector<M> tv_plus = inverse_dynamics(data, q, (qd + dq).eval(), qdd);
      const Vector<M> tv = tv_plus - inverse_dynamics(data, q, (qd - dq).eval(), qdd);
      const Vector<M> g_plus = gravity(data, (q + dq).eval());
      const Vector<M> gq = g_plus - gravity(data, (q - dq).eval());
      CHECK(rel_diff(dtau_dq.col(i), tq / (2 * e)) < 1e-6);
      CHECK(rel_diff(dtau_dqd.col(i), tv / (2 * e)) < 1e-6);
      CHECK(rel_diff(dg_dq.col(i), gq / (2 * e)) < 1e-6);
      for (int k = 0; k < M::n_contacts; ++k) {
        const Vector3 dp = contact_position(data, (q + dq).eval(), k) - contact_position(data, (q - dq).eval(), k);
        CHECK(rel_diff(contact_jacobian(data, q, k).col(i), dp / (2 * e)) < 1e-6);
      }
    }
  }
}

TEMPLATE_TEST_CASE("data.D is the full D after forward dynamics and mass_matrix", "[algorithms]", tripod15, leg3,
                   tripod12) {
  using M = TestType;
  Rng rng(7);
  Data<M> data;
  const Vector<M> q1 = random_q<M>(rng), q2 = random_q<M>(rng), qd = rng.vec<M>(-1, 1), tau = rng.vec<M>(-1, 1);
  REQUIRE(forward_dynamics(data, q1, qd, tau).ok());
  CHECK(same_bits(mass_matrix(data, q1), Eval<M>(q1).D()));
  CHECK(data.D == data.D.transpose());
  // a forward dynamics at another q, then D there: D(q2), not the factorised triangle
  REQUIRE(forward_dynamics(data, q2, qd, tau).ok());
  CHECK(same_bits(mass_matrix(data, q2), Eval<M>(q2).D()));
  // forward dynamics with D already held for q2 factorises as without it: the same q̈
  Data<M> from_full;
  mass_matrix(from_full, q2);
  REQUIRE(forward_dynamics(from_full, q2, qd, tau).ok());
  CHECK(same_bits(from_full.qdd, data.qdd));
  CHECK(from_full.evaluations.factorizations == 1);
}

TEST_CASE("the sines and cosines are recomputed when q changes and reused while it does not", "[algorithms]") {
  using M = tripod15;
  Rng rng(9);
  Data<M> data;
  const Vector<M> q = random_q<M>(rng), qd = rng.vec<M>(-1, 1), qdd = rng.vec<M>(-1, 1);
  CHECK(data.evaluations.trig == 0);
  inverse_dynamics(data, q, qd, qdd);
  CHECK(data.evaluations.trig == 1);
  gravity(data, q);
  nonlinear_effects(data, q, qd);
  mass_matrix(data, q);
  mass_matrix(data, q);
  kinetic_energy(data, q, qd);
  contact_jacobian(data, q, 1);
  contact_jacobian(data, q, 2);
  CHECK(data.evaluations.trig == 1);
  CHECK(data.evaluations.mass_matrix == 1);
  CHECK(data.evaluations.contact_jacobians == 1);
  CHECK(data.configuration() == q);
  Vector<M> q2 = q;
  q2(7) = std::nextafter(q2(7), 10.0);  // one ulp is another q
  CHECK(same_bits(inverse_dynamics(data, q2, qd, qdd), Eval<M>(q2).tau(qd, qdd)));
  CHECK(data.evaluations.trig == 2);
  CHECK(data.configuration() == q2);
  mass_matrix(data, q2);
  CHECK(data.evaluations.mass_matrix == 2);
  gravity(data, q);  // back to q: recomputed for q
  CHECK(data.evaluations.trig == 3);
  CHECK(same_bits(data.g, Eval<M>(q).g()));
}

namespace {
// Whether a Data's member is public: false for a private one (access is checked in a requires-expression).
template <class T>
concept PublicCache = requires(T& d) { d.cache; };
struct AllPublic {
  int cache;
};
static_assert(PublicCache<AllPublic>);
}  // namespace

TEMPLATE_TEST_CASE("the cache is not public; data.D is D or untouched", "[algorithms]", tripod15, leg3, tripod12) {
  using M = TestType;
  static_assert(!PublicCache<Data<M>>);
  STATIC_REQUIRE(MassMatrixFactorization<M>::emitted);  // the model's own factorisation: it computes D itself
  Rng rng(11);
  Data<M> data;
  const Vector<M> q1 = random_q<M>(rng), q2 = random_q<M>(rng), qd = rng.vec<M>(-1, 1), tau = rng.vec<M>(-1, 1);
  const Matrix<M> D1 = mass_matrix(data, q1);
  // forward and constrained dynamics at q2 factorise without writing data.D
  REQUIRE(forward_dynamics(data, q2, qd, tau).ok());
  CHECK(data.evaluations.mass_matrix == 1);
  CHECK(same_bits(data.D, D1));
  REQUIRE(constrained_dynamics(data, q2, qd, tau, ContactSet<M>{}).ok());
  CHECK(data.evaluations.factorizations == 1);  // reused at q2 (mass_matrix at q1 did not factorise)
  CHECK(same_bits(data.D, D1));
  // what was factorised is D(q2): solving D(q2) b gives b
  const Vector<M> b = rng.vec<M>(-1, 1);
  CHECK((data.factor.solve(Eval<M>(q2).D() * b) - b).norm() <= 1e-9 * b.norm());
  CHECK(same_bits(mass_matrix(data, q2), Eval<M>(q2).D()));
  CHECK(data.evaluations.mass_matrix == 2);
  CHECK(data.evaluations.factorizations == 1);
}

}  // namespace test_algorithms
