// Generated code diffs like a datasheet: changing the value of one
// baked parameter of tripod15 changes only the lines that state that value
// (its constexpr, its metadata, its line in the header comment), never a
// line of a dynamics function; changing the structure (a body more) changes
// the functions it affects and leaves the others alone, and the names of the
// terms it does not change.
//
// The experiment a reviewer runs: copy models/tripod15.yaml, change one
// value, generate both, diff. Both copies are named tripod15.yaml (in
// folders of their own), since the generated code names its model file.
//
// Run from the repository root (ctest does).

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "process_helpers.hpp"

namespace test_readable_diffs {

namespace fs = std::filesystem;
using tripodyn::test::run;
using tripodyn::test::slurp;
using tripodyn::test::TempDir;

namespace {

/// models/tripod15.yaml with `from` replaced by `to`, generated into <dir>/out.
fs::path generate_variant(const fs::path& dir, const std::string& from, const std::string& to) {
  std::string text = slurp("models/tripod15.yaml");
  if (!from.empty()) {
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
  }
  fs::create_directories(dir);
  {
    std::ofstream out(dir / "tripod15.yaml", std::ios::binary);
    out << text;
  }
  const auto r = run({TRIPODYN_GEN_EXE, "--quiet", "-o", (dir / "out").string(), (dir / "tripod15.yaml").string()}, dir);
  INFO(r.err);
  REQUIRE(r.status == 0);
  return dir / "out";
}

/// The changed lines of `a` -> `b` (removed lines prefixed '-', added '+'), from diff(1).
std::vector<std::string> changed_lines(const fs::path& a, const fs::path& b, const fs::path& scratch) {
  const auto r = run({"/usr/bin/diff", "--unchanged-line-format=", "--old-line-format=-%L", "--new-line-format=+%L",
                      a.string(), b.string()},
                     scratch);
  REQUIRE(r.status <= 1);  // 0 same, 1 different, 2 trouble
  return tripodyn::test::lines_of(r.out);
}

std::vector<std::string> changes_of(const std::string& from, const std::string& to) {
  TempDir scratch;
  const fs::path a = generate_variant(scratch.path / "a", "", ""), b = generate_variant(scratch.path / "b", from, to);
  std::vector<std::string> all;
  for (const char* file : {"tripod15.hpp", "tripod15.cpp"})
    for (auto& l : changed_lines(a / file, b / file, scratch.path)) all.push_back(std::move(l));
  return all;
}

/// The line is one of the three that state parameter `name`'s value.
bool states_value_of(const std::string& line, const std::string& name) {
  const std::string body = line.substr(1);
  return body.find("static constexpr double " + name + " = ") != std::string::npos ||  // struct baked
         body.find("{\"" + name + "\", ") != std::string::npos ||                      // ParameterInfo
         std::regex_search(body, std::regex("^//   " + name + " +="));                  // header comment
}

const std::string kBody = "  - {name: A_shank,    frame: A_shank,";
const std::string kBodyAndKneeMass = "  - {name: A_knee_mass, frame: A_thigh, mass: 0.05}\n" + kBody;
const std::string kKneeMasses = "\n  - {name: A_knee_mass, frame: A_thigh, mass: 0.05}\n  - {name: B_knee_mass, frame: B_thigh, mass: 0.05}\n"
                                "  - {name: C_knee_mass, frame: C_thigh, mass: 0.05}\n";

}  // namespace

TEST_CASE("a baked length or mass changes only the lines that state its value", "[generator][diff]") {
  for (const auto& [name, from, to] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"d2", "d2: {value: 0.4,", "d2: {value: 0.45,"}, {"m1", "m1: {value: 0.1,", "m1: {value: 0.11,"}}) {
    const auto changes = changes_of(from, to);
    INFO("parameter " << name << ": " << changes.size() << " changed lines");
    for (const auto& l : changes) INFO(l);
    CHECK(changes.size() == 6);  // 3 lines, each removed and added
    CHECK(changes.size() <= 40);  // a structural change stays local
    for (const auto& l : changes) {
      INFO(l);
      CHECK(states_value_of(l, name));
    }
  }
}

TEST_CASE("a body more changes the functions it affects and leaves the others alone", "[generator][diff]") {
  // a point mass on leg A's shank moves D, C, g, tau and the energies, not a
  // contact's kinematics
  const auto changes = changes_of(kBody, kBodyAndKneeMass);
  REQUIRE(!changes.empty());
  TempDir scratch;
  const fs::path b = generate_variant(scratch.path / "b", kBody, kBodyAndKneeMass);
  const fs::path a = generate_variant(scratch.path / "a", "", "");
  // the contact functions of the three feet are byte-identical
  const std::string src_a = slurp(a / "tripod15.cpp"), src_b = slurp(b / "tripod15.cpp");
  for (const char* fn : {"contact_foot_A_position", "contact_foot_B_jacobian", "contact_foot_C_jdot_qd"}) {
    const auto body = [&](const std::string& src) {
      const auto start = src.find(std::string("void tripod15::") + fn + "(");
      REQUIRE(start != std::string::npos);
      return src.substr(start, src.find("\n}\n", start) - start);
    };
    INFO(fn);
    CHECK(body(src_a) == body(src_b));
  }
  // and the mass matrix did change
  CHECK(std::any_of(changes.begin(), changes.end(), [](const std::string& l) { return l.find("D[") != std::string::npos; }));
}

namespace {

/// The source's baked terms, `constexpr double k_NAME = EXPRESSION;`, as
/// (expression, name) pairs.
std::multimap<std::string, std::string> named_terms(const std::string& source) {
  std::multimap<std::string, std::string> terms;
  const std::regex line(R"(^(?:constexpr|const) double (k_\w+) = (.*);$)");
  std::smatch m;
  for (const auto& l : tripodyn::test::lines_of(source))
    if (std::regex_match(l, m, line)) terms.emplace(m[2].str(), m[1].str());
  return terms;
}

}  // namespace

TEST_CASE("a body more keeps the name of every term it leaves as it was", "[generator][diff]") {
  // names say what a term is (k_d2_twice, k_d1_mount_c1, or a hash of its
  // structure), not when it was first used: the knee masses' new terms do
  // not rename the others (a mass on each leg: the legs stay alike, in lanes)
  TempDir scratch;
  const fs::path a = generate_variant(scratch.path / "a", "", "");
  const fs::path b = generate_variant(scratch.path / "b", "\n\ncontacts:", kKneeMasses + "\ncontacts:");
  const auto before = named_terms(slurp(a / "tripod15.cpp")), after = named_terms(slurp(b / "tripod15.cpp"));
  int kept = 0;
  for (const auto& term : before) {  // not `[expression, name]`: clang 14's lambdas cannot capture a structured binding
    const std::string& expression = term.first;
    const std::string& name = term.second;
    const auto [first, last] = after.equal_range(expression);
    if (first == last) continue;  // a term the body changes
    INFO(name << " = " << expression);
    CHECK(std::any_of(first, last, [&](const auto& t) { return t.second == name; }));
    ++kept;
  }
  CHECK(kept >= 100);  // tripod15 has about 165 baked terms
}

}  // namespace test_readable_diffs
