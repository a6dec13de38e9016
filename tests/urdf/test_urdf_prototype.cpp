// models/prototype.urdf, the physical prototype written as a robot
// description (links at their joints, inertials at mid-link), imported with
// a floating base and compiled (tests/urdf/CMakeLists.txt does both at build
// time), against two things it must equal at 50 random states:
//
//  * tripod15 generated with --set of the prototype's numbers
//    (M = 3, d1 = 0.04, d2 = d3 = 0.2; r, masses of the legs and thickness are
//    tripod15's defaults), to 1e-10;
//  * an Orocos KDL tree built from urdfdom's reading of the same file
//    (urdf_kdl_tree.hpp), to 1e-10.
//
// Run from the repository root (ctest does).

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <random>

#include "kdl_peer.hpp"
#include "prototype.hpp"
#include "tripod15.hpp"
#include "urdf_kdl_tree.hpp"

namespace test_urdf_prototype {

using namespace tripodyn;

namespace {

constexpr int n = 15;
using Vec = Eigen::Matrix<double, n, 1>;
using Mat = Eigen::Matrix<double, n, n>;

/// D, C qd and g of a generated model at q, qd (parameters at their defaults).
template <class M>
struct Dynamics {
  Mat D;
  Vec Cqd, g;
  Dynamics(const Vec& q, const Vec& qd) {
    static_assert(M::nq == n);
    const typename M::Constants k = M::constants(typename M::Params{});
    typename M::Trig t{};
    M::trig(q.data(), t);
    M::mass_matrix(t, q.data(), k, D.data());
    M::coriolis_vector(t, q.data(), qd.data(), k, Cqd.data());
    M::gravity(t, q.data(), k, g.data());
  }
};

double rel_err(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

}  // namespace

TEST_CASE("prototype.urdf imported = tripod15 with --set of the prototype's numbers = KDL from urdfdom", "[urdf][kdl]") {
  // the URDF's movable joints in the order of the file: legs A, B, C, each hip yaw, hip pitch, knee
  std::vector<std::string> joints;
  for (const char* leg : {"A", "B", "C"})
    for (const char* j : {"_hip_yaw", "_hip_pitch", "_knee"}) joints.push_back(std::string(leg) + j);
  test::UrdfKdlTree kdl("models/prototype.urdf", joints, true);
  REQUIRE(kdl.movable == n);
  kdl_peer::TreePeer peer(kdl_peer::TreeModel{kdl.tree, {}, {}}, kdl_peer::Params{});

  std::mt19937_64 rng(15);
  auto uniform = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  for (int trial = 0; trial < 50; ++trial) {
    Vec q, qd;
    for (int i = 0; i < n; ++i) {
      q[i] = uniform(-1.2, 1.2);
      qd[i] = uniform(-1, 1);
    }
    const Dynamics<models::prototype> imported(q, qd);
    const Dynamics<models::tripod15> by_set(q, qd);
    CHECK(rel_err(imported.D, by_set.D) < 1e-10);
    CHECK(rel_err(imported.Cqd, by_set.Cqd) < 1e-10);
    CHECK(rel_err(imported.g, by_set.g) < 1e-10);
    const Eigen::VectorXd qx = q, qdx = qd;
    CHECK(rel_err(imported.D, peer.mass_matrix(qx)) < 1e-10);
    CHECK(rel_err(imported.Cqd, peer.coriolis_vector(qx, qdx)) < 1e-10);
    CHECK(rel_err(imported.g, peer.gravity(qx)) < 1e-10);
  }
}

}  // namespace test_urdf_prototype
