// tests/urdf/odd_arm.urdf (a revolute, a prismatic and two revolute joints on
// slanted axes) imported and compiled at build time. Its revolute coordinates
// {0, 2, 3} are not consecutive, so its M::trig is the generator's other
// form: the angles gathered into a local array for the sincos kernel and the
// results scattered into Trig (every bundled model takes the in-place form).
// Checked: that trig against std::sin/std::cos, and the dynamics computed
// from it against an Orocos KDL tree built from urdfdom's reading of the file.
//
// Run from the repository root (ctest does).

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <bit>
#include <cmath>
#include <random>

#include "kdl_peer.hpp"
#include "odd_arm.hpp"
#include "ulps.hpp"
#include "urdf_kdl_tree.hpp"

namespace test_urdf_odd_arm {

using namespace tripodyn;
using Arm = models::odd_arm;

namespace {

using test::ulps_apart;
double rel_err(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

}  // namespace

TEST_CASE("odd_arm.urdf compiled: gathered trig within 1 ulp, dynamics equal KDL", "[urdf][kdl][sincos]") {
  STATIC_REQUIRE(Arm::nq == 4);
  test::UrdfKdlTree kdl("tests/urdf/odd_arm.urdf", {"shoulder", "extend", "elbow", "wrist"}, false);
  REQUIRE(kdl.movable == 4);
  kdl_peer::TreePeer peer(kdl_peer::TreeModel{kdl.tree, {}, {}}, kdl_peer::Params{});
  const Arm::Constants k = Arm::constants(Arm::Params{});

  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Vector4d q, qd;
    for (int i = 0; i < 4; ++i) {
      q[i] = u(rng);
      qd[i] = u(rng);
    }
    Arm::Trig t{};
    Arm::trig(q.data(), t);
    for (int i : {0, 2, 3}) {  // the revolute coordinates; 1 (the prismatic joint) has no angle
      CHECK(ulps_apart(t.s[static_cast<std::size_t>(i)], std::sin(q[i])) <= 1);
      CHECK(ulps_apart(t.c[static_cast<std::size_t>(i)], std::cos(q[i])) <= 1);
    }
    Eigen::Matrix4d D;
    Eigen::Vector4d Cqd, g;
    Arm::mass_matrix(t, q.data(), k, D.data());
    Arm::coriolis_vector(t, q.data(), qd.data(), k, Cqd.data());
    Arm::gravity(t, q.data(), k, g.data());
    const Eigen::VectorXd qx = q, qdx = qd;
    CHECK(rel_err(D, peer.mass_matrix(qx)) < 1e-10);
    CHECK(rel_err(Cqd, peer.coriolis_vector(qx, qdx)) < 1e-10);
    CHECK(rel_err(g, peer.gravity(qx)) < 1e-10);
  }
}

}  // namespace test_urdf_odd_arm
