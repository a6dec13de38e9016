// The travelling kick-and-swing gait of tripod15 (gait/travelling_gait.hpp, docs/gait.md): a period-3
// orbit of the return map whose three steps compose to a translation.
//   * the three steps taken one by one from s*, their frames composed here as homogeneous matrices,
//     come back to s* and move the ground by the prescribed translation 3 L (cos θ, sin θ) with no
//     turn; every foot and the platform move by that same vector (a translation, not a rotation);
//   * DP₃'s eigenvalues lie inside the unit circle (DP₃ and Newton's Jacobian, from the variational
//     equations, against central differences: test_travelling_gait_jacobian.cpp);
//   * 30 steps walked in the robot's own frame (gait::walk, the step parameters applied cyclically)
//     start every step on the orbit's section state and move the platform by 10 · 3 L along θ;
//   * a displaced foot comes back to the orbit open-loop (the cycles' deviations shrink).
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "tripod15_gait.hpp"
#include "tripodyn/tripodyn.hpp"

namespace test_travelling_gait {

namespace {

using W = tripodyn::models::tripod15;
using Vec = tripodyn::Vector<W>;
namespace gait = tripodyn::gait;

constexpr double step_length = 0.004;  // m a step: 12 mm a cycle
constexpr double direction = -0.4;     // rad, in the first step's frame

const gait::TravellingGait& travelling() {
  static const gait::TravellingGait g = [] {
    gait::TravelOptions opt;
    opt.step_length = step_length;
    opt.direction = direction;
    return gait::find_travelling_gait<W>(opt);
  }();
  return g;
}

Eigen::Vector2d target() { return 3.0 * step_length * Eigen::Vector2d(std::cos(direction), std::sin(direction)); }

/// The section state lifted: q with the three feet on the ground.
Vec lift(const gait::SectionCoordinates& s) {
  tripodyn::Data<W> d;
  Vec q, qd;
  REQUIRE(gait::section_lift<W>(s, q, qd, d));
  return q;
}

/// The feet's and the platform's horizontal positions of q, as homogeneous points (x, y, 1).
std::array<Eigen::Vector3d, 4> points(const Vec& q) {
  tripodyn::Data<W> d;
  std::array<Eigen::Vector3d, 4> p;
  for (int k = 0; k < 3; ++k) p[static_cast<std::size_t>(k)] << tripodyn::contact_position(d, q, k).head<2>(), 1.0;
  p[3] << q(0), q(1), 1.0;
  return p;
}

/// The planar rigid motion of a step: the next step's canonical frame in the start's.
Eigen::Matrix3d frame_motion(const gait::GaitStep& st) {
  Eigen::Matrix3d H = Eigen::Matrix3d::Identity();
  H(0, 0) = H(1, 1) = std::cos(st.yaw_turn);
  H(1, 0) = std::sin(st.yaw_turn);
  H(0, 1) = -H(1, 0);
  H.block<2, 1>(0, 2) = st.translation;
  return H;
}

}  // namespace

TEST_CASE("travelling gait: three different steps return to s* and translate the ground by 3 L with no turn",
          "[hybrid][gait][travel]") {
  const gait::TravellingGait& g = travelling();
  INFO(g.newton.reason);
  REQUIRE(g.newton.converged);
  std::array<gait::SectionCoordinates, 4> s;
  s[0] = g.section;
  Eigen::Matrix3d H = Eigen::Matrix3d::Identity();
  for (std::size_t k = 0; k < 3; ++k) {
    const gait::GaitStep st = gait::gait_step<W>(s[k], g.steps[k]);
    REQUIRE(st.ok);
    s[k + 1] = st.next;
    H = H * frame_motion(st);
  }
  CHECK((s[3] - s[0]).norm() <= 1e-8);
  CHECK((s[1] - s[0]).norm() > 1e-3);  // not a fixed point of one step: the orbit has period 3
  CHECK(std::atan2(H(1, 0), H(0, 0)) == Approx(0.0).margin(1e-9));  // no net heading change
  CHECK((H.block<2, 1>(0, 2) - target()).norm() <= 1e-8);
  // every foot and the platform move by the same vector: the cycle is a translation of the ground
  const auto before = points(lift(s[0])), after = points(lift(s[3]));
  for (std::size_t i = 0; i < 4; ++i) {
    INFO("point " << i);
    const Eigen::Vector3d moved = H * after[i] - before[i];
    CHECK((moved.head<2>() - target()).norm() <= 1e-7);
  }
  // the three steps are different: each lands its foot elsewhere relative to the platform
  CHECK(std::abs(g.steps[0].step - g.steps[1].step) > 1e-3);
  CHECK(std::abs(g.steps[1].step_side - g.steps[2].step_side) > 1e-3);
}

TEST_CASE("travelling gait: DP3's multipliers lie inside the unit circle", "[hybrid][gait][travel]") {
  const gait::TravellingGait& g = travelling();
  REQUIRE(g.newton.converged);
  REQUIRE(g.jacobian.rows() == 15);
  REQUIRE(g.multipliers.size() == 15);
  for (int i = 0; i < g.multipliers.size(); ++i) CHECK(std::abs(g.multipliers(i)) < 1.0);
  CHECK((tripodyn::floquet_multipliers(g.jacobian) - g.multipliers).norm() == 0.0);
}

TEST_CASE("travelling gait: 30 steps walked in the robot's frame move the platform by ten cycles' translation",
          "[hybrid][gait][travel][walk]") {
  const gait::TravellingGait& g = travelling();
  REQUIRE(g.newton.converged);
  const std::array<gait::SectionCoordinates, 3> orbit{g.section, g.cycle.steps[0].next, g.cycle.steps[1].next};
  tripodyn::Data<W> d;
  Vec q0, qd0;
  REQUIRE(gait::section_lift<W>(g.section, q0, qd0, d));
  gait::WalkOptions<W> opt;
  opt.step_cycle.assign(g.steps.begin(), g.steps.end());
  std::vector<double> deviation;
  std::vector<int> kick;
  const gait::WalkResult<W> r = gait::walk<W>(
      q0, qd0, 30, opt,
      [&](const gait::WalkStepStart<W>& st) {
        deviation.push_back((st.section - orbit[static_cast<std::size_t>(st.step % 3)]).norm());
        kick.push_back(st.kick_foot);
        CHECK(st.params.step == g.steps[static_cast<std::size_t>(st.step % 3)].step);
      },
      [](const auto&) { return true; }, [](int, const auto&) {});
  INFO(r.reason);
  REQUIRE(r.walked());
  CHECK(r.steps_walked == 30);
  for (std::size_t k = 0; k < deviation.size(); ++k) {
    INFO("step " << k);
    CHECK(deviation[k] < 1e-7);
  }
  CHECK(kick[0] == 2);
  CHECK(kick[1] == 0);
  CHECK(kick[2] == 1);
  // ten cycles: the platform and every foot 10 T* from where they started, the heading unchanged
  const auto before = points(q0), after = points(r.q);
  for (std::size_t i = 0; i < 4; ++i) {
    INFO("point " << i);
    CHECK(((after[i] - before[i]).head<2>() - 10.0 * target()).norm() <= 1e-5);
  }
  CHECK((r.q.head<2>() - q0.head<2>()).norm() == Approx(30 * step_length).epsilon(1e-4));
  CHECK(std::remainder(r.q(3) - q0(3), 2 * std::numbers::pi) == Approx(0.0).margin(1e-7));
}

TEST_CASE("travelling gait: a displaced foot returns to the orbit open-loop", "[hybrid][gait][travel]") {
  const gait::TravellingGait& g = travelling();
  REQUIRE(g.newton.converged);
  gait::SectionCoordinates s = g.section;
  s(0) += 0.02;  // leg A's hip yaw: foot A elsewhere, the section state 0.02 off s*
  std::vector<double> deviation{(s - g.section).norm()};
  for (int cycle = 0; cycle < 4; ++cycle) {
    const gait::GaitCycle c = gait::gait_cycle<W>(s, g.steps);
    INFO("cycle " << cycle << ": " << c.reason);
    REQUIRE(c.ok);
    s = c.next;
    deviation.push_back((s - g.section).norm());
  }
  // each cycle shrinks the deviation (the multipliers of P3 are 0.34 and below: 4 cycles about 1e-2)
  for (std::size_t k = 1; k < deviation.size(); ++k) CHECK(deviation[k] < deviation[k - 1]);
  CHECK(deviation.back() < 0.05 * deviation.front());
}

}  // namespace test_travelling_gait
