// The kick-and-swing gait of tripod15 (tripodyn/gait/):
// the leg relabelling is a symmetry (the same feet, energies and foot
// velocities, checked with the model's own kinematics) whose third power is
// the identity; the section's chart inverts its lift; the return map's
// fixed point (P(s*) computed again here), its Jacobian by central
// differences at two steps, the Floquet multipliers' independence of that
// step, stability, the feet's triangle as the step's rigid motion makes it,
// and that the hold before the kick forgets the rest of the state as fast as
// its closed loop, linearised here, says.
#include <catch2/catch.hpp>

#include <cmath>

#include "dense_linear_algebra.hpp"
#include "tripod15_gait.hpp"
#include "tripodyn/tripodyn.hpp"

namespace test_hybrid_gait {

using namespace tripodyn::gait;

namespace {

using M = tripodyn::models::tripod15;
using Vec = tripodyn::Vector<M>;
constexpr int leg_A = tripodyn::gait::leg_A<M>, leg_B = tripodyn::gait::leg_B<M>;
Vec posture() { return tripodyn::gait::posture<M>({}); }

/// A state of three-leg stance off every symmetry: tilted, turned, moving.
void generic_state(Vec& q, Vec& qd) {
  q = posture();
  q.head<6>() << 0.3, -0.2, 0.58, 0.7, 0.05, -0.03;
  q.segment<3>(leg_A) += Eigen::Vector3d(0.02, -0.01, 0.03);
  q.segment<3>(leg_B) += Eigen::Vector3d(-0.04, 0.02, 0.01);
  for (int i = 0; i < M::nq; ++i) qd(i) = 0.1 * std::sin(1.0 + 2.3 * i);
}

/// The feet's triangle up to a rigid motion (its three sides) and the platform's yaw relative to it (the
/// direction from the feet's centroid to foot C, the platform's yaw being 0 on the section), of s.
Eigen::Vector4d feet_geometry(const Eigen::VectorXd& s) {
  tripodyn::Data<M> d;
  Vec q, qd;
  section_lift<M>(SectionCoordinates(s), q, qd, d);
  Eigen::Vector3d p[3];
  for (int k = 0; k < 3; ++k) p[k] = tripodyn::contact_position(d, q, k);
  const Eigen::Vector3d c = (p[0] + p[1] + p[2]) / 3.0;
  return {(p[0] - p[1]).norm(), (p[1] - p[2]).norm(), (p[2] - p[0]).norm(), std::atan2(p[2].y() - c.y(), p[2].x() - c.x())};
}

/// The hold's closed loop linearised at its equilibrium: the legs at R (the stance reference of the feet where
/// they stand), at rest, where the static torques leave q̈ = 0. ẋ = A x on the pinned chain's tangent,
/// x = (v, v̇) with q − R = N v, N an orthonormal basis of the feet's Jacobian's null space (the flow keeps it:
/// J δq̈ = 0 there). ∂q̈/∂q and ∂q̈/∂q̇ are central differences of the constrained dynamics under
/// τ = −kp (q − R) − kd q̇ + static torques, the hold's law at its full gains.
Eigen::MatrixXd hold_linearisation(tripodyn::gait::StepController<M>& control, const Vec& R) {
  const StepParameters& p = control.parameters();
  tripodyn::Data<M> d;
  const auto qdd = [&](const Vec& q, const Vec& qd) {
    Vec tau = -p.kp * (q - R) - p.kd * qd + control.static_torques(q);
    tau.head<6>().setZero();
    REQUIRE(tripodyn::constrained_dynamics(d, q, qd, tau, tripodyn::Mode<M>::all()).ok());
    return Vec(d.qdd);
  };
  CHECK(qdd(R, Vec::Zero()).norm() < 1e-9);  // an equilibrium
  Eigen::Matrix<double, 9, M::nq> J;
  for (int k = 0; k < 3; ++k) J.middleRows<3>(3 * k) = tripodyn::contact_jacobian(d, R, k);
  const Eigen::MatrixXd K = tripodyn::testing::null_space(J);
  REQUIRE(K.cols() == 6);
  const Eigen::MatrixXd N = K.householderQr().householderQ() * Eigen::MatrixXd::Identity(M::nq, 6);
  Eigen::MatrixXd Aq(M::nq, 6), Av(M::nq, 6);
  const double h = 1e-6;
  for (int i = 0; i < 6; ++i) {
    const Vec u = N.col(i);
    Aq.col(i) = (qdd(R + h * u, Vec::Zero()) - qdd(R - h * u, Vec::Zero())) / (2 * h);
    Av.col(i) = (qdd(R, h * u) - qdd(R, -h * u)) / (2 * h);
  }
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(12, 12);
  A.topRightCorner(6, 6).setIdentity();
  A.bottomLeftCorner(6, 6) = N.transpose() * Aq;
  A.bottomRightCorner(6, 6) = N.transpose() * Av;
  return A;
}

/// The section's chart of the state the hold before the kick leaves at kick_start, from s.
Eigen::VectorXd after_hold(const Eigen::VectorXd& s) {
  tripodyn::Data<M> d;
  Vec q, qd;
  REQUIRE(section_lift<M>(SectionCoordinates(s), q, qd, d));
  tripodyn::gait::StepController<M> control(gait_parameters());
  control.settle_from(q);
  const auto r = tripodyn::simulate_hybrid(d, q, qd, tripodyn::Mode<M>::all(), control, 0.0, gait_parameters().kick_start,
                                           [](double, const Vec&, const Vec&, tripodyn::Mode<M>) { return true; },
                                           step_options<M>(M::Params{}));
  REQUIRE(r.ok());
  REQUIRE(r.events.empty());
  Vec q1 = r.q, qd1 = r.qd;
  to_canonical_frame<M>(q1, qd1);
  return section_chart<M>(q1, qd1);
}

}  // namespace

TEST_CASE("gait: the leg relabelling describes the same robot, and three of them are the identity", "[hybrid][gait]") {
  for (int k = 0; k < 3; ++k)  // the symmetry's condition: each leg's mount turned by the same angle
    CHECK(std::remainder(M::legs[relabelled_foot(k)].mount_angle - M::legs[k].mount_angle - relabelling_turn<M>(),
                         2 * M_PI) == Approx(0.0).margin(1e-15));
  tripodyn::Data<M> d;
  Vec q, qd;
  generic_state(q, qd);
  Vec q1 = q, qd1 = qd;
  relabel<M>(q1, qd1);
  for (int k = 0; k < 3; ++k) {
    const int old = relabelled_foot(k);
    CHECK((tripodyn::contact_position(d, q1, k) - tripodyn::contact_position(d, q, old)).norm() < 1e-12);
    CHECK((tripodyn::contact_jacobian(d, q1, k) * qd1 - tripodyn::contact_jacobian(d, q, old) * qd).norm() < 1e-12);
  }
  CHECK(tripodyn::kinetic_energy(d, q1, qd1) == Approx(tripodyn::kinetic_energy(d, q, qd)).epsilon(1e-12));
  CHECK(tripodyn::potential_energy(d, q1) == Approx(tripodyn::potential_energy(d, q)).epsilon(1e-12));
  relabel<M>(q1, qd1);
  relabel<M>(q1, qd1);
  q1(3) = std::remainder(q1(3) - q(3), 2 * M_PI) + q(3);  // the frame turned by 2π
  CHECK((q1 - q).norm() < 1e-12);
  CHECK((qd1 - qd).norm() < 1e-12);
}

TEST_CASE("gait: the canonical frame is a rigid motion the dynamics does not see", "[hybrid][gait]") {
  tripodyn::Data<M> d;
  Vec q, qd;
  generic_state(q, qd);
  Vec q1 = q, qd1 = qd;
  to_canonical_frame<M>(q1, qd1);
  CHECK(q1.head<2>().norm() == 0.0);
  CHECK(q1(3) == 0.0);
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d p = tripodyn::contact_position(d, q, k), p1 = tripodyn::contact_position(d, q1, k);
    CHECK(p1.z() == Approx(p.z()).margin(1e-13));  // heights kept, horizontal distances to the platform kept
    CHECK((p1 - q1.head<3>()).head<2>().norm() == Approx((p - q.head<3>()).head<2>().norm()).epsilon(1e-12));
    CHECK((tripodyn::contact_jacobian(d, q1, k) * qd1).norm() ==
          Approx((tripodyn::contact_jacobian(d, q, k) * qd).norm()).epsilon(1e-12));
  }
  CHECK(tripodyn::kinetic_energy(d, q1, qd1) == Approx(tripodyn::kinetic_energy(d, q, qd)).epsilon(1e-12));
}

TEST_CASE("gait: the section's lift puts the feet on the ground at rest, and the chart inverts it", "[hybrid][gait]") {
  tripodyn::Data<M> d;
  SectionCoordinates s = rest_section<M>();
  s.head<9>() += 0.01 * SectionCoordinates::LinSpaced(-1.0, 1.0).head<9>();
  s.tail<6>() << 0.05, -0.02, 0.01, 0.1, -0.2, 0.15;
  Vec q, qd;
  REQUIRE(section_lift<M>(s, q, qd, d));
  for (int k = 0; k < 3; ++k) {
    CHECK(std::abs(tripodyn::contact_position(d, q, k).z()) < 1e-13);
    CHECK((tripodyn::contact_jacobian(d, q, k) * qd).norm() < 1e-12);
  }
  CHECK((section_chart<M>(q, qd) - s).norm() == 0.0);
}

TEST_CASE("gait: a fixed point of the step's return map, its Jacobian and Floquet multipliers", "[hybrid][gait]") {
  const GaitFixedPoint g = find_gait_fixed_point<M>();
  INFO(g.newton.reason);
  REQUIRE(g.newton.converged);
  const auto P = gait_map<M>(gait_parameters());
  const Eigen::VectorXd x = g.newton.x;
  const auto px = P(x);
  REQUIRE(px);
  CHECK((*px - x).norm() <= 1e-9);
  double landing_miss = 0.0;  // |C' − C|: foot C's landing point from where it stood
  // the orbit is periodic in the full state, not only in the chart: the state the step lands in, relabelled and
  // in the canonical frame, is lift(s*) (a chart that dropped a knee would lift a foot standing elsewhere)
  {
    tripodyn::Data<M> d;
    Vec q0, qd0;
    REQUIRE(section_lift<M>(SectionCoordinates(x), q0, qd0, d));
    tripodyn::gait::StepController<M> control(gait_parameters());
    control.settle_from(q0);
    bool swung = false;
    const auto stop = [&](double, const Vec&, const Vec&, tripodyn::Mode<M> mode) {
      swung = swung || mode == tripodyn::Mode<M>::of({0, 1});
      return !(swung && mode == tripodyn::Mode<M>::all());
    };
    const auto r = tripodyn::simulate_hybrid(d, q0, qd0, tripodyn::Mode<M>::all(), control, 0.0, 3.3, stop,
                                             step_options<M>(M::Params{}));
    REQUIRE(r.events.size() == 2);
    Vec q1 = r.events[1].q, qd1 = r.events[1].qd_after;
    relabel<M>(q1, qd1);
    to_canonical_frame<M>(q1, qd1);
    CHECK((q1 - q0).norm() <= 1e-9);
    CHECK((qd1 - qd0).norm() <= 1e-8);
    CHECK(tripodyn::mechanical_energy(d, q1, qd1) == Approx(tripodyn::mechanical_energy(d, q0, qd0)).epsilon(1e-10));
    landing_miss = (tripodyn::contact_position(d, r.events[1].q, 2) - tripodyn::contact_position(d, q0, 2)).norm();
  }
  CHECK(g.step.ok);
  CHECK(g.step.min_normal_force > 1.0);  // the stance feet push throughout
  for (int i = 0; i < g.multipliers.size(); ++i) CHECK(std::abs(g.multipliers(i)) < 1.0);  // stable
  CHECK(std::abs(g.step.yaw_turn - 2 * M_PI / 3) < 0.05);  // the relabelling's turn, and the step's own yaw
  // DP at two steps (central differences: truncation O(h^2), the map's integration error O(eps/h))
  const auto J1 = tripodyn::central_difference_jacobian(P, x, 1e-5);
  const auto J2 = tripodyn::central_difference_jacobian(P, x, 1e-6);
  REQUIRE(J1);
  REQUIRE(J2);
  CHECK((*J1 - *J2).norm() <= 1e-4 * J1->norm());
  // the step's rigid motion g (a fixed point: the relabelled landing state is the start's) takes the feet
  // (A, B, C) to (B, C', A), C' where foot C lands, A and B pinned: |AB| = |CA|, |BC'| = |AB| and |C'A| = |BC|,
  // so ||AB| − |BC|| = ||BC'| − |BC|| ≤ |CC'| (the triangle inequality): the triangle is equilateral as far as
  // foot C lands where it stood
  const Eigen::Vector4d f = feet_geometry(x);
  INFO("sides " << f.head<3>().transpose() << ", foot C lands " << landing_miss << " m from where it stood");
  CHECK(std::abs(f(0) - f(2)) < 1e-9);
  CHECK(std::abs(f(0) - f(1)) <= landing_miss + 1e-9);
  CHECK(landing_miss < 0.01 * f(0));
  // the hold before the kick (kick_start, the legs held near critical damping, the static torques fed forward)
  // forgets what the feet do not fix as fast as its slowest closed-loop mode decays, e^(−σ T): its
  // linearisation at the equilibrium of the feet of s* gives σ (the platform swaying on the pinned legs)
  const double T = gait_parameters().kick_start;
  double sigma = 0.0;
  {
    tripodyn::Data<M> d;
    Vec q0, qd0;
    REQUIRE(section_lift<M>(SectionCoordinates(x), q0, qd0, d));
    tripodyn::gait::StepController<M> control(gait_parameters());
    const Eigen::VectorXcd lambda = tripodyn::testing::eigenvalues(hold_linearisation(control, control.stance_reference(q0)));
    sigma = -lambda.real().maxCoeff();
    INFO("hold's closed-loop eigenvalues " << lambda.transpose());
    REQUIRE(sigma > 0.0);  // the hold is stable
  }
  const double forget = std::exp(-sigma * T);
  INFO("slowest mode " << -sigma << " /s: e^(-sigma T) = " << forget);
  // the platform's rates (the feet and the posture unchanged, so the reference too): the state the hold leaves
  {
    Eigen::MatrixXd H(15, 6);
    const double h = 1e-5;
    for (int i = 0; i < 6; ++i) {
      Eigen::VectorXd a = x, b = x;
      a(9 + i) += h;
      b(9 + i) -= h;
      H.col(i) = (after_hold(a) - after_hold(b)) / (2 * h);
    }
    INFO("the hold's derivative in the platform's rates, norm " << H.norm());
    CHECK(H.norm() <= forget);
  }
  // the step: DP's multipliers beyond the four of the feet's triangle and the platform's yaw relative to it
  // (where the feet stand, which no hold forgets) are what the hold leaves
  const Eigen::VectorXcd m1 = tripodyn::floquet_multipliers(*J1), m2 = tripodyn::floquet_multipliers(*J2);
  // moduli (a conjugate pair may come in either order); the map's own error ε ~ 1e-10 is ε/h ~ 1e-4 at h = 1e-6
  for (int i = 0; i < m1.size(); ++i) CHECK(std::abs(std::abs(m1(i)) - std::abs(m2(i))) < 1e-3);
  INFO("multipliers " << m1.cwiseAbs().transpose());
  for (int i = 4; i < m1.size(); ++i) CHECK(std::abs(m1(i)) <= forget);
  // find_gait_fixed_point's DP and multipliers come from the variational equations: they are the differences'
  CHECK((g.newton.jacobian - *J1).norm() <= 1e-4 * J1->norm());
  REQUIRE(g.multipliers.size() == m1.size());
  for (int i = 0; i < m1.size(); ++i) CHECK(std::abs(std::abs(g.multipliers(i)) - std::abs(m1(i))) < 1e-3);
}

}  // namespace test_hybrid_gait
