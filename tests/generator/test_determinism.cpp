// tripodyn-gen is deterministic and its --check mode catches stale code.
//
//  * Three separate processes (so address-space randomisation, hence the
//    order of pointers, differs) generate every models/*.yaml into three
//    folders: the outputs must be byte-identical.
//  * `tripodyn-gen --check generated/ models/*.yaml` passes on the committed tree.
//  * A copy of models/leg3.yaml with d2 = 0.45 (kept under the name
//    leg3.yaml, in a folder of its own, since the generated header names the
//    model file by its base name) generates different code, and --check
//    against the committed generated/ exits 1 with a unified diff.
//
// Run from the repository root (ctest does).

#include <catch2/catch.hpp>


#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "process_helpers.hpp"

namespace test_determinism {

namespace fs = std::filesystem;
using tripodyn::test::Run;
using tripodyn::test::run;
using tripodyn::test::lines_of;
using tripodyn::test::slurp;
using tripodyn::test::spit;

namespace {


std::vector<std::string> model_files() {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator("models"))
    if (e.path().extension() == ".yaml") files.push_back((fs::path("models") / e.path().filename()).string());
  std::sort(files.begin(), files.end());
  return files;
}

/// file name -> contents, for every file of a folder
std::map<std::string, std::string> folder(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) files[e.path().filename().string()] = slurp(e.path());
  return files;
}

bool has_line(const std::vector<std::string>& lines, const std::string& line) {
  return std::find(lines.begin(), lines.end(), line) != lines.end();
}

bool has_line_starting(const std::vector<std::string>& lines, const std::string& prefix) {
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.rfind(prefix, 0) == 0; });
}

/// models/leg3.yaml with one text replaced, as <dir>/leg3.yaml
fs::path leg3_variant(const fs::path& dir, const std::string& from, const std::string& to) {
  std::string text = slurp("models/leg3.yaml");
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  const fs::path copy = dir / "leg3.yaml";
  spit(copy, text);
  return copy;
}

}  // namespace

TEST_CASE("three separate runs of tripodyn-gen write byte-identical files", "[cli][determinism]") {
  const auto models = model_files();
  REQUIRE(models.size() >= 5);
  tripodyn::test::TempDir scratch;
  std::vector<std::map<std::string, std::string>> outputs;
  for (int i = 0; i < 3; ++i) {
    const fs::path out = scratch.path / ("run" + std::to_string(i));
    std::vector<std::string> args{TRIPODYN_GEN_EXE, "-q", "-o", out.string()};
    args.insert(args.end(), models.begin(), models.end());
    const Run r = run(args, scratch.path);
    INFO(r.err);
    REQUIRE(r.status == 0);
    outputs.push_back(folder(out));
  }
  REQUIRE(outputs[0].size() == 2 * models.size() + 2);  // <model>.hpp and <model>.cpp each, and the two headers
  CHECK(outputs[0].count("tripodyn_sincos.hpp") == 1);
  CHECK(outputs[0].count("tripodyn_factorization_support.hpp") == 1);
  for (const auto& m : models) {
    const std::string stem = fs::path(m).stem().string();
    CHECK(outputs[0].count(stem + ".hpp") == 1);
    CHECK(outputs[0].count(stem + ".cpp") == 1);
  }
  for (int i = 1; i < 3; ++i) {
    REQUIRE(outputs[static_cast<std::size_t>(i)].size() == outputs[0].size());
    for (const auto& [name, text] : outputs[0]) {
      INFO("run " << i << ": " << name);
      REQUIRE(outputs[static_cast<std::size_t>(i)].count(name) == 1);
      CHECK(outputs[static_cast<std::size_t>(i)].at(name) == text);  // byte for byte
    }
  }
}

TEST_CASE("tripodyn-gen --check passes on the committed generated/ folder", "[cli][check]") {
  tripodyn::test::TempDir scratch;
  std::vector<std::string> args{TRIPODYN_GEN_EXE, "-q", "--check", "generated/"};
  const auto models = model_files();
  args.insert(args.end(), models.begin(), models.end());
  const Run r = run(args, scratch.path);
  INFO(r.out << r.err);
  CHECK(r.status == 0);
  CHECK(r.out.empty());
}

TEST_CASE("a changed parameter default changes the generated code and --check catches it", "[cli][check]") {
  tripodyn::test::TempDir scratch, copy_dir, out;
  const fs::path copy = leg3_variant(copy_dir.path, "d2: {value: 0.4,", "d2: {value: 0.45,");

  const Run gen = run({TRIPODYN_GEN_EXE, "-q", copy.string(), "-o", out.path.string()}, scratch.path);
  INFO(gen.err);
  REQUIRE(gen.status == 0);
  const std::string header = slurp(out.path / "leg3.hpp"), source = slurp(out.path / "leg3.cpp");
  const std::string committed_header = slurp("generated/leg3.hpp"), committed_source = slurp("generated/leg3.cpp");
  // the header holds the defaults (the Params struct and the comment block) ...
  CHECK(header != committed_header);
  CHECK(has_line(lines_of(header), "    double d2 = 0.45;  ///< thigh length"));
  CHECK(has_line(lines_of(committed_header), "    double d2 = 0.4;  ///< thigh length"));
  // ... while d2 is a runtime parameter: the code reads p.d2, its default is not in the source
  CHECK(source == committed_source);

  // --check against the committed folder: exit 1 and a unified diff on stdout
  const Run check = run({TRIPODYN_GEN_EXE, "-q", "--check", "generated", copy.string()}, scratch.path);
  CHECK(check.status == 1);
  const auto lines = lines_of(check.out);
  INFO(check.out);
  CHECK(has_line(lines, "--- generated/leg3.hpp (committed)"));
  CHECK(has_line(lines, "+++ generated/leg3.hpp (regenerated from " + copy.string() + ")"));
  CHECK(has_line_starting(lines, "@@ -"));
  CHECK(has_line(lines, "-    double d2 = 0.4;  ///< thigh length"));
  CHECK(has_line(lines, "+    double d2 = 0.45;  ///< thigh length"));
  CHECK(has_line_starting(lines, "-//   d2         = 0.4 "));
  CHECK(has_line_starting(lines, "+//   d2         = 0.45 "));
  // the removal comes right before the addition, as diff -u prints them
  const auto minus = std::find(lines.begin(), lines.end(), "-    double d2 = 0.4;  ///< thigh length");
  REQUIRE(minus != lines.end());
  REQUIRE(minus + 1 != lines.end());
  CHECK(*(minus + 1) == "+    double d2 = 0.45;  ///< thigh length");
  // the source is unchanged, so no diff of it
  CHECK_FALSE(has_line_starting(lines, "--- generated/leg3.cpp"));
  CHECK(check.err.find("stale") != std::string::npos);
  // the committed files are untouched by --check
  CHECK(slurp("generated/leg3.hpp") == committed_header);
}

TEST_CASE("a changed baked parameter changes the generated source too", "[cli][check]") {
  tripodyn::test::TempDir scratch, copy_dir, out;
  const fs::path copy = leg3_variant(copy_dir.path, "d2: {value: 0.4,", "d2: {value: 0.45, baked: true,");
  const Run gen = run({TRIPODYN_GEN_EXE, "-q", copy.string(), "-o", out.path.string()}, scratch.path);
  INFO(gen.err);
  REQUIRE(gen.status == 0);
  CHECK(slurp(out.path / "leg3.hpp") != slurp("generated/leg3.hpp"));
  CHECK(slurp(out.path / "leg3.cpp") != slurp("generated/leg3.cpp"));
  const Run check = run({TRIPODYN_GEN_EXE, "-q", "--check", "generated", copy.string()}, scratch.path);
  CHECK(check.status == 1);
  const auto lines = lines_of(check.out);
  CHECK(has_line(lines, "--- generated/leg3.cpp (committed)"));
  CHECK(has_line_starting(lines, "+//   d2         = 0.45                   baked"));
}

}  // namespace test_determinism
