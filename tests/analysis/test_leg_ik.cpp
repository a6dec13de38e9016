// Leg inverse kinematics: the closed form of leg_ik.hpp and the damped
// Newton solver of contact_ik.hpp, checked by round trips through the
// *generated* forward kinematics (leg3's and tripod15's contact positions),
// on both knee branches, and on targets out of reach.

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "leg3.hpp"
#include "tripod15.hpp"
#include "tripodyn/contact_ik.hpp"
#include "tripodyn/analysis/leg_ik.hpp"
#include "tripodyn/analysis/tripod_legs.hpp"

namespace test_leg_ik {

using tripodyn::ContactIkOptions;
using tripodyn::ContactIkStatus;
using tripodyn::ContactSet;
using tripodyn::analysis::InsectLeg;
using tripodyn::analysis::KneeBranch;
using tripodyn::analysis::insect_leg_ik;
using tripodyn::solve_contact_ik;
using tripodyn::models::leg3;
using tripodyn::models::tripod15;

namespace {

constexpr double pi = std::numbers::pi;

// The default parameters (docs/model-definitions.md, models/leg3.yaml and
// models/tripod15.yaml): r, d1, d2, d3,
// and tripod15's legs A, B, C: placement angle and first coordinate.
const InsectLeg leg3_geometry{0.12, 0.0, 0.1, 0.4, 0.4};
struct Placement {
  double angle;
  int first;
};
const std::array<Placement, 3> tripod15_legs{{{2 * std::numbers::pi / 3, 6}, {-2 * std::numbers::pi / 3, 9}, {0.0, 12}}};

template <class M>
Eigen::Vector3d generated_foot(const typename M::Params& p, const tripodyn::Vector<M>& q, int contact) {
  typename M::Trig t;
  M::trig(q.data(), t);
  Eigen::Vector3d x;
  M::contact_position(contact, t, q.data(), M::constants(p), x.data());
  return x;
}

/// Leg angles the closed form returns: q2 in (-1.4, 1.4), |q3| in
/// (0.15, pi - 0.15) so that the knee branch is unambiguous, and the foot
/// ahead of the yaw axis (rho > 0.05; rho < 0 is the hip-flip solution with
/// q1 + pi, which the closed form does not return).
std::array<double, 3> random_leg_angles(std::mt19937_64& rng, KneeBranch branch) {
  std::uniform_real_distribution<double> yaw(-1.2, 1.2), pitch(-1.4, 1.4), knee(0.15, pi - 0.15);
  for (;;) {
    const double q1 = yaw(rng), q2 = pitch(rng), q3 = (branch == KneeBranch::up ? 1.0 : -1.0) * knee(rng);
    if (0.1 + 0.4 * std::cos(q2) + 0.4 * std::cos(q2 + q3) > 0.05) return {q1, q2, q3};
  }
}

}  // namespace

TEST_CASE("closed-form leg IK round-trips through leg3's generated foot position, both knee branches", "[analysis][ik]") {
  std::mt19937_64 rng(7);
  const leg3::Params p{};
  for (KneeBranch branch : {KneeBranch::up, KneeBranch::down}) {
    for (int n = 0; n < 200; ++n) {
      const auto q_true = random_leg_angles(rng, branch);
      tripodyn::Vector<leg3> q(q_true[0], q_true[1], q_true[2]);
      const Eigen::Vector3d target = generated_foot<leg3>(p, q, 0);
      const auto ik = insect_leg_ik(leg3_geometry, target, branch);
      REQUIRE(ik.ok());
      // The same angles (the branch and the yaw are unique here) ...
      CHECK(ik.q[0] == Approx(q_true[0]).margin(1e-9));
      CHECK(ik.q[1] == Approx(q_true[1]).margin(1e-9));
      CHECK(ik.q[2] == Approx(q_true[2]).margin(1e-9));
      // ... and the generated forward kinematics puts the foot on the target.
      const tripodyn::Vector<leg3> q_ik(ik.q[0], ik.q[1], ik.q[2]);
      CHECK((generated_foot<leg3>(p, q_ik, 0) - target).norm() < 1e-12);
    }
  }
}

TEST_CASE("the two knee branches reach the same target with opposite knees", "[analysis][ik]") {
  const leg3::Params p{};
  const Eigen::Vector3d target(0.55, 0.1, -0.5);
  const auto up = insect_leg_ik(leg3_geometry, target, KneeBranch::up);
  const auto down = insect_leg_ik(leg3_geometry, target, KneeBranch::down);
  REQUIRE(up.ok());
  REQUIRE(down.ok());
  CHECK(up.q[2] > 0.1);
  CHECK(down.q[2] == Approx(-up.q[2]));
  CHECK(up.q[0] == Approx(down.q[0]));
  for (const auto& r : {up, down}) {
    const tripodyn::Vector<leg3> q(r.q[0], r.q[1], r.q[2]);
    CHECK((generated_foot<leg3>(p, q, 0) - target).norm() < 1e-12);
  }
  // Knee above the hip-pitch-to-foot line on the "up" branch: its depth is
  // smaller than the line's at the same horizontal position.
  const double knee_u = 0.4 * std::cos(up.q[1]), knee_w = 0.4 * std::sin(up.q[1]);
  const double foot_u = std::hypot(target.x() - 0.12, target.y()) - 0.1, foot_w = -target.z();
  CHECK(knee_w < foot_w * knee_u / foot_u);
}

TEST_CASE("closed-form leg IK round-trips through tripod15's generated feet on all three legs", "[analysis][ik]") {
  std::mt19937_64 rng(11);
  const tripod15::Params p{};
  std::uniform_real_distribution<double> base(-0.5, 0.5);
  for (KneeBranch branch : {KneeBranch::up, KneeBranch::down}) {
    for (int n = 0; n < 50; ++n) {
      tripodyn::Vector<tripod15> q = tripodyn::Vector<tripod15>::Zero();
      q.head<3>() << base(rng), base(rng), 0.5 + base(rng);  // level platform, translated
      for (int leg = 0; leg < 3; ++leg) {
        const auto a = random_leg_angles(rng, branch);
        for (int j = 0; j < 3; ++j) q(tripod15_legs[leg].first + j) = a[j];
      }
      for (int leg = 0; leg < 3; ++leg) {
        InsectLeg g = leg3_geometry;
        g.mount_angle = tripod15_legs[leg].angle;
        const Eigen::Vector3d foot = generated_foot<tripod15>(p, q, leg);
        const auto ik = insect_leg_ik(g, foot - q.head<3>(), branch);
        REQUIRE(ik.ok());
        tripodyn::Vector<tripod15> q_ik = q;
        for (int j = 0; j < 3; ++j) q_ik(tripod15_legs[leg].first + j) = ik.q[j];
        CHECK((generated_foot<tripod15>(p, q_ik, leg) - foot).norm() < 1e-12);
        CHECK((q_ik - q).norm() < 1e-9);
      }
    }
  }
}

TEST_CASE("closed-form leg IK: a target out of reach is an error naming the foot and the distance", "[analysis][ik]") {
  // Hip-pitch joint at (0.22, 0, 0); target 1.0 m beyond it: L = 1.0 > d2 + d3 = 0.8.
  const auto far = insect_leg_ik(leg3_geometry, Eigen::Vector3d(1.22, 0.0, 0.0), KneeBranch::up);
  CHECK_FALSE(far.ok());
  CHECK(far.distance == Approx(1.0));
  const std::string msg = far.describe("foot_C");
  CHECK(msg.find("foot_C") == 0);
  CHECK(msg.find("is 1 m from the hip-pitch joint") != std::string::npos);
  CHECK(msg.find("outside the leg's reach [0, 0.8] m") != std::string::npos);
  // Shorter thigh than shank: the foot cannot come closer than |d2 - d3| = 0.2.
  const InsectLeg unequal{0.12, 0.0, 0.1, 0.3, 0.5};
  const auto near = insect_leg_ik(unequal, Eigen::Vector3d(0.22 + 0.1, 0.0, 0.0), KneeBranch::up);
  CHECK_FALSE(near.ok());
  CHECK(near.distance == Approx(0.1));
  // Exactly at full stretch is reachable (knee straight).
  const auto stretched = insect_leg_ik(leg3_geometry, Eigen::Vector3d(0.22 + 0.8, 0.0, 0.0), KneeBranch::up);
  REQUIRE(stretched.ok());
  CHECK(stretched.q[2] == Approx(0.0).margin(1e-7));
}

TEST_CASE("damped Newton contact IK converges on leg3 and agrees with the closed form", "[analysis][ik]") {
  std::mt19937_64 rng(3);
  const leg3::Params p{};
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  for (KneeBranch branch : {KneeBranch::up, KneeBranch::down}) {
    for (int n = 0; n < 50; ++n) {
      const auto q_true = random_leg_angles(rng, branch);
      const tripodyn::Vector<leg3> qt(q_true[0], q_true[1], q_true[2]);
      const Eigen::Vector3d target = generated_foot<leg3>(p, qt, 0);
      const tripodyn::Vector<leg3> q0 = qt + tripodyn::Vector<leg3>(jitter(rng), jitter(rng), jitter(rng));
      const auto r = solve_contact_ik<leg3>(leg3::constants(p), 0, target, q0);
      REQUIRE(r.ok());
      CHECK(r.error <= 1e-12);
      CHECK((generated_foot<leg3>(p, r.q, 0) - target).norm() <= 1e-12);
      CHECK(r.iterations <= 30);
      // Started near a solution of a regular 3x3 problem: it lands on it.
      const auto cf = insect_leg_ik(leg3_geometry, target, branch);
      REQUIRE(cf.ok());
      if (std::signbit(r.q(2)) == std::signbit(cf.q[2]) && std::abs(std::remainder(r.q(0) - cf.q[0], 2 * pi)) < 1e-6)
        CHECK(std::abs(std::remainder(r.q(1) - cf.q[1], 2 * pi)) < 1e-8);
    }
  }
}

TEST_CASE("damped Newton contact IK puts all three tripod15 feet with the platform held", "[analysis][ik]") {
  const tripod15::Params p{};
  tripodyn::Vector<tripod15> q_true = tripodyn::Vector<tripod15>::Zero();
  q_true.head<6>() << 0.05, -0.02, 0.6, 0.1, 0.05, -0.04;  // a tilted, turned platform
  const std::array<double, 9> legs{0.2, 0.5, 1.0, -0.1, 0.6, 0.9, 0.05, 0.4, 1.1};
  for (int i = 0; i < 9; ++i) q_true(6 + i) = legs[i];
  const auto S = ContactSet<tripod15>::all();
  tripodyn::StackedVector<tripod15> targets(9);
  for (int c = 0; c < 3; ++c) targets.segment<3>(3 * c) = generated_foot<tripod15>(p, q_true, c);
  tripodyn::Vector<tripod15> q0 = q_true;
  q0.tail<9>().array() += 0.15;
  Eigen::Matrix<int, 15, 1> free = Eigen::Matrix<int, 15, 1>::Ones();
  free.head<6>().setZero();
  const auto r = solve_contact_ik<tripod15>(tripod15::constants(p), S, targets, q0, free);
  REQUIRE(r.ok());
  CHECK((r.q.head<6>() - q_true.head<6>()).norm() == 0.0);  // the platform did not move
  for (int c = 0; c < 3; ++c) CHECK((generated_foot<tripod15>(p, r.q, c) - targets.segment<3>(3 * c)).norm() <= 1e-12);
}

TEST_CASE("damped Newton contact IK reports non-convergence instead of looping", "[analysis][ik]") {
  const leg3::Params p{};
  const tripodyn::Vector<leg3> q0(0.1, 0.3, 0.8);
  // 2 m away: out of reach. The foot ends stretched towards the target.
  const Eigen::Vector3d far(2.0, 0.3, -0.4);
  ContactIkOptions opt;
  opt.max_iterations = 200;
  const auto r = solve_contact_ik<leg3>(leg3::constants(p), 0, far, q0, opt);
  CHECK_FALSE(r.ok());
  CHECK((r.status == ContactIkStatus::stalled || r.status == ContactIkStatus::max_iterations));
  CHECK(r.iterations <= 200);
  // Closest point of the reachable sphere around the hip-pitch joint.
  const Eigen::Vector3d hip_pitch(0.12 + 0.1 * std::cos(r.q(0)), 0.1 * std::sin(r.q(0)), 0.0);
  CHECK(r.error == Approx((far - hip_pitch).norm() - 0.8).epsilon(1e-6));
  // A reachable target with a cap too small to get there.
  opt.max_iterations = 1;
  const auto capped = solve_contact_ik<leg3>(leg3::constants(p), 0, Eigen::Vector3d(0.5, 0.2, -0.5), q0, opt);
  CHECK(capped.status == ContactIkStatus::max_iterations);
  CHECK(capped.iterations == 1);
  CHECK(capped.error > 1e-6);
  // Nothing free: invalid.
  tripodyn::StackedVector<leg3> x(3);
  x << 0.5, 0.2, -0.5;
  const auto none = solve_contact_ik<leg3>(leg3::constants(p), ContactSet<leg3>::all(), x, q0, Eigen::Matrix<int, 3, 1>::Zero());
  CHECK(none.status == ContactIkStatus::invalid_argument);
}

// The legs and typed parameters the generator emits from the model files'
// `legs` and `parameters`, against the model files' rows (written again
// above) and against the generated kinematics.
TEST_CASE("the generated legs and parameters are the model file's, and the kinematics agrees", "[leg_ik][legs]") {
  static_assert(tripodyn::analysis::TripodModel<tripod15>);
  static_assert(tripodyn::analysis::InsectLegModel<leg3> && !tripodyn::analysis::TripodModel<leg3>);
  REQUIRE(tripod15::legs.size() == 3);
  const tripod15::Params p{};
  for (int i = 0; i < 3; ++i) {
    const auto& leg = tripod15::legs[static_cast<std::size_t>(i)];
    CHECK(std::string(leg.name) == std::string(1, "ABC"[i]));
    CHECK(std::string(tripod15::contact_names[static_cast<std::size_t>(leg.contact)]) == std::string("foot_") + "ABC"[i]);
    CHECK(leg.first_coordinate == tripod15_legs[static_cast<std::size_t>(i)].first);
    CHECK(leg.n_coordinates == 3);
    // the double nearest to ±2π/3 (2.0943951023931954923...): rounded once, within half an ulp
    const long double exact = i == 2 ? 0.0L : (i == 0 ? 1 : -1) * 2.0943951023931954923084289221863353L;
    CHECK(std::abs(static_cast<long double>(leg.mount_angle) - exact) <= 0.5L * 4.440892098500626e-16L);
    // legs stretched out, platform at the origin: the foot at r + d1 + d2 + d3 along the mount angle
    tripodyn::Vector<tripod15> q = tripodyn::Vector<tripod15>::Zero();
    const double rho = 0.12 + 0.1 + 0.4 + 0.4;
    const Eigen::Vector3d foot = generated_foot<tripod15>(p, q, leg.contact);
    CHECK(foot.x() == Approx(rho * std::cos(tripod15_legs[static_cast<std::size_t>(i)].angle)).margin(1e-14));
    CHECK(foot.y() == Approx(rho * std::sin(tripod15_legs[static_cast<std::size_t>(i)].angle)).margin(1e-14));
    // the leg's coordinates move its foot, the other legs' do not
    for (int k = 6; k < 15; ++k) {
      tripodyn::Vector<tripod15> qk = q;
      qk(k) = 0.3;
      const double moved = (generated_foot<tripod15>(p, qk, leg.contact) - foot).norm();
      const bool own = k >= leg.first_coordinate && k < leg.first_coordinate + leg.n_coordinates;
      INFO("leg " << leg.name << ", coordinate " << k);
      if (own) CHECK(moved > 1e-3);
      else CHECK(moved == 0.0);
    }
  }
  // typed parameters: baked values of the file, and the runtime field where a parameter is runtime
  CHECK(tripod15::param::d2(p) == 0.4);
  CHECK(tripod15::param::r(p) == 0.12);
  CHECK(tripod15::param::M(p) == 1.0);
  leg3::Params lp{};
  lp.d2 = 0.45;
  lp.r = 0.2;
  CHECK(leg3::param::d2(lp) == 0.45);
  const InsectLeg g = tripodyn::analysis::insect_leg<leg3>(lp, 0);
  CHECK(g.mount_radius == 0.2);
  CHECK(g.d1 == 0.1);
  CHECK(g.d2 == 0.45);
  CHECK(g.d3 == 0.4);
  CHECK(g.mount_angle == 0.0);
  CHECK(leg3::legs[0].first_coordinate == 0);
  CHECK(leg3::legs[0].n_coordinates == 3);
}

}  // namespace test_leg_ik
