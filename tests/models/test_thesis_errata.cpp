// docs/thesis-errata.md, as tests: the thesis' printed leg equations
// (eq. 3.10-3.13) are not physically consistent; the derived ones are.
//   (a) eq. 3.10-3.11's D depends on the hip-yaw angle theta1, about a vertical axis
//   (b) eq. 3.12's C with eq. 3.10's D breaks the power balance: Ddot - 2C is not
//       skew-symmetric, so a passive leg without gravity changes its kinetic energy
//   (c) eq. 3.13's g is not the gradient of any potential (its mixed partials differ)
// Each check also runs on the generated leg3 (or its derivation with the
// thesis' simplified inertias i_k * identity) and must pass there.

#include <catch2/catch.hpp>

#include <boost/numeric/odeint.hpp>

#include <cmath>

#include "model_test_support.hpp"
#include "tripodyn/gen/derive.hpp"
#include "tripodyn/gen/model_parser.hpp"

namespace test_thesis_errata {

using namespace tripodyn;
using namespace tripodyn::test;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

// Thesis parameters as in eq. 3.10-3.13: inertias i_k * I3, centres mid-link.
struct Thesis {
  double i1 = 0.1 * 0.01 / 12, i2 = 0.5 * 0.16 / 12, i3 = 0.5 * 0.16 / 12;
  double d2 = 0.4, d3 = 0.4, m2 = 0.5, m3 = 0.5, g = 9.81;

  Matrix3d D(const Vector3d& q) const {  // eq. 3.10, 3.11
    const double c1 = std::cos(q[0]), s1 = std::sin(q[0]), c2 = std::cos(q[1]), c3 = std::cos(q[2]);
    const double psi = i1 * c1 * c1 + i2 * c2 * c2 + i3 * c3 * c3 + d2 * d2 * m2 * c2 * c2 + d2 * d2 * m3 * c1 * c1 +
                       d3 * d3 * m3 * c1 * c1 + d2 * d2 * m2 * s1 * s1 + d2 * d2 * m3 * s1 * s1 + d3 * d3 * m3 * s1 * s1 +
                       2 * d2 * d3 * m3 * c1 * c1 + 2 * d2 * d3 * m3 * s1 * s1;
    const double a = i2 * c2 * c2 + i3 * c3 * c3, b = i3 * c3 * c3;
    Matrix3d m;
    m << psi, a, b, a, a, b, b, b, b;
    return m;
  }
  Matrix3d C(const Vector3d& q, const Vector3d& qd) const {  // eq. 3.12
    const double k1 = std::cos(q[0]) * std::sin(q[0]), k2 = std::cos(q[1]) * std::sin(q[1]),
                 k3 = std::cos(q[2]) * std::sin(q[2]);
    Matrix3d m;
    m << -i1 * k1 * qd[0], -2 * i2 * k2 * qd[1], -2 * i3 * k3 * qd[2],  //
        i2 * k2 * qd[0], -i2 * k2 * qd[1], -2 * i3 * k3 * qd[2],       //
        i3 * k3 * qd[0], i3 * k3 * qd[1], -i3 * k3 * qd[2];
    return m;
  }
  Vector3d gravity(const Vector3d& q) const {  // eq. 3.13
    const double s2 = std::sin(q[1]), c2 = std::cos(q[1]), s3 = std::sin(q[2]), c3 = std::cos(q[2]);
    return {0, g / 2 * (d3 * m3 * s2 * s3 + d3 * m3 * c2 * c3 - d2 * m2 * c2), d3 * g * m3 / 2 * (s2 * s3 - c2 * c3)};
  }
};

// dK/dt of a passive, gravity-free motion: qd^T (Ddot/2 - C) qd
template <class DFun, class CFun>
double power_residual(const DFun& D, const CFun& C, const Vector3d& q, const Vector3d& qd) {
  const double h = 1e-6;
  const Matrix3d Ddot = (D(Vector3d(q + h * qd)) - D(Vector3d(q - h * qd))) / (2 * h);
  return qd.dot((0.5 * Ddot - C(q, qd)) * qd);
}

// Kinetic energy after integrating D qdd = -C qd (no gravity, no torque) for `T` seconds.
template <class DFun, class CFun>
double kinetic_drift(const DFun& D, const CFun& C, Vector3d q0, Vector3d qd0, double T) {
  using State = std::array<double, 6>;
  State x{q0[0], q0[1], q0[2], qd0[0], qd0[1], qd0[2]};
  auto rhs = [&](const State& s, State& dx, double) {
    const Vector3d q(s[0], s[1], s[2]), qd(s[3], s[4], s[5]);
    const Vector3d qdd = testing::ldlt_solve(D(q), -C(q, qd) * qd);
    for (int i = 0; i < 3; ++i) {
      dx[static_cast<std::size_t>(i)] = qd[i];
      dx[static_cast<std::size_t>(i + 3)] = qdd[i];
    }
  };
  boost::numeric::odeint::integrate_const(boost::numeric::odeint::runge_kutta4<State>(), rhs, x, 0.0, T, 1e-4);
  const Vector3d q(x[0], x[1], x[2]), qd(x[3], x[4], x[5]);
  const double K0 = 0.5 * qd0.dot(D(q0) * qd0), K1 = 0.5 * qd.dot(D(q) * qd);
  return std::fabs(K1 - K0) / K0;
}

}  // namespace

TEST_CASE("thesis eq. 3.10-3.11: D depends on the hip yaw; the derived D does not", "[errata]") {
  const Thesis th;
  using M = models::leg3;
  const Vector3d q(0.3, 0.5, -0.7);
  Vector3d q_yawed = q;
  q_yawed[0] += 0.8;
  const double thesis_change = (th.D(q) - th.D(q_yawed)).cwiseAbs().maxCoeff();
  const double derived_change = (Eval<M>(q).D() - Eval<M>(q_yawed).D()).cwiseAbs().maxCoeff();
  CHECK(thesis_change > 1e-4);
  CHECK(derived_change < 1e-15);

  // The same simplification as the thesis (inertias i_k * identity), derived
  // by tripodyn-gen: its D differs from eq. 3.10 too.
  const std::string text = R"(model: leg3_thesis
parameters: {g: 9.81, r: 0, d1: 0, d2: 0.4, d3: 0.4, m1: 0.1, m2: 0.5, m3: 0.5}
derived: {i1: m1*0.01/12, i2: m2*0.16/12, i3: m3*0.16/12}
coordinates: [q1, q2, q3]
frames:
  - {name: hip,   parent: world, theta: q1, a: d1, alpha: -pi/2}
  - {name: thigh, parent: hip,   theta: q2, a: d2}
  - {name: shank, parent: thigh, theta: q3, a: d3}
bodies:
  - {name: thigh, frame: thigh, mass: m2, com: [-d2/2, 0, 0], inertia: {diag: [i2, i2, i2]}}
  - {name: shank, frame: shank, mass: m3, com: [-d3/2, 0, 0], inertia: {diag: [i3, i3, i3]}}
)";
  auto parsed = gen::parse_model_text(text, "leg3_thesis.yaml");
  REQUIRE(parsed.model);
  const gen::DerivedModel model = gen::derive(*parsed.model);
  GiNaC::exmap values;
  for (int k = 0; k < 3; ++k) {
    values[model.tree.in.s[static_cast<std::size_t>(k)]] = std::sin(q[k]);
    values[model.tree.in.c[static_cast<std::size_t>(k)]] = std::cos(q[k]);
  }
  for (const auto& p : model.spec.parameters) values[p.symbol] = GiNaC::evalf(p.value);
  Matrix3d derived;
  const auto& outs = model.function("mass_matrix").outputs;
  for (std::size_t i = 0; i < 9; ++i) derived.data()[i] = model.program.evaluate(outs[i].second, values);
  CHECK((derived - th.D(q)).cwiseAbs().maxCoeff() > 1e-3);
}

TEST_CASE("thesis eq. 3.12: C breaks the power balance; the derived C keeps it", "[errata]") {
  const Thesis th;
  using M = models::leg3;
  auto thesis_D = [&](const Vector3d& q) { return th.D(q); };
  auto thesis_C = [&](const Vector3d& q, const Vector3d& qd) { return th.C(q, qd); };
  auto derived_D = [](const Vector3d& q) { return Eval<M>(q).D(); };
  auto derived_C = [](const Vector3d& q, const Vector3d& qd) { return Eval<M>(q).C(qd); };
  const Vector3d q(0.3, 0.5, -0.7), qd(1.0, -0.8, 1.5);
  CHECK(std::fabs(power_residual(thesis_D, thesis_C, q, qd)) > 1e-3);
  CHECK(std::fabs(power_residual(derived_D, derived_C, q, qd)) < 1e-8);
  // one second of passive, gravity-free motion
  const double thesis_drift = kinetic_drift(thesis_D, thesis_C, q, qd, 1.0);
  const double derived_drift = kinetic_drift(derived_D, derived_C, q, qd, 1.0);
  INFO("relative change of kinetic energy: thesis " << thesis_drift << ", derived " << derived_drift);
  CHECK(thesis_drift > 0.05);
  CHECK(derived_drift < 1e-8);
}

TEST_CASE("thesis eq. 3.13: g is not a gradient; the derived g is", "[errata]") {
  const Thesis th;
  using M = models::leg3;
  const Vector3d q(0.3, 0.5, -0.7);
  const double h = 1e-6;
  auto mixed = [&](auto&& g) {  // dg2/dq3 - dg3/dq2
    Vector3d a = q, b = q, c = q, d = q;
    a[2] += h;
    b[2] -= h;
    c[1] += h;
    d[1] -= h;
    return (g(a)[1] - g(b)[1]) / (2 * h) - (g(c)[2] - g(d)[2]) / (2 * h);
  };
  CHECK(std::fabs(mixed([&](const Vector3d& x) { return th.gravity(x); })) > 0.1);
  CHECK(std::fabs(mixed([](const Vector3d& x) { return Vector3d(Eval<M>(x).g()); })) < 1e-6);
}

}  // namespace test_thesis_errata
