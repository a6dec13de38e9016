// Closed forms from the thesis and docs/model-definitions.md: pendulum2 must come out
// exactly as thesis eq. 3.15-3.18, leg3's foot as eq. 3.4 shifted by the
// platform radius, leg3's gravity as the derivative of the hand-written P.

#include <catch2/catch.hpp>

#include <cmath>

#include "model_test_support.hpp"

namespace test_closed_forms {

using namespace tripodyn;
using namespace tripodyn::test;

TEST_CASE("pendulum2 equals thesis eq. 3.15-3.18", "[closed-form][pendulum2]") {
  using M = models::pendulum2;
  States<M> s(7);
  const double m = 1.0, g = 9.81;
  for (int trial = 0; trial < 100; ++trial) {
    const Vec<M> q = s.q(), qd = s.qd(), qdd = s.qd();
    const double d = q[0], phi = q[1], dd = qd[0], dphi = qd[1];
    const Eval<M> e(q);
    Mat<M> D;
    D << m, 0, 0, m * d * d;
    const Eigen::Vector2d Cqd(-m * d * dphi * dphi, 2 * m * d * dd * dphi);
    const Eigen::Vector2d grav(m * g * std::cos(phi), -m * g * d * std::sin(phi));
    CHECK(rel_err(e.D(), D) < 1e-12);
    CHECK(rel_err(e.Cqd(qd), Cqd) < 1e-12);
    CHECK(rel_err(e.g(), grav) < 1e-12);
    // eq. 3.17: m d'' - m d phi'^2 + m g cos phi = f ; eq. 3.18: m d^2 phi'' + 2 m d d' phi' - m g d sin phi = 0
    const Vec<M> tau = e.tau(qd, qdd);
    CHECK(tau[0] == Approx(m * qdd[0] - m * d * dphi * dphi + m * g * std::cos(phi)).epsilon(1e-12).margin(1e-12));
    CHECK(tau[1] ==
          Approx(m * d * d * qdd[1] + 2 * m * d * dd * dphi - m * g * d * std::sin(phi)).epsilon(1e-12).margin(1e-12));
    CHECK(e.P() == Approx(m * g * d * std::cos(phi)).epsilon(1e-12).margin(1e-12));             // eq. 3.15
    CHECK(e.K(qd) == Approx(0.5 * m * (dd * dd + dphi * dphi * d * d)).epsilon(1e-12).margin(1e-12));  // eq. 3.16
  }
}

TEST_CASE("leg3 foot position equals thesis eq. 3.4 shifted by r", "[closed-form][leg3]") {
  using M = models::leg3;
  States<M> s(3);
  for (double d2 : {0.4, 0.45}) {
    M::Params p;
    p.d2 = d2;
    for (int trial = 0; trial < 100; ++trial) {
      const Vec<M> q = s.q();
      const double rho = p.d1 + p.d2 * std::cos(q[1]) + p.d3 * std::cos(q[1] + q[2]);
      const Eigen::Vector3d expected(p.r + rho * std::cos(q[0]), rho * std::sin(q[0]),
                                     -(p.d2 * std::sin(q[1]) + p.d3 * std::sin(q[1] + q[2])));
      REQUIRE(rel_err(Eval<M>(q, p).pos(0), expected) < 1e-14);
    }
  }
}

TEST_CASE("leg3 gravity equals the derivative of the hand-written potential", "[closed-form][leg3]") {
  // Hip link stays in the platform plane; thigh centre at z = -d2/2 sin q2;
  // shank centre at z = -(d2 sin q2 + d3/2 sin(q2 + q3)).
  using M = models::leg3;
  const M::Params p;
  States<M> s(5);
  for (int trial = 0; trial < 100; ++trial) {
    const Vec<M> q = s.q();
    const double c2 = std::cos(q[1]), c23 = std::cos(q[1] + q[2]);
    const double s2 = std::sin(q[1]), s23 = std::sin(q[1] + q[2]);
    const double P = -p.g * (p.m2 * p.d2 / 2 * s2 + p.m3 * (p.d2 * s2 + p.d3 / 2 * s23));
    const Eigen::Vector3d g(0, -p.g * ((p.m2 / 2 + p.m3) * p.d2 * c2 + p.m3 * p.d3 / 2 * c23), -p.g * p.m3 * p.d3 / 2 * c23);
    const Eval<M> e(q);
    REQUIRE(e.P() == Approx(P).epsilon(1e-13).margin(1e-14));
    REQUIRE(rel_err(e.g(), g) < 1e-13);
  }
}

TEST_CASE("semisimple stance feet stay on the world x axis for every tilt", "[closed-form][semisimple]") {
  using M = models::semisimple;
  const M::Params p;
  const double rho = p.r + p.d1 + p.d2 * std::cos(p.theta_s2) + p.d3 * std::cos(p.theta_s2 + p.theta_s3);
  States<M> s(9);
  for (int trial = 0; trial < 50; ++trial) {
    Vec<M> q = s.q();
    q[0] = s.uniform(-1.5, 1.5);
    const Eval<M> e(q);
    // contacts: 0 foot_C, 1 foot_A, 2 foot_B
    REQUIRE(rel_err(e.pos(1), Eigen::Vector3d(rho * std::sqrt(3.0) / 2, 0, 0)) < 1e-14);
    REQUIRE(rel_err(e.pos(2), Eigen::Vector3d(-rho * std::sqrt(3.0) / 2, 0, 0)) < 1e-14);
  }
}

TEST_CASE("tripod15 feet sit at the leg3 closed form around the platform", "[closed-form][tripod15]") {
  using M = models::tripod15;
  struct {
    double r = 0.12, d1 = 0.1, d2 = 0.4, d3 = 0.4;  // default parameters (baked into tripod15)
  } p;
  States<M> s(11);
  const double placement[3] = {2 * M_PI / 3, -2 * M_PI / 3, 0};
  for (int trial = 0; trial < 50; ++trial) {
    Vec<M> q = s.q();
    q.segment<3>(3).setZero();  // level platform: world axes = platform axes
    const Eval<M> e(q);
    for (int leg = 0; leg < 3; ++leg) {
      const double q1 = q[6 + 3 * leg], q2 = q[7 + 3 * leg], q3 = q[8 + 3 * leg];
      const double rho = p.d1 + p.d2 * std::cos(q2) + p.d3 * std::cos(q2 + q3);
      const Eigen::Vector3d local(p.r + rho * std::cos(q1), rho * std::sin(q1), -(p.d2 * std::sin(q2) + p.d3 * std::sin(q2 + q3)));
      const Eigen::Vector3d expected = q.head<3>() + Eigen::AngleAxisd(placement[leg], Eigen::Vector3d::UnitZ()) * local;
      REQUIRE(rel_err(e.pos(leg), expected) < 1e-14);
    }
  }
}

}  // namespace test_closed_forms
