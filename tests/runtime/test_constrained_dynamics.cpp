#include <catch2/catch.hpp>

#include "runtime_test_helpers.hpp"
#include "tripodyn/constrained_dynamics.hpp"

using namespace tripodyn;
using namespace tripodyn::testing;
using T12 = telescopic_tripod12;
using PM = point_mass3;
using P2 = closed_form_pendulum2;

TEST_CASE("constrained dynamics satisfies the KKT equations of thesis eq. 2.5", "[constrained]") {
  StateSampler<T12> s(31);
  const T12::Params p{};
  Data<T12> data(p);
  const ContactSet<T12> sets[] = {ContactSet<T12>{}, ContactSet<T12>::of({0}), ContactSet<T12>::of({1, 2}),
                                  ContactSet<T12>::all()};
  for (int trial = 0; trial < 5; ++trial) {
    const Vector<T12> q = s.q(), qd = s.qd(), tau = s.qd();
    for (const auto S : sets) {
      const auto res = constrained_dynamics<T12>(data, q, qd, tau, S);
      REQUIRE(res.ok());
      const Matrix<T12> D = mass_matrix_at<T12>(p, q);
      const Vector<T12> h = nonlinear_effects_at<T12>(p, q, qd);
      REQUIRE(data.lambda.size() == 3 * S.size());
      // D qdd + h = tau + J^T lambda
      const Vector<T12> r1 = D * data.qdd + h - tau - data.J.transpose() * data.lambda;
      CHECK(r1.norm() <= 1e-9 * (1.0 + tau.norm() + h.norm()));
      // J qdd + Jdot qd = 0, per foot from the model directly
      for (int k : S) {
        const Vector3 acc = contact_jacobian_at<T12>(p, q, k) * data.qdd + contact_jdot_qd_at<T12>(p, q, qd, k);
        CHECK(acc.norm() <= 1e-9);
        CHECK(data.force(k).norm() > 0.0);
      }
      // Reference: the full KKT matrix [D J^T; J 0][qdd; -lambda] = [tau - h; -Jdot qd] by full-pivot LU.
      if (!S.empty()) {
        const Eigen::VectorXd z =
            dense_kkt_solve(D, data.J, tau - h, -data.Jdot_qd);
        CHECK((z.head(T12::nq) - data.qdd).norm() <= 1e-8 * (1.0 + data.qdd.norm()));
        CHECK((-z.tail(3 * S.size()) - data.lambda).norm() <= 1e-8 * (1.0 + data.lambda.norm()));
      } else {
        CHECK((data.qdd - ldlt_solve(D, tau - h)).norm() <= 1e-10 * (1.0 + data.qdd.norm()));
      }
    }
  }
}

TEST_CASE("a resting point mass: the contact force carries its weight", "[constrained]") {
  const PM::Params p{9.81, 2.0};
  Data<PM> data(p);
  const auto res = constrained_dynamics<PM>(data, Vector<PM>(0.1, 0.2, 0.0), Vector<PM>::Zero(), Vector<PM>::Zero(), ContactSet<PM>::from_names({"mass"}));
  REQUIRE(res.ok());
  CHECK(data.qdd.norm() <= 1e-14);
  CHECK(data.force(0).isApprox(Vector3(0, 0, 2.0 * 9.81)));
  CHECK(data.force(1).isZero());
}

TEST_CASE("singular KKT: two identical contacts are reported", "[constrained]") {
  Data<PM> data;
  const auto res = constrained_dynamics<PM>(data, Vector<PM>(0.1, 0.2, 0.0), Vector<PM>(0.3, 0.0, -1.0), Vector<PM>::Zero(), ContactSet<PM>::all());
  CHECK(res.status == Status::singular_contact_constraints);
  CHECK(res.mass.ok());
  CHECK(res.constraints.row >= 0);
  CHECK(res.constraints.index >= 0);
  CHECK(res.constraints.min_pivot_ratio < 1e-12);
  CHECK(data.qdd.array().isNaN().all());
  CHECK(data.lambda.array().isNaN().all());
}

TEST_CASE("singular KKT: a contact whose Jacobian has a zero row (planar pendulum tip)", "[constrained]") {
  // The tip of pendulum2 never moves along x: J_S has a zero row, J D^-1 J^T is rank 2 of 3.
  Data<P2> data;
  const auto res = constrained_dynamics<P2>(data, Vector<P2>(1.0, 0.2), Vector<P2>(0.0, 0.0), Vector<P2>::Zero(), ContactSet<P2>::all());
  CHECK(res.status == Status::singular_contact_constraints);
  CHECK(res.constraints.row == 0);  // the x row
  CHECK(res.constraints.index == 0);
}

TEST_CASE("constrained dynamics reports a singular mass matrix first", "[constrained]") {
  Data<P2> data;
  const auto res = constrained_dynamics<P2>(data, Vector<P2>(0.0, 0.2), Vector<P2>(0.0, 0.0), Vector<P2>::Zero(), ContactSet<P2>{});
  CHECK(res.status == Status::singular_mass_matrix);
  CHECK(res.mass.index == 1);
}

TEST_CASE("constrained_response: the change of q̈ and λ a change of τ makes, from the KKT system", "[constrained]") {
  StateSampler<T12> s(47);
  const T12::Params p{};
  Data<T12> data(p);
  const ContactSet<T12> sets[] = {ContactSet<T12>{}, ContactSet<T12>::of({1}), ContactSet<T12>::of({0, 2}),
                                  ContactSet<T12>::all()};
  for (int trial = 0; trial < 4; ++trial) {
    const Vector<T12> q = s.q(), qd = s.qd(), tau = s.qd(), dtau = s.qd();
    for (const auto S : sets) {
      REQUIRE(constrained_dynamics<T12>(data, q, qd, tau, S).ok());
      Vector<T12> dqdd;
      StackedVector<T12> dlambda;
      constrained_response<T12>(data, dtau, dqdd, dlambda);
      // Reference: [D J^T; J 0][dqdd; -dlambda] = [dtau; 0] by full-pivot LU (the KKT system is linear in τ)
      const Matrix<T12> D = mass_matrix_at<T12>(p, q);
      const Eigen::VectorXd z = dense_kkt_solve(D, data.J, dtau, Eigen::VectorXd::Zero(3 * S.size()));
      CHECK((z.head(T12::nq) - dqdd).norm() <= 1e-8 * (1.0 + dqdd.norm()));
      REQUIRE(dlambda.size() == 3 * S.size());
      CHECK((-z.tail(3 * S.size()) - dlambda).norm() <= 1e-8 * (1.0 + dlambda.norm()));
      // and it is the difference of two solutions: constrained dynamics at tau + dtau
      const Vector<T12> qdd0 = data.qdd;
      Data<T12> other(p);
      REQUIRE(constrained_dynamics<T12>(other, q, qd, tau + dtau, S).ok());
      CHECK((other.qdd - qdd0 - dqdd).norm() <= 1e-8 * (1.0 + other.qdd.norm()));
    }
  }
}
