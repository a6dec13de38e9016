// One kick-and-swing step of tripod15 (tripodyn/gait/kick_and_swing_step.hpp): the events
// are the lift-off of foot C and its touchdown, in that order; the tilt is
// passive (no torque on the platform's coordinates), the swing foot clears
// the ground, lands where the virtual constraint puts it (H(φ_land) = 0 of
// the constraint's design), and the run ends with all
// three feet pushing.
#include <catch2/catch.hpp>

#include <cmath>

#include "tripod15_gait.hpp"
#include "tripodyn/tripodyn.hpp"

namespace test_hybrid_kick_and_swing {

namespace {
using M = tripodyn::models::tripod15;
using Vec = tripodyn::Vector<M>;
using Mode = tripodyn::Mode<M>;
using tripodyn::gait::pitch;
}  // namespace

TEST_CASE("one kick-and-swing step of tripod15: lift-off, swing, touchdown, three feet down", "[hybrid][step]") {
  tripodyn::gait::StepController<M> control;
  tripodyn::Data<M> data, check;
  double clearance = 0.0, base_torque = 0.0;
  const auto observe = [&](double t, const Vec& q, const Vec& qd, Mode mode) {
    base_torque = std::fmax(base_torque, control(t, q, qd, mode).head<6>().cwiseAbs().maxCoeff());
    if (mode == Mode::of({0, 1})) clearance = std::fmax(clearance, tripodyn::contact_position(check, q, 2).z());
  };
  tripodyn::HybridOptions<M> opt;
  opt.dt = 2e-3;
  const auto r = tripodyn::simulate_hybrid(data, tripodyn::gait::posture<M>({}), Vec::Zero(), Mode::all(), control, 0.0, 0.6, observe, opt);
  INFO(r.what());
  REQUIRE(r.ok());
  REQUIRE(r.events.size() == 2);
  const auto& lift = r.events[0];
  const auto& land = r.events[1];
  CHECK(lift.kind == tripodyn::EventKind::lift_off);
  CHECK(lift.foot == 2);
  CHECK(lift.before == Mode::all());
  CHECK(lift.after == Mode::of({0, 1}));
  CHECK(land.kind == tripodyn::EventKind::touchdown);
  CHECK(land.foot == 2);
  CHECK(land.before == Mode::of({0, 1}));
  CHECK(land.after == Mode::all());
  CHECK(land.table_3_8_row == 1);  // two-leg stance, three-leg when colliding, three-leg stance
  CHECK(land.kinetic_energy_after < land.kinetic_energy_before);
  CHECK(land.t > lift.t + 0.05);
  CHECK(base_torque == 0.0);  // the tilt (and the whole platform) is passive
  CHECK(clearance > 0.01);    // the swing foot cleared the ground by more than a centimetre
  CHECK(std::abs(control.foot_c_from_line(land.q) - control.x_land()) < 1e-3);
  CHECK(std::abs(control.x_land() - control.x_stand() - control.parameters().step) < 1e-12);
  // three feet down and pushing at the end, the platform level again
  CHECK(r.mode == Mode::all());
  REQUIRE(tripodyn::constrained_dynamics(check, r.q, r.qd, control(r.t, r.q, r.qd, r.mode), r.mode).ok());
  for (int k = 0; k < 3; ++k) CHECK(check.force(k).z() > 1.0);
  CHECK(std::abs(r.q(pitch)) < 1e-3);
}

TEST_CASE("the controller's own dynamics (torques_and_dynamics) are the constrained dynamics under its torques",
          "[hybrid][step]") {
  // The swing's computed torque solves the dynamics at τ with leg C unforced and takes q̈, λ as affine in
  // leg C's torques; the flow takes those. They must be a second, independent solve at the final τ.
  tripodyn::gait::StepController<M> control;
  tripodyn::Data<M> data, own, direct;
  int swing_samples = 0, stance_samples = 0;
  double worst_qdd = 0.0, worst_lambda = 0.0;
  const auto observe = [&](double t, const Vec& q, const Vec& qd, Mode mode) {
    Vec tau;
    const auto r = control.torques_and_dynamics(own, t, q, qd, mode, tripodyn::ConstraintOptions{}, tau);
    const Vec tau_direct = control(t, q, qd, mode);
    REQUIRE(r.ok());
    REQUIRE(tripodyn::constrained_dynamics(direct, q, qd, tau_direct, mode).ok());
    CHECK((tau.array() == tau_direct.array()).all());
    worst_qdd = std::fmax(worst_qdd, (own.qdd - direct.qdd).norm() / (1.0 + direct.qdd.norm()));
    worst_lambda = std::fmax(worst_lambda, (own.lambda - direct.lambda).norm() / (1.0 + direct.lambda.norm()));
    if (mode == Mode::of({0, 1})) {
      ++swing_samples;
    } else {
      ++stance_samples;
      CHECK((own.qdd.array() == direct.qdd.array()).all());  // no computed torque: the same solve
    }
  };
  tripodyn::HybridOptions<M> opt;
  opt.dt = 5e-3;
  const auto r = tripodyn::simulate_hybrid(data, tripodyn::gait::posture<M>({}), Vec::Zero(), Mode::all(), control, 0.0, 0.6, observe, opt);
  REQUIRE(r.ok());
  CHECK(swing_samples > 10);
  CHECK(stance_samples > 10);
  CHECK(worst_qdd <= 1e-10);
  CHECK(worst_lambda <= 1e-10);
}

}  // namespace test_hybrid_kick_and_swing
