// semisimple with leg C frozen is an inverted pendulum about the A-B foot
// line (the world x axis): at its equilibrium the linearised rate of phi0
// must be sqrt(m g l / I), with m, l and I computed here by hand from the
// body positions (platform centre and knee points), not from the model.

#include <catch2/catch.hpp>

#include <cmath>

#include "model_test_support.hpp"

namespace test_semisimple_pendulum {

using namespace tripodyn;
using namespace tripodyn::test;

namespace {

struct Point {
  double m, y, z;  // mass and position at phi0 = 0 (x does not matter for the tilt)
};

// Bodies at phi0 = 0. Platform frame P: centre (0, -rho/2, h), x along world -y,
// y along world x. A leg placed at psi has its hip-yaw axis at r u(psi) in P and
// its knee at r u(psi) + (d1 + d2 cos q2) u(psi + q1) + (0, 0, -d2 sin q2).
std::vector<Point> bodies_at_zero_tilt(const models::semisimple::Params& p, double yaw_c, double pitch_c, double& rho,
                                       double& h) {
  h = p.d2 * std::sin(p.theta_s2) + p.d3 * std::sin(p.theta_s2 + p.theta_s3);
  rho = p.r + p.d1 + p.d2 * std::cos(p.theta_s2) + p.d3 * std::cos(p.theta_s2 + p.theta_s3);
  std::vector<Point> out{{p.M, -rho / 2, h}};
  auto knee = [&](double psi, double q1, double q2) {
    const double reach = p.d1 + p.d2 * std::cos(q2);
    const double px = p.r * std::cos(psi) + reach * std::cos(psi + q1);
    const double pz = -p.d2 * std::sin(q2);
    // world y = -(P x) + centre y ; world z = centre z + P z
    out.push_back({p.mk, -rho / 2 - px, h + pz});
  };
  knee(2 * M_PI / 3, 0, p.theta_s2);
  knee(-2 * M_PI / 3, 0, p.theta_s2);
  knee(0, yaw_c, pitch_c);
  return out;
}

}  // namespace

TEST_CASE("semisimple: phi0 is an inverted pendulum about the A-B foot line", "[semisimple][pendulum]") {
  using M = models::semisimple;
  const M::Params p;
  for (double yaw_c : {-0.4, 0.0, 0.3}) {
    for (double pitch_c : {0.2, 0.6}) {
      double rho = 0, h = 0;
      const auto bodies = bodies_at_zero_tilt(p, yaw_c, pitch_c, rho, h);
      double m = 0, my = 0, mz = 0, I = p.M * (3 * p.r * p.r + p.t * p.t) / 12;  // disc about an in-plane axis
      for (const auto& b : bodies) {
        m += b.m;
        my += b.m * b.y;
        mz += b.m * b.z;
        I += b.m * (b.y * b.y + b.z * b.z);
      }
      const double l = std::hypot(my, mz) / m;
      // Rx(phi) moves (y, z) to (c y - s z, s y + c z): the centre of mass is above the line when c y - s z = 0
      const double phi_eq = std::atan2(my, mz);
      const double rate = std::sqrt(m * p.g * l / I);

      Vec<M> q(phi_eq, yaw_c, pitch_c);
      const Eval<M> e(q);
      REQUIRE(std::fabs(e.g()[0]) < 1e-12);  // an equilibrium of phi0
      REQUIRE(e.D()(0, 0) == Approx(I).epsilon(1e-12));
      const double h_fd = 1e-6;
      Vec<M> qp = q, qm = q;
      qp[0] += h_fd;
      qm[0] -= h_fd;
      const double stiffness = (Eval<M>(qp).g()[0] - Eval<M>(qm).g()[0]) / (2 * h_fd);
      REQUIRE(stiffness < 0);  // inverted: gravity pushes it further away
      const double model_rate = std::sqrt(-stiffness / e.D()(0, 0));
      INFO("yaw " << yaw_c << " pitch " << pitch_c << ": rate " << model_rate << " 1/s, expected " << rate);
      REQUIRE(model_rate == Approx(rate).epsilon(1e-7));
    }
  }
}

}  // namespace test_semisimple_pendulum
