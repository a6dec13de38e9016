// Passive simulation (runtime simulate.hpp, tau = 0) of the generated
// models: K + P is conserved by dopri5 at tight tolerance, the pendulum2 rod
// falling through d = 0 stops at the singular mass matrix, and Euler / RK4
// show their orders in the energy error.
#include <catch2/catch.hpp>
#include <cstdio>
#include <limits>
#include <string>

#include "runtime_models_support.hpp"
#include "tripodyn/simulate.hpp"

namespace test_simulate_models {

using namespace tripodyn;
using namespace tripodyn::rtm;

namespace {

/// Records the energy drift |E(t) - E(0)| / |E(0)| and the range of one
/// coordinate over the observed states.
template <class M>
struct Tracker {
  int coord = 0;
  double E0 = std::numeric_limits<double>::quiet_NaN();
  double max_rel = 0.0, last_rel = 0.0;
  double cmin = std::numeric_limits<double>::infinity(), cmax = -std::numeric_limits<double>::infinity();
  int calls = 0;
  void operator()(double, const Vector<M>& q, const Vector<M>&, double E) {
    if (calls++ == 0) E0 = E;
    last_rel = std::abs(E - E0) / std::abs(E0);
    max_rel = std::max(max_rel, last_rel);
    cmin = std::min(cmin, q(coord));
    cmax = std::max(cmax, q(coord));
  }
};

SimulationOptions tight(double dt = 1e-3) {
  SimulationOptions o;
  o.integrator = Integrator::dopri5;
  o.dt = dt;
  o.abs_tol = o.rel_tol = 1e-12;
  return o;
}

template <class M>
SimulationResult<M> run(const Vector<M>& q0, const Vector<M>& qd0, double t1, Tracker<M>& tr,
                        const SimulationOptions& o, const typename M::Params& p = {}) {
  Data<M> data(p);
  return simulate<M>(data, q0, qd0, Vector<M>::Zero(), 0.0, t1, tr, o);
}

template <class M>
void report(const char* what, const SimulationResult<M>& r, const Tracker<M>& tr) {
  std::printf(
      "%-34s E0 = %9.5f J, max |dE|/|E0| = %.2e, %zu steps, %zu rhs evaluations, min pivot ratio %.2e, "
      "q[%d] in [%.3f, %.3f]\n",
      what, tr.E0, tr.max_rel, r.steps, r.rhs_evaluations, r.min_pivot_ratio, tr.coord, tr.cmin, tr.cmax);
}

}  // namespace

TEST_CASE("dopri5 keeps K + P of the passive generated models to 1e-8", "[simulate]") {
  SECTION("leg3 over 5 s") {
    using M = leg3;
    const Vector<M> q0(0.3, -0.6, 0.5), qd0(1.5, -2.0, 3.0);
    Tracker<M> tr;
    tr.coord = 2;
    const auto r = run<M>(q0, qd0, 5.0, tr, tight());
    REQUIRE(r.ok());
    CHECK(r.t == 5.0);
    REQUIRE(std::abs(tr.E0) > 0.5);
    CHECK(tr.max_rel <= 1e-8);
    CHECK(tr.cmax - tr.cmin > 1.0);  // the leg really moves
    report("leg3, 5 s:", r, tr);
  }
  SECTION("pendulum2 over 1 s, rod length kept away from 0") {
    // tau = 0: the rod is passive and the mass a projectile, so also check
    // the mass position against free fall p0 + v0 t - g t^2/2 e_z.
    using M = pendulum2;
    const Vector<M> q0(1.0, 0.3), qd0(0.5, 3.0);
    Tracker<M> tr;
    tr.coord = 0;
    const auto r = run<M>(q0, qd0, 1.0, tr, tight());
    REQUIRE(r.ok());
    CHECK(tr.cmin > 0.3);  // regular all along (D = diag(m, m d^2))
    CHECK(tr.max_rel <= 1e-8);
    const Eval<M> e0(q0), e1(r.q);
    const Vector3 v0 = e0.J(0) * qd0;
    const Vector3 p_exact = e0.pos(0) + v0 * 1.0 - Vector3(0, 0, 0.5 * e0.p.g);
    CHECK((e1.pos(0) - p_exact).norm() <= 1e-8);
    report("pendulum2, 1 s:", r, tr);
  }
  SECTION("tripod15 falling freely with moving legs, 1 s") {
    using M = tripod15;
    Rng rng(15);
    Vector<M> q0 = random_standing_tripod15(rng);
    q0(2) += 1.0;  // up in the air
    Vector<M> qd0 = rng.vec<M>(-2.0, 2.0);
    qd0.segment<3>(3) = rng.vec<M>(-0.3, 0.3).head<3>();  // slow platform rotation: pitch stays regular
    Tracker<M> tr;
    tr.coord = 4;  // Euler pitch
    const auto r = run<M>(q0, qd0, 1.0, tr, tight());
    REQUIRE(r.ok());
    CHECK(std::max(std::abs(tr.cmin), std::abs(tr.cmax)) < 1.2);
    REQUIRE(std::abs(tr.E0) > 0.5);
    CHECK(tr.max_rel <= 1e-8);
    // Free fall of the centre of mass: the platform height drops by about
    // g/2 t^2 = 4.9 m (legs moving relative to it change this a little).
    CHECK(q0(2) - r.q(2) > 3.0);
    report("tripod15 free fall, 1 s:", r, tr);
  }
  SECTION("tripod12 falling about the pinned foot A, away from q2 = 0") {
    using M = tripod12;
    Rng rng(12);
    const Vector<M> q0 = random_standing_tripod12(rng);
    const Vector<M> qd0 = rng.vec<M>(-1.0, 1.0);
    Tracker<M> tr;
    tr.coord = 1;  // foot tilt q2
    // The robot tips over about foot A (nothing holds it: there is no
    // ground in passive simulation); by 0.4 s the tilt has grown from 0.8
    // to about 2.5 rad. q2 = 0 and q2 = pi (shank A vertical, up or down)
    // are singular.
    const double t1 = 0.4;
    const auto r = run<M>(q0, qd0, t1, tr, tight());
    REQUIRE(r.ok());
    CHECK(tr.cmin > 0.2);                     // stays away from the singular q2 = 0 ...
    CHECK(tr.cmax < std::numbers::pi - 0.2);  // ... and q2 = pi
    CHECK(tr.max_rel <= 1e-8);
    report("tripod12 from standing, 0.4 s:", r, tr);
  }
  SECTION("semisimple over 2 s") {
    using M = semisimple;
    const Vector<M> q0(0.1, 0.3, 0.2), qd0(0.5, -0.8, 1.0);
    Tracker<M> tr;
    tr.coord = 2;  // theta2c: d1 + d2 cos theta2c = 0 would be singular
    const auto r = run<M>(q0, qd0, 2.0, tr, tight());
    REQUIRE(r.ok());
    REQUIRE(std::abs(tr.E0) > 0.5);
    CHECK(tr.max_rel <= 1e-8);
    report("semisimple, 2 s:", r, tr);
  }
}

TEST_CASE("pendulum2's passive rod falling along itself stops at the singular d = 0", "[simulate]") {
  // q0 = (1, 0), at rest: the mass falls straight down the vertical rod,
  // d = 1 - g t^2/2, and reaches d = 0 (D = diag(m, m d^2) singular) at
  // t* = sqrt(2/g) = 0.4515 s. The equations stay regular in d, so only the
  // singularity check stops the run.
  using M = pendulum2;
  const double t_star = std::sqrt(2.0 / 9.81);
  for (Integrator i : {Integrator::dopri5, Integrator::rk4, Integrator::euler}) {
    SimulationOptions o = tight();
    o.integrator = i;
    Tracker<M> tr;
    const auto r = run<M>(Vector<M>(1.0, 0.0), Vector<M>::Zero(), 1.0, tr, o);
    INFO(to_string(i) << ": " << r.reason << " at t = " << r.t_event);
    CHECK(r.status == Status::singular_mass_matrix);
    CHECK(std::string(r.reason).find("singular") != std::string::npos);
    CHECK(r.index == 1);  // the phi1 pivot m d^2
    CHECK(r.t_event == Approx(t_star).margin(2e-3));
    CHECK(r.t <= r.t_event);
    CHECK(r.q(0) > 0.0);  // the last good state is before d = 0
    CHECK(r.q(0) == Approx(1.0 - 0.5 * 9.81 * r.t * r.t).margin(i == Integrator::euler ? 5e-3 : 1e-9));
    std::printf(
        "pendulum2 (1, 0) at rest, %-6s: stopped at t = %.6f s (d = 0 at t* = %.6f s), last good t = %.6f, "
        "d = %.2e: %s\n",
        to_string(i), r.t_event, t_star, r.t, r.q(0), r.reason);
  }
}

TEST_CASE("pendulum2 from phi1 = 0.1 passes 0.0998 m from the pivot and matches free fall", "[simulate]") {
  // The mass falls from (y, z) = (-sin 0.1, cos 0.1) straight down; the
  // smallest rod length is sin(0.1) = 0.0998 m at t = sqrt(2 cos(0.1)/g).
  using M = pendulum2;
  const Vector<M> q0(1.0, 0.1);
  Tracker<M> tr;
  tr.coord = 0;
  double d_min = 1e9, t_min = 0;
  const auto obs = [&](double t, const Vector<M>& q, const Vector<M>& qd, double E) {
    tr(t, q, qd, E);
    if (q(0) < d_min) {
      d_min = q(0);
      t_min = t;
    }
  };
  const double t1 = 0.8;
  Data<M> data;
  const auto r = simulate<M>(data, q0, Vector<M>::Zero(), Vector<M>::Zero(), 0.0, t1, obs, tight());
  REQUIRE(r.ok());
  CHECK(r.t == t1);
  // Sampled every ms at 4.4 m/s, the observed minimum is within 0.2 mm; the
  // runtime's own pivot-ratio minimum (d^2 here, m = 1) resolves it exactly.
  CHECK(d_min == Approx(std::sin(0.1)).epsilon(2e-3));
  CHECK(t_min == Approx(std::sqrt(2 * std::cos(0.1) / 9.81)).margin(1e-3));
  CHECK(r.min_pivot_ratio == Approx(std::pow(std::sin(0.1), 2)).epsilon(1e-4));
  CHECK(tr.max_rel <= 1e-8);
  // Free fall in Cartesian coordinates (the tip is the mass).
  const Eval<M> e1(r.q);
  const Vector3 p_exact(0.0, -std::sin(0.1), std::cos(0.1) - 0.5 * 9.81 * t1 * t1);
  const Vector3 v_exact(0.0, 0.0, -9.81 * t1);
  CHECK((e1.pos(0) - p_exact).norm() <= 1e-8);
  CHECK((e1.J(0) * r.qd - v_exact).norm() <= 1e-7);
  CHECK(r.q(1) > std::numbers::pi / 2);  // it went past the horizontal, below the pivot
  std::printf(
      "pendulum2 (1, 0.1) at rest: d_min = %.6f m at t = %.4f s (exact %.6f at %.4f), |p - free fall| = %.2e, "
      "energy drift %.2e, min pivot ratio %.3e\n",
      d_min, t_min, std::sin(0.1), std::sqrt(2 * std::cos(0.1) / 9.81), (e1.pos(0) - p_exact).norm(), tr.max_rel,
      r.min_pivot_ratio);
}

TEST_CASE("Euler and RK4: the energy error shrinks at first and fourth order", "[simulate]") {
  // Fixed steps dt, dt/2, dt/4 over the same interval; the observed order
  // is log2 of the ratio of successive energy errors at the end time.
  const auto orders = [](auto model_tag, const auto& q0, const auto& qd0, double t1, Integrator method, double dt0,
                         std::array<double, 3>& err) {
    using M = decltype(model_tag);
    for (int k = 0; k < 3; ++k) {
      SimulationOptions o;
      o.integrator = method;
      o.dt = dt0 / (1 << k);
      Tracker<M> tr;
      Data<M> data;
      const auto r = simulate<M>(data, q0, qd0, Vector<M>::Zero(), 0.0, t1, tr, o);
      REQUIRE(r.ok());
      err[static_cast<std::size_t>(k)] = tr.last_rel;
    }
    return std::array<double, 2>{std::log2(err[0] / err[1]), std::log2(err[1] / err[2])};
  };
  // Euler from dt = 1e-3, RK4 from 1e-2, over t1: orders near 1 and 4.
  const auto check_orders = [&](const char* name, auto model_tag, const auto& q0, const auto& qd0, double t1) {
    std::array<double, 3> ee{}, er{};
    const auto pe = orders(model_tag, q0, qd0, t1, Integrator::euler, 1e-3, ee);
    const auto pr = orders(model_tag, q0, qd0, t1, Integrator::rk4, 1e-2, er);
    std::printf("%s Euler dt = 1e-3/1,2,4: energy error %.3e %.3e %.3e, order %.3f %.3f\n", name, ee[0], ee[1], ee[2],
                pe[0], pe[1]);
    std::printf("%s RK4   dt = 1e-2/1,2,4: energy error %.3e %.3e %.3e, order %.3f %.3f\n", name, er[0], er[1], er[2],
                pr[0], pr[1]);
    for (double p : pe) CHECK(p == Approx(1.0).margin(0.1));
    for (double p : pr) CHECK(p == Approx(4.0).margin(0.3));
  };
  SECTION("leg3") {
    // Over 0.2 s (at 0.5 s and these steps the error is not yet asymptotic).
    check_orders("leg3", leg3{}, Vector<leg3>(0.3, 0.4, -0.8), Vector<leg3>(1.5, -2.0, 3.0), 0.2);
  }
  SECTION("tripod15") {
    Rng rng(16);
    const Vector<tripod15> q0 = random_standing_tripod15(rng);
    const Vector<tripod15> qd0 = rng.vec<tripod15>(-1.0, 1.0);
    check_orders("tripod15", tripod15{}, q0, qd0, 0.3);
  }
}

}  // namespace test_simulate_models
