// The hybrid simulator on another generated model: leg3 (a leg on a fixed
// platform, docs/model-definitions.md) swinging down under gravity until its
// foot touches the plane of the platform. Three coordinates, one foot:
// pinned, the foot's Jacobian is square, so the impact (e = 0) stops the leg
// (q̇⁺ = 0, K⁺ = 0) and the stance is still.
#include <catch2/catch.hpp>

#include <cmath>

#include "leg3.hpp"
#include "tripodyn/tripodyn.hpp"

namespace test_hybrid_models {

using namespace tripodyn;
using L3 = tripodyn::models::leg3;

TEST_CASE("leg3 swinging down lands on its foot, which stops it", "[hybrid][leg3]") {
  Data<L3> data;
  const Vector<L3> q0(0.0, -0.6, 0.3);  // foot at z = 0.4 sin 0.6 + 0.4 sin 0.3 > 0 (eq. 3.4: z = −(d2 s2 + d3 s23))
  REQUIRE(contact_position(data, q0, 0).z() == Approx(0.4 * std::sin(0.6) + 0.4 * std::sin(0.3)));
  HybridOptions<L3> opt;
  opt.dt = 1e-3;
  double lowest = 1.0;
  const auto observe = [&](double, const Vector<L3>& q, const Vector<L3>&, Mode<L3>) {
    lowest = std::fmin(lowest, contact_position(data, q, 0).z());
  };
  const HybridResult<L3> r =
      simulate_hybrid(data, q0, Vector<L3>::Zero(), Mode<L3>{}, ZeroTorque<L3>{}, 0.0, 2.0, observe, opt);
  INFO(r.what());
  REQUIRE(r.ok());
  REQUIRE(r.events.size() == 1);
  const auto& e = r.events[0];
  CHECK(e.kind == EventKind::touchdown);
  CHECK(e.after == Mode<L3>::all());
  CHECK(std::abs(contact_position(data, e.q, 0).z()) < 1e-9);
  CHECK(e.qd_before.norm() > 0.5);
  CHECK(e.qd_after.norm() < 1e-9);
  CHECK(std::abs(e.kinetic_energy_after) < 1e-15);
  CHECK(r.qd.norm() < 1e-9);  // still after it
  CHECK((r.q - e.q).norm() < 1e-9);
  CHECK(lowest > -1e-9);  // the foot never went through the ground
}

}  // namespace test_hybrid_models
