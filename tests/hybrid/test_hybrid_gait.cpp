// The kick-and-swing gait of tripod15 (tripodyn/gait/):
// the leg relabelling is a symmetry (the same feet, energies and foot
// velocities, checked with the model's own kinematics) whose third power is
// the identity; the section's chart inverts its lift; the return map's
// fixed point (P(s*) computed again here), its Jacobian by central
// differences at two steps, the Floquet multipliers' independence of that
// step, stability, and that DP acts through the feet's triangle alone.
#include <catch2/catch.hpp>

#include <cmath>

#include "dense_linear_algebra.hpp"
#include "tripod15_gait.hpp"
#include "tripodyn/tripodyn.hpp"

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
  // the feet land where they stood: the triangle that repeats under the relabelling is equilateral
  const Eigen::Vector4d f = feet_geometry(x);
  CHECK(std::abs(f(0) - f(1)) < 1e-4);
  CHECK(std::abs(f(1) - f(2)) < 1e-4);
  // the hold before the kick forgets all but the feet: DP is small on the perturbations that keep the
  // triangle and the platform's yaw relative to it (the null space of their derivative, 11 of 15); DP's fifth
  // singular value is 1e-3 of its first, and the triangle's four numbers span its four leading directions to
  // a few 1e-3
  Eigen::Matrix<double, 4, 15> DG;
  for (int i = 0; i < 15; ++i) {
    Eigen::VectorXd a = x, b = x;
    a(i) += 1e-6;
    b(i) -= 1e-6;
    DG.col(i) = (feet_geometry(a) - feet_geometry(b)) / 2e-6;
  }
  const Eigen::MatrixXd keep = tripodyn::testing::null_space(DG);
  REQUIRE(keep.cols() == 11);
  const Eigen::MatrixXd basis = keep.householderQr().householderQ() * Eigen::MatrixXd::Identity(15, 11);
  CHECK((*J1 * basis).norm() <= 1e-2 * J1->norm());
  const Eigen::VectorXcd m1 = tripodyn::floquet_multipliers(*J1), m2 = tripodyn::floquet_multipliers(*J2);
  // moduli (a conjugate pair may come in either order); the map's own error ε ~ 1e-10 is ε/h ~ 1e-4 at h = 1e-6
  for (int i = 0; i < m1.size(); ++i) CHECK(std::abs(std::abs(m1(i)) - std::abs(m2(i))) < 1e-3);
  // find_gait_fixed_point's DP and multipliers come from the variational equations: they are the differences'
  CHECK((g.newton.jacobian - *J1).norm() <= 1e-4 * J1->norm());
  REQUIRE(g.multipliers.size() == m1.size());
  for (int i = 0; i < m1.size(); ++i) CHECK(std::abs(std::abs(g.multipliers(i)) - std::abs(m1(i))) < 1e-3);
}
