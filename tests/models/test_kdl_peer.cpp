// The generated models against an independent implementation: Orocos KDL
// (ChainDynParam for the leg, TreeIdSolver_RNE for the trees, built from
// the same tables by hand in tests/peers/kdl_peer.cpp, sharing no code with
// the generator). Also: tripod12 and tripod15 are one physical robot.

#include <catch2/catch.hpp>

#include "kdl_peer.hpp"
#include "model_test_support.hpp"

namespace test_kdl_peer {

using namespace tripodyn;
using namespace tripodyn::test;

namespace {
template <class M, class Peer>
void compare_with_peer(Peer& peer, double tol, unsigned seed) {
  States<M> s(seed);
  for (int trial = 0; trial < 50; ++trial) {
    const Vec<M> q = s.q(), qd = s.qd();
    const Eval<M> e(q);
    Mat<M> D;
    Vec<M> cqd, g;
    peer.mass_matrix(q.data(), D.data());
    peer.coriolis_vector(q.data(), qd.data(), cqd.data());
    peer.gravity(q.data(), g.data());
    INFO("trial " << trial);
    REQUIRE(rel_err(e.D(), D) < tol);
    REQUIRE(rel_err(e.Cqd(qd), cqd) < tol);
    REQUIRE(rel_err(e.g(), g) < tol);
    for (int k = 0; k < M::n_contacts; ++k) {
      Eigen::Vector3d pos;
      peer.contact_position(k, q.data(), pos.data());
      REQUIRE(rel_err(e.pos(k), pos) < tol);
    }
  }
}
}  // namespace

TEST_CASE("leg3 equals KDL ChainDynParam", "[kdl][leg3]") {
  kdl_peer::Leg3Peer peer;
  compare_with_peer<models::leg3>(peer, 1e-10, 1);
}

TEST_CASE("tripod15 equals KDL TreeIdSolver_RNE", "[kdl][tripod15]") {
  auto peer = kdl_peer::TreePeer::tripod15();
  compare_with_peer<models::tripod15>(peer, 1e-9, 2);
}

TEST_CASE("tripod12 equals KDL TreeIdSolver_RNE", "[kdl][tripod12]") {
  auto peer = kdl_peer::TreePeer::tripod12();
  compare_with_peer<models::tripod12>(peer, 1e-9, 3);
}

namespace {
// tripod12 state -> tripod15 coordinates of the same physical pose: platform
// position and Z-Y-X Euler angles from the platform frame (KDL peer), leg A
// angles (-q6, q5, q4), legs B and C unchanged.
Vec<models::tripod15> to_tripod15(kdl_peer::TreePeer& peer12, const Vec<models::tripod12>& q) {
  const Eigen::Matrix4d T = peer12.frame_pose("platform", q.data());
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  Vec<models::tripod15> out;
  out.head<3>() = T.topRightCorner<3, 1>();
  out[4] = std::asin(-R(2, 0));           // pitch
  out[3] = std::atan2(R(1, 0), R(0, 0));  // yaw
  out[5] = std::atan2(R(2, 1), R(2, 2));  // roll
  out.segment<3>(6) << -q[5], q[4], q[3];
  out.segment<6>(9) = q.segment<6>(6);
  return out;
}
}  // namespace

TEST_CASE("tripod12 and tripod15 are one robot: same energies with foot A at rest", "[tripod12][tripod15]") {
  auto peer12 = kdl_peer::TreePeer::tripod12();
  States<models::tripod12> s(4);
  const double h = 1e-6;
  for (int trial = 0; trial < 30; ++trial) {
    const Vec<models::tripod12> q12 = s.q(), qd12 = s.qd();
    const Vec<models::tripod15> q15 = to_tripod15(peer12, q12);
    // the tripod15 velocity of the same motion, by differentiating the map
    const Vec<models::tripod15> qd15 =
        (to_tripod15(peer12, Vec<models::tripod12>(q12 + h * qd12)) - to_tripod15(peer12, Vec<models::tripod12>(q12 - h * qd12))) /
        (2 * h);
    const Eval<models::tripod12> e12(q12);
    const Eval<models::tripod15> e15(q15);
    INFO("trial " << trial);
    // foot A of tripod15 sits at tripod12's root, and stays there
    REQUIRE(e15.pos(0).norm() < 1e-12);
    REQUIRE((e15.J(0) * qd15).norm() < 1e-6);
    REQUIRE(e15.P() == Approx(e12.P()).epsilon(1e-12));
    REQUIRE(e15.K(qd15) == Approx(e12.K(qd12)).epsilon(1e-7));
    // and the other feet coincide
    REQUIRE(rel_err(e15.pos(1), e12.pos(0)) < 1e-12);
    REQUIRE(rel_err(e15.pos(2), e12.pos(1)) < 1e-12);
  }
}

}  // namespace test_kdl_peer
