// Physics every generated model must obey, checked on all five bundled
// models at random regular states: D symmetric positive definite,
// Ddot - 2C skew-symmetric, g = dP/dq, K = 1/2 qd^T D qd, the RNE route
// (tau, C qd) equal to the CRBA + Christoffel route, and contact Jacobians
// equal to derivatives of contact positions.

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include <catch2/catch.hpp>

#include "model_test_support.hpp"

namespace test_model_physics {

using namespace tripodyn;
using namespace tripodyn::test;

#define ALL_MODELS models::leg3, models::pendulum2, models::tripod15, models::tripod12, models::semisimple

TEMPLATE_TEST_CASE("mass matrix is symmetric positive definite", "[physics]", ALL_MODELS) {
  using M = TestType;
  States<M> s;
  for (int trial = 0; trial < 50; ++trial) {
    const Vec<M> q = s.q();
    const Mat<M> D = Eval<M>(q).D();
    REQUIRE((D - D.transpose()).cwiseAbs().maxCoeff() <= 1e-14 * D.cwiseAbs().maxCoeff());
    REQUIRE(testing::min_symmetric_eigenvalue(D) > 0);
  }
}

TEMPLATE_TEST_CASE("mass_matrix_lower writes D's lower triangle, bit for bit, and nothing above it", "[physics]",
                   ALL_MODELS) {
  // Forward dynamics factorises D from this (half the stores of the full D):
  // its entries must be mass_matrix's, and the upper triangle is not its to write.
  using M = TestType;
  States<M> s;
  for (int trial = 0; trial < 20; ++trial) {
    const Vec<M> q = s.q();
    const Eval<M> e(q);
    const Mat<M> D = e.D();
    Mat<M> lower = Mat<M>::Constant(std::numeric_limits<double>::quiet_NaN());
    M::mass_matrix_lower(e.t, q.data(), e.consts, lower.data());
    for (int j = 0; j < M::nq; ++j)
      for (int i = 0; i < M::nq; ++i) {
        INFO("D(" << i << ", " << j << ")");
        if (i >= j) {
          CHECK(std::bit_cast<std::uint64_t>(lower(i, j)) == std::bit_cast<std::uint64_t>(D(i, j)));
        } else {
          CHECK(std::isnan(lower(i, j)));
        }
      }
  }
}

TEMPLATE_TEST_CASE("kinetic energy equals 1/2 qd^T D qd", "[physics]", ALL_MODELS) {
  using M = TestType;
  States<M> s;
  for (int trial = 0; trial < 50; ++trial) {
    const Vec<M> q = s.q(), qd = s.qd();
    const Eval<M> e(q);
    const double K = 0.5 * qd.dot(e.D() * qd);
    REQUIRE(e.K(qd) == Approx(K).epsilon(1e-12));
  }
}

TEMPLATE_TEST_CASE("Ddot - 2C is skew-symmetric (Christoffel C)", "[physics]", ALL_MODELS) {
  using M = TestType;
  States<M> s;
  const double h = 1e-6;
  for (int trial = 0; trial < 30; ++trial) {
    const Vec<M> q = s.q(), qd = s.qd();
    const Vec<M> qp = q + h * qd, qm = q - h * qd;
    const Mat<M> Ddot = (Eval<M>(qp).D() - Eval<M>(qm).D()) / (2 * h);
    const Mat<M> N = Ddot - 2 * Eval<M>(q).C(qd);
    const double scale = std::max(1.0, Ddot.cwiseAbs().maxCoeff());
    REQUIRE((N + N.transpose()).cwiseAbs().maxCoeff() / scale < 1e-7);
    // and it is not trivially so: N itself is not zero when qd != 0
    if (M::nq > 1) REQUIRE(N.cwiseAbs().maxCoeff() > 1e-6);
  }
}

TEMPLATE_TEST_CASE("Christoffel C qd equals the Newton-Euler C qd", "[physics]", ALL_MODELS) {
  using M = TestType;
  States<M> s;
  for (int trial = 0; trial < 50; ++trial) {
    const Vec<M> q = s.q(), qd = s.qd();
    const Eval<M> e(q);
    const Vec<M> christoffel = e.C(qd) * qd;
    REQUIRE(rel_err(e.Cqd(qd), christoffel) < 1e-12);
  }
}

TEMPLATE_TEST_CASE("gravity is the gradient of the potential energy", "[physics]", ALL_MODELS) {
  using M = TestType;
  States<M> s;
  const double h = 1e-6;
  for (int trial = 0; trial < 30; ++trial) {
    const Vec<M> q = s.q();
    Vec<M> grad;
    for (int i = 0; i < M::nq; ++i) {
      Vec<M> qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      grad[i] = (Eval<M>(qp).P() - Eval<M>(qm).P()) / (2 * h);
    }
    REQUIRE(rel_err(Eval<M>(q).g(), grad) < 1e-8);
  }
}

TEMPLATE_TEST_CASE("inverse dynamics equals D qdd + C qd + g", "[physics]", ALL_MODELS) {
  using M = TestType;
  States<M> s;
  for (int trial = 0; trial < 50; ++trial) {
    const Vec<M> q = s.q(), qd = s.qd(), qdd = s.qd();
    const Eval<M> e(q);
    const Vec<M> lagrange = e.D() * qdd + e.C(qd) * qd + e.g();
    REQUIRE(rel_err(e.tau(qd, qdd), lagrange) < 1e-12);
    REQUIRE(rel_err(e.h(qd), Vec<M>(e.Cqd(qd) + e.g())) < 1e-12);
  }
}

TEMPLATE_TEST_CASE("contact Jacobian is dp/dq and Jdot qd its rate", "[physics][contacts]", ALL_MODELS) {
  using M = TestType;
  States<M> s;
  const double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const Vec<M> q = s.q(), qd = s.qd();
    for (int k = 0; k < M::n_contacts; ++k) {
      const Eval<M> e(q);
      Jac<M> fd;
      for (int i = 0; i < M::nq; ++i) {
        Vec<M> qp = q, qm = q;
        qp[i] += h;
        qm[i] -= h;
        fd.col(i) = (Eval<M>(qp).pos(k) - Eval<M>(qm).pos(k)) / (2 * h);
      }
      REQUIRE(rel_err(e.J(k), fd) < 1e-8);
      const Vec<M> qp = q + h * qd, qm = q - h * qd;
      const Eigen::Vector3d jdot_qd = (Eval<M>(qp).J(k) - Eval<M>(qm).J(k)) / (2 * h) * qd;
      REQUIRE(rel_err(e.Jdot_qd(k, qd), jdot_qd) < 1e-7);
    }
  }
}

}  // namespace test_model_physics
