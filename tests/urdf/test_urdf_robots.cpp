// Five real robot descriptions (tests/urdf/robots/, as labs ship them),
// imported at build time by tripodyn-gen --from-urdf, generated and compiled,
// against an Orocos KDL tree built from urdfdom's reading of the same file
// (urdf_kdl_tree.hpp: fixed joints as KDL segments, nothing merged; a mimic
// joint as a joint of its own, coupled here through q_kdl = E q). At random
// states D, g, C q̇ and τ must agree to 1e-12 (relative to the largest entry,
// at least 1), and forward dynamics through tripodyn::Data<M> must give a q̈
// that KDL's inverse dynamics maps back to τ to 1e-12.
//
// What the files hold that the importer must read right: panda's finger
// mimic joint and seven links on fixed joints merged into their parents;
// hyq's placeholder inertias (1e-6 in every entry) on links fixed to the
// shanks; romeo's 37 coordinates (floating), 26 fixed joints and two
// tensors beyond the triangle inequality.
//
// Run from the repository root (ctest does).

#include <catch2/catch.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "hyq.hpp"
#include "kdl_peer.hpp"
#include "n2dof_planar.hpp"
#include "panda.hpp"
#include "romeo.hpp"
#include "solo.hpp"
#include "tripodyn/forward_dynamics.hpp"
#include "urdf_kdl_tree.hpp"

namespace test_urdf_robots {

using namespace tripodyn;

namespace {

double rel_err(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

/// The KDL tree of `file` with the model's coordinates first (in the model's
/// order) and the mimic joints after them, and the map E from the model's
/// coordinates to the KDL joints (q_kdl = E q + offsets).
struct KdlOfModel {
  std::unique_ptr<test::UrdfKdlTree> kdl;
  Eigen::MatrixXd E;
  Eigen::VectorXd offset;
};

template <class M>
KdlOfModel kdl_of(const std::string& file, bool floating) {
  const urdf::ModelInterfaceSharedPtr u = urdf::parseURDFFile(file);
  REQUIRE(u);
  const int base = floating ? 6 : 0;
  std::vector<std::string> order;
  std::map<std::string, int> coordinate;  // URDF joint -> model coordinate
  for (int i = base; i < M::nq; ++i) {
    order.push_back(M::coordinate_names[static_cast<std::size_t>(i)]);
    coordinate[order.back()] = i;
  }
  std::vector<urdf::JointSharedPtr> mimics;
  for (const auto& [name, j] : u->joints_)
    if (j->mimic && j->type != urdf::Joint::FIXED) {
      order.push_back(name);
      mimics.push_back(j);
    }
  KdlOfModel r;
  r.kdl = std::make_unique<test::UrdfKdlTree>(file, order, floating);
  const int n = M::nq + static_cast<int>(mimics.size());
  REQUIRE(r.kdl->movable == n);
  r.E = Eigen::MatrixXd::Zero(n, M::nq);
  r.E.topRows(M::nq).setIdentity();
  r.offset = Eigen::VectorXd::Zero(n);
  for (std::size_t k = 0; k < mimics.size(); ++k) {
    const int row = M::nq + static_cast<int>(k);
    r.E(row, coordinate.at(mimics[k]->mimic->joint_name)) = mimics[k]->mimic->multiplier;
    r.offset[row] = mimics[k]->mimic->offset;
  }
  return r;
}

struct Worst {
  double D = 0, g = 0, Cqd = 0, tau = 0, fd = 0;
};

template <class M>
Worst compare_with_kdl(const std::string& file, bool floating, int trials) {
  KdlOfModel k = kdl_of<M>(file, floating);
  kdl_peer::TreePeer peer(kdl_peer::TreeModel{k.kdl->tree, {}, {}}, kdl_peer::Params{});
  const typename M::Constants consts = M::constants(typename M::Params{});
  Data<M> data;
  std::mt19937_64 rng(17 + M::nq);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  Worst w;
  for (int trial = 0; trial < trials; ++trial) {
    Vector<M> q, qd, qdd;
    for (int i = 0; i < M::nq; ++i) {
      q[i] = u(rng);
      qd[i] = u(rng);
      qdd[i] = 2 * u(rng);
    }
    typename M::Trig t{};
    M::trig(q.data(), t);
    Matrix<M> D;
    Vector<M> g, Cqd, tau;
    M::mass_matrix(t, q.data(), consts, D.data());
    M::gravity(t, q.data(), consts, g.data());
    M::coriolis_vector(t, q.data(), qd.data(), consts, Cqd.data());
    M::inverse_dynamics(t, q.data(), qd.data(), qdd.data(), consts, tau.data());
    const Eigen::VectorXd qk = k.E * q + k.offset, qdk = k.E * qd, qddk = k.E * qdd;
    const Eigen::MatrixXd Et = k.E.transpose();
    const Eigen::MatrixXd D_ref = Et * peer.mass_matrix(qk) * k.E;
    Eigen::VectorXd g_ref(qk.size()), tau_ref(qk.size());
    peer.gravity(qk.data(), g_ref.data());
    peer.inverse_dynamics(qk.data(), qdk.data(), qddk.data(), tau_ref.data());
    const Eigen::VectorXd Cqd_ref = Et * peer.coriolis_vector(qk, qdk);
    w.D = std::max(w.D, rel_err(D, D_ref));
    w.g = std::max(w.g, rel_err(g, Et * g_ref));
    w.Cqd = std::max(w.Cqd, rel_err(Cqd, Cqd_ref));
    w.tau = std::max(w.tau, rel_err(tau, Et * tau_ref));
    // forward dynamics through the runtime: KDL's inverse dynamics of its q̈ gives τ back
    REQUIRE(forward_dynamics<M>(data, q, qd, tau).ok());
    Eigen::VectorXd tau_back(qk.size());
    const Eigen::VectorXd qdd_fd = k.E * data.qdd;
    peer.inverse_dynamics(qk.data(), qdk.data(), qdd_fd.data(), tau_back.data());
    w.fd = std::max(w.fd, rel_err(Et * tau_back, Et * tau_ref));
  }
  return w;
}

void check(const Worst& w, const char* robot) {
  INFO(robot << ": worst relative differences D " << w.D << ", g " << w.g << ", C qd " << w.Cqd << ", tau " << w.tau
             << ", tau of the forward dynamics' qdd " << w.fd);
  CHECK(w.D <= 1e-12);
  CHECK(w.g <= 1e-12);
  CHECK(w.Cqd <= 1e-12);
  CHECK(w.tau <= 1e-12);
  CHECK(w.fd <= 1e-12);
}

}  // namespace

TEST_CASE("double_pendulum.urdf: a planar arm without contacts, against KDL", "[urdf][kdl][robots]") {
  using M = models::n2dof_planar;
  STATIC_REQUIRE(M::nq == 2);
  STATIC_REQUIRE(M::n_contacts == 0);
  check(compare_with_kdl<M>("tests/urdf/robots/double_pendulum.urdf", false, 40), "double_pendulum");
}

TEST_CASE("panda.urdf: the finger mimic joint is one coordinate, fixed links merged, against KDL", "[urdf][kdl][robots]") {
  using M = models::panda;
  STATIC_REQUIRE(M::nq == 8);  // seven arm joints and one finger coordinate for both fingers
  check(compare_with_kdl<M>("tests/urdf/robots/panda.urdf", false, 30), "panda");
}

TEST_CASE("solo12.urdf: floating quadruped, against KDL", "[urdf][kdl][robots]") {
  using M = models::solo;
  STATIC_REQUIRE(M::nq == 18);
  check(compare_with_kdl<M>("tests/urdf/robots/solo12.urdf", true, 20), "solo12");
}

TEST_CASE("hyq_no_sensors.urdf: placeholder inertias kept, against KDL", "[urdf][kdl][robots]") {
  using M = models::hyq;
  STATIC_REQUIRE(M::nq == 18);
  check(compare_with_kdl<M>("tests/urdf/robots/hyq_no_sensors.urdf", true, 20), "hyq");
}

TEST_CASE("romeo_small.urdf: 37 coordinates, 26 fixed joints merged, against KDL", "[urdf][kdl][robots]") {
  using M = models::romeo;
  STATIC_REQUIRE(M::nq == 37);
  check(compare_with_kdl<M>("tests/urdf/robots/romeo_small.urdf", true, 10), "romeo");
}

// romeo is generated with every function (its derivatives too): the two
// longest, ∂τ/∂(q, q̇) and the Coriolis matrix, are emitted as chains of parts
// (tripodyn-gen --split-above, docs/build-time.md). The derivatives must be
// those of its inverse dynamics and gravity, by central differences.
TEST_CASE("romeo's derivatives, written in parts, against differences of its inverse dynamics", "[urdf][robots][split]") {
  using M = models::romeo;
  constexpr int n = M::nq;
  const M::Constants k = M::constants(M::Params{});
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 3; ++trial) {
    Eigen::VectorXd q(n), qd(n), qdd(n);
    for (int i = 0; i < n; ++i) q[i] = u(rng), qd[i] = u(rng), qdd[i] = u(rng);
    const auto tau = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv) {
      M::Trig t;
      M::trig(qq.data(), t);
      Eigen::VectorXd out(n);
      M::inverse_dynamics(t, qq.data(), vv.data(), qdd.data(), k, out.data());
      return out;
    };
    const auto gravity = [&](const Eigen::VectorXd& qq) {
      M::Trig t;
      M::trig(qq.data(), t);
      Eigen::VectorXd out(n);
      M::gravity(t, qq.data(), k, out.data());
      return out;
    };
    M::Trig t;
    M::trig(q.data(), t);
    Eigen::MatrixXd dtau_dq(n, n), dtau_dqd(n, n), dg_dq(n, n), fd_q(n, n), fd_qd(n, n), fd_g(n, n);
    M::inverse_dynamics_derivatives(t, q.data(), qd.data(), qdd.data(), k, dtau_dq.data(), dtau_dqd.data());
    M::gravity_derivative(t, q.data(), k, dg_dq.data());
    const double h = 1e-6;
    for (int j = 0; j < n; ++j) {
      Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
      e[j] = h;
      fd_q.col(j) = (tau(q + e, qd) - tau(q - e, qd)) / (2 * h);
      fd_qd.col(j) = (tau(q, qd + e) - tau(q, qd - e)) / (2 * h);
      fd_g.col(j) = (gravity(q + e) - gravity(q - e)) / (2 * h);
    }
    INFO("trial " << trial);
    CHECK(rel_err(dtau_dq, fd_q) < 1e-6);
    CHECK(rel_err(dtau_dqd, fd_qd) < 1e-6);
    CHECK(rel_err(dg_dq, fd_g) < 1e-6);
    CHECK(dtau_dq.cwiseAbs().maxCoeff() > 1e-2);  // not vacuous
  }
}

// What keeps romeo's code within a minute of compiling (docs/build-time.md):
// no function of its generated source is longer than tripodyn-gen's
// --split-above default, 5 000 statements; its two longest are in parts.
TEST_CASE("romeo's generated source: no function longer than 5 000 statements", "[urdf][robots][split]") {
  std::ifstream in(TRIPODYN_ROMEO_SOURCE);
  REQUIRE(in);
  int longest = 0, statements = -1, parted = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("void ", 0) == 0 || line.rfind("double ", 0) == 0 || line.rfind("[[gnu::noinline]]", 0) == 0) {
      statements = 0;  // a function opens at column 0
      parted += line.find("_part") != std::string::npos && line.find("_part0(") != std::string::npos;
    } else if (line == "}") {
      longest = std::max(longest, statements);
      statements = -1;
    } else if (statements >= 0 && line.rfind("  ", 0) == 0 && line.find(" = ") != std::string::npos) {
      ++statements;
    }
  }
  CHECK(longest > 500);  // the count sees the statements
  CHECK(longest <= 5000);
  CHECK(parted == 2);  // inverse_dynamics_derivatives and coriolis_matrix
}

}  // namespace test_urdf_robots
