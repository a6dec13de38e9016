// tripodyn-gen --set NAME=VALUE: a parameter's value replaced at generation
// time, for sweeps without editing the model file.
//
//  * Generating tripod15 (every parameter baked) with --set of the
//    prototype's numbers gives exactly the code of a copy of the file with
//    those values typed in: the same source byte for byte, and the same
//    header except for the one line that records the overrides.
//  * The parser applies overrides to runtime parameters too (exact
//    rationals), and reports an unknown name, a bad value, and a value that
//    makes the model invalid, with exit status 2 and nothing written.
//
// Run from the repository root (ctest does).

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "process_helpers.hpp"
#include "tripodyn/gen/model_parser.hpp"

namespace test_parameter_overrides {

namespace fs = std::filesystem;
using tripodyn::test::run;
using tripodyn::test::slurp;
using tripodyn::test::TempDir;

namespace {

void replace_once(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  REQUIRE(text.find(from, at + 1) == std::string::npos);
  text.replace(at, from.size(), to);
}

std::string without_line(std::string text, const std::string& line) {
  replace_once(text, line + "\n", "");
  return text;
}

}  // namespace

TEST_CASE("--set on baked parameters equals editing the model file", "[overrides]") {
  TempDir dir("tripodyn-overrides");
  // the edited copy keeps the file name: the header names its model file
  fs::create_directories(dir.path / "edited");
  std::string text = slurp("models/tripod15.yaml");
  replace_once(text, "d2: {value: 0.4,", "d2: {value: 0.2,");
  replace_once(text, "M:  {value: 1.0,", "M:  {value: 3,");
  {
    std::ofstream out(dir.path / "edited" / "tripod15.yaml", std::ios::binary);
    out << text;
  }
  const auto by_set = run({TRIPODYN_GEN_EXE, "--quiet", "--set", "d2=0.2", "--set", "M=3", "models/tripod15.yaml", "-o",
                           (dir.path / "set").string()},
                          dir.path);
  REQUIRE(by_set.status == 0);
  const auto by_edit = run({TRIPODYN_GEN_EXE, "--quiet", (dir.path / "edited" / "tripod15.yaml").string(), "-o",
                            (dir.path / "edit").string()},
                           dir.path);
  REQUIRE(by_edit.status == 0);

  const std::string set_source = slurp(dir.path / "set" / "tripod15.cpp");
  CHECK(set_source == slurp(dir.path / "edit" / "tripod15.cpp"));
  const std::string set_header = slurp(dir.path / "set" / "tripod15.hpp");
  // the overrides did change the physics: baked values are constexpr members of the header
  CHECK(set_header.find("static constexpr double d2 = 0.2;") != std::string::npos);
  CHECK(set_header.find("static constexpr double M = 3.0;") != std::string::npos);
  CHECK(without_line(set_header, "// Overridden at generation time (tripodyn-gen --set): d2=0.2 M=3") ==
        slurp(dir.path / "edit" / "tripod15.hpp"));
}

TEST_CASE("the parser applies overrides to runtime parameters exactly", "[overrides]") {
  using namespace tripodyn::gen;
  const auto r = parse_model_file("models/leg3.yaml", "leg3.yaml", {{"d2", "0.45"}, {"m3", "1/4"}});
  REQUIRE(r.diagnostics.empty());
  REQUIRE(r.model);
  for (const auto& p : r.model->parameters) {
    if (p.name == "d2") {
      CHECK(p.runtime);
      CHECK(GiNaC::is_zero(p.value - GiNaC::numeric(9, 20)));
    }
    if (p.name == "m3") CHECK(GiNaC::is_zero(p.value - GiNaC::numeric(1, 4)));
  }
  REQUIRE(r.model->overrides.size() == 2);
  CHECK(r.model->overrides[0].name == "d2");
  CHECK(r.model->overrides[1].value == "1/4");
}

TEST_CASE("bad overrides: clear errors, exit 2, nothing written", "[overrides]") {
  TempDir dir("tripodyn-overrides");
  struct Case {
    std::vector<std::string> set;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {{"dx=1"}, "models/leg3.yaml:8:3: error: --set dx=1: the model has no parameter 'dx' (its parameters: g, r, d1, d2, d3, m1, m2, m3, t)\n"},
      {{"d2=1", "d2=2"}, "models/leg3.yaml:8:3: error: --set d2=2: the parameter 'd2' is given twice\n"},
      {{"d2=abc"}, "models/leg3.yaml:11:3: error: --set d2=abc: parameter 'd2': unknown symbol 'abc'\n"},
      {{"d2=1/0"}, "models/leg3.yaml:11:3: error: --set d2=1/0: parameter 'd2': '1/0': division by zero\n"},
      {{"d2=1e999"}, "models/leg3.yaml:11:3: error: --set d2=1e999: parameter 'd2': the number '1e999' is out of range\n"},
      {{"d2=d2"}, "models/leg3.yaml:11:3: error: --set d2=d2: parameter 'd2': 'd2' is used in its own definition\n"},
      {{"d2=0.4\tx"}, "models/leg3.yaml:8:3: error: --set d2=0.4 x: the value holds a control character\n"},
      {{"d2"}, "tripodyn-gen: --set 'd2': expected NAME=VALUE\n"},
      {{"m1=-1"}, "models/leg3.yaml:40:42: error: body 'hip_link': mass must be positive at the default parameters\n"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args = {TRIPODYN_GEN_EXE, "--quiet"};
    for (const auto& s : c.set) {
      args.push_back("--set");
      args.push_back(s);
    }
    args.insert(args.end(), {"models/leg3.yaml", "-o", (dir.path / "out").string()});
    const auto r = run(args, dir.path);
    INFO(c.set.front());
    CHECK(r.status == 2);
    CHECK(r.err == c.expected);
    CHECK_FALSE(fs::exists(dir.path / "out"));
  }
}

TEST_CASE("--print-name prints the model names and writes nothing", "[overrides]") {
  TempDir dir("tripodyn-overrides");
  const auto r = run({TRIPODYN_GEN_EXE, "--print-name", "models/leg3.yaml", "models/tripod15.yaml"}, dir.path);
  CHECK(r.status == 0);
  CHECK(r.out == "leg3\ntripod15\n");
}

}  // namespace test_parameter_overrides
