// Three-leg stance on the prototype as models/prototype.urdf describes it
// (3 kg platform, hip link 0.04 m, thigh and shank 0.2 m) and on the
// thesis' model (1 kg, 0.1/0.4/0.4 m), by tripod15_rt with runtime lengths.
// Expected values by an independent static-equilibrium solve written here:
// each leg's link centres by its own planar kinematics (hip yaw about the
// vertical, pitch and knee about z x u), the three normal forces from the
// whole robot's weight and moments about its centre of mass (no tangential
// force: nothing pushes sideways and nothing twists about the vertical),
// and every joint's motor torque as minus the moment, about its axis, of
// the gravity and ground forces on the links beyond it (the J^T f of the
// leg, written out).

#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <numbers>

#include "tripod15_rt.hpp"
#include "tripodyn/analysis/three_leg_stance.hpp"

namespace test_prototype_stance {

using namespace tripodyn::analysis;
using tripodyn::Vector;
using M = tripodyn::models::tripod15_rt;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double g0 = 9.81, radius = 0.12;
constexpr std::array<double, 3> mount{2 * pi / 3, -2 * pi / 3, 0.0};  // legs A, B, C

M::Params robot(double platform_mass, double d1, double d2, double d3) {
  M::Params p;
  p.M = platform_mass;
  p.d1 = d1;
  p.d2 = d2;
  p.d3 = d3;
  return p;  // legs 0.1 / 0.5 / 0.5 kg, as the prototype and the thesis
}

/// Motor torques of all nine joints and the ground forces, in static equilibrium at q.
struct Equilibrium {
  Eigen::Matrix<double, 9, 1> tau;
  std::array<Eigen::Vector3d, 3> foot;
  Eigen::Vector3d normal;
};

Equilibrium static_equilibrium(const M::Params& p, const Vector<M>& q) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ(), base = q.head<3>();
  struct Point {
    Eigen::Vector3d x;
    double m;
  };
  std::array<std::array<Point, 3>, 3> links{};  // per leg: hip link, thigh, shank centres
  std::array<std::array<Eigen::Vector3d, 3>, 3> joint{};
  std::array<Eigen::Vector3d, 3> axis_pitch{};
  Equilibrium e;
  double W = p.M * g0;
  Eigen::Vector3d moment_sum = p.M * g0 * base;
  for (int i = 0; i < 3; ++i) {
    const double yaw = q(6 + 3 * i), t2 = q(7 + 3 * i), t3 = q(8 + 3 * i);
    const Eigen::Vector3d u(std::cos(mount[i] + yaw), std::sin(mount[i] + yaw), 0.0);
    const Eigen::Vector3d h0 = base + radius * Eigen::Vector3d(std::cos(mount[i]), std::sin(mount[i]), 0.0);
    const Eigen::Vector3d h1 = h0 + p.d1 * u;
    const Eigen::Vector3d knee = h1 + p.d2 * (std::cos(t2) * u - std::sin(t2) * z);
    e.foot[i] = knee + p.d3 * (std::cos(t2 + t3) * u - std::sin(t2 + t3) * z);
    joint[i] = {h0, h1, knee};
    axis_pitch[i] = z.cross(u);
    links[i] = {Point{(h0 + h1) / 2, p.m1}, Point{(h1 + knee) / 2, p.m2}, Point{(knee + e.foot[i]) / 2, p.m3}};
    for (const Point& l : links[i]) {
      W += l.m * g0;
      moment_sum += l.m * g0 * l.x;
    }
  }
  const Eigen::Vector3d cm = moment_sum / W;
  Eigen::Matrix3d A;
  for (int i = 0; i < 3; ++i) A.col(i) << 1.0, e.foot[i].x(), e.foot[i].y();
  e.normal = A.lu().solve(Eigen::Vector3d(W, W * cm.x(), W * cm.y()));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d a = j == 0 ? z : axis_pitch[i];
      Eigen::Vector3d mom = (e.foot[i] - joint[i][j]).cross(Eigen::Vector3d(0, 0, e.normal(i)));
      for (int k = j; k < 3; ++k) mom += (links[i][k].x - joint[i][j]).cross(Eigen::Vector3d(0, 0, -links[i][k].m * g0));
      e.tau(3 * i + j) = -a.dot(mom);
    }
  return e;
}

ThreeLegStanceSetup fig_4_1_setup() {  // theta2 pi/6, theta3 pi/3 -> pi/6 in 2 s, the stance triangle
  ThreeLegStanceSetup s;
  s.steps = 400;
  return s;
}

/// The largest |tau| over the run: the independent solve's and the program's full static one.
std::array<double, 2> peaks(const M::Params& p) {
  const auto res = three_leg_stance<M>(p, M::constants(p), fig_4_1_setup());
  REQUIRE(res.ok());
  double mine = 0.0, program = 0.0;
  for (const auto& smp : res.samples) {
    REQUIRE(smp.q.segment<3>(3).norm() < 1e-12);  // the platform stays level
    const Equilibrium e = static_equilibrium(p, smp.q);
    for (int i = 0; i < 3; ++i) REQUIRE((e.foot[i] - res.feet[i]).norm() < 1e-12);  // same kinematics, own code
    for (int i = 0; i < 3; ++i) CHECK(std::abs(smp.full_static.lambda(3 * i + 2) - e.normal(i)) < 1e-9);
    CHECK((smp.full_static.tau - e.tau).cwiseAbs().maxCoeff() < 1e-9);
    mine = std::fmax(mine, e.tau.cwiseAbs().maxCoeff());
    program = std::fmax(program, smp.full_static.tau.cwiseAbs().maxCoeff());
  }
  return {mine, program};
}

}  // namespace

TEST_CASE("prototype at t = 0: three equal legs (0, pi/6, pi/3), hip pitch holds n lever - leg weights, closed form",
          "[analysis][stance][prototype]") {
  const M::Params p = robot(3.0, 0.04, 0.2, 0.2);
  const auto res = three_leg_stance<M>(p, M::constants(p), fig_4_1_setup());
  REQUIRE(res.ok());
  // shank vertical (theta2 + theta3 = pi/2): the foot is d2 cos(pi/6) beyond the hip pitch axis
  const double n = (3.0 + 3 * 1.1) * g0 / 3, c2 = std::cos(pi / 6);
  const double tau2 = n * 0.2 * c2 - 0.5 * g0 * 0.1 * c2 - 0.5 * g0 * 0.2 * c2;  // 2.294 N m
  for (int leg = 0; leg < 3; ++leg) {
    CHECK(std::abs(res.samples.front().full_static.tau(3 * leg + 1)) == Approx(tau2).epsilon(1e-12));
    CHECK(std::abs(res.samples.front().full_static.tau(3 * leg + 2)) < 1e-12);  // the shank's line passes the knee
  }
}

TEST_CASE("prototype (3 kg, 0.2 m links): static torques = own equilibrium solve; peak 2.31 N m, halving M saves 36 %",
          "[analysis][stance][prototype]") {
  const auto full = peaks(robot(3.0, 0.04, 0.2, 0.2));
  const auto half = peaks(robot(1.5, 0.04, 0.2, 0.2));
  CHECK(full[1] == Approx(full[0]).epsilon(1e-9));
  CHECK(half[1] == Approx(half[0]).epsilon(1e-9));
  // a separate computation of the same stance: 2.31 N m, 3.43 T1, 36 % less at 1.5 kg
  CHECK(full[0] == Approx(2.31).margin(0.005));
  CHECK(full[0] / 0.6735 == Approx(3.43).margin(0.01));  // the motor's working torque T1, thesis Table 3.10
  CHECK(1.0 - half[0] / full[0] == Approx(0.36).margin(0.005));
}

TEST_CASE("thesis' model (1 kg, 0.1/0.4/0.4 m): static torques = own equilibrium solve; halving M saves 25 %",
          "[analysis][stance][prototype]") {
  const auto full = peaks(robot(1.0, 0.1, 0.4, 0.4));
  const auto half = peaks(robot(0.5, 0.1, 0.4, 0.4));
  CHECK(full[1] == Approx(full[0]).epsilon(1e-9));
  CHECK(half[1] == Approx(half[0]).epsilon(1e-9));
  CHECK(full[0] == Approx(2.36).margin(0.005));
  CHECK(1.0 - half[0] / full[0] == Approx(0.25).margin(0.005));
}

TEST_CASE("thesis' model at h_C = 0.5, theta2_0 = pi/3: the whole robot's static CoP inside, torques = own solve, 3.10 N m",
          "[analysis][stance][prototype]") {
  const M::Params p = robot(1.0, 0.1, 0.4, 0.4);
  ThreeLegStanceSetup s = fig_4_1_setup();
  s.theta2_0 = pi / 3;
  s.hc = 0.5;
  s.allow_pull = true;  // the thesis' method: foot C pulls after t = 1.21 s
  const auto res = three_leg_stance<M>(p, M::constants(p), s);
  REQUIRE(res.ok());
  double peak = 0.0;
  for (const auto& smp : res.samples) {
    const Equilibrium e = static_equilibrium(p, smp.q);
    CHECK(e.normal.minCoeff() > 0);  // every foot presses
    CHECK((smp.full_static.tau - e.tau).cwiseAbs().maxCoeff() < 1e-9);
    peak = std::fmax(peak, e.tau.cwiseAbs().maxCoeff());
  }
  CHECK(peak == Approx(3.10).margin(0.01));  // the knee of leg C at t = 0
}

}  // namespace test_prototype_stance
