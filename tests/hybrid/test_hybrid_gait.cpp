// The kick-and-swing gait of tripod15 (examples/kick_and_swing/gait_*.hpp):
// the leg relabelling is a symmetry (the same feet, energies and foot
// velocities, checked with the model's own kinematics) whose third power is
// the identity; the section's chart inverts its lift.
#include <catch2/catch.hpp>

#include <cmath>

#include "gait_fixed_point.hpp"

using namespace kick_and_swing;

namespace {

/// A state of three-leg stance off every symmetry: tilted, turned, moving.
void generic_state(Vec& q, Vec& qd) {
  q = posture();
  q.head<6>() << 0.3, -0.2, 0.58, 0.7, 0.05, -0.03;
  q.segment<3>(leg_A) += Eigen::Vector3d(0.02, -0.01, 0.03);
  q.segment<3>(leg_B) += Eigen::Vector3d(-0.04, 0.02, 0.01);
  for (int i = 0; i < M::nq; ++i) qd(i) = 0.1 * std::sin(1.0 + 2.3 * i);
}

}  // namespace

TEST_CASE("gait: the leg relabelling describes the same robot, and three of them are the identity", "[hybrid][gait]") {
  for (int k = 0; k < 3; ++k)  // the symmetry's condition: each leg's mount turned by the same angle
    CHECK(std::remainder(M::legs[relabelled_foot(k)].mount_angle - M::legs[k].mount_angle - relabelling_turn(),
                         2 * M_PI) == Approx(0.0).margin(1e-15));
  tripodyn::Data<M> d;
  Vec q, qd;
  generic_state(q, qd);
  Vec q1 = q, qd1 = qd;
  relabel(q1, qd1);
  for (int k = 0; k < 3; ++k) {
    const int old = relabelled_foot(k);
    CHECK((tripodyn::contact_position(d, q1, k) - tripodyn::contact_position(d, q, old)).norm() < 1e-12);
    CHECK((tripodyn::contact_jacobian(d, q1, k) * qd1 - tripodyn::contact_jacobian(d, q, old) * qd).norm() < 1e-12);
  }
  CHECK(tripodyn::kinetic_energy(d, q1, qd1) == Approx(tripodyn::kinetic_energy(d, q, qd)).epsilon(1e-12));
  CHECK(tripodyn::potential_energy(d, q1) == Approx(tripodyn::potential_energy(d, q)).epsilon(1e-12));
  relabel(q1, qd1);
  relabel(q1, qd1);
  q1(3) = std::remainder(q1(3) - q(3), 2 * M_PI) + q(3);  // the frame turned by 2π
  CHECK((q1 - q).norm() < 1e-12);
  CHECK((qd1 - qd).norm() < 1e-12);
}

TEST_CASE("gait: the canonical frame is a rigid motion the dynamics does not see", "[hybrid][gait]") {
  tripodyn::Data<M> d;
  Vec q, qd;
  generic_state(q, qd);
  Vec q1 = q, qd1 = qd;
  to_canonical_frame(q1, qd1);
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
  SectionCoordinates s = rest_section();
  s.head<9>() += 0.01 * SectionCoordinates::LinSpaced(-1.0, 1.0).head<9>();
  s.tail<6>() << 0.05, -0.02, 0.01, 0.1, -0.2, 0.15;
  Vec q, qd;
  REQUIRE(section_lift(s, q, qd, d));
  for (int k = 0; k < 3; ++k) {
    CHECK(std::abs(tripodyn::contact_position(d, q, k).z()) < 1e-13);
    CHECK((tripodyn::contact_jacobian(d, q, k) * qd).norm() < 1e-12);
  }
  CHECK((section_chart(q, qd) - s).norm() == 0.0);
}
