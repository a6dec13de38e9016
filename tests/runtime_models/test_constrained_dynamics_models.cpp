// Constrained dynamics (runtime constrained_dynamics.hpp) on the generated
// tripods: feet pinned to the ground (thesis eq. 2.5),
//   D qdd + h = tau + J_S^T lambda,   J_S qdd + Jdot_S qd = 0.
// The foot acceleration is also checked by central differences of the foot
// velocity J(q) qd along the motion, which does not use the generated
// Jdot qd, and the statics by a force balance built from the model's masses.
#include <catch2/catch.hpp>
#include <cstdio>

#include "runtime_models_support.hpp"
#include "tripodyn/constrained_dynamics.hpp"
#include "tripodyn/impact.hpp"

namespace test_constrained_dynamics_models {

using namespace tripodyn;
using namespace tripodyn::rtm;

namespace {

/// Foot accelerations of `feet` by central differences of J(q) qd along
/// q(t) = q + t qd + t^2/2 qdd, qd(t) = qd + t qdd.
template <class M>
VectorXd foot_acceleration_fd(const Vector<M>& q, const Vector<M>& qd, const Vector<M>& qdd,
                              const std::vector<int>& feet, double h = 1e-5) {
  const auto vel = [&](double t) {
    const Vector<M> qt = q + t * qd + 0.5 * t * t * qdd;
    const Vector<M> qdt = qd + t * qdd;
    return VectorXd(Eval<M>(qt).J(feet) * qdt);
  };
  return (vel(h) - vel(-h)) / (2 * h);
}

template <class M>
void check_constrained(const Vector<M>& q, const Vector<M>& qd, const Vector<M>& tau, const std::vector<int>& feet,
                       Data<M>& data, double& worst_eq, double& worst_fd, double& worst_kkt) {
  ContactSet<M> S;
  for (int k : feet) S.insert(k);
  const auto res = constrained_dynamics<M>(data, q, qd, tau, S);
  REQUIRE(res.ok());
  const Eval<M> ev(q);
  const MatrixXd D = ev.D(), J = ev.J(feet);
  VectorXd jdqd(3 * feet.size());
  for (std::size_t i = 0; i < feet.size(); ++i)
    jdqd.segment<3>(3 * static_cast<Eigen::Index>(i)) = ev.Jdot_qd(feet[i], qd);
  const Vector<M> h = ev.h(qd);
  const VectorXd lambda = data.lambda;
  const Vector<M> qdd = data.qdd;
  // Constraint: the pinned feet do not accelerate.
  const double acc_scale = 1.0 + jdqd.norm() + J.norm() * qdd.norm();
  const double e_acc = (J * qdd + jdqd).norm() / acc_scale;
  // Equations of motion with the contact forces.
  const double f_scale = 1.0 + tau.norm() + h.norm() + (J.transpose() * lambda).norm();
  const double e_eom = (D * qdd + h - tau - J.transpose() * lambda).norm() / f_scale;
  CHECK(e_acc <= 1e-10);
  CHECK(e_eom <= 1e-10);
  worst_eq = std::max({worst_eq, e_acc, e_eom});
  // The same without the generated Jdot qd: central differences (O(h^2) ~ 1e-10).
  const double e_fd = foot_acceleration_fd<M>(q, qd, qdd, feet).norm() / acc_scale;
  CHECK(e_fd <= 1e-7);
  worst_fd = std::max(worst_fd, e_fd);
  // Dense reference: [D J^T; J 0][qdd; -lambda] = [tau - h; -Jdot qd], full-pivot LU.
  const Eigen::Index n = M::nq, m = J.rows();
  MatrixXd K = MatrixXd::Zero(n + m, n + m);
  K.topLeftCorner(n, n) = D;
  K.topRightCorner(n, m) = J.transpose();
  K.bottomLeftCorner(m, n) = J;
  VectorXd rhs(n + m);
  rhs << tau - h, -jdqd;
  const VectorXd z = testing::full_lu_solve(K, rhs);
  const double e_kkt =
      std::max((z.head(n) - qdd).norm() / (1.0 + qdd.norm()), (-z.tail(m) - lambda).norm() / (1.0 + lambda.norm()));
  CHECK(e_kkt <= 1e-8);
  worst_kkt = std::max(worst_kkt, e_kkt);
  // data.force(k) is lambda's block of foot k.
  for (std::size_t i = 0; i < feet.size(); ++i)
    CHECK(data.force(feet[i]) == Vector3(lambda.segment<3>(3 * static_cast<Eigen::Index>(i))));
}

}  // namespace

TEST_CASE("tripod15 with three or two feet pinned: constraint, equations of motion, dense KKT", "[constrained]") {
  using M = tripod15;
  Rng r(77);
  Data<M> data;
  const std::vector<std::vector<int>> sets{{0, 1, 2}, {0, 1}, {1, 2}, {0, 2}};
  double worst_eq = 0, worst_fd = 0, worst_kkt = 0;
  for (int trial = 0; trial < 25; ++trial) {
    // Random regular states, and standing ones (feet on z = 0).
    const Vector<M> q = trial % 2 ? random_q<M>(r) : random_standing_tripod15(r);
    const Vector<M> qd = r.vec<M>(-1.5, 1.5), tau = r.vec<M>(-5.0, 5.0);
    for (const auto& feet : sets) check_constrained<M>(q, qd, tau, feet, data, worst_eq, worst_fd, worst_kkt);
  }
  std::printf(
      "tripod15 pinned feet: max residual of constraint/EOM %.2e, finite-difference foot acceleration %.2e, "
      "dense KKT difference %.2e\n",
      worst_eq, worst_fd, worst_kkt);
}

TEST_CASE("constrained dynamics factorises D with the model's factorisation; the impact map then computes D and reuses it",
          "[constrained]") {
  using M = tripod15;
  Rng r(78);
  const Vector<M> q = random_standing_tripod15(r), qd = r.vec<M>(-1.5, 1.5), tau = r.vec<M>(-5.0, 5.0);
  Data<M> data;
  REQUIRE(constrained_dynamics<M>(data, q, qd, tau, ContactSet<M>::all()).ok());
  CHECK(data.evaluations.mass_matrix == 0);
  CHECK(data.evaluations.factorizations == 1);
  const Vector<M> qdd = data.qdd;
  REQUIRE(impact_map<M>(data, q, qd, ContactSet<M>::all(), 0.0).ok());  // needs D itself (kinetic energy)
  CHECK(data.evaluations.mass_matrix == 1);
  CHECK(data.evaluations.factorizations == 1);
  CHECK(data.D == Eval<M>(q).D());
  // the same q̈ as on a Data that computed D first
  Data<M> with_d;
  compute_mass_matrix(with_d, q);
  REQUIRE(constrained_dynamics<M>(with_d, q, qd, tau, ContactSet<M>::all()).ok());
  CHECK(with_d.qdd == qdd);
}

TEMPLATE_TEST_CASE("the Schur complement from half solves equals J D^-1 J^T of a dense LDLT of D, every contact set",
                   "[constrained]", tripod15, tripod12, semisimple, leg3, pendulum2) {
  using M = TestType;
  Rng r(4200 + M::nq);
  Data<M> data;
  for (int trial = 0; trial < 10; ++trial) {
    const Vector<M> q = random_q<M>(r), qd = r.vec<M>(-1.0, 1.0), tau = r.vec<M>(-2.0, 2.0);
    const Eval<M> ev(q);
    const Eigen::LDLT<Matrix<M>> ldlt(ev.D());
    for (unsigned mask = 1; mask < (1u << M::n_contacts); ++mask) {
      std::vector<int> feet;
      ContactSet<M> S;
      for (int k = 0; k < M::n_contacts; ++k)
        if (mask & (1u << k)) feet.push_back(k), S.insert(k);
      constrained_dynamics<M>(data, q, qd, tau, S);  // A is computed whether or not it is regular
      const MatrixXd J = ev.J(feet);
      const MatrixXd expected = J * ldlt.solve(J.transpose());
      const MatrixXd A = data.schur.A();
      REQUIRE(A.rows() == J.rows());
      CHECK((A - expected).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + expected.cwiseAbs().maxCoeff()));
      CHECK(A == A.transpose());
    }
  }
}

TEST_CASE("tripod12 with foot_B and foot_C pinned (three feet stand)", "[constrained]") {
  using M = tripod12;
  Rng r(78);
  Data<M> data;
  double worst_eq = 0, worst_fd = 0, worst_kkt = 0;
  for (int trial = 0; trial < 25; ++trial) {
    const Vector<M> q = trial % 2 ? random_q<M>(r) : random_standing_tripod12(r);
    const Vector<M> qd = r.vec<M>(-1.5, 1.5), tau = r.vec<M>(-5.0, 5.0);
    check_constrained<M>(q, qd, tau, {0, 1}, data, worst_eq, worst_fd, worst_kkt);
  }
  std::printf("tripod12 feet B, C pinned: max residual %.2e, finite-difference %.2e, dense KKT %.2e\n", worst_eq,
              worst_fd, worst_kkt);
}

TEST_CASE("statics: at rest with tau = g - J^T lambda0 the solver returns qdd = 0 and lambda0", "[constrained]") {
  Rng r(79);
  SECTION("tripod15, any lambda0, three and two feet") {
    using M = tripod15;
    Data<M> data;
    for (int trial = 0; trial < 20; ++trial) {
      const Vector<M> q = trial % 2 ? random_q<M>(r) : random_standing_tripod15(r);
      for (const std::vector<int>& feet : {std::vector<int>{0, 1, 2}, std::vector<int>{0, 2}}) {
        const Eval<M> ev(q);
        VectorXd lambda0(3 * feet.size());
        for (Eigen::Index i = 0; i < lambda0.size(); ++i) lambda0(i) = i % 3 == 2 ? r.u(0.0, 20.0) : r.u(-5.0, 5.0);
        const Vector<M> tau = ev.g() - ev.J(feet).transpose() * lambda0;
        ContactSet<M> S;
        for (int k : feet) S.insert(k);
        REQUIRE(constrained_dynamics<M>(data, q, Vector<M>::Zero(), tau, S).ok());
        CHECK(data.qdd.norm() <= 1e-9);
        CHECK((data.lambda - lambda0).norm() <= 1e-9 * (1.0 + lambda0.norm()));
      }
    }
  }
  SECTION("tripod15 standing with the base unactuated: the feet carry the weight") {
    // The base is not driven: tau_base = 0. A lambda0 that balances the
    // base's gravity terms, J_base^T lambda0 = g_base (6 equations, 9
    // unknowns), is reconstructed here by a minimum-norm solve; the joints
    // then need tau_joints = g_joints - J_joints^T lambda0. The base z
    // equation is the vertical force balance: sum lambda_z = m g with
    // m = M + 3 (m1 + m2 + m3) = 4.3 kg from the model file.
    using M = tripod15;
    Data<M> data;
    for (int trial = 0; trial < 20; ++trial) {
      const Vector<M> q = random_standing_tripod15(r);
      const Eval<M> ev(q);
      const MatrixXd J = ev.J({0, 1, 2});
      const Vector<M> g = ev.g();
      const MatrixXd JbT = J.leftCols(6).transpose();  // 6 x 9
      const VectorXd lambda0 = Eigen::CompleteOrthogonalDecomposition<MatrixXd>(JbT).solve(g.head(6));
      REQUIRE((JbT * lambda0 - g.head(6)).norm() <= 1e-10);
      CHECK(lambda0(2) + lambda0(5) + lambda0(8) == Approx(4.3 * 9.81).epsilon(1e-12));
      Vector<M> tau = g - J.transpose() * lambda0;
      CHECK(tau.head(6).norm() <= 1e-10);
      tau.head(6).setZero();
      REQUIRE(constrained_dynamics<M>(data, q, Vector<M>::Zero(), tau, ContactSet<M>::all()).ok());
      CHECK(data.qdd.norm() <= 1e-9);
      CHECK((data.lambda - lambda0).norm() <= 1e-9 * lambda0.norm());
      CHECK(data.lambda(2) + data.lambda(5) + data.lambda(8) == Approx(4.3 * 9.81).epsilon(1e-10));
    }
  }
  SECTION("tripod12 standing, feet B and C pinned, foot angles q1..q3 free") {
    // Foot A is a point contact: its three angles are not driven. lambda0 at
    // B and C balances g over q1..q3 (3 equations, 6 unknowns).
    using M = tripod12;
    Data<M> data;
    for (int trial = 0; trial < 20; ++trial) {
      const Vector<M> q = random_standing_tripod12(r);
      const Eval<M> ev(q);
      const MatrixXd J = ev.J({0, 1});
      const Vector<M> g = ev.g();
      const MatrixXd JfT = J.leftCols(3).transpose();
      VectorXd lambda0 = Eigen::CompleteOrthogonalDecomposition<MatrixXd>(JfT).solve(g.head(3));
      REQUIRE((JfT * lambda0 - g.head(3)).norm() <= 1e-10);
      Vector<M> tau = g - J.transpose() * lambda0;
      tau.head(3).setZero();
      REQUIRE(constrained_dynamics<M>(data, q, Vector<M>::Zero(), tau, ContactSet<M>::all()).ok());
      CHECK(data.qdd.norm() <= 1e-9);
      CHECK((data.lambda - lambda0).norm() <= 1e-9 * (1.0 + lambda0.norm()));
    }
  }
}

TEST_CASE("degenerate pinned feet are reported, not solved", "[constrained]") {
  // semisimple: feet A and B lie on the tilt axis (world x) for every phi0,
  // at (+-rho sqrt(3)/2, 0, 0); their Jacobians are zero, so pinning them
  // adds nothing: J D^-1 J^T = 0 is rank-deficient.
  using M = semisimple;
  const M::Params p{};
  const double rho = p.r + p.d1 + p.d2 * std::cos(p.theta_s2) + p.d3 * std::cos(p.theta_s2 + p.theta_s3);
  Rng r(80);
  Data<M> data(p);
  for (int trial = 0; trial < 5; ++trial) {
    const Vector<M> q = random_q<M>(r), qd = r.vec<M>(-1, 1);
    const Eval<M> ev(q);
    CHECK((ev.pos(1) - Vector3(rho * std::sqrt(3.0) / 2, 0, 0)).norm() <= 1e-12);
    CHECK((ev.pos(2) - Vector3(-rho * std::sqrt(3.0) / 2, 0, 0)).norm() <= 1e-12);
    CHECK(ev.J(1).norm() <= 1e-12);
    const auto res = constrained_dynamics<M>(data, q, qd, Vector<M>::Zero(), ContactSet<M>::of({0, 1}));
    CHECK(res.status == Status::singular_contact_constraints);
    CHECK(res.constraints.index == 1);  // foot_A
    CHECK(data.qdd.hasNaN());
    // Foot C alone is a regular constraint.
    CHECK(constrained_dynamics<M>(data, q, qd, Vector<M>::Zero(), ContactSet<M>::of({0})).ok());
  }
  // tripod12 at q2 = 0 (foot yaw and twist on one axis): the mass matrix.
  Vector<tripod12> q12 = random_standing_tripod12(r);
  q12(1) = 0.0;
  Data<tripod12> d12;
  const auto res = constrained_dynamics<tripod12>(d12, q12, Vector<tripod12>::Zero(), Vector<tripod12>::Zero(), ContactSet<tripod12>::all());
  CHECK(res.status == Status::singular_mass_matrix);
  CHECK(d12.lambda.hasNaN());
}

}  // namespace test_constrained_dynamics_models
