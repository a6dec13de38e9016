// Unit tests of the CLI's model-independent pieces on a hand-written model
// (tests/support/point_mass3.hpp): the model metadata, runtime and baked
// parameters, number and vector parsing, the argv rewrite
// for values that start with '-', atomic files.

#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "model_adapter.hpp"
#include "plot_output.hpp"
#include "point_mass3.hpp"

namespace test_cli_units {

using namespace tripodyn::cli;
using tripodyn::testing::point_mass3;

namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST_CASE("runtime parameters are settable by name, baked ones give a clear error", "[cli]") {
  const ModelAdapter<point_mass3> m;
  CHECK(m.name() == "point_mass3");
  CHECK(m.description() == "a free point mass");
  CHECK(m.model_file() == "point_mass3.yaml");
  REQUIRE(m.parameters().size() == 4);  // g, m (runtime, Params order), then k, w (baked)
  CHECK(m.parameters()[1].name == "m");
  CHECK(m.parameters()[1].value == 2.0);
  CHECK(m.parameters()[2].name == "k");
  CHECK(m.parameters()[2].baked);
  CHECK(m.parameters()[3].value_text == "sqrt(2)/2 + pi/12 + 1/1000");
  REQUIRE(m.coordinates().size() == 3);
  CHECK(m.coordinates()[2].doc == "world z, up");

  ParameterValues v = m.default_parameters();
  REQUIRE(v == ParameterValues{9.81, 2.0});
  m.set_parameter(v, "m", 3.0);
  CHECK(v == ParameterValues{9.81, 3.0});
  CHECK(parse_parameters(m, {"g=1.5", "m=4,g=2"}) == ParameterValues{2.0, 4.0});

  try {
    m.set_parameter(v, "k", 1.0);
    FAIL("a baked parameter was set");
  } catch (const UsageError& e) {
    const std::string msg = e.what();
    INFO(msg);
    CHECK(msg.find("baked into the generated code") != std::string::npos);
    CHECK(msg.find("baked: true") != std::string::npos);
    CHECK(msg.find("point_mass3.yaml") != std::string::npos);  // the header's model_file, not an assumed path
    CHECK(msg.find("regenerate") != std::string::npos);
    CHECK(msg.find("3.5") != std::string::npos);
  }
  try {
    m.set_parameter(v, "nope", 1.0);
    FAIL("an unknown parameter was set");
  } catch (const UsageError& e) {
    const std::string msg = e.what();
    CHECK(msg.find("no parameter 'nope'") != std::string::npos);
    CHECK(msg.find("g, m") != std::string::npos);
  }
  CHECK_THROWS_AS(parse_parameters(m, {"m"}), UsageError);
  CHECK_THROWS_AS(parse_parameters(m, {"m=nan"}), UsageError);
  CHECK_THROWS_AS(parse_parameters(m, {"=1"}), UsageError);

  // The parameters reach the model: D = m I, g = (0, 0, m g).
  const EvalResult r = m.eval(parse_parameters(m, {"m=3", "g=2"}), Eigen::Vector3d(1, 2, 3), Eigen::Vector3d::Zero(),
                              Eigen::Vector3d::Zero());
  CHECK(r.D(0, 0) == 3.0);
  CHECK(r.g(2) == 6.0);
  CHECK(r.potential == Approx(3.0 * 2.0 * 3.0));
}

TEST_CASE("numbers and vectors parse strictly", "[cli]") {
  CHECK(parse_number(" -0.5 ", "x") == -0.5);
  CHECK(parse_number("1e-3", "x") == 1e-3);
  CHECK(parse_number("+2", "x") == 2.0);
  for (const char* bad : {"", "abc", "1.2.3", "nan", "NaN", "inf", "-inf", "1e999", "0x", "1,2", "1 2"})
    CHECK_THROWS_AS(parse_number(bad, "x"), UsageError);
  CHECK(parse_numbers("-0.5,1.2,0", "--q") == std::vector<double>{-0.5, 1.2, 0.0});
  CHECK(parse_numbers("1, 2 ,3", "--q") == std::vector<double>{1, 2, 3});
  for (const char* bad : {"", "1,,2", "1,", ",1", "1,nan", "1;2"})
    CHECK_THROWS_AS(parse_numbers(bad, "--q"), UsageError);
  CHECK(parse_names("foot_B, foot_C", "--contacts") == std::vector<std::string>{"foot_B", "foot_C"});
  CHECK_THROWS_AS(parse_names("foot_B,", "--contacts"), UsageError);

  const ModelAdapter<point_mass3> m;
  try {
    m.parse_coordinates("1,2", "--q");
    FAIL("wrong length accepted");
  } catch (const UsageError& e) {
    const std::string msg = e.what();
    CHECK(msg.find("expected 3") != std::string::npos);
    CHECK(msg.find("x, y, z") != std::string::npos);
  }
  CHECK(m.parse_coordinates("-1,-2,-3", "--q") == Eigen::Vector3d(-1, -2, -3));
}

TEST_CASE("values that start with '-' are attached to their option", "[cli]") {
  const std::set<std::string, std::less<>> opts{"q", "qd", "e"};
  using V = std::vector<std::string>;
  CHECK(attach_dash_values(V{"tripodyn", "eval", "leg3", "--q", "-0.5,1.2,0", "--json"}, opts) ==
        V{"tripodyn", "eval", "leg3", "--q=-0.5,1.2,0", "--json"});
  CHECK(attach_dash_values(V{"--q", "0.5", "--qd", "-1", "--e", "-.5"}, opts) == V{"--q", "0.5", "--qd=-1", "--e=-.5"});
  // Not a value option, a following long option, '=' already, after "--": unchanged.
  CHECK(attach_dash_values(V{"--json", "-1"}, opts) == V{"--json", "-1"});
  CHECK(attach_dash_values(V{"--q", "--json"}, opts) == V{"--q", "--json"});
  CHECK(attach_dash_values(V{"--q=-1", "-2"}, opts) == V{"--q=-1", "-2"});
  CHECK(attach_dash_values(V{"--", "--q", "-1"}, opts) == V{"--", "--q", "-1"});
}

TEST_CASE("AtomicFile replaces the target only on commit", "[cli]") {
  char dir_template[] = "/tmp/tripodyn_cli_unit_XXXXXX";
  REQUIRE(::mkdtemp(dir_template) != nullptr);
  const std::string dir = dir_template, path = dir + "/out.csv";
  { std::ofstream(path) << "old\n"; }
  {
    AtomicFile f(path);
    f.write("new, unfinished\n");
    // destroyed without commit: an error path
  }
  CHECK(read(path) == "old\n");
  {
    AtomicFile f(path);
    f.write("a\n");
    const long at = f.tell();
    f.write("b\n");
    f.truncate(at);
    f.write("c\n");
    f.commit();
  }
  CHECK(read(path) == "a\nc\n");
  CHECK_THROWS_AS(AtomicFile(dir + "/no/such/folder/x.csv"), UsageError);
  CHECK_THROWS_WITH(AtomicFile(dir + "/no/such/folder/x.csv"), "--out: folder '" + dir + "/no/such/folder' does not exist");
  CHECK_THROWS_AS(AtomicFile(dir), UsageError);
  CHECK_THROWS_WITH(AtomicFile(dir), "--out: '" + dir + "' is a folder, expected a file name");
  std::remove(path.c_str());
  CHECK(::rmdir(dir.c_str()) == 0);  // no temporary left behind
}

TEST_CASE("gnuplot_string: gnuplot reads back exactly the bytes, runs nothing", "[cli][hostile]") {
  // each string printed by gnuplot itself (stdout of `gnuplot script`) must come back byte for byte
  std::vector<std::string> texts{"plain title 42",
                                 "`touch gnuplot_string_X`",
                                 "a\nsystem(\"touch gnuplot_string_Y\")",
                                 "'\"; print 1; \"'",
                                 "@GPVAL_PWD and \\ backslash",
                                 ".7 after an escape: \x01" "7 and \xcf\x86 (UTF-8 phi)",
                                 "{/Symbol f}_0 enhanced text"};
  std::string all;
  for (int c = 1; c < 256; ++c) all.push_back(static_cast<char>(c));
  texts.push_back(all);
  char dir_name[] = "/tmp/tripodyn-gnuplot-string-XXXXXX";
  REQUIRE(::mkdtemp(dir_name) != nullptr);
  const std::string dir = dir_name;
  for (const auto& t : texts) {
    const std::string lit = gnuplot_string(t);
    CHECK(lit.find_first_of("`@'\n") == std::string::npos);  // nothing gnuplot would act on
    {
      std::ofstream s(dir + "/s.gp");
      s << "set print '" << dir << "/out.txt'\nprint " << lit << "\n";
    }
    const std::string cmd = "cd " + dir + " && gnuplot s.gp 2>/dev/null";
    REQUIRE(std::system(cmd.c_str()) == 0);
    CHECK(read(dir + "/out.txt") == t + "\n");
  }
  CHECK_FALSE(std::ifstream(dir + "/gnuplot_string_X").good());
  CHECK_FALSE(std::ifstream(dir + "/gnuplot_string_Y").good());
  CHECK(gnuplot_file("|cmd") == gnuplot_string("./|cmd"));
  CHECK(gnuplot_file("/abs/x.csv") == gnuplot_string("/abs/x.csv"));
  std::system(("rm -rf " + dir).c_str());
}

}  // namespace test_cli_units
