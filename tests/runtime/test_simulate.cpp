#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "runtime_test_helpers.hpp"
#include "tripodyn/simulate.hpp"

using namespace tripodyn;
using namespace tripodyn::testing;
using P2 = closed_form_pendulum2;

namespace {

// With f = 0 the rod of pendulum2 is passive: the mass is a projectile.
// Closed form in Cartesian (y, z), mapped back to q = (d, phi1):
// p = (0, -d sin phi1, d cos phi1).
Vector<P2> projectile(const Vector<P2>& q0, const Vector<P2>& qd0, double g, double t, Vector<P2>* qd = nullptr) {
  const double d = q0(0), ph = q0(1), dd = qd0(0), w = qd0(1);
  const double y0 = -d * std::sin(ph), z0 = d * std::cos(ph);
  const double vy = -dd * std::sin(ph) - d * std::cos(ph) * w, vz = dd * std::cos(ph) - d * std::sin(ph) * w;
  const double y = y0 + vy * t, z = z0 + vz * t - 0.5 * g * t * t;
  const double vyt = vy, vzt = vz - g * t;
  const double r = std::hypot(y, z);
  if (qd) {
    // d' = (y y' + z z') / r, phi' from phi = atan2(-y, z): phi' = (-y' z + y z') / r^2
    (*qd)(0) = (y * vyt + z * vzt) / r;
    (*qd)(1) = (-vyt * z + y * vzt) / (r * r);
  }
  return Vector<P2>(r, std::atan2(-y, z));
}

struct EnergyTracker {
  double E0 = std::numeric_limits<double>::quiet_NaN();
  double max_rel = 0.0;
  int calls = 0;
  void operator()(double, const Vector<P2>&, const Vector<P2>&, double E) {
    if (calls++ == 0) E0 = E;
    max_rel = std::fmax(max_rel, std::abs(E - E0) / std::abs(E0));
  }
};

SimulationOptions options(Integrator i, double dt) {
  SimulationOptions o;
  o.integrator = i;
  o.dt = dt;
  return o;
}

const P2::Params kP{};
const Vector<P2> kQ0(1.0, 0.5), kQd0(0.0, 2.0);  // regular on [0, 1]: d stays in [0.96, 5.5]

}  // namespace

TEST_CASE("dopri5 keeps energy to 1e-8 and follows the closed form", "[simulate]") {
  Data<P2> data(kP);
  EnergyTracker E;
  SimulationOptions o = options(Integrator::dopri5, 1e-2);
  o.abs_tol = o.rel_tol = 1e-12;
  const auto r = simulate<P2>(data, kQ0, kQd0, Vector<P2>::Zero(), 0.0, 1.0, E, o);
  REQUIRE(r.ok());
  CHECK(r.t == 1.0);
  CHECK(E.calls == 101);
  CHECK(r.observations == 101);
  Vector<P2> qd_exact;
  const Vector<P2> q_exact = projectile(kQ0, kQd0, kP.g, 1.0, &qd_exact);
  CHECK((r.q - q_exact).norm() <= 1e-8);
  CHECK((r.qd - qd_exact).norm() <= 1e-7);
  CHECK(E.max_rel <= 1e-8);
  std::printf("dopri5 (tol 1e-12): energy drift %.3g relative, %zu steps, %zu evaluations, |q - exact| %.3g\n",
              E.max_rel, r.steps, r.rhs_evaluations, (r.q - q_exact).norm());
}

TEST_CASE("Euler (Algorithm 1) is first order, RK4 fourth order", "[simulate]") {
  Data<P2> data(kP);
  const Vector<P2> q_exact = projectile(kQ0, kQd0, kP.g, 1.0);
  double err[2][2], drift[2][2];
  const Integrator methods[2] = {Integrator::euler, Integrator::rk4};
  for (int m = 0; m < 2; ++m)
    for (int h = 0; h < 2; ++h) {
      const double dt = h == 0 ? 2e-3 : 1e-3;
      EnergyTracker E;
      const auto r = simulate<P2>(data, kQ0, kQd0, Vector<P2>::Zero(), 0.0, 1.0, E, options(methods[m], dt));
      REQUIRE(r.ok());
      CHECK(r.steps == static_cast<std::size_t>(std::lround(1.0 / dt)));
      CHECK(E.calls == static_cast<int>(r.steps) + 1);
      err[m][h] = (r.q - q_exact).norm();
      drift[m][h] = E.max_rel;
      std::printf("%s dt=%g: |q - exact| = %.3g, energy drift %.3g relative\n", to_string(methods[m]), dt,
                  err[m][h], drift[m][h]);
    }
  CHECK(err[0][0] / err[0][1] == Approx(2.0).epsilon(0.1));   // Euler: first order
  CHECK(err[1][0] / err[1][1] == Approx(16.0).epsilon(0.15));  // RK4: fourth order
  CHECK(drift[0][1] > 1e-4);                                   // Euler drifts visibly
  CHECK(drift[1][1] < 1e-9);
}

TEST_CASE("the passive rod falling through d = 0 stops at the singularity", "[simulate]") {
  Data<P2> data(kP);
  // q0 = (1, 0), at rest, f = 0: the mass falls straight down the rod,
  // d = 1 - g t^2 / 2, and reaches d = 0 (D = diag(m, m d^2) singular) at
  // t* = sqrt(2 / g) = 0.45152 s. phi1 stays 0, so the equations are regular
  // in d and a stepper would go on to d < 0 unless stopped.
  const double t_star = std::sqrt(2.0 / kP.g);
  for (Integrator i : {Integrator::euler, Integrator::rk4, Integrator::dopri5}) {
    double last_seen = -1.0, max_seen = -1.0;
    bool in_order = true;
    EnergyTracker tracker;
    const auto E = [&](double t, const Vector<P2>& q, const Vector<P2>& qd, double energy) {
      in_order = in_order && t > last_seen;
      last_seen = t;
      max_seen = std::fmax(max_seen, t);
      tracker(t, q, qd, energy);
    };
    const auto r = simulate<P2>(data, Vector<P2>(1.0, 0.0), Vector<P2>::Zero(), Vector<P2>::Zero(), 0.0, 1.0, E, options(i, 1e-3));
    INFO(to_string(i) << ": " << r.reason << " at " << r.t_event);
    // Confirmed samples only: the observer saw every output before the event, none at or after it.
    CHECK(in_order);
    CHECK(max_seen < r.t_event);
    CHECK(max_seen >= r.t_event - 1e-3 - 1e-12);
    CHECK(r.observations == static_cast<std::size_t>(std::floor(max_seen / 1e-3 + 0.5)) + 1);
    CHECK(r.status == Status::singular_mass_matrix);
    CHECK(r.index == 1);
    CHECK(r.t_event == Approx(t_star).margin(1.5e-3));
    CHECK(r.t <= r.t_event);
    CHECK(r.q(0) > 0.0);  // the last good state is before the singularity
    CHECK(r.q(0) < 0.02);
    std::printf("%s: stopped at t = %.6f s (exact d = 0 at %.6f s), last good state t = %.6f, d = %.3g: %s\n",
                to_string(i), r.t_event, t_star, r.t, r.q(0), r.reason);
  }
}

TEST_CASE("the passive rod from phi1 = 0.1 passes the pivot at d = sin(0.1), not d = 0", "[simulate]") {
  Data<P2> data(kP);
  // q0 = (1.0, 0.1), at rest, f = 0: free fall from (y, z) = (-sin 0.1, cos 0.1)
  // straight down; the smallest rod length is d = sin(0.1) = 0.0998 at
  // t = sqrt(2 cos(0.1) / g) = 0.4504 s. D is regular there (pivot ratio d^2 = 0.00997):
  // the run goes on, and agrees with the closed form afterwards.
  const Vector<P2> q0(1.0, 0.1);
  SimulationOptions o = options(Integrator::dopri5, 1e-3);
  o.abs_tol = o.rel_tol = 1e-12;
  const auto r = simulate<P2>(data, q0, Vector<P2>::Zero(), Vector<P2>::Zero(), 0.0, 0.8, NoObserver{}, o);
  REQUIRE(r.ok());
  CHECK(r.min_pivot_ratio == Approx(std::pow(std::sin(0.1), 2)).epsilon(1e-3));
  CHECK((r.q - projectile(q0, Vector<P2>::Zero(), kP.g, 0.8)).norm() <= 1e-6);
  std::printf("phi1(0) = 0.1: d_min^2 = %.6f (exact %.6f), q(0.8) error %.3g\n", r.min_pivot_ratio,
              std::pow(std::sin(0.1), 2), (r.q - projectile(q0, Vector<P2>::Zero(), kP.g, 0.8)).norm());

  // A pivot tolerance above d_min^2 turns the close pass into a stop: d^2 = 0.02
  // is reached at t = sqrt(2 (cos 0.1 - sqrt(0.02 - sin^2 0.1)) / g) = 0.4271 s.
  o.relative_pivot_tolerance = 0.02;
  const double t_stop = std::sqrt(2.0 * (std::cos(0.1) - std::sqrt(0.02 - std::pow(std::sin(0.1), 2))) / kP.g);
  for (Integrator i : {Integrator::euler, Integrator::rk4, Integrator::dopri5}) {
    o.integrator = i;
    const auto s = simulate<P2>(data, q0, Vector<P2>::Zero(), Vector<P2>::Zero(), 0.0, 0.8, NoObserver{}, o);
    CHECK(s.status == Status::singular_mass_matrix);
    CHECK(s.index == 1);
    CHECK(s.t_event == Approx(t_stop).margin(2e-3));
  }
  // Fixed steps with the default tolerance go through as well.
  for (Integrator i : {Integrator::euler, Integrator::rk4}) {
    const auto s = simulate<P2>(data, q0, Vector<P2>::Zero(), Vector<P2>::Zero(), 0.0, 0.8, NoObserver{}, options(i, 1e-4));
    CHECK(s.ok());
  }
}

TEST_CASE("non-finite states and bad arguments stop the run", "[simulate]") {
  Data<P2> data(kP);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (Integrator i : {Integrator::euler, Integrator::rk4, Integrator::dopri5}) {
    const auto r = simulate<P2>(data, kQ0, kQd0, Vector<P2>(nan, 0.0), 0.0, 1.0, NoObserver{}, options(i, 1e-3));
    CHECK(r.status == Status::non_finite_state);
    CHECK(r.t_event < 2e-3);
    CHECK(r.q == kQ0);
  }
  CHECK(simulate<P2>(data, Vector<P2>(nan, 0.0), kQd0, Vector<P2>::Zero(), 0.0, 1.0).status == Status::non_finite_state);
  CHECK(simulate<P2>(data, Vector<P2>(0.0, 0.0), kQd0, Vector<P2>::Zero(), 0.0, 1.0).status ==
        Status::singular_mass_matrix);
  CHECK(simulate<P2>(data, kQ0, kQd0, Vector<P2>::Zero(), 1.0, 0.0).status == Status::invalid_argument);
  CHECK(simulate<P2>(data, kQ0, kQd0, Vector<P2>::Zero(), 0.0, 1.0, NoObserver{}, options(Integrator::rk4, 0.0))
            .status == Status::invalid_argument);
}

TEST_CASE("an observer returning false stops the run; outputs on the dopri5 grid", "[simulate]") {
  Data<P2> data(kP);
  int calls = 0;
  double last_t = -1.0;
  const auto stop_after_half = [&](double t, const Vector<P2>&, const Vector<P2>&, double) {
    ++calls;
    last_t = t;
    return t < 0.5 - 1e-12;
  };
  const auto r = simulate<P2>(data, kQ0, kQd0, Vector<P2>::Zero(), 0.0, 1.0, stop_after_half, options(Integrator::dopri5, 0.1));
  CHECK(r.ok());
  CHECK(r.stopped_by_observer);
  CHECK(calls == 6);  // 0, 0.1, ..., 0.5
  CHECK(last_t == Approx(0.5));
  CHECK(r.t == Approx(0.5));

  // t1 off the output grid: the last output is at t1.
  std::vector<double> ts;
  const auto rec = [&](double t, const Vector<P2>&, const Vector<P2>&, double) { ts.push_back(t); };
  const auto r2 = simulate<P2>(data, kQ0, kQd0, Vector<P2>::Zero(), 0.0, 0.25, rec, options(Integrator::dopri5, 0.1));
  CHECK(r2.ok());
  REQUIRE(ts.size() == 4);
  CHECK(ts[2] == Approx(0.2));
  CHECK(ts[3] == Approx(0.25));
  ts.clear();
  const auto r3 = simulate<P2>(data, kQ0, kQd0, Vector<P2>::Zero(), 0.0, 0.25, rec, options(Integrator::rk4, 0.1));
  CHECK(r3.ok());
  REQUIRE(ts.size() == 4);
  CHECK(ts[3] == 0.25);
  CHECK(r3.t == 0.25);
}

TEST_CASE("a constant rod force does work: K + P - f d is conserved", "[simulate]") {
  Data<P2> data(kP);
  const double f = 15.0;  // pushes the mass out along the rod
  double max_dev = 0.0, ref = std::numeric_limits<double>::quiet_NaN();
  const auto obs = [&](double, const Vector<P2>& q, const Vector<P2>&, double E) {
    const double c = E - f * q(0);
    if (std::isnan(ref)) ref = c;
    max_dev = std::fmax(max_dev, std::abs(c - ref) / std::abs(ref));
  };
  SimulationOptions o = options(Integrator::dopri5, 1e-2);
  o.abs_tol = o.rel_tol = 1e-12;
  const auto r = simulate<P2>(data, kQ0, kQd0, Vector<P2>(f, 0.0), 0.0, 1.0, obs, o);
  REQUIRE(r.ok());
  CHECK(max_dev <= 1e-8);
}
