// examples/controller, tested:
//
//  * the swing path meets the thesis' conditions (eq. 3.89-3.92) and its v,
//    a are the derivatives of p;
//  * the controller's reference (IK, J^-1 v, J^-1 (a - Jdot qd)) puts the
//    generated foot on the path, and its qd, qdd are the time derivatives
//    of its q (central differences);
//  * closed loop at 1 kHz against the runtime's simulator: with the plant's
//    masses exactly the model's, the foot stays on the path up to the
//    zero-order hold; with every mass 10 % heavier (D, C qd, g all scale by
//    1.1, the inertias being m-proportional), computed torque leaves the
//    error e = q_d - q the linear system
//        1.1 e'' + Kd e' + Kp e = 0.1 D^-1(q_d) tau_d(t),   tau_d = ID(q_d, qd_d, qdd_d),
//    integrated here on its own: the simulated error must follow it, and
//    the foot error stays below the bound the example states (1 mm);
//  * the control step allocates nothing (global operator new is counted);
//  * tripod15's gravity compensation on three pinned feet: the
//    constrained dynamics with those torques gives q̈ = 0 and the same foot
//    forces (unique: J_c has full rank), whose vertical parts carry the weight.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "allocation_counter.hpp"
#include "dense_linear_algebra.hpp"
#include "swing_simulation.hpp"
#include "tripod_gravity_compensation.hpp"
#include "tripodyn/constrained_dynamics.hpp"

// Every allocation of this executable is counted (the control loop must make none).

using namespace tripodyn;
using namespace tripodyn::examples;
using Leg = models::leg3;
using Vec3 = Vector<Leg>;

TEST_CASE("the swing path leaves and returns to the ground vertically (eq. 3.89-3.92)", "[controller][path]") {
  const SwingTrajectory path = example_path();
  const double ground = path.p0.z();
  CHECK((path.at(0).p - path.p0).norm() < 1e-15);
  CHECK((path.at(path.duration).p - path.p1).norm() < 1e-15);  // (3.91)
  for (int k = 1; k < 100; ++k) CHECK(path.at(path.duration * k / 100).p.z() > ground);  // (3.90)
  for (const double t : {0.0, path.duration}) {  // (3.92): the velocity at both ends is along z
    const auto s = path.at(t);
    CHECK(s.v.head<2>().norm() < 1e-15);
    CHECK(std::abs(s.v.z()) > 0.1);
  }
  const double h = 1e-6;
  for (int k = 1; k < 20; ++k) {
    const double t = path.duration * k / 20;
    const auto s = path.at(t), before = path.at(t - h), after = path.at(t + h);
    CHECK(((after.p - before.p) / (2 * h) - s.v).norm() < 1e-7);
    CHECK(((after.v - before.v) / (2 * h) - s.a).norm() < 1e-5);
  }
}

TEST_CASE("the controller's reference: the generated foot on the path, qd and qdd the derivatives of q", "[controller][reference]") {
  const Leg::Params model;
  SwingLegController controller(model);
  const SwingTrajectory path = example_path();
  Data<Leg> fk(model);
  const double h = 1e-5;
  for (int k = 1; k < 25; ++k) {
    const double t = path.duration * k / 25;
    const auto r = controller.reference(path.at(t));
    REQUIRE(r.reachable);
    CHECK(r.q[2] > 0);  // knee up
    compute_trig(fk, r.q);
    Vector3 foot;
    Leg::contact_foot_position(fk.trig, r.q.data(), fk.constants(), foot.data());
    CHECK((foot - path.at(t).p).norm() < 1e-12);
    const Vec3 q_before = controller.reference(path.at(t - h)).q, q_after = controller.reference(path.at(t + h)).q;
    const Vec3 qd_before = controller.reference(path.at(t - h)).qd, qd_after = controller.reference(path.at(t + h)).qd;
    CHECK(((q_after - q_before) / (2 * h) - r.qd).cwiseAbs().maxCoeff() < 1e-6);
    CHECK(((qd_after - qd_before) / (2 * h) - r.qdd).cwiseAbs().maxCoeff() < 1e-4);
  }
  // out of reach: not reachable, the last reference kept
  const Vec3 last = controller.reference(path.at(0.1)).q;
  SwingTrajectory::Sample far{Vector3(2.0, 0, 0), Vector3::Zero(), Vector3::Zero()};
  const auto r = controller.reference(far);
  CHECK_FALSE(r.reachable);
  CHECK(r.q == last);
}

namespace {

/// The error of computed torque with every plant mass `scale` times the
/// model's, by the linear theory (file comment), RK4 at `dt` from e = ė = 0;
/// sampled every `period`.
std::vector<Vec3> predicted_joint_error(const Leg::Params& model, const SwingTrajectory& path, double scale, double period) {
  SwingLegController reference(model);  // its own: only the reference is used
  Data<Leg> d(model);
  const double kp = reference.kp(), kd = reference.kd();
  auto forcing = [&](double t) -> Vec3 {  // (scale - 1) D^-1 tau_d
    const auto r = reference.reference(path.at(t));
    compute_mass_matrix(d, r.q);
    Vec3 tau;
    Leg::inverse_dynamics(d.trig, r.q.data(), r.qd.data(), r.qdd.data(), d.constants(), tau.data());
    return (scale - 1) * testing::ldlt_solve(d.D, tau);
  };
  auto rate = [&](double t, const Vec3& e, const Vec3& de, Vec3& dde) { dde = (forcing(t) - kd * de - kp * e) / scale; };
  std::vector<Vec3> out;
  Vec3 e = Vec3::Zero(), de = Vec3::Zero();
  const int substeps = 20;
  const double dt = period / substeps;
  const int n = static_cast<int>(path.duration / period + 0.5);
  for (int k = 0; k < n; ++k) {
    out.push_back(e);
    for (int s = 0; s < substeps; ++s) {
      const double t = k * period + s * dt;
      Vec3 a1, a2, a3, a4;
      rate(t, e, de, a1);
      rate(t + dt / 2, e + dt / 2 * de, de + dt / 2 * a1, a2);
      rate(t + dt / 2, e + dt / 2 * (de + dt / 2 * a1), de + dt / 2 * a2, a3);
      rate(t + dt, e + dt * (de + dt / 2 * a2), de + dt * a3, a4);
      e += dt * de + dt * dt / 6 * (a1 + a2 + a3);
      de += dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    }
  }
  return out;
}

double max_norm(const std::vector<Vec3>& v) {
  double m = 0;
  for (const auto& x : v) m = std::max(m, x.cwiseAbs().maxCoeff());
  return m;
}

}  // namespace

TEST_CASE("computed-torque swing at 1 kHz against the simulator: the linear theory of the error, and its bound", "[controller][swing]") {
  const Leg::Params model;
  const SwingTrajectory path = example_path();
  SwingLegController controller(model);
  const SwingRun exact = run_swing(controller, model, path, 1e-3, true);
  const SwingRun heavy = run_swing(controller, heavier_by_ten_percent(model), path, 1e-3, true);
  REQUIRE(exact.ok);
  REQUIRE(heavy.ok);
  CHECK(heavy.steps == 500);
  INFO("max foot error: exact model " << exact.max_foot_error << " m, masses 10 % heavier " << heavy.max_foot_error << " m");

  const std::vector<Vec3> predicted = predicted_joint_error(model, path, 1.1, 1e-3);
  REQUIRE(predicted.size() == heavy.joint_error.size());
  double deviation = 0;
  for (std::size_t k = 0; k < predicted.size(); ++k)
    deviation = std::max(deviation, (heavy.joint_error[k] - predicted[k]).cwiseAbs().maxCoeff());
  const double size = max_norm(predicted);
  INFO("joint error: predicted max " << size << " rad, simulated max " << max_norm(heavy.joint_error) << " rad, largest difference "
                                      << deviation << " rad; exact-model max " << max_norm(exact.joint_error) << " rad");
  CHECK(size > 1e-4);                // the model error is felt ...
  CHECK(deviation < 0.05 * size);    // ... as the theory says (the 1 ms hold and O(e^2) terms aside)
  CHECK(max_norm(exact.joint_error) < 0.05 * size);  // with the exact model only the hold is left
  CHECK(heavy.max_foot_error < 1e-3);  // the bound the example states
}

TEST_CASE("the control step allocates nothing", "[controller][noalloc]") {
  const Leg::Params model;
  SwingLegController controller(model);
  const SwingTrajectory path = example_path();
  const auto start = controller.reference(path.at(0));
  const Vec3 q = start.q, qd = start.qd;
  Vec3 sum = Vec3::Zero();
  const long before = tripodyn::testing::allocation_count();
  for (int k = 0; k < 1000; ++k) sum += controller.torque(q, qd, path.at(k * path.duration / 1000));
  const long during = tripodyn::testing::allocation_count() - before;
  CHECK(during == 0);
  CHECK(sum.allFinite());
  // the counter counts: one std::vector allocates once
  const long probe = tripodyn::testing::allocation_count();
  std::vector<double> v(16);
  CHECK(tripodyn::testing::allocation_count() - probe == 1);
}

TEST_CASE("tripod15 gravity compensation on three pinned feet = constrained dynamics at rest", "[controller][tripod15]") {
  bool reachable = false;
  const TripodVector q = example_stance(reachable);
  REQUIRE(reachable);
  Data<Tripod> data;
  // the feet are where the stance put them: on the ground, 0.45 m from the centre
  for (int k = 0; k < 3; ++k) {
    Vector3 p;
    compute_trig(data, q);
    Tripod::contact_position(k, data.trig, q.data(), data.constants(), p.data());
    CHECK(std::abs(p.z()) < 1e-12);
    CHECK(std::hypot(p.x(), p.y()) == Approx(0.45).epsilon(1e-12));
  }
  const GravityCompensation gc = gravity_compensation(data, q);
  CHECK(gc.residual < 1e-10);
  CHECK(gc.tau.head<6>().isZero(0.0));  // the platform is not actuated
  const TripodVector qd = TripodVector::Zero();
  const auto S = ContactSet<Tripod>::all();
  const auto res = constrained_dynamics<Tripod>(data, q, qd, gc.tau, S);
  REQUIRE(res.ok());
  CHECK(data.qdd.cwiseAbs().maxCoeff() < 1e-9);
  // the feet carry the weight: M + 3 (m1 + m2 + m3) = 1 + 3 * 1.1 kg
  double vertical = 0;
  for (int k = 0; k < 3; ++k) vertical += data.force(k).z();
  CHECK(vertical == Approx(9.81 * (1.0 + 3 * 1.1)).epsilon(1e-10));
  // J_c has full rank: the forces that keep the feet still are unique, the compensation's
  for (int k = 0; k < 3; ++k) CHECK((data.force(k) - gc.lambda.segment<3>(3 * k)).norm() < 1e-9);
  // without the compensation it falls
  REQUIRE(constrained_dynamics<Tripod>(data, q, qd, TripodVector::Zero(), S).ok());
  CHECK(data.qdd.cwiseAbs().maxCoeff() > 1e-2);
}
