// Leg C's joint torques for the kick that tips a tripod over the A-B foot
// line (analysis/kick_torques.hpp), on tripod15_rt at the thesis' geometry
// and at the prototype's. Expected values written out here: in the
// symmetric stance every foot is at the horizontal distance
// R = r + d1 + d2 cos θ2 + d3 cos(θ2 + θ3) from the platform centre, so the
// A-B line is h_C = 1.5 R from foot C (an equilateral triangle); a vertical
// ground force n at foot C has no moment about leg C's vertical hip-yaw
// axis, the arm d2 cos θ2 + d3 cos(θ2 + θ3) about its hip pitch and
// d3 cos(θ2 + θ3) about its knee. The sign is the motor's (minus the
// moment of the ground force), checked against a central difference of the
// foot's height, not the generated Jacobian.

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "tripod15_rt.hpp"
#include "tripodyn/analysis/kick_torques.hpp"

namespace test_kick_torques {

using namespace tripodyn::analysis;
using M = tripodyn::models::tripod15_rt;

namespace {

constexpr double pi = std::numbers::pi, radius = 0.12;

void check_kick(const M::Params& p, double theta2, double theta3, double moment) {
  ThreeLegStanceSetup s;
  s.theta2_0 = theta2;
  s.theta3_0 = theta3;
  const KickTorques k = kick_torques<M>(p, moment, s);
  REQUIRE(k.ok());
  const double arm_knee = p.d3 * std::cos(theta2 + theta3), arm_pitch = p.d2 * std::cos(theta2) + arm_knee;
  const double R = radius + p.d1 + arm_pitch;
  CHECK(k.foot_line_distance == Approx(1.5 * R).epsilon(1e-12));
  const double n = moment / (1.5 * R);
  CHECK(k.normal_force == Approx(n).epsilon(1e-12));
  CHECK(std::abs(k.tau(0)) < 1e-12 * n);
  CHECK(std::abs(k.tau(1)) == Approx(n * arm_pitch).epsilon(1e-12));
  CHECK(std::abs(k.tau(2)) == Approx(n * std::abs(arm_knee)).margin(1e-12 * n));

  // the sign: tau_j = -n dz_C/dq_j, dz_C/dq_j by a central difference of foot C's position
  ThreeLegStanceSetup one = s;
  one.steps = 1;
  const auto st = three_leg_stance<M>(p, M::constants(p), one);
  REQUIRE(st.ok());
  const auto c = M::constants(p);
  for (int j = 1; j < 3; ++j) {
    auto height = [&](double dq) {
      tripodyn::Vector<M> q = st.samples.front().q;
      q(first_coordinate<M>(leg_C) + j) += dq;
      M::Trig t;
      M::trig(q.data(), t);
      double pos[3];
      M::contact_position(2, t, q.data(), c, pos);
      return pos[2];
    };
    const double h = 1e-6, dz = (height(h) - height(-h)) / (2 * h);
    if (std::abs(dz) > 1e-6) CHECK(k.tau(j) == Approx(-n * dz).epsilon(1e-7));
  }
}

}  // namespace

TEST_CASE("kick torques: the thesis' geometry, stance posture (knee arm zero) and a bent knee", "[kick]") {
  check_kick(M::Params{}, pi / 6, pi / 3, 34.5);
  check_kick(M::Params{}, pi / 6, pi / 4, 34.5);
}

TEST_CASE("kick torques: the prototype's geometry", "[kick]") {
  M::Params p;
  p.M = 3.0;
  p.d1 = 0.04;
  p.d2 = p.d3 = 0.2;
  check_kick(p, pi / 6, pi / 3, 50.5);
  check_kick(p, pi / 5, pi / 4, 50.5);
}

TEST_CASE("kick torques: a posture the legs cannot stand in is an error, not a number", "[kick]") {
  ThreeLegStanceSetup s;
  s.theta2_0 = -pi / 2;  // the foot above the hip: the platform below the ground
  const KickTorques k = kick_torques<M>(M::Params{}, 34.5, s);
  CHECK_FALSE(k.ok());
  CHECK_FALSE(k.message.empty());
}

}  // namespace test_kick_torques
