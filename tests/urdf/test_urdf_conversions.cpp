// tripodyn-gen --to-urdf and --from-urdf, run as a user runs them.
//
//  * Round trip: models/*.yaml -> URDF -> model file gives the same D, C qd
//    and g at random states (to 1e-12), GiNaC evaluating both derivations.
//  * Import against an independent peer: a URDF with slanted joint axes,
//    full origins, rotated inertials with full tensors and a slanted
//    prismatic joint, imported, against an Orocos KDL tree built from
//    urdfdom's reading of the same file (urdf_kdl_tree.hpp).
//  * What URDF or tripodyn cannot say: a mimic joint below the joint it
//    mimics, planar and floating joints,
//    kinematic loops (import), a coordinate driving two steps (export):
//    file:line:column errors, exit 2, nothing written.
//
// Run from the repository root (ctest does).

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>

#include "kdl_peer.hpp"
#include "process_helpers.hpp"
#include "symbolic_dynamics.hpp"
#include "urdf_kdl_tree.hpp"

namespace test_urdf_conversions {

namespace fs = std::filesystem;
using namespace tripodyn::test;

namespace {

struct RandomStates {
  std::mt19937_64 rng{2024};
  Eigen::VectorXd uniform(int n, double a, double b) {
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = std::uniform_real_distribution<double>(a, b)(rng);
    return v;
  }
};

void round_trip(const std::string& model, int states) {
  TempDir dir("tripodyn-urdf");
  const fs::path urdf = dir.path / (model + ".urdf"), back = dir.path / (model + "_back.yaml");
  const Run to = gen({"--to-urdf", "models/" + model + ".yaml", "-o", urdf.string()}, dir.path);
  INFO(to.err);
  REQUIRE(to.status == 0);
  const Run from = gen({"--from-urdf", urdf.string(), "-o", back.string()}, dir.path);
  INFO(from.err);
  REQUIRE(from.status == 0);
  INFO(slurp(back));

  const SymbolicDynamics original("models/" + model + ".yaml"), imported(back.string());
  REQUIRE(imported.nq() == original.nq());
  RandomStates s;
  for (int k = 0; k < states; ++k) {
    const Eigen::VectorXd q = s.uniform(original.nq(), -1.2, 1.2), qd = s.uniform(original.nq(), -1, 1);
    const auto a = original.inputs(q, qd), b = imported.inputs(q, qd);
    CHECK(rel_err(imported.D(b), original.D(a)) < 1e-12);
    CHECK(rel_err(imported.Cqd(b), original.Cqd(a)) < 1e-12);
    CHECK(rel_err(imported.g(b), original.g(a)) < 1e-12);
  }
}

}  // namespace

TEST_CASE("round trip YAML -> URDF -> YAML: leg3 (revolute, D-H rows)", "[urdf]") { round_trip("leg3", 20); }
TEST_CASE("round trip YAML -> URDF -> YAML: pendulum2 (prismatic)", "[urdf]") { round_trip("pendulum2", 20); }
TEST_CASE("round trip YAML -> URDF -> YAML: semisimple (locked joints)", "[urdf]") { round_trip("semisimple", 5); }
TEST_CASE("round trip YAML -> URDF -> YAML: tripod15 (floating base)", "[urdf]") { round_trip("tripod15", 2); }

TEST_CASE("a URDF with slanted axes, full origins and rotated inertias: import equals KDL", "[urdf][kdl]") {
  TempDir dir("tripodyn-urdf");
  const fs::path yaml = dir.path / "odd_arm.yaml";
  const Run from = gen({"--from-urdf", "tests/urdf/odd_arm.urdf", "-o", yaml.string()}, dir.path);
  INFO(from.err);
  REQUIRE(from.status == 0);
  const SymbolicDynamics imported(yaml.string());
  REQUIRE(imported.nq() == 4);
  UrdfKdlTree kdl("tests/urdf/odd_arm.urdf", {"shoulder", "extend", "elbow", "wrist"}, false);
  REQUIRE(kdl.movable == 4);
  tripodyn::kdl_peer::TreePeer peer(tripodyn::kdl_peer::TreeModel{kdl.tree, {}, {}}, tripodyn::kdl_peer::Params{});
  RandomStates s;
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = s.uniform(4, -1.2, 1.2), qd = s.uniform(4, -1, 1);
    const auto v = imported.inputs(q, qd);
    CHECK(rel_err(imported.D(v), peer.mass_matrix(q)) < 1e-12);
    CHECK(rel_err(imported.Cqd(v), peer.coriolis_vector(q, qd)) < 1e-12);
    CHECK(rel_err(imported.g(v), peer.gravity(q)) < 1e-12);
  }
}

TEST_CASE("URDF import: what tripodyn cannot express is an error at its line", "[urdf][errors]") {
  TempDir dir("tripodyn-urdf");
  const std::string head = "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n  <link name=\"a\"/>\n"
                           "  <link name=\"b\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>\n"
                           "  <link name=\"c\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>\n";
  const std::string j1 = "  <joint name=\"j1\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/></joint>\n";
  struct Case {
    std::string name, body, expected;
  };
  const std::vector<Case> cases = {
      {"mimic", j1 + "  <joint name=\"j2\" type=\"continuous\"><parent link=\"b\"/><child link=\"c\"/>\n    <mimic joint=\"j1\"/></joint>\n",
       "mimic.urdf:8:5: error: joint 'j2' and joint 'j1' above it move with one coordinate: a coordinate may drive one joint "
       "of each path from the root\n"},
      {"planar", j1 + "  <joint name=\"j2\" type=\"planar\"><parent link=\"b\"/><child link=\"c\"/><axis xyz=\"0 0 1\"/></joint>\n",
       "planar.urdf:7:3: error: joint 'j2': planar joints are not supported (use two prismatic joints and a revolute one)\n"},
      {"floating", j1 + "  <joint name=\"j2\" type=\"floating\"><parent link=\"b\"/><child link=\"c\"/></joint>\n",
       "floating.urdf:7:3: error: joint 'j2': floating joints are not supported (for a floating root link, use --floating-base)\n"},
      {"loop", j1 + "  <joint name=\"j2\" type=\"continuous\"><parent link=\"a\"/><child link=\"c\"/></joint>\n" +
                   "  <joint name=\"j3\" type=\"continuous\"><parent link=\"b\"/><child link=\"c\"/></joint>\n",
       "loop.urdf:8:3: error: joint 'j3': link 'c' is already the child of joint 'j2' (line 7): kinematic loops are not supported\n"},
  };
  for (const auto& c : cases) {
    INFO(c.name);
    const fs::path urdf = dir.path / (c.name + ".urdf"), out = dir.path / (c.name + ".yaml");
    spit(urdf, head + c.body + "</robot>\n");
    const Run r = gen({"--from-urdf", urdf.string(), "-o", out.string()}, dir.path);
    CHECK(r.status == 2);
    CHECK(r.err == dir.path.string() + "/" + c.expected);
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("URDF export: a coordinate driving two steps (tripod12) is an error", "[urdf][errors]") {
  TempDir dir("tripodyn-urdf");
  const fs::path out = dir.path / "tripod12.urdf";
  const Run r = gen({"--to-urdf", "models/tripod12.yaml", "-o", out.string()}, dir.path);
  CHECK(r.status == 2);
  CHECK(r.err.find("models/tripod12.yaml:") == 0);
  CHECK(r.err.find("drives more than one step; URDF has one joint per coordinate") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("URDF import: broken XML and an unusable output are errors, nothing written", "[urdf][errors]") {
  TempDir dir("tripodyn-urdf");
  const fs::path urdf = dir.path / "broken.urdf", out = dir.path / "broken.yaml";
  spit(urdf, "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n  <link name=\"a\">\n</robot>\n");
  const Run r = gen({"--from-urdf", urdf.string(), "-o", out.string()}, dir.path);
  CHECK(r.status == 2);
  CHECK(r.err.find(urdf.string() + ":") == 0);
  CHECK(r.err.find(": error: XML: ") != std::string::npos);
  CHECK_FALSE(fs::exists(out));

  // -o names a folder: refused before anything is converted
  fs::create_directories(dir.path / "a_folder");
  const Run folder = gen({"--from-urdf", "tests/urdf/odd_arm.urdf", "-o", (dir.path / "a_folder").string()}, dir.path);
  CHECK(folder.status == 2);
  CHECK(folder.err.find("is not a regular file") != std::string::npos);
  const Run to = gen({"--to-urdf", "models/leg3.yaml", "-o", (dir.path / "a_folder").string()}, dir.path);
  CHECK(to.status == 2);
  CHECK(to.err.find("is not a regular file") != std::string::npos);
  CHECK(fs::is_empty(dir.path / "a_folder"));
}

TEST_CASE("URDF import: any URDF name becomes a valid model name", "[urdf]") {
  TempDir dir("tripodyn-urdf");
  const std::string inertial = "<inertial><mass value=\"1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial>";
  const fs::path urdf = dir.path / "names.urdf", out = dir.path / "names.yaml";
  spit(urdf, "<?xml version=\"1.0\"?>\n<robot name=\"my robot\">\n  <link name=\"base\"/>\n"
             "  <link name=\"int\">" + inertial + "</link>\n  <link name=\"__upper--arm\">" + inertial + "</link>\n"
             "  <link name=\"2nd\">" + inertial + "</link>\n"
             "  <joint name=\"sin\" type=\"continuous\"><parent link=\"base\"/><child link=\"int\"/></joint>\n"
             "  <joint name=\"for\" type=\"continuous\"><parent link=\"int\"/><child link=\"__upper--arm\"/><axis xyz=\"0 1 0\"/></joint>\n"
             "  <joint name=\"j 3\" type=\"continuous\"><parent link=\"__upper--arm\"/><child link=\"2nd\"/><axis xyz=\"1 0 0\"/></joint>\n"
             "</robot>\n");
  const Run r = gen({"--from-urdf", urdf.string(), "-o", out.string()}, dir.path);
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::string yaml = slurp(out);
  INFO(yaml);
  CHECK(yaml.find("model: my_robot\n") != std::string::npos);
  for (const char* name : {"{name: int_,", "{name: upper_arm,", "{name: n2nd,", "- sin_:", "- for_:", "- j_3:"})
    CHECK(yaml.find(name) != std::string::npos);
}

}  // namespace test_urdf_conversions
