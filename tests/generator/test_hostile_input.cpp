// Hostile and careless input to the generator: what the corpus
// in bad_models/ cannot show, because it needs several files, a particular
// output folder, a large generated input, or the whole generator run.
//
//   - valid extremes are accepted (a tiny inertia, a 256-frame chain listed child first);
//   - one rule for names, for every kind of name;
//   - the reserved macro list covers every macro of the compiler's headers;
//   - tripodyn-gen is all or nothing: a bad -o, an output path that is a
//     folder, two files naming one model, a non-finite number in the derived
//     code: exit 2, a one-line message, nothing written.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "tripodyn/gen/model_parser.hpp"

#include "process_helpers.hpp"

namespace test_hostile_input {

namespace fs = std::filesystem;
using tripodyn::test::Run;
using tripodyn::test::run;
using tripodyn::test::slurp;
using tripodyn::test::TempDir;
using namespace tripodyn::gen;

namespace {

std::string errors(const std::string& text) {
  std::string s;
  for (const auto& d : parse_model_text(text, "in.yaml").diagnostics) s += d.format() + "\n";
  return s;
}

// A one-link pendulum; `frames` and `bodies` replace its lists when given.
std::string pendulum(const std::string& name = "p", const std::string& params = "  m: {value: 1}\n  l: {value: 0.5}\n",
                     const std::string& body = "{name: bob, frame: link, mass: m}",
                     const std::string& frame = "{name: link, parent: world, theta: q1, a: l}",
                     const std::string& contact = "tip") {
  return "model: " + name + "\nparameters:\n  g: {value: 9.81}\n" + params + "coordinates: [q1]\nframes:\n  - " + frame +
         "\nbodies:\n  - " + body + "\ncontacts:\n  - {name: " + contact + ", frame: link}\n";
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::set<std::string> files_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir)) names.insert(fs::relative(e.path(), dir).string());
  return names;
}

}  // namespace

TEST_CASE("a tiny but valid inertia passes: positive definiteness is tested without a determinant", "[parser][hostile]") {
  // det = 1e-600 underflows to 0 in double precision; the scaled test does not
  CHECK(errors(pendulum("p", "  m: {value: 1}\n  l: {value: 0.5}\n",
                        "{name: bob, frame: link, mass: m, inertia: {diag: [1e-200, 1e-200, 1e-200]}}")) == "");
  CHECK(errors(pendulum("p", "  m: {value: 1}\n  l: {value: 0.5}\n",
                        "{name: bob, frame: link, mass: 1e-200, inertia: {diag: [1e-200, 1e-200, 1e-200]}}")) == "");
}

TEST_CASE("a chain of 256 frames listed child before parent is read without deep recursion", "[parser][hostile]") {
  std::string frames;
  for (int i = 254; i >= 0; --i) {
    const std::string parent = i == 0 ? std::string("world") : std::string("f").append(std::to_string(i - 1));
    frames += "  - {name: f" + std::to_string(i) + ", parent: " + parent + ", d: 0.01}\n";
  }
  const std::string text = "model: chain\nparameters:\n  g: {value: 9.81}\ncoordinates: [q1]\nframes:\n  - {name: link, parent: f254, theta: q1, a: 1}\n" +
                           frames + "bodies:\n  - {name: bob, frame: link, mass: 1}\n";
  const ParseResult r = parse_model_text(text, "chain.yaml");
  REQUIRE(r.diagnostics.empty());
  REQUIRE(r.model->frames.size() == 256);
  CHECK(r.model->frames.front().name == "f0");
  CHECK(r.model->frames.back().name == "link");
}

TEST_CASE("one rule for names, for every kind of name", "[parser][hostile]") {
  const std::string p = "  m: {value: 1}\n  l: {value: 0.5}\n";
  CHECK(errors(pendulum("p", p, "{name: Params, frame: link, mass: m}")) ==
        "in.yaml:10:12: error: body name 'Params' is reserved (a name the generated code uses)\n");
  CHECK(errors(pendulum("p", p, "{name: bob, frame: link, mass: m}", "{name: M_PI, parent: world, theta: q1, a: l}")) ==
        "in.yaml:8:12: error: frame name 'M_PI' is reserved (a macro of the C/C++ standard library)\n");
  CHECK(errors(pendulum("p", p, "{name: bob, frame: link, mass: m}", "{name: link, parent: world, theta: q1, a: l}", "_tip")) ==
        "in.yaml:12:12: error: contact name '_tip' is not a valid name (it starts with a letter: a leading _ is reserved in C++)\n");
  CHECK(errors(pendulum("mass__matrix")) ==
        "in.yaml:1:8: error: model name 'mass__matrix' is not a valid name (a double _ is reserved in C++)\n");
  CHECK(errors(pendulum("std")) == "in.yaml:1:8: error: model name 'std' is reserved (a name the generated code uses)\n");
  // a function emitted without being a name of `functions:` is reserved too
  CHECK(errors(pendulum("mass_matrix_lower")) ==
        "in.yaml:1:8: error: model name 'mass_matrix_lower' is reserved (a name the generated code uses)\n");
  CHECK(errors(pendulum("mass_matrix_lanes")) ==
        "in.yaml:1:8: error: model name 'mass_matrix_lanes' is reserved (a name the generated code uses)\n");
  CHECK(errors(pendulum("tripodyn_store_lanes")) ==
        "in.yaml:1:8: error: model name 'tripodyn_store_lanes' is reserved (a name the generated code uses)\n");
  CHECK(errors(pendulum("p", "  m: {value: 1}\n  l: {value: 0.5}\n  errno: {value: 1}\n")) ==
        "in.yaml:6:3: error: parameter name 'errno' is reserved (a macro of the C/C++ standard library)\n");
  // a leading underscore was accepted as a parameter but could not be used in an expression
  CHECK(errors(pendulum("p", "  _m: {value: 1}\n  l: {value: 0.5}\n", "{name: bob, frame: link, mass: _m}")) ==
        "in.yaml:4:3: error: parameter name '_m' is not a valid name (it starts with a letter: a leading _ is reserved in C++)\n");
}

TEST_CASE("the reserved macros are every macro of the compiler's standard headers", "[parser][hostile]") {
  // scripts/list-standard-macros.sh made the list; a compiler or libc upgrade
  // that adds a macro makes this fail until the list is made again
  TempDir scratch;
  const Run r = run({"/bin/bash", "scripts/list-standard-macros.sh"}, scratch.path);
  REQUIRE(r.status == 0);
  std::istringstream now(r.out);
  std::set<std::string> listed;
  {
    std::istringstream committed(slurp("generator/src/parse/standard_macros.inc"));
    for (std::string l; std::getline(committed, l);)
      if (!l.empty() && l[0] == '"') listed.insert(l);
  }
  std::size_t checked = 0;
  for (std::string l; std::getline(now, l);) {
    if (l.empty() || l[0] != '"') continue;
    INFO(l);
    CHECK(listed.count(l) == 1);
    ++checked;
  }
  CHECK(checked > 1000);
  CHECK(listed.count("\"NAN\",") == 1);
  CHECK(listed.count("\"M_PI\",") == 1);
}

TEST_CASE("a file larger than 1 MiB is one diagnostic, not read", "[parser][hostile]") {
  const std::string text = pendulum() + "# " + std::string(1 << 20, 'x') + "\n";
  CHECK(errors(text) == "in.yaml:1:1: error: the file is too large (" + std::to_string(text.size()) +
                            " bytes; a model file has at most 1048576)\n");
}

TEST_CASE("tripodyn-gen: two files naming the same model exit 2 and write nothing", "[cli][hostile]") {
  TempDir scratch, out;
  write(scratch.path / "a.yaml", pendulum("arm"));
  write(scratch.path / "b.yaml", pendulum("arm"));
  const std::string a = (scratch.path / "a.yaml").string(), b = (scratch.path / "b.yaml").string();
  const Run r = run({TRIPODYN_GEN_EXE, "-q", a, b, "-o", out.path.string()}, scratch.path);
  CHECK(r.status == 2);
  CHECK(r.err == b + ":1:8: error: model 'arm' is also the model of " + a + " (both would write arm.hpp and arm.cpp)\n");
  CHECK(fs::is_empty(out.path));
}

TEST_CASE("tripodyn-gen: a bad -o exits 2 before anything is derived", "[cli][hostile]") {
  TempDir scratch;
  write(scratch.path / "p.yaml", pendulum());
  write(scratch.path / "plain", "not a folder");
  const std::string model = (scratch.path / "p.yaml").string();
  {
    const std::string o = (scratch.path / "plain").string();
    const Run r = run({TRIPODYN_GEN_EXE, "-q", model, "-o", o}, scratch.path);
    CHECK(r.status == 2);
    CHECK(r.err == "tripodyn-gen: -o " + o + ": " + o + " exists and is not a folder\n");
  }
  {
    const std::string o = (scratch.path / "plain" / "sub").string();  // under a file
    const Run r = run({TRIPODYN_GEN_EXE, "-q", model, "-o", o}, scratch.path);
    CHECK(r.status == 2);
    CHECK(r.err == "tripodyn-gen: -o " + o + ": " + (scratch.path / "plain").string() + " exists and is not a folder\n");
  }
  {
    const std::string o = (scratch.path / std::string(300, 'd')).string();
    const Run r = run({TRIPODYN_GEN_EXE, "-q", model, "-o", o}, scratch.path);
    CHECK(r.status == 2);
    CHECK(r.err.find("is too long for the file system (300 characters; at most 255)") != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
  CHECK(files_in(scratch.path) == std::set<std::string>{"p.yaml", "plain", "stderr", "stdout"});
}

TEST_CASE("tripodyn-gen: an output path that is a folder exits 2 and writes nothing, not even the other file", "[cli][hostile]") {
  TempDir scratch, out;
  write(scratch.path / "p.yaml", pendulum("t"));
  fs::create_directory(out.path / "t.cpp");
  const Run r = run({TRIPODYN_GEN_EXE, "-q", (scratch.path / "p.yaml").string(), "-o", out.path.string()}, scratch.path);
  CHECK(r.status == 2);
  CHECK(r.err == "tripodyn-gen: cannot write " + (out.path / "t.cpp").string() + ": " + (out.path / "t.cpp").string() +
                     " exists and is not a regular file\n");
  CHECK(files_in(out.path) == std::set<std::string>{"t.cpp"});
}

TEST_CASE("tripodyn-gen: several good files are all written, and no temporary is left", "[cli][hostile]") {
  TempDir scratch, out;
  write(scratch.path / "a.yaml", pendulum("first"));
  write(scratch.path / "b.yaml", pendulum("second"));
  const Run r = run({TRIPODYN_GEN_EXE, "-q", (scratch.path / "a.yaml").string(), (scratch.path / "b.yaml").string(), "-o",
                     (out.path / "new" / "folder").string()},
                    scratch.path);
  CHECK(r.status == 0);
  CHECK(r.err == "");
  // with the folder's two headers that both sources include, once
  CHECK(files_in(out.path / "new" / "folder") == std::set<std::string>{"first.cpp", "first.hpp", "second.cpp", "second.hpp",
                                                                       "tripodyn_factorization_support.hpp", "tripodyn_sincos.hpp"});
}

TEST_CASE("tripodyn-gen: the folder's headers by a rule of their own (--kernel-only, --no-kernel), and --check of them",
          "[cli][hostile]") {
  TempDir scratch, models_only, kernel_only;
  write(scratch.path / "p.yaml", pendulum("p"));
  const std::string model = (scratch.path / "p.yaml").string();
  const Run without = run({TRIPODYN_GEN_EXE, "-q", "--no-kernel", model, "-o", models_only.path.string()}, scratch.path);
  CHECK(without.status == 0);
  CHECK(files_in(models_only.path) == std::set<std::string>{"p.cpp", "p.hpp"});
  const Run alone = run({TRIPODYN_GEN_EXE, "-q", "--kernel-only", "-o", kernel_only.path.string()}, scratch.path);
  CHECK(alone.status == 0);
  CHECK(files_in(kernel_only.path) == std::set<std::string>{"tripodyn_factorization_support.hpp", "tripodyn_sincos.hpp"});
  // the folder without the headers is stale, and says which files are missing
  const Run check = run({TRIPODYN_GEN_EXE, "-q", "--check", models_only.path.string(), model}, scratch.path);
  CHECK(check.status == 1);
  for (const char* header : {"tripodyn_sincos.hpp", "tripodyn_factorization_support.hpp"})
    CHECK(check.out.find((models_only.path / header).string() + " is missing") != std::string::npos);
  CHECK(run({TRIPODYN_GEN_EXE, "-q", "--check", kernel_only.path.string(), "--kernel-only"}, scratch.path).status == 0);
  // an edited header is stale: a unified diff
  for (const char* header : {"tripodyn_sincos.hpp", "tripodyn_factorization_support.hpp"}) {
    INFO(header);
    const std::string original = slurp(kernel_only.path / header);
    write(kernel_only.path / header, "// edited\n");
    const Run edited = run({TRIPODYN_GEN_EXE, "-q", "--check", kernel_only.path.string(), "--kernel-only"}, scratch.path);
    CHECK(edited.status == 1);
    CHECK(edited.out.find("-// edited") != std::string::npos);
    write(kernel_only.path / header, original);
  }
  // --kernel-only takes no model file
  const Run usage = run({TRIPODYN_GEN_EXE, "-q", "--kernel-only", model, "-o", kernel_only.path.string()}, scratch.path);
  CHECK(usage.status == 2);
  CHECK(usage.err.find("without model files") != std::string::npos);
}

TEST_CASE("tripodyn-gen --templated: the templates into their own folder, the model's files as without it", "[cli][hostile]") {
  TempDir scratch, plain, with, templates;
  write(scratch.path / "p.yaml", pendulum("p"));
  const std::string model = (scratch.path / "p.yaml").string();
  REQUIRE(run({TRIPODYN_GEN_EXE, "-q", model, "-o", plain.path.string()}, scratch.path).status == 0);
  const Run r = run({TRIPODYN_GEN_EXE, "-q", model, "-o", with.path.string(), "--templated", templates.path.string()},
                    scratch.path);
  CHECK(r.status == 0);
  CHECK(files_in(templates.path) == std::set<std::string>{"p_templated.hpp"});
  for (const char* f : {"p.hpp", "p.cpp", "tripodyn_sincos.hpp", "tripodyn_factorization_support.hpp"}) {
    INFO(f);
    CHECK(slurp(with.path / f) == slurp(plain.path / f));  // the double code does not change
  }
  const std::string t = slurp(templates.path / "p_templated.hpp");
  CHECK(t.find("#include \"p.hpp\"") != std::string::npos);
  CHECK(t.find("struct p {") != std::string::npos);
  CHECK(t.find("static void inverse_dynamics(const TrigOf<T>&") != std::string::npos);
  // it is not compared: --check takes no --templated
  CHECK(run({TRIPODYN_GEN_EXE, "-q", model, "--check", plain.path.string(), "--templated", templates.path.string()},
            scratch.path).status == 2);
}

TEST_CASE("tripodyn-gen: a model may not be called tripodyn_sincos or tripodyn_factorization_support (the folder's headers)",
          "[cli][hostile]") {
  for (const std::string name : {"tripodyn_sincos", "tripodyn_factorization_support"}) {
    INFO(name);
    TempDir scratch, out;
    write(scratch.path / "p.yaml", pendulum(name));
    const Run r = run({TRIPODYN_GEN_EXE, "-q", (scratch.path / "p.yaml").string(), "-o", out.path.string()}, scratch.path);
    CHECK(r.status == 2);
    CHECK(r.err.find("model name '" + name + "' is reserved") != std::string::npos);
    CHECK(fs::is_empty(out.path));
  }
}

TEST_CASE("tripodyn-gen: baked values whose products overflow double precision exit 2, nothing written", "[cli][hostile]") {
  // every value is finite (1e200), but the mass matrix holds m*l^2 = 1e600
  TempDir scratch, out;
  write(scratch.path / "big.yaml",
        pendulum("big", "  m: {value: 1e200, baked: true}\n  l: {value: 1e200, baked: true}\n"));
  const std::string model = (scratch.path / "big.yaml").string();
  const Run r = run({TRIPODYN_GEN_EXE, "-q", model, "-o", out.path.string()}, scratch.path);
  CHECK(r.status == 2);
  CHECK(r.err.rfind(model + ": error: the dynamics of model 'big' are not finite in double precision at the default parameters", 0) == 0);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK(fs::is_empty(out.path));
}

}  // namespace test_hostile_input
