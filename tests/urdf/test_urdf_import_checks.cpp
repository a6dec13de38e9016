// tripodyn-gen --from-urdf on what robot files from labs hold and on broken
// or hostile input, run as a user runs it:
//
//  * tests/urdf/lab_habits.urdf (a pitch 3.8 mrad from 90 degrees, links on
//    fixed joints merged, a placeholder inertia, a <mimic> in a fixed joint,
//    a real mimic joint, a link of mass 0 with an inertia tensor) against a
//    KDL tree of urdfdom's reading of it, the mimic joint coupled in the test;
//  * invalid numbers, missing attributes, XML that TinyXML alone would take
//    (two roots, an undefined entity), nesting and element limits, inputs
//    without end (/dev/zero): one error each, file:line:column, exit 2,
//    nothing written;
//  * names that would break the written model file, the coordinate limit,
//    gravity kept through --to-urdf and --from-urdf, --to-urdf's output for a
//    model path that is not UTF-8.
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

namespace test_urdf_import_checks {

namespace fs = std::filesystem;
using namespace tripodyn::test;

namespace {

/// A one-joint robot whose strings are put in by the test.
std::string one_joint(const std::string& mass, const std::string& ixx, const std::string& axis, const std::string& joint_name = "j1") {
  return "<?xml version=\"1.0\"?>\n<robot name=\"r\">\n  <link name=\"base\"/>\n"
         "  <link name=\"l1\">\n    <inertial>\n      <mass value=\"" + mass + "\"/>\n"
         "      <inertia ixx=\"" + ixx + "\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/>\n    </inertial>\n  </link>\n"
         "  <joint name=\"" + joint_name + "\" type=\"revolute\">\n    <parent link=\"base\"/>\n    <child link=\"l1\"/>\n"
         "    <origin xyz=\"0 0.2 0\"/>\n    <axis xyz=\"" + axis + "\"/>\n  </joint>\n</robot>\n";
}

struct Imported {
  Run run;
  std::string yaml;  ///< empty if nothing was written
};

Imported import(const TempDir& dir, const std::string& name, const std::string& text, std::vector<std::string> extra = {}) {
  const fs::path urdf = dir.path / (name + ".urdf"), out = dir.path / (name + ".yaml");
  spit(urdf, text);
  std::vector<std::string> args = {"--from-urdf", urdf.string(), "-o", out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  Imported r{gen(args, dir.path), ""};
  if (fs::exists(out)) r.yaml = slurp(out);
  return r;
}

}  // namespace

TEST_CASE("lab_habits.urdf: near-gimbal origin, merged fixed links, mimic, mass-0 link, against KDL", "[urdf][kdl]") {
  TempDir dir("tripodyn-urdf");
  const fs::path yaml = dir.path / "lab_habits.yaml";
  const Run from = gen({"--from-urdf", "tests/urdf/lab_habits.urdf", "-o", yaml.string()}, dir.path);
  REQUIRE(from.status == 0);
  // one warning, for the placeholder, at its <inertial>
  CHECK(from.err == "tests/urdf/lab_habits.urdf:25:5: warning: link 'camera': inertia is not positive definite (no rigid body has it); used as given\n");
  const std::string text = slurp(yaml);
  INFO(text);
  CHECK(text.find("{ry: 1.567}") != std::string::npos);  // the pitch as written, not snapped to pi/2
  CHECK(text.find("name: sensor") == std::string::npos);  // merged into upper
  CHECK(text.find("name: camera") == std::string::npos);
  const SymbolicDynamics imported(yaml.string());
  REQUIRE(imported.nq() == 4);  // shoulder, elbow, finger_a_joint (and finger_b_joint with it), ankle

  // KDL: the four coordinates, then finger_b_joint = -finger_a_joint + 0.01
  UrdfKdlTree kdl("tests/urdf/lab_habits.urdf", {"shoulder", "elbow", "finger_a_joint", "ankle", "finger_b_joint"}, false);
  REQUIRE(kdl.movable == 5);
  tripodyn::kdl_peer::TreePeer peer(tripodyn::kdl_peer::TreeModel{kdl.tree, {}, {}}, tripodyn::kdl_peer::Params{});
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(5, 4);
  E.topRows(4).setIdentity();
  E(4, 2) = -1;
  Eigen::VectorXd offset = Eigen::VectorXd::Zero(5);
  offset[4] = 0.01;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  for (int k = 0; k < 20; ++k) {
    Eigen::VectorXd q(4), qd(4);
    for (int i = 0; i < 4; ++i) {
      q[i] = u(rng);
      qd[i] = u(rng);
    }
    const Eigen::VectorXd qk = E * q + offset, qdk = E * qd;
    const auto v = imported.inputs(q, qd);
    CHECK(rel_err(imported.D(v), E.transpose() * peer.mass_matrix(qk) * E) < 1e-12);
    CHECK(rel_err(imported.Cqd(v), E.transpose() * peer.coriolis_vector(qk, qdk)) < 1e-12);
    CHECK(rel_err(imported.g(v), E.transpose() * peer.gravity(qk)) < 1e-12);
  }

  // --strict refuses the placeholder, at the same place
  const fs::path strict_out = dir.path / "strict.yaml";
  const Run strict = gen({"--from-urdf", "tests/urdf/lab_habits.urdf", "--strict", "-o", strict_out.string()}, dir.path);
  CHECK(strict.status == 2);
  CHECK(strict.err == "tests/urdf/lab_habits.urdf:25:5: error: link 'camera': inertia is not positive definite (no rigid body has it); --strict refuses it\n");
  CHECK_FALSE(fs::exists(strict_out));
}

// Places: the attribute holding the bad value (line 6 column 13 is `value` of
// `      <mass value=...`), or the element missing an attribute.
TEST_CASE("URDF import: invalid numbers and missing attributes are one error each at their line", "[urdf][errors]") {
  TempDir dir("tripodyn-urdf");
  struct Case {
    std::string name, text, expected;
  };
  const std::vector<Case> cases = {
      {"nan", one_joint("nan", "0.1", "0 0 1"), "nan.urdf:6:13: error: link 'l1': <mass value=\"nan\">: 'nan' is not a finite number\n"},
      {"inf", one_joint("1", "inf", "0 0 1"),
       "inf.urdf:7:16: error: link 'l1' inertia: <inertia ixx=\"inf\">: 'inf' is not a finite number\n"},
      {"huge", one_joint("1e400", "0.1", "0 0 1"),
       "huge.urdf:6:13: error: link 'l1': <mass value=\"1e400\">: '1e400' is out of the range of a double\n"},
      {"words", one_joint("2 kg", "0.1", "0 0 1"), "words.urdf:6:13: error: link 'l1': <mass value=\"2 kg\">: more than 1 number\n"},
      {"short_axis", one_joint("1", "0.1", "0 1"),
       "short_axis.urdf:14:11: error: joint 'j1' axis: <axis xyz=\"0 1\">: expected 3 numbers, found 2\n"},
      {"zero_axis", one_joint("1", "0.1", "0 0 0"),
       "zero_axis.urdf:14:11: error: joint 'j1': the axis is zero (a joint turns about or slides along a direction)\n"},
      {"negative_mass", one_joint("-1", "0.1", "0 0 1"), "negative_mass.urdf:6:13: error: link 'l1': the mass -1 is negative\n"},
      {"missing", [] {
         std::string t = one_joint("1", "0.1", "0 0 1");
         t.replace(t.find("ixx=\"0.1\" "), 10, "");
         return t;
       }(),
       "missing.urdf:7:7: error: link 'l1' inertia: <inertia> has no 'ixx' attribute\n"},
  };
  for (const auto& c : cases) {
    INFO(c.name);
    const Imported r = import(dir, c.name, c.text);
    CHECK(r.run.status == 2);
    CHECK(r.run.err == dir.path.string() + "/" + c.expected);
    CHECK(r.yaml.empty());
  }
  // white space around a number is white space
  const Imported spaced = import(dir, "spaced", one_joint("  2  ", "0.1", "0 0 1"));
  CHECK(spaced.run.status == 0);
  CHECK(spaced.yaml.find("mass: 2,") != std::string::npos);
  // an axis of 1e308 1e308 0 is (1, 1, 0)/sqrt(2), its norm computed without overflow
  const Imported big_axis = import(dir, "big_axis", one_joint("1", "0.1", "1e308 1e308 0"));
  INFO(big_axis.run.err);
  REQUIRE(big_axis.run.status == 0);
  CHECK(big_axis.yaml.find("{rz: 0.7853981633974483}, {ry: 1.5707963267948966}, {rz: j1}") != std::string::npos);
}

TEST_CASE("URDF import: XML that is not one well-formed, bounded document is refused", "[urdf][errors]") {
  TempDir dir("tripodyn-urdf");
  const std::string robot = "<robot name=\"r\"><link name=\"a\"/></robot>";
  struct Case {
    std::string name, text, expected;
  };
  std::string deep = "<robot name=\"r\">";
  for (int i = 0; i < 50000; ++i) deep += "<a>";
  for (int i = 0; i < 50000; ++i) deep += "</a>";
  deep += "</robot>\n";
  std::string many = "<robot name=\"r\">";
  for (int i = 0; i < 100000; ++i) many += "<a/>";  // with <robot>, 100001 elements: the last <a/> is one too many
  many += "</robot>\n";
  const std::vector<Case> cases = {
      {"two_roots", robot + "\n<robot name=\"s\"/>\n",
       "two_roots.urdf:2:1: error: XML: a second root element (an XML file has one root element, <robot>)\n"},
      {"entity", "<robot name=\"r\"><link name=\"a&ouml;\"/></robot>\n",
       "entity.urdf:1:30: error: XML: undefined entity '&ouml;' (a URDF file may use &lt; &gt; &amp; &quot; &apos; and character references)\n"},
      {"doctype", "<!DOCTYPE robot [<!ENTITY x \"y\">]>\n" + robot,
       "doctype.urdf:1:1: error: XML: a DOCTYPE with declarations is not supported in a URDF file (no entity may be defined)\n"},
      {"deep", deep, "deep.urdf:1:110: error: XML: elements nest more than 32 deep (a URDF file needs 4)\n"},
      {"many", many, "many.urdf:1:400013: error: XML: more than 100000 elements (the limit of a URDF file)\n"},
      // TinyXML places an empty document nowhere (0:0); the message has a place all the same
      {"empty", "", "empty.urdf:1:1: error: XML: the file holds no element\n"},
      {"blank", " \n\t\n", "blank.urdf:1:1: error: XML: the file holds no element\n"},
  };
  for (const auto& c : cases) {
    INFO(c.name);
    const Imported r = import(dir, c.name, c.text);
    CHECK(r.run.status == 2);
    CHECK(r.run.err == dir.path.string() + "/" + c.expected);
    CHECK(r.yaml.empty());
  }
  // an input without end is read up to the limit, then refused
  for (const std::vector<std::string> args :
       {std::vector<std::string>{"--from-urdf", "/dev/zero", "-o", (dir.path / "z.yaml").string()},
        std::vector<std::string>{"/dev/zero", "-o", (dir.path / "zero_out").string()}}) {
    const Run r = gen(args, dir.path);
    CHECK(r.status == 2);
    CHECK(r.err.find("/dev/zero:1:1: error: the file is too large (more than ") == 0);
  }
}

TEST_CASE("URDF import: names cannot add keys to the model file; limits are one message", "[urdf][errors]") {
  TempDir dir("tripodyn-urdf");
  // a newline (&#10;) and ': ' in a joint name stay inside the coordinate's name and its quoted description
  const Imported injected = import(dir, "injected", one_joint("1", "0.1", "0 0 1", "j1&#10;functions: [gravity]&#10;contacts: x"));
  INFO(injected.run.err);
  REQUIRE(injected.run.status == 0);
  CHECK(injected.yaml.find("\nfunctions:") == std::string::npos);
  CHECK(injected.yaml.find("\ncontacts:") == std::string::npos);
  CHECK(injected.yaml.find("  - j1_functions_gravity_contacts_x: \"revolute joint j1_functions: [gravity]_contacts: x (base -> l1)\"\n") !=
        std::string::npos);

  // a message naming such a name stays one line
  const Imported two_roots = import(dir, "newline_name", "<robot name=\"r\"><link name=\"a&#10;b\"/><link name=\"c\"/></robot>\n");
  CHECK(two_roots.run.status == 2);
  CHECK(two_roots.run.err == dir.path.string() + "/newline_name.urdf:1:39: error: link 'c' is a second root (no joint has it as child; "
                                                 "link 'a?b' is the first): a URDF robot is one tree\n");

  // 64 coordinates (a chain) are a model; 65 are one error
  auto chain = [](int n) {
    std::string t = "<robot name=\"chain\">\n<link name=\"l0\"/>\n";
    for (int i = 1; i <= n; ++i)
      t += "<link name=\"l" + std::to_string(i) +
           "\"><inertial><origin xyz=\"0.05 0 0\"/><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>\n"
           "<joint name=\"j" + std::to_string(i) + "\" type=\"revolute\"><parent link=\"l" + std::to_string(i - 1) + "\"/><child link=\"l" +
           std::to_string(i) + "\"/><origin xyz=\"0.1 0 0\"/><axis xyz=\"0 " + (i % 2 ? "1" : "0") + " " + (i % 2 ? "0" : "1") + "\"/></joint>\n";
    return t + "</robot>\n";
  };
  const Imported at_limit = import(dir, "chain64", chain(64));
  INFO(at_limit.run.err);
  CHECK(at_limit.run.status == 0);
  const Imported beyond = import(dir, "chain65", chain(65));
  CHECK(beyond.run.status == 2);
  CHECK(beyond.run.err == dir.path.string() + "/chain65.urdf:1:1: error: the robot has 65 coordinates, more than the limit of 64 of a model\n");
}

TEST_CASE("URDF: --to-urdf then --from-urdf keeps gravity; a path that is not UTF-8 gives ASCII XML", "[urdf]") {
  TempDir dir("tripodyn-urdf");
  const fs::path urdf = dir.path / "leg3.urdf", back = dir.path / "leg3_back.yaml";
  const Run to = gen({"--to-urdf", "models/leg3.yaml", "--set", "g=3.71", "-o", urdf.string()}, dir.path);
  REQUIRE(to.status == 0);
  const Run from = gen({"--from-urdf", urdf.string(), "-o", back.string()}, dir.path);
  REQUIRE(from.status == 0);
  CHECK(slurp(back).find("  g: {value: 3.71, doc: gravity}\ngravity: [0, 0, -g]\n") != std::string::npos);

  const fs::path odd = dir.path / "leg3_\xff\xfe.yaml", odd_urdf = dir.path / "odd.urdf";
  fs::copy_file("models/leg3.yaml", odd);
  const Run odd_to = gen({"--to-urdf", odd.string(), "-o", odd_urdf.string()}, dir.path);
  REQUIRE(odd_to.status == 0);
  const std::string xml = slurp(odd_urdf);
  CHECK(std::all_of(xml.begin(), xml.end(), [](char c) { return static_cast<unsigned char>(c) < 0x80; }));
  const Run odd_back = gen({"--from-urdf", odd_urdf.string(), "-o", (dir.path / "odd_back.yaml").string()}, dir.path);
  CHECK(odd_back.status == 0);
}

TEST_CASE("a model file with a second YAML document is refused, the second broken or not", "[urdf][errors]") {
  TempDir dir("tripodyn-urdf");
  const std::string leg3 = slurp("models/leg3.yaml");
  for (const std::string second : {"---\nfoo: [\n", "---\nmodel: other\n"}) {
    const fs::path model = dir.path / "two.yaml";
    spit(model, leg3 + second);
    const Run r = gen({model.string(), "-o", (dir.path / "out").string()}, dir.path);
    CHECK(r.status == 2);
    CHECK(r.err.find("error: a second YAML document ('---' or '...' ends the first): a model file is one document") != std::string::npos);
  }
}

}  // namespace test_urdf_import_checks
