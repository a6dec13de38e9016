// The hybrid simulator on tripod15: a flat drop (free fall, closed form),
// the impact's momentum balance and energy, the constrained equations along
// a run, a lift-off where λ_z crosses 0, a collapse stopped as a fall.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "closed_form_pendulum2.hpp"
#include "dense_linear_algebra.hpp"
#include "tripod15_scenes.hpp"

namespace test_hybrid_tripod15 {

using namespace tripodyn;
using namespace tripodyn::testing;

namespace {
const Mode<T15> all_feet = Mode<T15>::all();

/// The equations of motion from the emitted functions, apart from the runtime's solve.
struct Equations {
  Matrix<T15> D;
  Vector<T15> h;
  StackedJacobian<T15> J;
  StackedVector<T15> Jdot_qd;
  Equations(const Vector<T15>& q, const Vector<T15>& qd, Mode<T15> S) {
    const T15::Constants k = T15::constants({});
    T15::Trig t;
    T15::trig(q.data(), t);
    T15::mass_matrix(t, q.data(), k, D.data());
    T15::nonlinear_effects(t, q.data(), qd.data(), k, h.data());
    J.resize(3 * S.size(), T15::nq);
    Jdot_qd.resize(3 * S.size());
    int i = 0;
    for (int c : S) {
      ContactJacobian<T15> Jc;
      T15::contact_jacobian(c, t, q.data(), k, Jc.data());
      J.middleRows<3>(3 * i) = Jc;
      T15::contact_jdot_qd(c, t, q.data(), qd.data(), k, Jdot_qd.data() + 3 * i);
      ++i;
    }
  }
};

double foot_height(const Vector<T15>& q, int c) {
  T15::Trig t;
  T15::trig(q.data(), t);
  double p[3];
  T15::contact_position(c, t, q.data(), T15::constants({}), p);
  return p[2];
}
}  // namespace

TEST_CASE("tripod15 dropped flat lands on all three feet at sqrt(2 h / g)", "[hybrid][tripod15]") {
  Data<T15> data;
  const double h = 0.05;
  const Vector<T15> q0 = tripod15_posture(tripod15_foot_depth + h);
  for (int c = 0; c < 3; ++c) REQUIRE(foot_height(q0, c) == Approx(h).epsilon(1e-12));
  const double t_land = std::sqrt(2 * h / tripod15_g);
  const HybridResult<T15> r =
      simulate_hybrid(data, q0, Vector<T15>::Zero(), Mode<T15>{}, HoldPosture{}, 0.0, t_land + 0.01);
  REQUIRE(r.ok());
  REQUIRE(!r.events.empty());
  const auto& e = r.events[0];
  CHECK(e.kind == EventKind::touchdown);
  CHECK(std::abs(e.t - t_land) < 1e-9);
  CHECK(e.before.empty());
  CHECK(e.after == all_feet);
  CHECK(e.impulse_set == all_feet);
  for (int c = 0; c < 3; ++c) CHECK(std::abs(foot_height(e.q, c)) < 1e-9);
  CHECK(e.qd_before(2) == Approx(-tripod15_g * t_land).epsilon(1e-9));  // v = g t, straight down
}

TEST_CASE("tripod15's impact: D (q̇⁺ − q̇⁻) = J_Sᵀ Λ, J_S q̇⁺ = −e J_S q̇⁻, K not increasing", "[hybrid][tripod15]") {
  for (const double e : {0.0, 0.5, 1.0}) {
    for (const double pitch : {0.0, 0.15}) {
      INFO("e = " << e << ", pitch = " << pitch);
      Data<T15> data;
      Vector<T15> q0 = tripod15_posture(tripod15_foot_depth + 0.1);
      q0(4) = pitch;  // tilted: one foot lands first
      q0(2) += 0.2;
      HybridOptions<T15> opt;
      opt.restitution = e;
      const HybridResult<T15> r =
          simulate_hybrid(data, q0, Vector<T15>::Zero(), Mode<T15>{}, HoldPosture{}, 0.0, 0.5, NoHybridObserver{}, opt);
      REQUIRE(!r.events.empty());
      const auto& ev = r.events[0];
      REQUIRE(ev.kind == EventKind::touchdown);
      REQUIRE(!ev.impulse_set.empty());
      CHECK(ev.impulse_set.size() == (pitch == 0.0 ? 3 : 1));
      const Equations eq(ev.q, ev.qd_before, ev.impulse_set);
      const Vector<T15> dp = eq.D * (ev.qd_after - ev.qd_before);
      // Λ from the momentum jump alone (least squares on J_Sᵀ Λ = D Δq̇), and the logged one
      const StackedVector<T15> Lambda = ldlt_solve(eq.J * eq.J.transpose(), eq.J * dp);
      CHECK((dp - eq.J.transpose() * Lambda).norm() < 1e-9 * (1 + dp.norm()));
      for (int c : ev.impulse_set)
        CHECK((ev.impulse[static_cast<std::size_t>(c)] - Lambda.segment<3>(3 * ev.impulse_set.rank(c))).norm() < 1e-9);
      const StackedVector<T15> v_minus = eq.J * ev.qd_before, v_plus = eq.J * ev.qd_after;
      for (int i = 0; i < ev.impulse_set.size(); ++i) {
        CHECK(std::abs(v_plus(3 * i)) < 1e-10);
        CHECK(std::abs(v_plus(3 * i + 1)) < 1e-10);
        CHECK(std::abs(v_plus(3 * i + 2) + e * v_minus(3 * i + 2)) < 1e-10);
        CHECK(Lambda(3 * i + 2) > 0.0);
      }
      const double K_minus = 0.5 * ev.qd_before.dot(eq.D * ev.qd_before);
      const double K_plus = 0.5 * ev.qd_after.dot(eq.D * ev.qd_after);
      CHECK(ev.kinetic_energy_before == Approx(K_minus).epsilon(1e-12));
      CHECK(ev.kinetic_energy_after == Approx(K_plus).epsilon(1e-12).margin(1e-14));
      CHECK(K_plus <= K_minus * (1 + 1e-12));
      if (e == 1.0 && pitch == 0.0) CHECK(K_plus == Approx(K_minus).epsilon(1e-9));  // normal approach: conserved
    }
  }
}

TEST_CASE("tripod15 landing and standing: the constrained equations hold along the run", "[hybrid][tripod15]") {
  Data<T15> data, check;
  const HoldPosture hold;
  double worst_dynamics = 0.0, worst_constraint = 0.0, worst_drift = 0.0;
  int stance_samples = 0;
  Vector3 feet0[3];
  bool have_feet = false;
  const auto observe = [&](double t, const Vector<T15>& q, const Vector<T15>& qd, Mode<T15> S) {
    if (S.empty()) return;
    const Vector<T15> tau = hold(t, q, qd, S);
    REQUIRE(constrained_dynamics(check, q, qd, tau, S).ok());
    const Equations eq(q, qd, S);
    const Vector<T15> r1 = eq.D * check.qdd + eq.h - tau - eq.J.transpose() * check.lambda;
    const StackedVector<T15> r2 = eq.J * check.qdd + eq.Jdot_qd;
    worst_dynamics = std::fmax(worst_dynamics, r1.cwiseAbs().maxCoeff());
    worst_constraint = std::fmax(worst_constraint, r2.cwiseAbs().maxCoeff());
    for (int c = 0; c < 3; ++c) {
      const Vector3 p = contact_position(check, q, c);
      if (!have_feet) feet0[c] = p;
      worst_drift = std::fmax(worst_drift, (p - feet0[c]).norm());
    }
    have_feet = true;
    ++stance_samples;
  };
  HybridOptions<T15> opt;
  opt.dt = 2e-3;
  const Vector<T15> q0 = tripod15_posture(tripod15_foot_depth + 0.02);
  const HybridResult<T15> r = simulate_hybrid(data, q0, Vector<T15>::Zero(), Mode<T15>{}, hold, 0.0, 0.5, observe, opt);
  INFO(r.what());
  REQUIRE(r.ok());
  CHECK(r.mode == all_feet);
  CHECK(stance_samples > 200);
  CHECK(worst_dynamics < 1e-8);
  CHECK(worst_constraint < 1e-8);
  CHECK(worst_drift < 1e-7);  // the pinned feet stay where they landed
}

TEST_CASE("tripod15 lifts foot C off where its normal force crosses 0", "[hybrid][tripod15]") {
  // the posture held, then leg C's hip pitch retracted at 20 rad/s from t = 0.2 s: the platform's C side
  // drops faster than it can follow, and foot C is unloaded
  struct PullFootC {
    HoldPosture hold;
    Vector<T15> operator()(double t, const Vector<T15>& q, const Vector<T15>& qd, Mode<T15> S) const {
      HoldPosture h = hold;
      if (t > 0.2) h.q_ref(13) -= 20.0 * (t - 0.2);
      return h(t, q, qd, S);
    }
  } pull;
  Data<T15> data;
  const HybridResult<T15> r = simulate_hybrid(data, tripod15_posture(tripod15_foot_depth), Vector<T15>::Zero(),
                                              all_feet, pull, 0.0, 1.0);
  INFO(r.what());
  REQUIRE(!r.events.empty());
  const auto& e = r.events[0];
  CHECK(e.kind == EventKind::lift_off);
  CHECK(e.foot == 2);
  CHECK(e.before == all_feet);
  CHECK(e.after == Mode<T15>::of({0, 1}));
  CHECK(e.t > 0.2);
  Data<T15> check;
  REQUIRE(constrained_dynamics(check, e.q, e.qd_before, pull(e.t, e.q, e.qd_before, all_feet), all_feet).ok());
  CHECK(std::abs(check.force(2).z()) < 1e-8);
  CHECK(check.force(0).z() > 1.0);  // A and B still carry the robot
  CHECK(check.force(1).z() > 1.0);
}

TEST_CASE("tripod15 without torques collapses: stopped as a fall below the platform height", "[hybrid][tripod15]") {
  Data<T15> data;
  HybridOptions<T15> opt;
  opt.height_coordinate = 2;
  opt.min_height = 0.4;
  const HybridResult<T15> r = simulate_hybrid(data, tripod15_posture(tripod15_foot_depth), Vector<T15>::Zero(),
                                              all_feet, ZeroTorque<T15>{}, 0.0, 5.0, NoHybridObserver{}, opt);
  INFO(r.what());
  CHECK(r.status == Status::fall);
  CHECK(r.q(2) == Approx(0.4).margin(1e-9));
  REQUIRE(!r.events.empty());
  CHECK(r.events.back().kind == EventKind::fall);
  CHECK(std::string(r.what()).find("fall") != std::string::npos);
}

TEST_CASE("a singular state stops the hybrid run with its reason", "[hybrid]") {
  // pendulum2's rod (tests/support) pointing up, its tip in flight, shrinking: D = diag(m, m d²) is singular
  // at d = 0 (d = 0.5 − 5 t − g t² / 2), where the tip would also touch the ground
  using P = tripodyn::testing::closed_form_pendulum2;
  Data<P> data;
  const HybridResult<P> r = simulate_hybrid(data, Vector<P>(0.5, 0.0), Vector<P>(-5.0, 0.0), Mode<P>{},
                                            ZeroTorque<P>{}, 0.0, 1.0);
  INFO(r.what());
  CHECK(r.status == Status::singular_mass_matrix);
  CHECK(r.index == 1);  // φ1's pivot, m d²
  // where the pivot ratio D_11 / D_11(t0) = (d / d0)² reaches 1e-8 (relative_pivot_tolerance): d = 1e-4 d0
  const double t_singular = (-5.0 + std::sqrt(25.0 + 2 * 9.81 * (0.5 - 0.5e-4))) / 9.81;
  CHECK(std::abs(r.t - t_singular) < 1e-9);
  REQUIRE(r.events.size() == 1);
  CHECK(r.events[0].kind == EventKind::singular);
  CHECK(std::string(r.what()).find("singular") != std::string::npos);
}

TEST_CASE("tripod15 without torques: K + P is constant on each flow, and drops by the impact's loss", "[hybrid][tripod15]") {
  // the feet pinned do no work, so the passive flows conserve K + P; the impact (e = 0) takes K⁻ − K⁺
  Data<T15> data, check;
  const double h = 0.05;
  HybridOptions<T15> opt;
  opt.dt = 2e-3;
  opt.height_coordinate = 2;
  opt.min_height = 0.45;  // the legs fold: stop before they are folded through
  struct Sample {
    double t, E;
    int feet;
  };
  std::vector<Sample> samples;
  const auto observe = [&](double t, const Vector<T15>& q, const Vector<T15>& qd, Mode<T15> S) {
    samples.push_back({t, mechanical_energy(check, q, qd), S.size()});
  };
  const HybridResult<T15> r = simulate_hybrid(data, tripod15_posture(tripod15_foot_depth + h), Vector<T15>::Zero(),
                                              Mode<T15>{}, ZeroTorque<T15>{}, 0.0, 1.0, observe, opt);
  INFO(r.what());
  CHECK(r.status == Status::fall);
  REQUIRE(r.events.size() == 2);
  const auto& land = r.events[0];
  REQUIRE(land.kind == EventKind::touchdown);
  double E_flight = 0.0, E_stance = 0.0;
  int flight = 0, stance = 0;
  double worst = 0.0;
  for (const Sample& s : samples) {
    double& E0 = s.feet == 0 ? E_flight : E_stance;
    int& n = s.feet == 0 ? flight : stance;
    if (n++ == 0) E0 = s.E;
    worst = std::fmax(worst, std::abs(s.E - E0));
  }
  CHECK(flight > 20);
  CHECK(stance > 20);
  CHECK(worst < 1e-8);  // J, on a total of about 27 J
  CHECK(E_stance - E_flight == Approx(land.kinetic_energy_after - land.kinetic_energy_before).epsilon(1e-7));
  CHECK(land.kinetic_energy_after < land.kinetic_energy_before);
}

}  // namespace test_hybrid_tripod15
