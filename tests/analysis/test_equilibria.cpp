// Equilibria of the reduced equation: the type agrees with the eigenvalues
// of the linearisation (a finite-difference Jacobian of (s, ṡ) ↦ (ṡ, s̈) and
// Eigen's eigensolver), the frozen semisimple equilibrium and rate agree
// with a hand computation of the centre of mass and inertia about the foot
// line, and the centre gains agree with the closed form from D and ∂g.

#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "dense_linear_algebra.hpp"
#include "pendulum2.hpp"
#include "semisimple.hpp"
#include "semisimple_by_hand.hpp"
#include "tripodyn/analysis/constraint_design.hpp"

namespace test_equilibria {

using namespace tripodyn;
using namespace tripodyn::analysis;
using M = models::semisimple;

namespace {

/// Eigenvalues of the finite-difference Jacobian of (s, ṡ) -> (ṡ, s̈). The
/// step shrinks with the constraint's speed |Φ′| (a gain of -700 turns the
/// hip 700 times as fast as s: with a fixed step the third-order error of the
/// difference would dominate).
template <class Model>
Eigen::Vector2cd linearisation_eigenvalues(const ReducedDynamics<Model>& rd, double s) {
  Vector<Model> q, dq, ddq;
  rd.constraint().evaluate(s, q, dq, ddq);
  const double h = 1e-6 / std::max(1.0, dq.cwiseAbs().maxCoeff());
  Eigen::Matrix2d J;
  J << 0, 1, (rd.acceleration(s + h, 0) - rd.acceleration(s - h, 0)) / (2 * h),
      (rd.acceleration(s, h) - rd.acceleration(s, -h)) / (2 * h);
  return testing::eigenvalues(J);
}

template <class Model>
void check_type_against_eigenvalues(const ReducedDynamics<Model>& rd, const Equilibrium& e) {
  const Eigen::Vector2cd ev = linearisation_eigenvalues(rd, e.s);
  const double re = std::max(std::fabs(ev[0].real()), std::fabs(ev[1].real()));
  const double im = std::max(std::fabs(ev[0].imag()), std::fabs(ev[1].imag()));
  if (e.type == EquilibriumType::saddle) {
    CHECK(im < 1e-6 * re);
    CHECK(ev[0].real() * ev[1].real() < 0);  // one stable, one unstable direction
    CHECK(re == Approx(e.eigenvalues[0].real()).epsilon(1e-5));
  } else if (e.type == EquilibriumType::centre) {
    CHECK(re < 1e-6 * im);
    CHECK(im == Approx(std::fabs(e.eigenvalues[0].imag())).epsilon(1e-5));
  }
}

}  // namespace

TEST_CASE("pendulum2 upright: a saddle with rate sqrt(g/d)", "[analysis][equilibria]") {
  using P = models::pendulum2;
  const ReducedDynamics<P> rd(P::Params{}, VirtualConstraint<P>::frozen(1, Eigen::Vector2d(0.9, 0.0)));
  const EquilibriumScan scan = find_equilibria(rd, -1.0, 1.0);
  REQUIRE(scan.equilibria.size() == 1);
  const Equilibrium& e = scan.equilibria[0];
  CHECK(e.s == Approx(0.0).margin(1e-14));
  CHECK(e.type == EquilibriumType::saddle);
  CHECK(e.eigenvalues[0].real() == Approx(std::sqrt(9.81 / 0.9)).epsilon(1e-9));
  check_type_against_eigenvalues(rd, e);
  // hanging down: a centre with omega = sqrt(g/d)
  const EquilibriumScan down = find_equilibria(rd, 2.0, 4.0);
  REQUIRE(down.equilibria.size() == 1);
  CHECK(down.equilibria[0].s == Approx(M_PI).epsilon(1e-14));
  CHECK(down.equilibria[0].type == EquilibriumType::centre);
  CHECK(down.equilibria[0].eigenvalues[0].imag() == Approx(std::sqrt(9.81 / 0.9)).epsilon(1e-9));
  check_type_against_eigenvalues(rd, down.equilibria[0]);
}

TEST_CASE("semisimple, leg C frozen: the equilibrium is where the centre of mass is above the foot line",
          "[analysis][equilibria]") {
  const M::Params p;
  const double pitch = M_PI / 6;
  const ReducedDynamics<M> rd(p, VirtualConstraint<M>::frozen(0, Eigen::Vector3d(0, 0, pitch)));
  const EquilibriumScan scan = find_equilibria(rd, -M_PI / 2, M_PI / 2);
  REQUIRE(scan.equilibria.size() == 1);
  const Equilibrium& e = scan.equilibria[0];
  CHECK(e.type == EquilibriumType::saddle);
  check_type_against_eigenvalues(rd, e);
  const auto by_hand = tripodyn::test::semisimple_frozen_by_hand(p, pitch);
  CHECK(e.s == Approx(by_hand.phi0).epsilon(1e-10));
  CHECK(e.eigenvalues[0].real() == Approx(by_hand.rate).epsilon(1e-8));
}

TEST_CASE("centre gains of the linear constraint through the frozen equilibrium", "[analysis][equilibria]") {
  const M::Params p;
  const Eigen::Vector3d frozen(0, 0, M_PI / 6);
  const ReducedDynamics<M> rd(p, VirtualConstraint<M>::frozen(0, frozen));
  const double s_star = find_equilibria(rd, -M_PI / 2, M_PI / 2).equilibria.at(0).s;
  const CentreGains g = centre_gains<M>(p, 0, frozen, 2, s_star);
  // closed form straight from the generated D and g: alpha = D_00 + k D_02, gamma' = dg_0/dphi0 + k dg_0/dtheta2c
  Eigen::Vector3d q(s_star, 0, M_PI / 6);
  const M::Constants kc = M::constants(p);
  M::Trig t;
  M::trig(q.data(), t);
  Eigen::Matrix3d D;
  M::mass_matrix(t, q.data(), kc, D.data());
  const auto g0 = [&](Eigen::Vector3d x) {
    M::Trig tt;
    M::trig(x.data(), tt);
    Eigen::Vector3d gv;
    M::gravity(tt, x.data(), kc, gv.data());
    return gv[0];
  };
  const double hh = 1e-5;
  const double a = (g0(q + Eigen::Vector3d(hh, 0, 0)) - g0(q - Eigen::Vector3d(hh, 0, 0))) / (2 * hh);
  const double b = (g0(q + Eigen::Vector3d(0, 0, hh)) - g0(q - Eigen::Vector3d(0, 0, hh))) / (2 * hh);
  CHECK(g.alpha0 == Approx(D(0, 0)).epsilon(1e-12));
  CHECK(g.alpha1 == Approx(D(0, 2)).epsilon(1e-12));
  CHECK(g.gp0 == Approx(a).epsilon(1e-7));
  CHECK(g.gp1 == Approx(b).epsilon(1e-6));
  REQUIRE(g.any);
  CHECK(g.bounded);
  CHECK(std::min(g.lo, g.hi) == g.lo);
  CHECK(g.k_alpha == Approx(-D(0, 0) / D(0, 2)).epsilon(1e-10));
  CHECK(g.k_gamma == Approx(-a / b).epsilon(1e-5));
  // inside: a centre (type and eigenvalues agree); outside: a saddle
  for (double f : {0.2, 0.5, 0.8}) {
    const double k = g.lo + f * (g.hi - g.lo);
    const ReducedDynamics<M> rk(p, VirtualConstraint<M>::linear(0, frozen, 2, k, s_star));
    const Equilibrium e = equilibrium_at(rk, s_star, 1e-9);
    CHECK(e.type == EquilibriumType::centre);
    check_type_against_eigenvalues(rk, e);
  }
  for (double k : {g.lo - 10, g.hi + 1, 0.0}) {
    const ReducedDynamics<M> rk(p, VirtualConstraint<M>::linear(0, frozen, 2, k, s_star));
    const Equilibrium e = equilibrium_at(rk, s_star, 1e-9);
    CHECK(e.type == EquilibriumType::saddle);
    check_type_against_eigenvalues(rk, e);
  }
}

}  // namespace test_equilibria
