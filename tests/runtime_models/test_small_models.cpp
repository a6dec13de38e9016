// The runtime on the smallest shapes a generated model can have: no contact
// point (arm2_free, pendulum1_baked, free_body), one coordinate
// (pendulum1_baked, slider1_contact), no runtime parameter (pendulum1_baked,
// slider1_contact), a fixed base or a floating one (free_body). Data<M> and
// every algorithm must compile for each of them; the expected values are
// closed forms of the model files in tests/runtime_models/models/.
#include <catch2/catch.hpp>

#include <cmath>

#include "arm2_free.hpp"
#include "dense_linear_algebra.hpp"
#include "free_body.hpp"
#include "pendulum1_baked.hpp"
#include "slider1_contact.hpp"
#include "tripodyn/constrained_dynamics.hpp"
#include "tripodyn/contact_ik.hpp"
#include "tripodyn/energy.hpp"
#include "tripodyn/forward_dynamics.hpp"
#include "tripodyn/impact.hpp"
#include "tripodyn/linearization.hpp"
#include "tripodyn/simulate.hpp"

namespace test_small_models {

using namespace tripodyn;
using tripodyn::models::arm2_free;
using tripodyn::models::free_body;
using tripodyn::models::pendulum1_baked;
using tripodyn::models::slider1_contact;

namespace {

constexpr double g0 = 9.81;

/// Every runtime entry point instantiated for M, with a state of `q`.
template <class M>
void run_every_algorithm(const Vector<M>& q) {
  Data<M> data;
  const Vector<M> qd = Vector<M>::Constant(0.3), tau = Vector<M>::Zero();
  REQUIRE(forward_dynamics<M>(data, q, qd, tau).ok());
  CHECK(data.qdd.allFinite());
  CHECK(std::isfinite(mechanical_energy<M>(data, q, qd)));
  const auto none = ContactSet<M>{};
  const auto c = constrained_dynamics<M>(data, q, qd, tau, none);
  REQUIRE(c.ok());
  CHECK(data.lambda.size() == 0);
  const auto all = ContactSet<M>::all();
  const auto impact = resolve_impact<M>(data, q, qd, all);
  CHECK(impact.status != Status::invalid_argument);
  CHECK(impact.qd_plus.allFinite());
  const auto sim = simulate<M>(data, q, qd, tau, 0.0, 0.05);
  CHECK(sim.ok());
  LinearizationData<M> lin;
  CHECK(linearized_forward_dynamics<M>(data, q, qd, tau, lin).ok());
  CHECK(lin.A.allFinite());
  CHECK(lin.B.allFinite());
}

}  // namespace

TEST_CASE("pendulum1_baked: D = m l^2 + Ixx and g = m g l sin(phi)", "[small_models]") {
  using M = pendulum1_baked;
  STATIC_REQUIRE(M::nq == 1);
  STATIC_REQUIRE(M::n_contacts == 0);
  STATIC_REQUIRE(M::n_params == 0);
  const double m = 2, l = 0.7, Ixx = 0.01;
  Data<M> data;
  for (double phi : {-2.0, -0.4, 0.0, 0.9, 2.5}) {
    Vector<M> q, qd, tau;
    q << phi;
    qd << 1.3;
    tau << 0.25;
    REQUIRE(forward_dynamics<M>(data, q, qd, tau).ok());
    const double expected = (0.25 - m * g0 * l * std::sin(phi)) / (m * l * l + Ixx);
    CHECK(data.qdd[0] == Approx(expected).epsilon(1e-14));
    const double energy = 0.5 * (m * l * l + Ixx) * 1.3 * 1.3 - m * g0 * l * std::cos(phi);
    CHECK(mechanical_energy<M>(data, q, qd) == Approx(energy).epsilon(1e-14));
  }
  Vector<M> q;
  q << 0.4;
  run_every_algorithm<M>(q);
}

TEST_CASE("pendulum1_baked: a passive swing keeps its energy", "[small_models]") {
  using M = pendulum1_baked;
  Data<M> data;
  Vector<M> q, qd;
  q << 1.0;
  qd << 0.0;
  const double e0 = mechanical_energy<M>(data, q, qd);
  SimulationOptions opt;
  opt.dt = 1e-3;
  const auto r = simulate<M>(data, q, qd, Vector<M>::Zero(), 0.0, 2.0, NoObserver{}, opt);
  REQUIRE(r.ok());
  CHECK(mechanical_energy<M>(data, r.q, r.qd) == Approx(e0).epsilon(1e-6));
}

TEST_CASE("slider1_contact: one coordinate and one contact", "[small_models]") {
  using M = slider1_contact;
  STATIC_REQUIRE(M::nq == 1);
  STATIC_REQUIRE(M::n_contacts == 1);
  STATIC_REQUIRE(M::n_params == 0);
  const double m = 3;
  Data<M> data;
  Vector<M> q, qd, tau;
  q << 0.1;
  qd << 0.0;
  tau << 5.0;
  REQUIRE(forward_dynamics<M>(data, q, qd, tau).ok());
  CHECK(data.qdd[0] == Approx(5.0 / m - g0).epsilon(1e-14));
  // the pad's Jacobian (0, 0, 1) has two zero rows: pinning it in 3-D is a
  // rank-deficient constraint, which the runtime reports instead of a q̈
  const auto c = constrained_dynamics<M>(data, q, qd, tau, ContactSet<M>::all());
  CHECK(c.status == Status::singular_contact_constraints);
  CHECK(std::isnan(data.qdd[0]));
  qd << -2.0;
  const auto impact = impact_map<M>(data, q, qd, ContactSet<M>::all(), 0.0);
  CHECK(impact.status == Status::singular_contact_constraints);
  // contact IK: the pad at height 0.25 means s = 0.35
  Vector<M> q0;
  q0 << 0.0;
  const auto ik = solve_contact_ik<M>(data.constants(), 0, Vector3(0, 0, 0.25), q0);
  REQUIRE(ik.ok());
  CHECK(ik.q[0] == Approx(0.35).epsilon(1e-12));
  run_every_algorithm<M>(q);
}

TEST_CASE("arm2_free: fixed base, runtime parameters, no contacts", "[small_models]") {
  using M = arm2_free;
  STATIC_REQUIRE(M::nq == 2);
  STATIC_REQUIRE(M::n_contacts == 0);
  // D of the planar arm about parallel y axes, closed form: link 1 a rod
  // segment with com at l1/2, link 2 with com a = 0.2 below the elbow.
  const double l1 = 0.5, m1 = 1.5, m2 = 0.8, a = 0.2, I1 = 0.03, I2 = 0.01;
  Data<M> data;
  Vector<M> q, qd, tau;
  q << 0.7, -1.1;
  qd << 0.0, 0.0;
  tau << 0.0, 0.0;
  const double c2 = std::cos(q[1]);
  Eigen::Matrix2d D;
  D(0, 0) = I1 + m1 * l1 * l1 / 4 + I2 + m2 * (l1 * l1 + a * a + 2 * l1 * a * c2);
  D(0, 1) = D(1, 0) = I2 + m2 * (a * a + l1 * a * c2);
  D(1, 1) = I2 + m2 * a * a;
  // gravity: V = -g (m1 l1/2 cos q1 + m2 (l1 cos q1 + a cos(q1 + q2)))
  Eigen::Vector2d gq(g0 * (m1 * l1 / 2 * std::sin(q[0]) + m2 * (l1 * std::sin(q[0]) + a * std::sin(q[0] + q[1]))),
                     g0 * m2 * a * std::sin(q[0] + q[1]));
  REQUIRE(forward_dynamics<M>(data, q, qd, tau).ok());
  const Eigen::Vector2d expected = testing::ldlt_solve(D, -gq);
  CHECK((data.qdd - expected).norm() <= 1e-13 * (1 + expected.norm()));
  // runtime parameters change the answer without generating again
  M::Params heavier;
  heavier.m2 = 2 * heavier.m2;
  data.set_params(heavier);
  REQUIRE(forward_dynamics<M>(data, q, qd, tau).ok());
  CHECK((data.qdd - expected).norm() > 1e-3);
  run_every_algorithm<M>(q);
}

TEST_CASE("free_body: floating base without contacts falls freely", "[small_models]") {
  using M = free_body;
  STATIC_REQUIRE(M::nq == 6);
  STATIC_REQUIRE(M::n_contacts == 0);
  Data<M> data;
  Vector<M> q, qd = Vector<M>::Zero(), tau = Vector<M>::Zero();
  q << 0.3, -0.2, 1.0, 0.4, -0.3, 0.2;
  // at rest, without torques, the body does not turn and every point of it
  // (its frame's origin too) accelerates with -g along z
  REQUIRE(forward_dynamics<M>(data, q, qd, tau).ok());
  Vector<M> expected;
  expected << 0, 0, -g0, 0, 0, 0;
  CHECK((data.qdd - expected).norm() <= 1e-12);
  run_every_algorithm<M>(q);
}

}  // namespace test_small_models
