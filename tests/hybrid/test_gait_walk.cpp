// Walking (runtime gait/walk.hpp) and the step-to-step correction
// (gait/step_feedback.hpp) on tripod15:
//   * from the gait's fixed point s* every step starts on s* again (the walk
//     carries the state from step to step in the robot's coordinates and
//     world frame, in and out of each step's relabelled canonical chart: it
//     agrees with the return map only if relabelling and frames are right),
//     the kick foot turns C, A, B, and after three steps the platform is back;
//   * a start perturbed by 5 % of the step's peak platform rate, in each of
//     the six platform directions, returns to the orbit as the return map's
//     linearisation (central differences of P, taken here) says;
//   * a displaced foot (a section state off s*) returns, and faster with the
//     correction, whose closed-loop multipliers are inside the open loop's;
//   * every touchdown the walk reports, in the robot's coordinates, balances
//     momentum with its impulses on the robot's feet, D (q̇⁺ − q̇⁻) = J_Sᵀ Λ,
//     and its kinetic energies are ½ q̇ᵀ D q̇ there; the kick foot lands;
//   * 30 steps from the stance posture at rest do not fall, and every sample
//     satisfies D q̈ + C q̇ + g = τ + J_Sᵀ λ, J_S q̈ + J̇_S q̇ = 0 with D, C q̇, g,
//     J, J̇ q̇ evaluated here.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "tripod15_gait.hpp"
#include "tripodyn/tripodyn.hpp"

namespace test_gait_walk {

namespace {

using W = tripodyn::models::tripod15;
using Vec = tripodyn::Vector<W>;
namespace gait = tripodyn::gait;

const gait::SectionCoordinates& s_star() {
  static const gait::SectionCoordinates s = [] {
    const gait::GaitFixedPoint g = gait::find_gait_fixed_point<W>();
    REQUIRE(g.newton.converged);
    return gait::SectionCoordinates(g.newton.x);
  }();
  return s;
}

void lift(const gait::SectionCoordinates& s, Vec& q, Vec& qd) {
  tripodyn::Data<W> d;
  REQUIRE(gait::section_lift<W>(s, q, qd, d));
}

/// |s_k − s*| at each step's start, and the result.
struct Deviations {
  std::vector<double> dev;
  std::vector<int> kick;
  gait::WalkResult<W> result;
};

Deviations walk_deviations(const Vec& q, const Vec& qd, int steps, const gait::StepFeedback* feedback = nullptr) {
  Deviations out;
  gait::WalkOptions<W> opt;
  opt.feedback = feedback;
  out.result = gait::walk<W>(
      q, qd, steps, opt,
      [&](const gait::WalkStepStart<W>& st) {
        out.dev.push_back((st.section - s_star()).norm());
        out.kick.push_back(st.kick_foot);
      },
      [](const auto&) { return true; }, [](int, const auto&) {});
  return out;
}

}  // namespace

TEST_CASE("walk: from the gait's fixed point each step starts on it again, the kick foot turning C, A, B", "[gait][walk]") {
  Vec q, qd;
  lift(s_star(), q, qd);
  const Deviations d = walk_deviations(q, qd, 6);
  REQUIRE(d.result.walked());
  CHECK(d.result.steps_walked == 6);
  for (std::size_t k = 0; k < d.dev.size(); ++k) {
    INFO("step " << k);
    CHECK(d.dev[k] < 1e-8);
  }
  CHECK(d.kick == std::vector<int>{2, 0, 1, 2, 0, 1});
  // six steps, each leg twice: every step is the same rigid motion of the ground, a turn by 2π/3 + δ (δ the
  // platform's own yaw a step) about the feet's circumcentre O (docs/gait.md), so the platform is back where
  // it started turned by 6δ about O
  tripodyn::Data<W> data;
  Eigen::Vector2d p[3];
  for (int k = 0; k < 3; ++k) p[k] = tripodyn::contact_position(data, q, k).head<2>();
  const Eigen::Vector2d a = p[1] - p[0], b = p[2] - p[0];  // circumcentre: |O − p_k| equal
  const Eigen::Vector2d O = p[0] + Eigen::Vector2d(b.y() * a.squaredNorm() - a.y() * b.squaredNorm(),
                                                   a.x() * b.squaredNorm() - b.x() * a.squaredNorm()) /
                                       (2 * (a.x() * b.y() - a.y() * b.x()));
  const gait::GaitStep st = gait::gait_step<W>(s_star());
  REQUIRE(st.ok);
  const double delta = st.yaw_turn - gait::relabelling_turn<W>();
  const Eigen::Vector2d expected = O + Eigen::Rotation2Dd(6 * delta) * (q.head<2>() - O);
  INFO("delta " << delta << ", platform moved " << (d.result.q.head<2>() - q.head<2>()).norm());
  CHECK((d.result.q.head<2>() - expected).norm() < 1e-7);
  CHECK(std::abs(d.result.q(2) - q(2)) < 1e-8);
}

TEST_CASE("walk: perturbed_velocity adds to the platform's rates and keeps the feet at rest", "[gait][walk]") {
  Vec q, qd;
  lift(s_star(), q, qd);
  tripodyn::Data<W> d;
  Eigen::Matrix<double, 6, 1> delta;
  delta << 0.01, -0.02, 0.005, 0.001, 0.03, -0.04;
  const Vec qd1 = gait::perturbed_velocity<W>(d, q, qd, delta);
  CHECK((qd1.head<6>() - qd.head<6>() - delta).norm() < 1e-15);
  for (int k = 0; k < 3; ++k) CHECK((tripodyn::contact_jacobian(d, q, k) * qd1).norm() < 1e-12);
}

TEST_CASE("walk: a start 5 % off the step's velocity, in six directions, returns to the orbit", "[gait][walk]") {
  Vec q, qd;
  lift(s_star(), q, qd);
  std::array<double, 6> peak{};  // the largest |rate| of each platform coordinate over one step of the orbit
  gait::walk<W>(
      q, qd, 1, gait::WalkOptions<W>{}, [](const auto&) {},
      [&](const gait::WalkSample<W>& s) {
        for (int i = 0; i < 6; ++i) peak[static_cast<std::size_t>(i)] = std::max(peak[static_cast<std::size_t>(i)], std::abs(s.qd(i)));
        return true;
      },
      [](int, const auto&) {});
  tripodyn::Data<W> data;
  // DP at s* by central differences of the return map (the relabelled step; the walk runs in the robot's frame)
  const auto J = tripodyn::central_difference_jacobian(gait::gait_map<W>(gait::gait_parameters()), Eigen::VectorXd(s_star()), 1e-5);
  REQUIRE(J);
  for (int dir = 0; dir < 6; ++dir) {
    for (double sign : {1.0, -1.0}) {
      Eigen::Matrix<double, 6, 1> delta = Eigen::Matrix<double, 6, 1>::Zero();
      delta(dir) = sign * 0.05 * peak[static_cast<std::size_t>(dir)];
      const Vec qd1 = gait::perturbed_velocity<W>(data, q, qd, delta);
      const Eigen::VectorXd e0 = gait::section_chart<W>(q, qd1) - s_star();
      const Deviations d = walk_deviations(q, qd1, 4);
      const double e1 = (*J * e0).norm(), e3 = (*J * (*J * (*J * e0))).norm();
      INFO("direction " << dir << ", sign " << sign << ": deviation " << d.dev[0] << " -> " << d.dev[1] << " -> "
                        << d.dev[3] << "; linearised " << e1 << " -> " << e3);
      REQUIRE(d.result.walked());
      CHECK(d.dev[0] > 1e-4);
      CHECK(d.dev[0] == Approx(e0.norm()).epsilon(1e-12));
      // a rate perturbation keeps the feet: the hold before the kick forgets most of it (test_hybrid_gait: as
      // its slowest closed-loop mode decays), and what is left returns with the feet's multipliers
      CHECK(d.dev[1] < 0.5 * d.dev[0]);
      CHECK(d.dev[3] < d.dev[1]);
      // as the return map's linearisation says (the 5 % start is in its linear range)
      CHECK(d.dev[1] == Approx(e1).epsilon(0.05));
      CHECK(d.dev[3] == Approx(e3).epsilon(0.1));
    }
  }
}

TEST_CASE("walk: a displaced foot returns to the orbit, faster with the step-to-step correction", "[gait][walk][feedback]") {
  const gait::StepFeedbackDesign design = gait::design_step_feedback<W>(s_star(), gait::gait_parameters());
  REQUIRE(design.ok);
  const double open = std::abs(design.open_loop_multipliers(0));
  CHECK(open == Approx(0.6547).margin(2e-3));  // docs/gait.md
  for (int i = 0; i < design.closed_loop_multipliers.size(); ++i) CHECK(std::abs(design.closed_loop_multipliers(i)) < 1.0);
  // the kick, the landing tilt and the step length move the landing foot in the kick leg's plane alone: they
  // damp the two real multipliers (the third largest falls by 0.1 or more) and leave the largest, the
  // sideways pair, within 0.05 of where it was
  CHECK(std::abs(design.closed_loop_multipliers(2)) < std::abs(design.open_loop_multipliers(2)) - 0.1);
  CHECK(std::abs(std::abs(design.closed_loop_multipliers(0)) - open) < 0.05);
  // the linearisation's B against the return map itself: phi_land 2e-3 rad larger and smaller (the
  // symmetric difference: the map's curvature cancels)
  {
    const gait::FeedbackOffsets dp(0.0, 2e-3, 0.0);
    const gait::GaitStep up = gait::gait_step<W>(s_star(), gait::with_offsets(gait::gait_parameters(), dp));
    const gait::GaitStep down = gait::gait_step<W>(s_star(), gait::with_offsets(gait::gait_parameters(), -dp));
    REQUIRE(up.ok);
    REQUIRE(down.ok);
    const gait::SectionCoordinates predicted = design.linear.B * dp;
    CHECK((0.5 * (up.next - down.next) - predicted).norm() < 0.02 * predicted.norm());
  }
  // foot A moved: leg A's hip yaw 0.02 rad off (the feet's triangle changes, the section's lift re-seats the platform)
  gait::SectionCoordinates s0 = s_star();
  s0(0) += 0.02;
  Vec q, qd;
  lift(s0, q, qd);
  const Deviations o = walk_deviations(q, qd, 15), c = walk_deviations(q, qd, 15, &design.feedback);
  REQUIRE(o.result.walked());
  REQUIRE(c.result.walked());
  // the deviation turns among the legs (multipliers of phase near 2π/3): compared as the largest of three steps
  const auto window = [](const Deviations& d, std::size_t from) { return std::max({d.dev[from], d.dev[from + 1], d.dev[from + 2]}); };
  INFO("largest deviation over steps 0-2, 6-8, 12-14: open loop " << window(o, 0) << ", " << window(o, 6) << ", "
                                                                  << window(o, 12) << "; closed loop " << window(c, 0)
                                                                  << ", " << window(c, 6) << ", " << window(c, 12));
  CHECK(window(o, 12) < 0.01 * window(o, 0));
  CHECK(window(c, 12) < 0.01 * window(c, 0));
  CHECK(window(c, 12) < 0.5 * window(o, 12));
}

TEST_CASE("walk: 30 steps from the stance posture at rest, every sample on its constrained dynamics", "[gait][walk]") {
  tripodyn::Data<W> d;
  double worst_dynamics = 0.0, worst_constraint = 0.0;
  std::size_t samples = 0;
  const auto check = [&](const gait::WalkSample<W>& s) {
    ++samples;
    Vec rhs = s.tau;
    for (int k : s.mode) {
      const auto J = tripodyn::contact_jacobian(d, s.q, k);
      rhs += J.transpose() * s.force[static_cast<std::size_t>(k)];
      worst_constraint = std::max(worst_constraint, (J * s.qdd + tripodyn::contact_jdot_qd(d, s.q, s.qd, k)).norm());
    }
    const Vec lhs = tripodyn::mass_matrix(d, s.q) * s.qdd + tripodyn::coriolis_times_velocity(d, s.q, s.qd) +
                    tripodyn::gravity(d, s.q);
    worst_dynamics = std::max(worst_dynamics, (lhs - rhs).norm());
    for (int k = 0; k < 3; ++k)
      if (!s.mode.contains(k)) worst_dynamics = std::max(worst_dynamics, s.force[static_cast<std::size_t>(k)].norm());
    return true;
  };
  const auto r = gait::walk<W>(gait::posture<W>(W::Params{}), Vec::Zero(), 30, gait::WalkOptions<W>{},
                               [](const auto&) {}, check, [](int, const auto&) {});
  INFO(r.reason);
  REQUIRE(r.walked());
  CHECK(r.steps_walked == 30);
  CHECK(r.q(2) > 0.55);
  CHECK(samples > 30 * 80);
  INFO("worst residuals " << worst_dynamics << ", " << worst_constraint);
  CHECK(worst_dynamics < 1e-8);
  CHECK(worst_constraint < 1e-8);
}

TEST_CASE("walk: each touchdown, in the robot's coordinates, balances momentum with its impulses", "[gait][walk]") {
  tripodyn::Data<W> d;
  int touchdowns = 0;
  double worst_momentum = 0.0, worst_energy = 0.0;
  std::vector<int> kick, landed;
  const auto on_event = [&](int, const tripodyn::HybridEvent<W>& e) {
    if (e.kind != tripodyn::EventKind::touchdown) return;
    ++touchdowns;
    landed.push_back(e.foot);
    const auto D = tripodyn::mass_matrix(d, e.q);
    Vec impulse_torques = Vec::Zero();
    for (int k = 0; k < 3; ++k)
      impulse_torques += tripodyn::contact_jacobian(d, e.q, k).transpose() * e.impulse[static_cast<std::size_t>(k)];
    const Vec jump = D * (e.qd_after - e.qd_before);
    worst_momentum = std::max(worst_momentum, (jump - impulse_torques).norm() / jump.norm());
    worst_energy = std::max({worst_energy, std::abs(e.kinetic_energy_before - 0.5 * e.qd_before.dot(D * e.qd_before)),
                             std::abs(e.kinetic_energy_after - 0.5 * e.qd_after.dot(D * e.qd_after))});
  };
  Vec q, qd;
  lift(s_star(), q, qd);
  const auto r = gait::walk<W>(
      q, qd, 4, gait::WalkOptions<W>{}, [&](const gait::WalkStepStart<W>& st) { kick.push_back(st.kick_foot); },
      [](const auto&) { return true; }, on_event);
  REQUIRE(r.walked());
  REQUIRE(touchdowns == 4);
  CHECK(landed == kick);
  INFO("worst momentum residual " << worst_momentum << ", energy " << worst_energy);
  CHECK(worst_momentum < 1e-9);
  CHECK(worst_energy < 1e-12);
}

}  // namespace test_gait_walk
