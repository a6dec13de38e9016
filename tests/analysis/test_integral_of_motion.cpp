// The integral of motion of eq. 2.29-2.30 (quadrature) is conserved along
// trajectories of the reduced equation (dopri5, tolerance 1e-12) to 1e-8,
// and equals the closed form of the frozen pendulum.

#include <catch2/catch.hpp>

#include <cmath>

#include "pendulum2.hpp"
#include "semisimple.hpp"
#include "tripodyn/analysis/constraint_design.hpp"
#include "tripodyn/analysis/integral_of_motion.hpp"
#include "tripodyn/analysis/phase_portrait.hpp"

namespace test_integral_of_motion {

using namespace tripodyn;
using namespace tripodyn::analysis;

namespace {

template <class M>
double max_drift(const ReducedDynamics<M>& rd, double s0, double sd0, double t_end, double lo, double hi) {
  TrajectoryOptions o;
  o.t_end = t_end;
  o.dt = t_end / 200;
  const Trajectory tr = integrate_reduced(rd, s0, sd0, o, NoForce{},
                                          [&](double, double s, double) { return s < lo || s > hi; });
  REQUIRE(tr.samples.size() > 20);
  const IntegralOfMotion<M> I(rd, s0, sd0, lo, hi);
  double drift = 0.0;
  for (const auto& x : tr.samples)
    if (x.s >= lo && x.s <= hi) drift = std::max(drift, std::fabs(I.value(x.s, x.sd)));
  return drift;
}

}  // namespace

TEST_CASE("integral of motion: the frozen pendulum's closed form", "[analysis][integral]") {
  // alpha = m d^2, beta = 0, gamma = -m g d sin s: G = 2 (g/d)(cos s - cos s0), B = 0
  using P = models::pendulum2;
  const P::Params p;
  const ReducedDynamics<P> rd(p, VirtualConstraint<P>::frozen(1, Eigen::Vector2d(0.9, 0.0)));
  const double s0 = 0.7;
  const IntegralOfMotion<P> I(rd, s0, 0.3, -1.0, 1.5);
  for (double s : {-1.0, -0.2, 0.7, 1.1, 1.5}) {
    const auto t = I.terms(s);
    CHECK(t.B == Approx(0.0).margin(1e-15));
    CHECK(t.G == Approx(2 * p.g / 0.9 * (std::cos(s) - std::cos(s0))).margin(1e-12));
  }
}

TEST_CASE("integral of motion is conserved along reduced trajectories to 1e-8", "[analysis][integral]") {
  using M = models::semisimple;
  const Eigen::Vector3d frozen(0.0, 0.0, M_PI / 6);
  SECTION("frozen: beta = 0") {
    const ReducedDynamics<M> rd(M::Params{}, VirtualConstraint<M>::frozen(0, frozen));
    CHECK(max_drift(rd, -0.45, -0.2, 1.0, -0.9, -0.1) < 1e-8);
  }
  SECTION("linear gain (beta != 0)") {
    const ReducedDynamics<M> rd(M::Params{}, VirtualConstraint<M>::linear(0, frozen, 2, 3.0, -0.533));
    CHECK(max_drift(rd, -0.45, 0.5, 0.8, -0.9, -0.1) < 1e-8);
  }
  SECTION("a centre: closed orbits of the linear gain k = -30 through the frozen equilibrium") {
    const ReducedDynamics<M> frozen_rd(M::Params{}, VirtualConstraint<M>::frozen(0, frozen));
    const double s_star = find_equilibria(frozen_rd, -M_PI / 2, M_PI / 2).equilibria.at(0).s;
    const ReducedDynamics<M> rd(M::Params{}, VirtualConstraint<M>::linear(0, frozen, 2, -30.0, s_star));
    CHECK(max_drift(rd, s_star + 0.004, 0.0, 2.0, s_star - 0.012, s_star + 0.012) < 1e-8);
  }
  SECTION("Lagrange generator, both leg C coordinates moving") {
    auto c = VirtualConstraint<M>::lagrange(0, frozen, 2, -0.7, 0.1, -0.2, 1.0, -3.0);
    c.add_polynomial(1, {0.05, 0.3}, -0.45);
    const ReducedDynamics<M> rd(M::Params{}, c);
    CHECK(max_drift(rd, -0.5, 0.3, 0.5, -0.7, -0.2) < 1e-8);
  }
}

TEST_CASE("Lagrange k3: the motion from rest at s_a turns back exactly at s_b (dopri5, no quadrature)",
          "[analysis][integral][k3]") {
  using M = models::semisimple;
  const Eigen::Vector3d frozen(0.0, 0.0, 0.0);
  constexpr double s_a = -0.50, q_a = 1.0, s_b = -0.33, q_b = 2.5;
  const auto roots = solve_k3<M>(M::Params{}, 0, frozen, 2, s_a, q_a, s_b, q_b, -30.0, 30.0, 61);
  const K3Solution* valid = nullptr;
  for (const auto& r : roots)
    if (r.valid) valid = &r;
  REQUIRE(valid != nullptr);
  // The turning point of the motion from rest at s_a, on the same polynomial extended past its ends.
  const auto turning_point = [&](double k3) {
    auto c = VirtualConstraint<M>::lagrange(0, frozen, 2, s_a, q_a, s_b, q_b, k3);
    c.set_domain(s_a - 0.1, s_b + 0.1);
    const ReducedDynamics<M> rd(M::Params{}, c);
    TrajectoryOptions o;
    o.t_end = 5.0;
    o.dt = 1e-4;
    const Trajectory tr = integrate_reduced(rd, s_a, 0.0, o, NoForce{}, [](double t, double, double sd) { return t > 0.01 && sd <= 0; });
    REQUIRE(tr.stop == TrajectoryStop::predicate);
    // the first sample with sd <= 0 and the one before bracket the turn; s there by linear interpolation
    std::size_t k = 1;
    while (k + 1 < tr.samples.size() && !(tr.samples[k].t > 0.01 && tr.samples[k].sd <= 0)) ++k;
    const auto& a = tr.samples[k - 1];
    const auto& b = tr.samples[k];
    return a.s + (b.s - a.s) * a.sd / (a.sd - b.sd);
  };
  CHECK(turning_point(valid->k3) == Approx(s_b).margin(1e-6));
  // and it is k3 that does it: a little off, the motion turns elsewhere
  CHECK(std::fabs(turning_point(valid->k3 + 0.5) - s_b) > 1e-4);
  CHECK(std::fabs(turning_point(valid->k3 - 0.5) - s_b) > 1e-4);
}

}  // namespace test_integral_of_motion
