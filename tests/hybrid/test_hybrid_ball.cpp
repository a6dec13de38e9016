// The hybrid simulator on a ball (ball.hpp), whose hybrid motion is closed
// form: free fall, impacts with restitution, the contact force λ = m g e₃ − τ
// of a ball held on the ground, so every event time has an exact value.
#include <catch2/catch.hpp>

#include <cmath>
#include <utility>
#include <string>
#include <tuple>
#include <vector>

#include "ball.hpp"
#include "tripodyn/tripodyn.hpp"

namespace test_hybrid_ball {

using namespace tripodyn;
using B = tripodyn::testing::ball;

namespace {
constexpr double g = 9.81, m = 2.0;  // ball.hpp's defaults
const Mode<B> on_ground = Mode<B>::of({0});

Vector<B> at_height(double z) { return Vector<B>(0.0, 0.0, z); }
}  // namespace

TEST_CASE("a dropped ball lands at sqrt(2 h / g) and stays with e = 0", "[hybrid]") {
  Data<B> data;
  const double h = 0.3;
  const HybridResult<B> r =
      simulate_hybrid(data, at_height(h), Vector<B>::Zero(), Mode<B>{}, ZeroTorque<B>{}, 0.0, 1.0);
  REQUIRE(r.ok());
  REQUIRE(r.events.size() == 1);
  const auto& e = r.events[0];
  CHECK(e.kind == EventKind::touchdown);
  CHECK(e.foot == 0);
  CHECK(std::abs(e.t - std::sqrt(2 * h / g)) < 1e-10);
  CHECK(e.before.empty());
  CHECK(e.after == on_ground);
  CHECK(e.kinetic_energy_before == Approx(m * g * h).epsilon(1e-9));  // ½ m v², v² = 2 g h
  CHECK(std::abs(e.kinetic_energy_after) < 1e-20);
  CHECK(r.mode == on_ground);
  CHECK(std::abs(r.q(2)) < 1e-9);
  CHECK(r.qd.norm() < 1e-12);
}

TEST_CASE("a ball on the ground moving down lands at the start", "[hybrid]") {
  Data<B> data;
  const HybridResult<B> r =
      simulate_hybrid(data, at_height(0.0), Vector<B>(0.3, 0.0, -1.0), Mode<B>{}, ZeroTorque<B>{}, 0.0, 0.1);
  REQUIRE(r.ok());
  REQUIRE(r.events.size() == 1);
  CHECK(r.events[0].kind == EventKind::touchdown);
  CHECK(r.events[0].t == 0.0);
  CHECK(r.events[0].kinetic_energy_before == Approx(0.5 * m * (0.09 + 1.0)));
  CHECK(std::abs(r.events[0].kinetic_energy_after) < 1e-20);  // e = 0 and no slip: the ball stops
  CHECK(r.mode == on_ground);
}

TEST_CASE("a bouncing ball's impact times follow e^k, and the Zeno sequence stops the run", "[hybrid]") {
  Data<B> data;
  const double h = 0.2, e = 0.8;
  HybridOptions<B> opt;
  opt.restitution = e;
  opt.zeno_impacts = 10;
  opt.zeno_window = 0.02;
  const HybridResult<B> r = simulate_hybrid(data, at_height(h), Vector<B>::Zero(), Mode<B>{}, ZeroTorque<B>{}, 0.0,
                                            10.0, NoHybridObserver{}, opt);
  CHECK(r.status == Status::zeno_sequence);
  CHECK(std::string(r.what()).find("Zeno") != std::string::npos);
  // closed form: t_1 = sqrt(2h/g), then flights of 2 v_k / g with v_k = e^k v_0
  const double v0 = std::sqrt(2 * g * h);
  double t = std::sqrt(2 * h / g), v = v0;
  REQUIRE(r.events.size() >= 10);
  for (std::size_t k = 0; k < r.events.size(); ++k) {
    INFO("impact " << k);
    CHECK(r.events[k].kind == EventKind::touchdown);
    CHECK(std::abs(r.events[k].t - t) < 1e-9);
    CHECK(r.events[k].kinetic_energy_after == Approx(e * e * r.events[k].kinetic_energy_before).epsilon(1e-9));
    v *= e;
    t += 2 * v / g;
  }
  // the stop: the last 10 impacts within 0.02 s, the 10 before them not
  const auto n = r.events.size();
  CHECK(r.events[n - 1].t - r.events[n - 10].t <= 0.02);
  CHECK(r.events[n - 2].t - r.events[n - 11].t > 0.02);
  const double t_zeno = std::sqrt(2 * h / g) + 2 * v0 * e / (g * (1 - e));  // the sum of all the flights
  CHECK(r.t < t_zeno);
}

TEST_CASE("a ball pulled up lifts off where its normal force crosses 0", "[hybrid]") {
  Data<B> data;
  const double T = 0.25;  // τ_z = m g t / T: λ_z = m g (1 − t / T) crosses 0 at T
  const auto pull = [T](double t, const Vector<B>&, const Vector<B>&, Mode<B>) {
    return Vector<B>(0.0, 0.0, m * g * t / T);
  };
  const HybridResult<B> r = simulate_hybrid(data, at_height(0.0), Vector<B>::Zero(), on_ground, pull, 0.0, 0.4);
  REQUIRE(r.ok());
  REQUIRE(r.events.size() == 1);
  const auto& e = r.events[0];
  CHECK(e.kind == EventKind::lift_off);
  CHECK(e.before == on_ground);
  CHECK(e.after.empty());
  CHECK(std::abs(e.t - T) < 1e-10);
  // λ_z at the event, from the constrained dynamics there
  Data<B> check;
  REQUIRE(constrained_dynamics(check, e.q, e.qd_before, pull(e.t, e.q, e.qd_before, on_ground), on_ground).ok());
  CHECK(std::abs(check.lambda(2)) < 2e-9);  // crosses −force_tolerance (1e-9 N)
  // after it: z = ∫∫ (t/T − 1) g = g (t − T)³ / (6 T) (the force exceeds the weight)
  const double t1 = 0.4;
  CHECK(r.q(2) == Approx(g * std::pow(t1 - T, 3) / (6 * T)).epsilon(1e-8));
}

TEST_CASE("a foot that barely pulls at the start is kept, and lifts off when its force passes -1e-9 N", "[hybrid]") {
  Data<B> data;
  // λ_z = m g − τ_z = −5e-10 − 1e-3 t: within force_tolerance (1e-9 N) at t = 0, beyond it at t = 5e-7 s
  const auto pull = [](double t, const Vector<B>&, const Vector<B>&, Mode<B>) {
    return Vector<B>(0.0, 0.0, m * g + 5e-10 + 1e-3 * t);
  };
  const HybridResult<B> r = simulate_hybrid(data, at_height(0.0), Vector<B>::Zero(), on_ground, pull, 0.0, 1e-3);
  REQUIRE(r.ok());
  REQUIRE(r.events.size() == 1);
  CHECK(r.events[0].kind == EventKind::lift_off);
  CHECK(std::abs(r.events[0].t - 5e-7) < 1e-10);
}

TEST_CASE("a ball pressed sideways within its friction cone and pulled up at once lifts off, it does not slip",
          "[hybrid]") {
  // τ = (0.1 m g, 0, 0) until T, then (0.1 m g, 0, 2 m g): λ_t / λ_n = 0.1 < μ before T, λ_n = −m g after it.
  // Both the lift-off guard and the slip guard μ λ_n − |λ_t| jump below 0 at T; the foot leaves the ground.
  Data<B> data;
  const double T = 0.125, mu = 0.5;
  const auto press_then_pull = [T](double t, const Vector<B>&, const Vector<B>&, Mode<B>) {
    return Vector<B>(0.1 * m * g, 0.0, t < T ? 0.0 : 2.0 * m * g);
  };
  HybridOptions<B> opt;
  opt.friction = mu;
  const HybridResult<B> r = simulate_hybrid(data, at_height(0.0), Vector<B>::Zero(), on_ground, press_then_pull, 0.0,
                                            0.2, NoHybridObserver{}, opt);
  CHECK(r.ok());
  REQUIRE(r.events.size() == 1);
  CHECK(r.events[0].kind == EventKind::lift_off);
  CHECK(std::abs(r.events[0].t - T) < 1e-10);
}

TEST_CASE("a force switched at known times: the run stops at each (switch_times), exactly and with fewer evaluations",
          "[hybrid]") {
  // In flight from 1 m: τ_z = m g / 2 on [T1, T2), else 0, so z̈ = −g, −g/2, −g: a parabola on each piece, which
  // dopri5 integrates exactly. Stepping across a jump of τ costs rejected steps; stopping at it costs none.
  const double T1 = 0.1, T2 = 0.2, t1 = 0.3;
  const auto lift = [=](double t, const Vector<B>&, const Vector<B>&, Mode<B>) {
    return Vector<B>(0.0, 0.0, t >= T1 && t < T2 ? 0.5 * m * g : 0.0);
  };
  Data<B> data_across, data_stopped;
  HybridOptions<B> opt;
  const HybridResult<B> across =
      simulate_hybrid(data_across, at_height(1.0), Vector<B>::Zero(), Mode<B>{}, lift, 0.0, t1, NoHybridObserver{}, opt);
  opt.switch_times[0] = T1;
  opt.switch_times[1] = T2;
  const HybridResult<B> stopped =
      simulate_hybrid(data_stopped, at_height(1.0), Vector<B>::Zero(), Mode<B>{}, lift, 0.0, t1, NoHybridObserver{}, opt);
  REQUIRE(across.ok());
  REQUIRE(stopped.ok());
  // z(t1) and ż(t1) piece by piece
  double z = 1.0, v = 0.0, t = 0.0;
  for (const auto& [end, a] : {std::pair{T1, -g}, std::pair{T2, -0.5 * g}, std::pair{t1, -g}}) {
    z += v * (end - t) + 0.5 * a * (end - t) * (end - t);
    v += a * (end - t);
    t = end;
  }
  CHECK(std::abs(stopped.q(2) - z) < 1e-12);
  CHECK(std::abs(stopped.qd(2) - v) < 1e-11);
  CHECK(std::abs(across.q(2) - z) < 1e-9);
  CHECK(stopped.rhs_evaluations * 2 < across.rhs_evaluations);
}

TEST_CASE("a normal force that a switch at a known time takes below 0 lifts the foot off at that time", "[hybrid]") {
  // τ = (0.1 m g, 0, −m g) until T (λ_n = 2 m g), then (0.1 m g, 0, 2 m g): λ_n = −m g. With T a switch time the
  // guards are evaluated at T under the new law: the lift-off (not the slip it implies) fires at T itself.
  Data<B> data;
  const double T = 0.125, mu = 0.5, t1 = 0.2;
  const auto press_then_pull = [T](double t, const Vector<B>&, const Vector<B>&, Mode<B>) {
    return Vector<B>(0.1 * m * g, 0.0, t < T ? -m * g : 2.0 * m * g);
  };
  HybridOptions<B> opt;
  opt.friction = mu;
  opt.switch_times[0] = T;
  const HybridResult<B> r = simulate_hybrid(data, at_height(0.0), Vector<B>::Zero(), on_ground, press_then_pull, 0.0,
                                            t1, NoHybridObserver{}, opt);
  CHECK(r.ok());
  REQUIRE(r.events.size() == 1);
  CHECK(r.events[0].kind == EventKind::lift_off);
  CHECK(r.events[0].t == T);
  // after it z̈ = 2 g − g, ẍ = 0.1 g: z = g (t − T)² / 2, x = 0.1 g (t − T)² / 2
  CHECK(r.q(2) == Approx(0.5 * g * (t1 - T) * (t1 - T)).epsilon(1e-10));
  CHECK(r.q(0) == Approx(0.05 * g * (t1 - T) * (t1 - T)).epsilon(1e-10));
}

TEST_CASE("a ball pushed sideways slips at |λ_t| = μ λ_n, and the run stops", "[hybrid]") {
  Data<B> data;
  const double mu = 0.2, k = 10.0;  // τ_x = k t: λ_x = −k t, slips at t = μ m g / k
  const auto push = [k](double t, const Vector<B>&, const Vector<B>&, Mode<B>) { return Vector<B>(k * t, 0.0, 0.0); };
  HybridOptions<B> opt;
  opt.friction = mu;
  const HybridResult<B> r =
      simulate_hybrid(data, at_height(0.0), Vector<B>::Zero(), on_ground, push, 0.0, 1.0, NoHybridObserver{}, opt);
  CHECK(r.status == Status::slip);
  CHECK(r.index == 0);
  REQUIRE(r.events.size() == 1);
  CHECK(r.events[0].kind == EventKind::slip);
  CHECK(std::abs(r.events[0].t - mu * m * g / k) < 1e-10);
  CHECK(std::abs(r.t - mu * m * g / k) < 1e-10);
  CHECK(std::string(to_string(r.status)).find("slip") != std::string::npos);
}

TEST_CASE("a fall: too long in the air, or below the height", "[hybrid]") {
  Data<B> data;
  HybridOptions<B> opt;
  opt.max_flight_time = 0.1;
  HybridResult<B> r = simulate_hybrid(data, at_height(1.0), Vector<B>::Zero(), Mode<B>{}, ZeroTorque<B>{}, 0.0, 1.0,
                                      NoHybridObserver{}, opt);
  CHECK(r.status == Status::fall);
  CHECK(std::abs(r.t - 0.1) < 1e-10);
  CHECK(r.q(2) == Approx(1.0 - g * 0.01 / 2).epsilon(1e-12));
  opt = {};
  opt.height_coordinate = 2;
  opt.min_height = 0.5;
  r = simulate_hybrid(data, at_height(1.0), Vector<B>::Zero(), Mode<B>{}, ZeroTorque<B>{}, 0.0, 1.0,
                      NoHybridObserver{}, opt);
  CHECK(r.status == Status::fall);
  CHECK(std::abs(r.t - std::sqrt(2 * 0.5 / g)) < 1e-10);
  REQUIRE(r.events.size() == 1);
  CHECK(r.events[0].kind == EventKind::fall);
}

TEST_CASE("joint and torque limits stop the run where they are reached", "[hybrid]") {
  Data<B> data;
  HybridOptions<B> opt;
  opt.q_min(2) = 0.8;
  HybridResult<B> r = simulate_hybrid(data, at_height(1.0), Vector<B>::Zero(), Mode<B>{}, ZeroTorque<B>{}, 0.0, 1.0,
                                      NoHybridObserver{}, opt);
  CHECK(r.status == Status::joint_limit);
  CHECK(r.index == 2);
  CHECK(std::abs(r.t - std::sqrt(2 * 0.2 / g)) < 1e-10);
  opt = {};
  opt.tau_max(0) = 3.0;
  const auto ramp = [](double t, const Vector<B>&, const Vector<B>&, Mode<B>) { return Vector<B>(-6.0 * t, 0, 0); };
  r = simulate_hybrid(data, at_height(0.0), Vector<B>::Zero(), on_ground, ramp, 0.0, 1.0, NoHybridObserver{}, opt);
  CHECK(r.status == Status::torque_limit);
  CHECK(r.index == 0);
  CHECK(std::abs(r.t - 0.5) < 1e-10);
}

TEST_CASE("the observer sees the samples at t0 + k dt with their mode, and bounds are refused up front", "[hybrid]") {
  Data<B> data;
  std::vector<double> ts;
  std::vector<int> sizes;
  HybridOptions<B> opt;
  opt.dt = 0.05;
  const auto obs = [&](double t, const Vector<B>&, const Vector<B>&, Mode<B> s) {
    ts.push_back(t);
    sizes.push_back(s.size());
  };
  const double h = 0.3, t_land = std::sqrt(2 * h / g);
  const HybridResult<B> r =
      simulate_hybrid(data, at_height(h), Vector<B>::Zero(), Mode<B>{}, ZeroTorque<B>{}, 0.0, 0.5, obs, opt);
  REQUIRE(r.ok());
  REQUIRE(ts.size() == 11);
  for (std::size_t k = 0; k < ts.size(); ++k) {
    CHECK(ts[k] == Approx(0.05 * static_cast<double>(k)).margin(1e-12));
    CHECK(sizes[k] == (ts[k] < t_land ? 0 : 1));
  }
  opt.max_samples = 5;
  CHECK(simulate_hybrid(data, at_height(h), Vector<B>::Zero(), Mode<B>{}, ZeroTorque<B>{}, 0.0, 0.5, obs, opt).status ==
        Status::invalid_argument);
  opt = {};
  opt.restitution = 1.5;
  CHECK(simulate_hybrid(data, at_height(h), Vector<B>::Zero(), Mode<B>{}, ZeroTorque<B>{}, 0.0, 0.5, obs, opt).status ==
        Status::invalid_argument);
  // an initial state the guards would not see: a stance foot in the air or moving, a free foot underground
  for (const auto& [z, vx, mode] : {std::tuple{0.01, 0.0, on_ground}, std::tuple{0.0, 0.1, on_ground},
                                    std::tuple{-0.01, 0.0, Mode<B>{}}}) {
    const auto bad = simulate_hybrid(data, at_height(z), Vector<B>(vx, 0, 0), mode, ZeroTorque<B>{}, 0.0, 0.5);
    CHECK(bad.status == Status::invalid_argument);
    CHECK(bad.index == 0);
    CHECK(std::string(bad.what()).find("initial state") != std::string::npos);
  }
  opt = {};
  opt.restitution = 0.9;
  opt.max_events = 3;
  opt.zeno_window = 0.0;
  const auto r3 = simulate_hybrid(data, at_height(h), Vector<B>::Zero(), Mode<B>{}, ZeroTorque<B>{}, 0.0, 5.0,
                                  NoHybridObserver{}, opt);
  CHECK(r3.status == Status::event_budget_exhausted);
  CHECK(r3.events.size() == 3);
}

TEST_CASE("the event locator finds the first crossing, also of guards that cross and come back", "[hybrid]") {
  using L = GuardLayout<B>;
  const int a = L::lower(0), b = L::upper(1), c = L::torque(2);
  const auto guards = [&](double t, GuardValues<B>& g) {
    g.fill(1.0);
    g[a] = 0.5 - t;                                           // crosses at 0.5, below 0 at the step's end
    g[b] = (t - 0.475) * (t - 0.475) - 0.075 * 0.075;         // below 0 on (0.4, 0.55) only
    g[c] = 0.8 - t;                                           // crosses at 0.8
  };
  GuardValues<B> g0, gm, g1;
  guards(0.0, g0);
  guards(0.5, gm);
  guards(1.0, g1);
  GuardArming<B> armed{};
  armed.fill(true);
  GuardCrossing x = locate_crossing<B>(guards, StepGuards<B>{0.0, 0.5, 1.0, g0, gm, g1}, armed, 1e-12);
  REQUIRE(x.found());
  CHECK(x.guard == b);  // not below 0 at t = 1, but at the midpoint
  CHECK(std::abs(x.t - 0.4) < 1e-12);
  armed[static_cast<std::size_t>(b)] = false;  // unarmed guards do not fire
  x = locate_crossing<B>(guards, StepGuards<B>{0.0, 0.5, 1.0, g0, gm, g1}, armed, 1e-12);
  CHECK(x.guard == a);
  CHECK(std::abs(x.t - 0.5) < 1e-12);
  CHECK(x.t >= 0.5);  // the bracket's upper end: the guard has crossed there
  // a dip between the samples (below 0 on (0.7, 0.75) only): the parabola through them hints it, Brent finds it
  const int d = L::slip(0);
  const auto dip = [&](double t, GuardValues<B>& g) {
    g.fill(1.0);
    g[d] = (t - 0.725) * (t - 0.725) - 0.025 * 0.025;
  };
  GuardValues<B> h0, hm, h1;
  dip(0.4, h0);
  dip(0.6, hm);
  dip(0.8, h1);
  armed.fill(true);
  x = locate_crossing<B>(dip, StepGuards<B>{0.4, 0.6, 0.8, h0, hm, h1}, armed, 1e-12);
  CHECK(x.guard == d);
  CHECK(std::abs(x.t - 0.7) < 1e-12);
  guards(0.15, gm);
  guards(0.3, g1);  // a step that ends before every crossing
  CHECK(!locate_crossing<B>(guards, StepGuards<B>{0.0, 0.15, 0.3, g0, gm, g1}, armed, 1e-12).found());
}

}  // namespace test_hybrid_ball
