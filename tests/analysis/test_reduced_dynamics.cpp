// The reduced dynamics α s̈ + β ṡ² + γ = 0 equals the full model along the
// constraint: the full semisimple model (D, C q̇ + g from the generated
// mass_matrix and nonlinear_effects, solved with Eigen's LDLT) is simulated
// with the actuated coordinates held on q_a = Φ_a(s) by computed torque, and
// its s(t) is compared with the reduced equation's. The torques the reduced
// model reports are compared with the computed-torque ones.

#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "pendulum2.hpp"
#include "semisimple.hpp"
#include "tripodyn/analysis/phase_portrait.hpp"

namespace test_reduced_dynamics {

using namespace tripodyn;
using namespace tripodyn::analysis;
using M = models::semisimple;
using Vec = Eigen::Matrix<double, 3, 1>;
using Mat = Eigen::Matrix<double, 3, 3>;

namespace {

constexpr int s_index = 0;  // phi0

/// Full-model accelerations and actuator torques that keep q_a on Φ_a(s):
/// q̈ = D⁻¹(B u − h) with q̈_a − Φ_a′ q̈_s = Φ_a″ ṡ² + PD correction.
void computed_torque(const VirtualConstraint<M>& c, const Vec& q, const Vec& qd, Vec& qdd, Eigen::Vector2d& u) {
  static const M::Constants k = M::constants(M::Params{});
  M::Trig t;
  M::trig(q.data(), t);
  Mat D;
  Vec h;
  M::mass_matrix(t, q.data(), k, D.data());
  M::nonlinear_effects(t, q.data(), qd.data(), k, h.data());
  Vec phi, dphi, ddphi;
  c.evaluate(q[s_index], phi, dphi, ddphi);
  Eigen::Matrix<double, 3, 2> B = Eigen::Matrix<double, 3, 2>::Zero();
  B(1, 0) = 1;
  B(2, 1) = 1;
  const Eigen::LDLT<Mat> ldlt(D);
  const Eigen::Matrix<double, 3, 2> A = ldlt.solve(B);
  const Vec b = -ldlt.solve(h);
  // rows a = 1, 2: (A_a - dphi_a A_s) u = r - (b_a - dphi_a b_s)
  Eigen::Matrix2d K;
  Eigen::Vector2d rhs;
  const double kp = 400, kd = 40;
  for (int i = 0; i < 2; ++i) {
    const int a = i + 1;
    K.row(i) = A.row(a) - dphi[a] * A.row(s_index);
    const double r = ddphi[a] * qd[s_index] * qd[s_index] + kp * (phi[a] - q[a]) + kd * (dphi[a] * qd[s_index] - qd[a]);
    rhs[i] = r - (b[a] - dphi[a] * b[s_index]);
  }
  u = K.partialPivLu().solve(rhs);
  qdd = A * u + b;
}

void compare_full_and_reduced(const VirtualConstraint<M>& c, double s0, double sd0, double t_end) {
  namespace odeint = boost::numeric::odeint;
  const ReducedDynamics<M> rd(M::Params{}, c);
  TrajectoryOptions o;
  o.t_end = t_end;
  o.dt = 0.01;
  const Trajectory red = integrate_reduced(rd, s0, sd0, o);
  REQUIRE(red.stop == TrajectoryStop::end_time);

  using State = std::array<double, 6>;
  Vec q0, dq, ddq;
  c.evaluate(s0, q0, dq, ddq);
  const Vec qd0 = dq * sd0;
  State x{q0[0], q0[1], q0[2], qd0[0], qd0[1], qd0[2]};
  const auto rhs = [&](const State& s, State& ds, double) {
    Vec q(s[0], s[1], s[2]), qd(s[3], s[4], s[5]), qdd;
    Eigen::Vector2d u;
    computed_torque(c, q, qd, qdd, u);
    for (int i = 0; i < 3; ++i) {
      ds[i] = s[3 + i];
      ds[3 + i] = qdd[i];
    }
  };
  auto stepper = odeint::make_dense_output(1e-12, 1e-12, odeint::runge_kutta_dopri5<State>());
  std::size_t k = 1;
  double max_err = 0.0, max_tau_err = 0.0, max_residual = 0.0;
  stepper.initialize(x, 0.0, 1e-4);
  while (k < red.samples.size()) {
    const double t = red.samples[k].t;
    while (stepper.current_time() < t) stepper.do_step(rhs);
    State xt;
    stepper.calc_state(t, xt);
    max_err = std::max(max_err, std::fabs(xt[0] - red.samples[k].s) + std::fabs(xt[3] - red.samples[k].sd));
    // torques: the reduced model's (inverse dynamics on the lifted motion) vs the computed torque
    Vec q(xt[0], xt[1], xt[2]), qd(xt[3], xt[4], xt[5]), qdd;
    Eigen::Vector2d u;
    computed_torque(c, q, qd, qdd, u);
    const Vec tau = rd.torques(red.samples[k].s, red.samples[k].sd, red.samples[k].sdd);
    max_tau_err = std::max(max_tau_err, (tau.tail<2>() - u).cwiseAbs().maxCoeff());
    max_residual = std::max(max_residual, std::fabs(tau[s_index]));
    ++k;
  }
  CHECK(max_err < 1e-7);
  CHECK(max_tau_err < 1e-5);
  CHECK(max_residual < 1e-9);  // the passive row of τ vanishes on a reduced motion
}

}  // namespace

TEST_CASE("reduced dynamics equal the full model under computed torque", "[analysis][reduced]") {
  const Vec frozen(0.0, 0.0, M_PI / 6);
  SECTION("frozen leg C (saddle): a fall from near the equilibrium") {
    compare_full_and_reduced(VirtualConstraint<M>::frozen(s_index, frozen), -0.50, 0.0, 0.6);
  }
  SECTION("linear constraint theta2c = pi/6 + 3 (phi0 + 0.53)") {
    compare_full_and_reduced(VirtualConstraint<M>::linear(s_index, Vec(0.0, 0.2, M_PI / 6), 2, 3.0, -0.53), -0.45, 0.4, 0.8);
  }
  SECTION("Lagrange generator (quadratic in phi0), both coordinates of leg C moving") {
    auto c = VirtualConstraint<M>::lagrange(s_index, frozen, 2, -0.6, 0.2, -0.3, 0.9, 4.0);
    c.add_polynomial(1, {0.1, 0.5, -2.0}, -0.45);  // theta1c as well
    compare_full_and_reduced(c, -0.55, 0.3, 0.2);
  }
}

TEST_CASE("alpha, beta, gamma by hand for pendulum2 with the rod frozen", "[analysis][reduced]") {
  // eq. 3.18 with d frozen: m d^2 phi'' - m g d sin(phi) = 0: alpha = m d^2, beta = 0, gamma = -m g d sin(phi)
  using P = models::pendulum2;
  const P::Params p;
  const ReducedDynamics<P> rd(p, VirtualConstraint<P>::frozen(1, Eigen::Vector2d(0.9, 0.0)));
  for (double s : {-1.0, 0.0, 0.3, 2.0}) {
    const auto c = rd.coefficients(s);
    CHECK(c.alpha == Approx(p.m * 0.81).epsilon(1e-14));
    CHECK(c.beta == Approx(0.0).margin(1e-14));
    CHECK(c.gamma == Approx(-p.m * p.g * 0.9 * std::sin(s)).margin(1e-13));
  }
  // rod length following phi: d = 0.9 + 0.2 phi: D = diag(m, m d^2), C qd = (-m d phid^2, 2 m d dd phid)
  // passive row: alpha = m d^2, beta = 2 m d * 0.2 (d' = 0.2 per unit phi), gamma = -m g d sin(phi)
  const ReducedDynamics<P> rl(p, VirtualConstraint<P>::linear(1, Eigen::Vector2d(0.9, 0.0), 0, 0.2, 0.0));
  for (double s : {-0.5, 0.4}) {
    const double d = 0.9 + 0.2 * s;
    const auto c = rl.coefficients(s);
    CHECK(c.alpha == Approx(p.m * d * d).epsilon(1e-14));
    CHECK(c.beta == Approx(2 * p.m * d * 0.2).epsilon(1e-14));
    CHECK(c.gamma == Approx(-p.m * p.g * d * std::sin(s)).epsilon(1e-14));
  }
}

TEST_CASE("virtual constraints: values and derivatives", "[analysis][constraint]") {
  const Vec base(0.0, 0.1, 0.2);
  const auto c = VirtualConstraint<M>::lagrange(0, base, 2, -0.6, 0.2, -0.3, 0.9, 4.0);
  Vec q, dq, ddq;
  c.evaluate(-0.6, q, dq, ddq);
  CHECK(q[2] == Approx(0.2).epsilon(1e-14));
  c.evaluate(-0.3, q, dq, ddq);
  CHECK(q[2] == Approx(0.9).epsilon(1e-14));
  CHECK(q[0] == -0.3);
  CHECK(q[1] == 0.1);
  CHECK(dq[0] == 1.0);
  CHECK(ddq[2] == Approx(8.0).epsilon(1e-14));  // 2 k3
  // derivative by central differences
  const double s = -0.41, h = 1e-6;
  Vec qp, qm, d1, d2;
  c.evaluate(s + h, qp, d1, d2);
  c.evaluate(s - h, qm, d1, d2);
  c.evaluate(s, q, dq, ddq);
  CHECK(dq[2] == Approx((qp[2] - qm[2]) / (2 * h)).epsilon(1e-8));
  CHECK_FALSE(c.contains(-0.2));
  CHECK(c.contains(-0.45));
  CHECK_THROWS_AS(VirtualConstraint<M>::lagrange(0, base, 2, 0.1, 0, 0.1, 1, 0), std::invalid_argument);
  CHECK_THROWS_AS(VirtualConstraint<M>::linear(0, base, 0, 1.0, 0.0), std::invalid_argument);  // passive coordinate
}

}  // namespace test_reduced_dynamics
