// Three-leg stance (three_leg_stance.hpp, back_leg_motion.hpp) on the
// generated tripod15_rt: the motion keeps every foot on the ground (the
// generated foot positions and velocities), the back leg's rates agree with
// finite differences, the thesis' torques hold the platform in static
// equilibrium and agree with its printed closed form (eq. 3.87), the whole
// robot's torques make the runtime's constrained dynamics reproduce the
// prescribed motion, and impossible stances are errors with numbers.

#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <string>

#include "tripod15.hpp"
#include "tripod15_rt.hpp"
#include "tripodyn/analysis/back_leg_motion.hpp"
#include "tripodyn/analysis/three_leg_stance.hpp"
#include "tripodyn/constrained_dynamics.hpp"

namespace test_three_leg_stance {

using namespace tripodyn::analysis;
using tripodyn::ContactSet;
using tripodyn::analysis::InsectLeg;
using tripodyn::Vector;
using M = tripodyn::models::tripod15_rt;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double g0 = 9.81;

ThreeLegStanceSetup thesis_set_1(int steps = 40) {  // Fig. 4.1-4.3 postures, the stance triangle
  ThreeLegStanceSetup s;
  s.theta2_0 = pi / 6;
  s.theta3_0 = pi / 3;
  s.theta3_1 = pi / 6;
  s.duration = 2.0;
  s.steps = steps;
  return s;
}

ThreeLegStanceSetup thesis_set_2(int steps = 40) {  // Fig. 4.4-4.8 postures, a triangle legs A, B reach
  ThreeLegStanceSetup s = thesis_set_1(steps);
  s.theta2_0 = pi / 3;
  s.hc = 0.65;
  s.ab_width = 0.6;
  return s;
}

M::Params massless_legs() {
  M::Params p;
  p.m1 = p.m2 = p.m3 = 0.0;
  return p;
}

Eigen::Vector3d foot(const M::Params& p, const Vector<M>& q, int c) {
  M::Trig t;
  M::trig(q.data(), t);
  Eigen::Vector3d x;
  M::contact_position(c, t, q.data(), M::constants(p), x.data());
  return x;
}

tripodyn::ContactJacobian<M> jacobian(const M::Params& p, const Vector<M>& q, int c) {
  M::Trig t;
  M::trig(q.data(), t);
  tripodyn::ContactJacobian<M> J;
  M::contact_jacobian(c, t, q.data(), M::constants(p), J.data());
  return J;
}

}  // namespace

TEST_CASE("back-leg motion (eq. 3.43-3.46): theta3 linear, foot depth constant, rates = finite differences", "[analysis][stance]") {
  const InsectLeg leg{0.12, 0.0, 0.1, 0.4, 0.4};
  for (double th2 : {pi / 6, pi / 4}) {
    const BackLegMotion m(leg, th2, pi / 3, pi / 6, 2.0);
    CHECK(m.depth() == Approx(0.4 * std::sin(th2) + 0.4 * std::sin(th2 + pi / 3)));
    const double h = 1e-5;
    for (double t : {0.1, 0.5, 1.0, 1.7}) {
      const auto s = m.at(t), sp = m.at(t + h), sm = m.at(t - h);
      REQUIRE(s.regular);
      CHECK(s.theta3 == Approx(pi / 3 + (pi / 6 - pi / 3) * t / 2));
      const Eigen::Vector3d f = leg.foot({0.0, s.theta2, s.theta3});
      CHECK(f.z() == Approx(-m.depth()).epsilon(1e-13));
      CHECK(f.x() == Approx(0.12 + s.rho).epsilon(1e-13));
      CHECK(s.theta2_d == Approx((sp.theta2 - sm.theta2) / (2 * h)).epsilon(1e-7));
      CHECK(s.theta2_dd == Approx((sp.theta2 - 2 * s.theta2 + sm.theta2) / (h * h)).epsilon(1e-4));
      CHECK(s.rho_d == Approx((sp.rho - sm.rho) / (2 * h)).epsilon(1e-7));
      CHECK(s.rho_dd == Approx((sp.rho - 2 * s.rho + sm.rho) / (h * h)).epsilon(1e-4));
    }
  }
  // The thesis' second set starts with the foot below the hip-pitch joint:
  // d2 cos(pi/3) + d3 cos(2 pi/3) = 0, the rates are unbounded there.
  const BackLegMotion singular(leg, pi / 3, pi / 3, pi / 6, 2.0);
  CHECK_FALSE(singular.at(0.0).regular);
  CHECK(singular.at(1e-3).regular);
  CHECK(std::abs(singular.at(1e-6).theta2_d) > 10 * std::abs(singular.at(1e-2).theta2_d));
}

TEST_CASE("the stance keeps all three generated feet on the ground, at rest", "[analysis][stance]") {
  const M::Params p;
  for (const auto& setup : {thesis_set_1(), thesis_set_2()}) {
    const auto res = three_leg_stance<M>(p, M::constants(p), setup);
    REQUIRE(res.ok());
    REQUIRE(res.samples.size() == 41);
    CHECK(res.hc == Approx(setup.theta2_0 == pi / 6 ? 1.5 * (0.12 + 0.1 + 0.4 * std::cos(pi / 6)) : 0.65));
    int regular = 0;
    for (const auto& smp : res.samples) {
      for (int c = 0; c < 3; ++c) CHECK((foot(p, smp.q, c) - res.feet[c]).norm() < 1e-12);
      CHECK(smp.q(2) == Approx(res.depth));
      CHECK(smp.q(12) == 0.0);  // theta1c = 0
      CHECK(smp.q(13) == smp.leg.theta2);
      CHECK(smp.q(14) == smp.leg.theta3);
      if (!smp.regular) continue;
      ++regular;
      for (int c = 0; c < 3; ++c) CHECK((jacobian(p, smp.q, c) * smp.qd).norm() < 1e-12);
      // Leg C's rates from the pinned-foot solve = eq. 3.43-3.46's rates.
      CHECK(smp.qd(13) == Approx(smp.leg.theta2_d).margin(1e-10));
      CHECK(smp.qd(14) == Approx(smp.leg.theta3_d).margin(1e-10));
      CHECK(smp.qdd(13) == Approx(smp.leg.theta2_dd).margin(1e-8));
      CHECK(smp.qdd(14) == Approx(0.0).margin(1e-8));
    }
    CHECK(regular >= 40);
  }
}

TEST_CASE("three-leg-stance torques satisfy the static equilibrium of the platform", "[analysis][stance]") {
  const M::Params p = massless_legs();
  const auto res = three_leg_stance<M>(p, M::constants(p), thesis_set_1());
  REQUIRE(res.ok());
  const double W = 1.0 * g0;
  for (const auto& smp : res.samples) {
    const auto& th = smp.thesis;
    // Newton-Euler of the platform as a free body, from the foot positions
    // alone: the ground forces carry M g and have no moment about its centre.
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d f = th.lambda.segment<3>(3 * i);
      force += f;
      moment += (res.feet[i] - smp.q.head<3>()).cross(f);
    }
    CHECK((force - Eigen::Vector3d(0, 0, W)).norm() < 1e-12);
    CHECK(moment.norm() < 1e-12);
    CHECK(th.residual < 1e-12);
    // The generated gravity of the massless-leg model is the platform
    // weight: J_S^T lambda balances it on every coordinate, so the motors
    // hold tau = -J_l^T lambda and the legs feel no net generalized force.
    M::Trig t;
    M::trig(smp.q.data(), t);
    Vector<M> gq;
    M::gravity(t, smp.q.data(), M::constants(p), gq.data());
    Vector<M> Jtl = Vector<M>::Zero();
    for (int c = 0; c < 3; ++c) Jtl += jacobian(p, smp.q, c).transpose() * th.lambda.segment<3>(3 * c);
    CHECK((Jtl.head<6>() - gq.head<6>()).norm() < 1e-12);
    CHECK((Jtl.tail<9>() + th.tau).norm() < 1e-12);
    // The full model's minimum-norm forces are the thesis' here (no push,
    // no leg masses, Mz = 0): the two methods agree.
    CHECK((smp.full_static.lambda - th.lambda).norm() < 1e-10);
    CHECK((smp.full_static.tau - th.tau).norm() < 1e-10);
  }
}

TEST_CASE("thesis method: leg C torques are eq. 3.87 (sign: motor torque), scale with M", "[analysis][stance]") {
  for (double push : {0.0, -1.0}) {
    ThreeLegStanceSetup s = thesis_set_2();
    s.hc = 1.0;  // the thesis' h_C: legs A, B could not reach that line
    s.back_leg_only = true;
    s.push = push;
    M::Params p1, p05;
    p05.M = 0.5;
    const auto r1 = three_leg_stance<M>(p1, M::constants(p1), s);
    const auto r05 = three_leg_stance<M>(p05, M::constants(p05), s);
    REQUIRE(r1.ok());
    REQUIRE(r05.ok());
    for (std::size_t n = 0; n < r1.samples.size(); ++n) {
      const auto& smp = r1.samples[n];
      const double th2 = smp.leg.theta2, th23 = th2 + smp.leg.theta3;
      const double d = 0.12 + 0.1 + 0.4 * std::cos(th2) + 0.4 * std::cos(th23);  // foot C to the platform centre
      const double nC = 1.0 * g0 * (1 - d / 1.0);
      CHECK(smp.thesis.support.depth[leg_C] == Approx(d));
      CHECK(smp.thesis.tau(6) == Approx(0.0).margin(1e-12));
      CHECK(smp.thesis.tau(7) == Approx(nC * (0.4 * std::cos(th2) + 0.4 * std::cos(th23)) +
                                        push / 3 * (0.4 * std::sin(th2) + 0.4 * std::sin(th23)))
                                     .margin(1e-12));
      CHECK(smp.thesis.tau(8) == Approx(nC * 0.4 * std::cos(th23) + push / 3 * 0.4 * std::sin(th23)).margin(1e-12));
      if (push == 0.0) CHECK((r05.samples[n].thesis.tau.tail<3>() - 0.5 * smp.thesis.tau.tail<3>()).norm() < 1e-12);
    }
  }
}

TEST_CASE("thesis method, foot C pulling (the caption's h_C = 0.5): eq. 3.87 with n_C < 0, the sign change where d_C = h_C",
          "[analysis][stance]") {
  for (double theta2_0 : {pi / 3, pi / 6}) {  // Fig. 4.4-4.6 as saved, Fig. 4.3
    ThreeLegStanceSetup s = thesis_set_1(2000);
    s.theta2_0 = theta2_0;
    s.hc = 0.5;
    s.back_leg_only = true;
    REQUIRE(three_leg_stance<M>(M::Params{}, M::constants(M::Params{}), s).error == StanceError::cop_outside);
    s.allow_pull = true;
    const auto r = three_leg_stance<M>(M::Params{}, M::constants(M::Params{}), s);
    REQUIRE(r.ok());
    double own_min = 1e9, own_max = -1e9, own_end = 0, own_cross = -1, prev_d = -1;
    for (const auto& smp : r.samples) {
      const double th2 = smp.leg.theta2, th23 = th2 + smp.leg.theta3;
      const double d = 0.12 + 0.1 + 0.4 * std::cos(th2) + 0.4 * std::cos(th23);
      const double nC = g0 * (1 - d / 0.5);  // negative beyond the side A-B: foot C pulls
      const double tau2 = nC * (0.4 * std::cos(th2) + 0.4 * std::cos(th23));
      CHECK(smp.thesis.tau(7) == Approx(tau2).margin(1e-12));
      CHECK(smp.thesis.support.normal[leg_C] == Approx(nC).margin(1e-12));
      own_min = std::fmin(own_min, tau2);
      own_max = std::fmax(own_max, tau2);
      own_end = tau2;
      if (prev_d >= 0 && (prev_d - 0.5) * (d - 0.5) < 0) own_cross = smp.leg.t;
      prev_d = d;
    }
    if (theta2_0 == pi / 3) {
      // what the thesis' saved Fig. 4.4-4.6 show, in its sign (eq. 3.87: -tau): a minimum near -0.38 N m,
      // zero near t = 1.2 s where n_C changes sign, 0.42 N m at the end
      CHECK(-own_max == Approx(-0.38).margin(0.01));
      CHECK(-own_end == Approx(0.42).margin(0.01));
      CHECK(own_cross == Approx(1.21).margin(0.01));
    } else {
      CHECK(std::fmax(-own_min, own_max) == Approx(1.98).margin(0.01));  // the thesis' Fig. 4.3 peak
      CHECK(own_max < 0);                                                 // foot C pulls throughout
    }
  }
  // the whole robot at h_C = 0.5: its static CoP (the legs' weight moves it towards C) stays inside
  ThreeLegStanceSetup s = thesis_set_1(200);
  s.theta2_0 = pi / 3;
  s.hc = 0.5;
  s.allow_pull = true;
  const auto w = three_leg_stance<M>(M::Params{}, M::constants(M::Params{}), s);
  REQUIRE(w.ok());
  bool pulls = false;
  for (const auto& smp : w.samples) {
    CHECK(smp.full_static.support.ok());
    CHECK(smp.full_static.lambda(8) > 0);
    pulls = pulls || smp.thesis.support.normal[leg_C] < 0;
  }
  CHECK(pulls);
}

TEST_CASE("full model: constrained dynamics with the computed torques reproduces the motion and the forces", "[analysis][stance]") {
  for (double push : {0.0, -1.0}) {
    M::Params p;
    ThreeLegStanceSetup s = thesis_set_1(20);
    s.push = push;
    const auto res = three_leg_stance<M>(p, M::constants(p), s);
    REQUIRE(res.ok());
    tripodyn::Data<M> data(p);
    int checked = 0;
    for (const auto& smp : res.samples) {
      for (const auto* f : {&smp.full_static, &smp.full_dynamic}) {
        REQUIRE(f->valid);
        CHECK(f->residual < 1e-10);
        const bool dynamic = f == &smp.full_dynamic;
        Vector<M> tau = Vector<M>::Zero();
        tau(0) = -push;  // the external force on the platform centre
        tau.tail<9>() = f->tau;
        const Vector<M> qd = dynamic ? smp.qd : Vector<M>::Zero();
        const auto r = tripodyn::constrained_dynamics<M>(data, smp.q, qd, tau, ContactSet<M>::all());
        REQUIRE(r.ok());
        const Vector<M> qdd = dynamic ? smp.qdd : Vector<M>::Zero();
        CHECK((data.qdd - qdd).cwiseAbs().maxCoeff() < 1e-8);
        CHECK((data.lambda - f->lambda).cwiseAbs().maxCoeff() < 1e-8);
        ++checked;
      }
      // Leg masses: the normal forces carry the whole robot (4.3 kg), not M.
      CHECK(smp.full_static.lambda(2) + smp.full_static.lambda(5) + smp.full_static.lambda(8) ==
            Approx(res.total_mass * g0));
    }
    CHECK(res.total_mass == Approx(1.0 + 3 * (0.1 + 0.5 + 0.5)));
    CHECK(checked == 42);
  }
}

TEST_CASE("impossible stances are errors with numbers: CoP outside the triangle, a foot out of reach", "[analysis][stance]") {
  const M::Params p;
  // Fig. 4.1-4.3 as captioned: h_C = 0.5 m, but foot C is 0.566 m from the platform centre.
  ThreeLegStanceSetup s = thesis_set_1();
  s.hc = 0.5;
  auto r = three_leg_stance<M>(p, M::constants(p), s);
  CHECK(r.error == StanceError::cop_outside);
  CHECK(r.samples.empty());
  CHECK(r.message.find("t = 0 s") != std::string::npos);
  CHECK(r.message.find("d_C = 0.566") != std::string::npos);
  CHECK(r.message.find("h_C = 0.5 m") != std::string::npos);
  // Fig. 4.4-4.8 as captioned: h_C = 1 m, beyond the reach of legs A and B.
  s = thesis_set_2();
  s.hc = 1.0;
  r = three_leg_stance<M>(p, M::constants(p), s);
  CHECK(r.error == StanceError::foot_unreachable);
  CHECK(r.message.rfind("foot_A: target", 0) == 0);
  CHECK(r.message.find("from the hip-pitch joint, outside the leg's reach [0, 0.8] m at t = 0 s") != std::string::npos);
  // The same set with the initial stance triangle: the platform slides past side A-B.
  s = thesis_set_2();
  s.hc = std::numeric_limits<double>::quiet_NaN();
  s.ab_width = std::numeric_limits<double>::quiet_NaN();
  r = three_leg_stance<M>(p, M::constants(p), s);
  CHECK(r.error == StanceError::cop_outside);
  // A knee end angle the leg cannot keep the height with.
  s = thesis_set_1();
  s.theta3_1 = 2.5;
  s.back_leg_only = true;  // (legs A, B would be out of reach first)
  r = three_leg_stance<M>(p, M::constants(p), s);
  CHECK(r.error == StanceError::height_unreachable);
  CHECK(r.message.rfind("foot_C:", 0) == 0);
}

TEST_CASE("tripod15_rt with default masses is tripod15", "[analysis][stance]") {
  const M::Params p;
  const tripodyn::models::tripod15::Params p15;
  Vector<M> q, qd, qdd;
  for (int i = 0; i < 15; ++i) {
    q(i) = 0.1 * std::sin(1.3 * i + 0.2) + (i == 2 ? 0.6 : 0.0);
    qd(i) = 0.3 * std::cos(0.7 * i);
    qdd(i) = 0.2 * std::sin(2.1 * i);
  }
  M::Trig t;
  M::trig(q.data(), t);
  tripodyn::models::tripod15::Trig t15;
  tripodyn::models::tripod15::trig(q.data(), t15);
  Vector<M> a, b;
  M::inverse_dynamics(t, q.data(), qd.data(), qdd.data(), M::constants(p), a.data());
  tripodyn::models::tripod15::inverse_dynamics(t15, q.data(), qd.data(), qdd.data(), tripodyn::models::tripod15::constants(p15), b.data());
  CHECK((a - b).norm() < 1e-12 * b.norm());
  for (int c = 0; c < 3; ++c) {
    Eigen::Vector3d x15;
    tripodyn::models::tripod15::contact_position(c, t15, q.data(), tripodyn::models::tripod15::constants(p15), x15.data());
    CHECK((foot(p, q, c) - x15).norm() < 1e-14);
  }
}

}  // namespace test_three_leg_stance
