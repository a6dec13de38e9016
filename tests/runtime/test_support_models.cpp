// The hand-written test models must themselves be right before the runtime
// is tested on them: each quantity is rebuilt from another one (finite
// differences of P, p(q), D along a trajectory; Christoffel C vs J^T Jdot qd).
#include <catch2/catch.hpp>

#include "runtime_test_helpers.hpp"
#include "tripodyn/model_concept.hpp"

using namespace tripodyn;
using namespace tripodyn::testing;

static_assert(GeneratedModel<closed_form_pendulum2>);
static_assert(GeneratedModel<point_mass3>);
static_assert(GeneratedModel<telescopic_tripod12>);

namespace {

template <class M>
void check_model_consistency(unsigned seed) {
  StateSampler<M> s(seed);
  const typename M::Params p{};
  const double h = 1e-6;
  for (int trial = 0; trial < 5; ++trial) {
    const Vector<M> q = s.q(), qd = s.qd(), qdd = s.qd();
    typename M::Trig t;
    M::trig(q.data(), t);
    const Matrix<M> D = mass_matrix_at<M>(p, q);
    // D symmetric positive definite.
    CHECK((D - D.transpose()).norm() <= 1e-12 * D.norm());
    CHECK(min_symmetric_eigenvalue(D) > 0.0);
    // C qd from the Christoffel matrix equals coriolis_vector.
    Matrix<M> C;
    Vector<M> Cqd, g, hvec, tau;
    M::coriolis_matrix(t, q.data(), qd.data(), p, C.data());
    M::coriolis_vector(t, q.data(), qd.data(), p, Cqd.data());
    M::gravity(t, q.data(), p, g.data());
    M::nonlinear_effects(t, q.data(), qd.data(), p, hvec.data());
    M::inverse_dynamics(t, q.data(), qd.data(), qdd.data(), p, tau.data());
    CHECK((C * qd - Cqd).norm() <= 1e-10 * (1.0 + Cqd.norm()));
    CHECK((hvec - Cqd - g).norm() <= 1e-12 * (1.0 + hvec.norm()));
    CHECK((tau - D * qdd - hvec).norm() <= 1e-10 * (1.0 + tau.norm()));
    // Ddot - 2C skew-symmetric, Ddot by central differences along qd.
    const Matrix<M> Ddot = (mass_matrix_at<M>(p, q + h * qd) - mass_matrix_at<M>(p, q - h * qd)) / (2 * h);
    const Matrix<M> N = Ddot - 2.0 * C;
    CHECK((N + N.transpose()).norm() <= 1e-6 * (1.0 + Ddot.norm()));
    // g = dP/dq.
    for (int i = 0; i < M::nq; ++i) {
      Vector<M> e = Vector<M>::Zero();
      e(i) = h;
      typename M::Trig tp, tm;
      const Vector<M> qp = q + e, qm = q - e;
      M::trig(qp.data(), tp);
      M::trig(qm.data(), tm);
      const double dP = (M::potential_energy(tp, qp.data(), p) - M::potential_energy(tm, qm.data(), p)) / (2 * h);
      CHECK(dP == Approx(g(i)).margin(1e-6));
    }
    // K = 1/2 qd^T D qd.
    CHECK(M::kinetic_energy(t, q.data(), qd.data(), p) == Approx(0.5 * qd.dot(D * qd)).epsilon(1e-12));
    // Contacts: J = dp/dq, Jdot qd = d/dt (J) qd.
    for (int k = 0; k < M::n_contacts; ++k) {
      const ContactJacobian<M> J = contact_jacobian_at<M>(p, q, k);
      ContactJacobian<M> Jfd;
      for (int i = 0; i < M::nq; ++i) {
        Vector<M> e = Vector<M>::Zero();
        e(i) = h;
        Jfd.col(i) = (contact_position_at<M>(p, q + e, k) - contact_position_at<M>(p, q - e, k)) / (2 * h);
      }
      CHECK((J - Jfd).norm() <= 1e-7 * (1.0 + J.norm()));
      const ContactJacobian<M> Jdot =
          (contact_jacobian_at<M>(p, q + h * qd, k) - contact_jacobian_at<M>(p, q - h * qd, k)) / (2 * h);
      CHECK((Jdot * qd - contact_jdot_qd_at<M>(p, q, qd, k)).norm() <= 1e-6);
    }
  }
}

}  // namespace

TEST_CASE("support model closed_form_pendulum2 is self-consistent", "[support]") {
  check_model_consistency<closed_form_pendulum2>(11);
}
TEST_CASE("support model point_mass3 is self-consistent", "[support]") { check_model_consistency<point_mass3>(12); }
TEST_CASE("support model telescopic_tripod12 is self-consistent", "[support]") {
  check_model_consistency<telescopic_tripod12>(13);
}

TEST_CASE("closed_form_pendulum2 gives thesis eq. 3.17 and 3.18", "[support]") {
  using M = closed_form_pendulum2;
  const M::Params p{9.81, 1.7};
  const double d = 0.8, phi = 0.3, dd = -0.4, w = 1.1, ddd = 0.25, wd = -0.7, f = 0.0;
  (void)f;
  const Vector<M> q(d, phi), qd(dd, w), qdd(ddd, wd);
  M::Trig t;
  M::trig(q.data(), t);
  Vector<M> tau;
  M::inverse_dynamics(t, q.data(), qd.data(), qdd.data(), p, tau.data());
  const double m = p.m, g = p.g;
  CHECK(tau(0) == Approx(m * ddd - m * d * w * w + m * g * std::cos(phi)));                      // eq. 3.17: = f
  CHECK(tau(1) == Approx(m * d * d * wd + 2 * m * d * dd * w - m * g * d * std::sin(phi)));  // eq. 3.18: = 0
  CHECK(M::potential_energy(t, q.data(), p) == Approx(m * g * d * std::cos(phi)));
}
