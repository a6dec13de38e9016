// The model parser (generator/src/parse/model_parser.cpp).
//
// bad_models/: one mistake per file, and in <name>.expected the exact lines
// `tripodyn-gen bad_models/<name>.yaml -o DIR` must print on stderr. Every
// file is checked twice: through parse_model_file() and through the real
// binary (exit status 2, those stderr lines, nothing written). The positive
// tests read models/*.yaml and small models written inline.
//
// Run from the repository root (ctest does): the file names in the
// diagnostics are the relative paths given on the command line.

#include <catch2/catch.hpp>


#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "tripodyn/gen/model_parser.hpp"

#include "process_helpers.hpp"

namespace test_model_parser {

namespace fs = std::filesystem;
using tripodyn::test::Run;
using tripodyn::test::run;
using tripodyn::test::slurp;
using namespace tripodyn::gen;

namespace {

const fs::path kBadModels = "tests/generator/bad_models";

/// Every bad_models/*.yaml, sorted by name (relative paths, as a user types them).
std::vector<fs::path> bad_model_files() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(kBadModels))
    if (e.path().extension() == ".yaml") files.push_back(kBadModels / e.path().filename());
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<fs::path> real_model_files() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator("models"))
    if (e.path().extension() == ".yaml") files.push_back(fs::path("models") / e.path().filename());
  std::sort(files.begin(), files.end());
  return files;
}

std::string formatted(const Diagnostics& ds) {
  std::string s;
  for (const auto& d : ds) s += d.format() + "\n";
  return s;
}


const Parameter& parameter(const ModelSpec& m, const std::string& name) {
  const auto it = std::find_if(m.parameters.begin(), m.parameters.end(), [&](const Parameter& p) { return p.name == name; });
  REQUIRE(it != m.parameters.end());
  return *it;
}

const Frame& frame(const ModelSpec& m, const std::string& name) {
  const auto it = std::find_if(m.frames.begin(), m.frames.end(), [&](const Frame& f) { return f.name == name; });
  REQUIRE(it != m.frames.end());
  return *it;
}

ModelSpec parse_ok(const std::string& text) {
  ParseResult r = parse_model_text(text, "inline.yaml");
  INFO(formatted(r.diagnostics));
  REQUIRE(r.diagnostics.empty());
  REQUIRE(r.model);
  return std::move(*r.model);
}

std::string parse_errors(const std::string& text) { return formatted(parse_model_text(text, "inline.yaml").diagnostics); }

}  // namespace

TEST_CASE("the corpus of broken model files is there", "[parser][bad_models]") {
  const auto files = bad_model_files();
  CHECK(files.size() >= 50);
  for (const auto& f : files) {
    INFO(f.string());
    fs::path expected = f;
    expected.replace_extension(".expected");
    CHECK(fs::exists(expected));
  }
}

TEST_CASE("parse_model_file reports exactly the expected diagnostics for every broken model", "[parser][bad_models]") {
  for (const auto& f : bad_model_files()) {
    fs::path expected_file = f;
    expected_file.replace_extension(".expected");
    const std::string expected = slurp(expected_file);
    const ParseResult r = parse_model_file(f.string());
    INFO(f.string());
    CHECK_FALSE(r.model.has_value());
    CHECK(!r.diagnostics.empty());
    CHECK(formatted(r.diagnostics) == expected);
    // diagnostics come sorted by place in the file
    CHECK(std::is_sorted(r.diagnostics.begin(), r.diagnostics.end(), [](const Diagnostic& a, const Diagnostic& b) {
      return std::tie(a.line, a.column) < std::tie(b.line, b.column);
    }));
  }
}

TEST_CASE("tripodyn-gen exits 2 on every broken model, prints the expected lines and writes nothing", "[cli][bad_models]") {
  for (const auto& f : bad_model_files()) {
    fs::path expected_file = f;
    expected_file.replace_extension(".expected");
    const std::string expected = slurp(expected_file);
    tripodyn::test::TempDir scratch, out;
    const Run r = run({TRIPODYN_GEN_EXE, f.string(), "-o", out.path.string()}, scratch.path);
    INFO(f.string());
    CHECK(r.status == 2);
    CHECK(r.err == expected);
    CHECK(r.out.empty());
    CHECK(fs::is_empty(out.path));
  }
}

TEST_CASE("one bad file among good ones: tripodyn-gen writes nothing at all", "[cli][bad_models]") {
  tripodyn::test::TempDir scratch, out;
  const std::string bad = (kBadModels / "unknown_symbol.yaml").string();
  const Run r = run({TRIPODYN_GEN_EXE, "-q", "models/pendulum2.yaml", bad, "-o", out.path.string()}, scratch.path);
  CHECK(r.status == 2);
  CHECK(r.err == slurp(kBadModels / "unknown_symbol.expected"));
  CHECK(fs::is_empty(out.path));
}

TEST_CASE("every real model parses without a diagnostic", "[parser][models]") {
  const auto files = real_model_files();
  REQUIRE(files.size() >= 5);
  for (const auto& f : files) {
    INFO(f.string());
    const ParseResult r = parse_model_file(f.string());
    CHECK(formatted(r.diagnostics) == "");
    REQUIRE(r.model.has_value());
    CHECK(r.model->name == f.stem().string());
    CHECK(r.model->file == f.string());
    CHECK(!r.model->frames.empty());
    CHECK(!r.model->bodies.empty());
    CHECK(r.model->q.size() == r.model->coordinates.size());
  }
}

namespace {
// A small model the positive tests vary.
std::string pendulum(const std::string& parameters, const std::string& derived = "", const std::string& frames = "",
                     const std::string& body = "{name: bob, frame: link, mass: m}") {
  return "model: p\n"
         "parameters:\n"
         "  g: {value: 9.81}\n" +
         parameters +
         (derived.empty() ? "" : "derived:\n" + derived) +
         "coordinates: [q1]\n"
         "frames:\n" +
         (frames.empty() ? "  - {name: link, parent: world, theta: q1, a: l}\n" : frames) + "bodies:\n  - " + body + "\n";
}
}  // namespace

TEST_CASE("decimal literals are exact rationals", "[parser]") {
  const ModelSpec m = parse_ok(pendulum("  l: {value: 0.1}\n  m: {value: 1.5e-3}\n  k: {value: 2.50}\n  n: {value: .25}\n"
                                        "  big: {value: 12E2}\n"));
  CHECK(parameter(m, "l").value == GiNaC::ex(GiNaC::numeric(1, 10)));
  CHECK(parameter(m, "m").value == GiNaC::ex(GiNaC::numeric(3, 2000)));
  CHECK(parameter(m, "k").value == GiNaC::ex(GiNaC::numeric(5, 2)));
  CHECK(parameter(m, "n").value == GiNaC::ex(GiNaC::numeric(1, 4)));
  CHECK(parameter(m, "big").value == GiNaC::ex(1200));
  CHECK(parameter(m, "l").value_text == "0.1");
  CHECK(GiNaC::is_a<GiNaC::numeric>(parameter(m, "l").value));
  CHECK(GiNaC::ex_to<GiNaC::numeric>(parameter(m, "l").value).is_rational());
  // pi stays exact too
  const ModelSpec p = parse_ok(pendulum("  l: {value: pi/6}\n  m: {value: 1}\n"));
  CHECK((parameter(p, "l").value - GiNaC::Pi / 6).is_zero());
}

TEST_CASE("a baked parameter stays a named symbol, with a value, except in other parameters' values", "[parser]") {
  const ModelSpec m = parse_ok(pendulum("  l: {value: 0.5, baked: true}\n  m: {value: 2, baked: false}\n",
                                        "  k: l*m\n"));
  const Parameter& l = parameter(m, "l");
  const Parameter& mass = parameter(m, "m");
  CHECK_FALSE(l.runtime);
  CHECK(mass.runtime);
  CHECK(l.value == GiNaC::ex(GiNaC::numeric(1, 2)));
  // the frame's translation a: l is the baked symbol (the emitted code names
  // it baked::l); its value is in default_values()
  const Frame& link = frame(m, "link");
  REQUIRE(link.steps.size() == 2);  // Rz(q1), Tx(l)
  const Step& a = link.steps[1];
  CHECK(a.kind == Step::Kind::Translation);
  CHECK(a.axis == 0);
  CHECK(a.amount.is_equal(l.symbol));
  // the body mass is the runtime parameter's symbol
  REQUIRE(m.bodies.size() == 1);
  CHECK(m.bodies[0].mass.is_equal(mass.symbol));
  // derived: both kept as symbols
  REQUIRE(m.derived.size() == 1);
  CHECK((m.derived[0].value - GiNaC::ex(mass.symbol) * l.symbol).expand().is_zero());
  // default_values() holds both
  const auto d = m.default_values();
  CHECK(d.at(mass.symbol) == GiNaC::ex(2));
  CHECK(d.at(l.symbol) == GiNaC::ex(GiNaC::numeric(1, 2)));
  // a baked parameter may give the value of a later one
  const ModelSpec b = parse_ok(pendulum("  l: {value: 0.5, baked: true}\n  m: {value: 4*l}\n"));
  CHECK(parameter(b, "m").value == GiNaC::ex(2));
}

TEST_CASE("derived parameters resolve, also through earlier derived ones", "[parser]") {
  const ModelSpec m = parse_ok(pendulum("  l: {value: 0.5}\n  m: {value: 2}\n",
                                        "  L2: l^2\n  I_cross: m*L2/12\n", "",
                                        "{name: bob, frame: link, mass: m, com: [-l/2, 0, 0], inertia: {diag: [I_cross/100, I_cross, I_cross]}}"));
  const auto& l = parameter(m, "l").symbol;
  const auto& mass = parameter(m, "m").symbol;
  REQUIRE(m.derived.size() == 2);
  CHECK(m.derived[1].name == "I_cross");
  CHECK(m.derived[1].text == "m*L2/12");
  CHECK((m.derived[1].value - mass * GiNaC::pow(l, 2) / 12).expand().is_zero());
  REQUIRE(m.bodies.size() == 1);
  const Body& b = m.bodies[0];
  CHECK((b.inertia[4] - mass * GiNaC::pow(l, 2) / 12).expand().is_zero());
  CHECK(b.inertia[1].is_zero());
  CHECK((b.com[0] + GiNaC::ex(l) / 2).is_zero());
  // the real models: leg3's I2_cross is m2 (d2^2 + t^2) / 12
  const ParseResult leg3 = parse_model_file("models/leg3.yaml");
  REQUIRE(leg3.model);
  const auto it = std::find_if(leg3.model->derived.begin(), leg3.model->derived.end(),
                               [](const DerivedParameter& d) { return d.name == "I2_cross"; });
  REQUIRE(it != leg3.model->derived.end());
  const auto& m2 = parameter(*leg3.model, "m2").symbol;
  const auto& d2 = parameter(*leg3.model, "d2").symbol;
  const auto& t = parameter(*leg3.model, "t").symbol;
  CHECK((it->value - m2 * (GiNaC::pow(d2, 2) + GiNaC::pow(t, 2)) / 12).expand().is_zero());
}

TEST_CASE("frames come out parents first, even when the file lists a child first", "[parser]") {
  const ModelSpec m = parse_ok(pendulum("  l: {value: 0.5}\n  m: {value: 1}\n", "",
                                        "  - {name: tip, parent: link, a: l}\n"
                                        "  - {name: side, parent: world, d: l}\n"
                                        "  - {name: link, parent: mount, theta: q1, a: l}\n"
                                        "  - {name: mount, parent: world, d: 1}\n",
                                        "{name: bob, frame: tip, mass: m}"));
  std::vector<std::string> order;
  for (const auto& f : m.frames) order.push_back(f.name);
  const auto pos = [&](const std::string& n) { return std::find(order.begin(), order.end(), n) - order.begin(); };
  REQUIRE(order.size() == 4);
  CHECK(pos("mount") < pos("link"));
  CHECK(pos("link") < pos("tip"));
  for (const auto& f : m.frames) {
    INFO(f.name);
    if (f.parent != "world") CHECK(pos(f.parent) < pos(f.name));
  }
  // frames already in order keep the file's order
  const ParseResult t15 = parse_model_file("models/tripod15.yaml");
  REQUIRE(t15.model);
  CHECK(t15.model->frames.front().name == "platform");
  CHECK(t15.model->frames.back().name == "C_shank");
}

TEST_CASE("sibling rows may share one coordinate (tripod12's leg A hip yaw q6)", "[parser]") {
  const ParseResult r = parse_model_file("models/tripod12.yaml");
  REQUIRE(r.diagnostics.empty());
  REQUIRE(r.model);
  const ModelSpec& m = *r.model;
  const auto q6 = std::find_if(m.coordinates.begin(), m.coordinates.end(), [](const Coordinate& c) { return c.name == "q6"; });
  REQUIRE(q6 != m.coordinates.end());
  const GiNaC::symbol& q = m.q[static_cast<std::size_t>(q6 - m.coordinates.begin())];
  std::vector<std::string> users;
  for (const auto& f : m.frames)
    for (const auto& s : f.steps)
      if (s.amount.has(q)) users.push_back(f.name);
  std::sort(users.begin(), users.end());
  CHECK(users == std::vector<std::string>{"B1", "C1", "R4"});
  for (const auto& name : users) CHECK(frame(m, name).parent == "R3");
  // ... but the same coordinate twice down one chain is refused (bad_models/coordinate_twice_on_path)
}

TEST_CASE("the three frame forms become elementary steps", "[parser]") {
  const ModelSpec m = parse_ok(
      "model: forms\nparameters:\n  g: {value: 9.81}\n  l: {value: 0.5}\n"
      "coordinates: [x, y, z, a, b, c, q, s]\n"
      "frames:\n"
      "  - {name: base, parent: world, floating: [x, y, z, a, b, c]}\n"
      "  - {name: dh, parent: base, theta: q, d: 0, a: l, alpha: -pi/2}\n"
      "  - {name: st, parent: dh, steps: [{ry: pi/4}, {tz: s + l}]}\n"
      "bodies:\n  - {name: m, frame: st, mass: 1}\n");
  const Frame& base = frame(m, "base");
  REQUIRE(base.steps.size() == 6);  // Tx Ty Tz Rz Ry Rx
  const int axes[6] = {0, 1, 2, 2, 1, 0};
  for (int i = 0; i < 6; ++i) {
    CHECK(base.steps[static_cast<std::size_t>(i)].axis == axes[i]);
    CHECK((base.steps[static_cast<std::size_t>(i)].kind == Step::Kind::Translation) == (i < 3));
  }
  const Frame& dh = frame(m, "dh");
  REQUIRE(dh.steps.size() == 3);  // Rz(q), Tx(l), Rx(-pi/2); d = 0 is dropped
  CHECK((dh.steps[0].kind == Step::Kind::Rotation && dh.steps[0].axis == 2));
  CHECK((dh.steps[1].kind == Step::Kind::Translation && dh.steps[1].axis == 0));
  CHECK((dh.steps[2].kind == Step::Kind::Rotation && dh.steps[2].axis == 0));
  CHECK((dh.steps[2].amount + GiNaC::Pi / 2).is_zero());
  const Frame& st = frame(m, "st");
  REQUIRE(st.steps.size() == 2);
  CHECK((st.steps[0].kind == Step::Kind::Rotation && st.steps[0].axis == 1));
  CHECK((st.steps[1].kind == Step::Kind::Translation && st.steps[1].axis == 2));
  CHECK(st.steps[1].text == "s + l");
}

TEST_CASE("gravity defaults to [0, 0, -g]", "[parser]") {
  const ModelSpec m = parse_ok(pendulum("  l: {value: 0.5}\n  m: {value: 1}\n"));
  const auto& g = parameter(m, "g").symbol;
  CHECK(m.gravity[0].is_zero());
  CHECK(m.gravity[1].is_zero());
  CHECK((m.gravity[2] + g).is_zero());
}

TEST_CASE("columns inside scalars point at the token, whatever the quoting", "[parser]") {
  auto with_a = [](const std::string& a) {
    return "model: p\nparameters:\n  g: {value: 9.81}\ncoordinates: [q1]\nframes:\n"
           "  - {name: link, parent: world, theta: q1, a: " + a + "}\nbodies:\n  - {name: b, frame: link, mass: 1}\n";
  };
  // line 6 is the frame; its value of a starts at column 47
  CHECK(parse_errors(with_a("2*len")) == "inline.yaml:6:49: error: frame 'link' a: unknown symbol 'len'\n");
  CHECK(parse_errors(with_a("\"2*len\"")) == "inline.yaml:6:50: error: frame 'link' a: unknown symbol 'len'\n");
  CHECK(parse_errors(with_a("'2*len'")) == "inline.yaml:6:50: error: frame 'link' a: unknown symbol 'len'\n");
  // '' in a single-quoted scalar is one character of the value, two of the file
  // (the value here is "1''*len", not an expression: the mistake is the quote)
  CHECK(parse_errors(with_a("'1''*len'")) == "inline.yaml:6:49: error: frame 'link' a: unexpected character '''\n");
  // escapes in a double-quoted scalar: \x32 is "2"
  CHECK(parse_errors(with_a("\"\\x32*len\"")) == "inline.yaml:6:53: error: frame 'link' a: unknown symbol 'len'\n");
  // an anchor before the scalar
  CHECK(parse_errors(with_a("&x 2*len")) == "inline.yaml:6:52: error: frame 'link' a: unknown symbol 'len'\n");
  // a block scalar: the value starts on the next line
  const std::string block = "model: p\nparameters:\n  g: {value: 9.81}\nderived:\n  k: |\n    2 *\n      len\n"
                            "coordinates: [q1]\nframes:\n  - {name: link, parent: world, theta: q1}\n"
                            "bodies:\n  - {name: b, frame: link, mass: 1}\n";
  CHECK(parse_errors(block) == "inline.yaml:7:7: error: derived 'k': unknown symbol 'len'\n");
}

TEST_CASE("a file that cannot be opened is one diagnostic, not a crash", "[parser]") {
  const ParseResult r = parse_model_file("tests/generator/bad_models/no_such_file.yaml");
  CHECK_FALSE(r.model);
  REQUIRE(r.diagnostics.size() == 1);
  CHECK(r.diagnostics[0].message == "cannot open the file");
}

TEST_CASE("the annotated example of docs/model-format.md is models/leg3.yaml", "[cli][docs]") {
  // the last ```yaml block of the document
  const std::string doc = slurp("docs/model-format.md");
  const auto open = doc.rfind("```yaml\n");
  REQUIRE(open != std::string::npos);
  const auto begin = open + 8;
  const auto end = doc.find("```\n", begin);
  REQUIRE(end != std::string::npos);
  const std::string example = doc.substr(begin, end - begin);
  REQUIRE(example.find("\nmodel: leg3\n") != std::string::npos);
  // under the name leg3.yaml (the header names the model file), in a folder of its own
  tripodyn::test::TempDir dir, out, scratch;
  {
    std::ofstream f(dir.path / "leg3.yaml", std::ios::binary);
    f << example;
  }
  const Run r = run({TRIPODYN_GEN_EXE, "-q", (dir.path / "leg3.yaml").string(), "-o", out.path.string()}, scratch.path);
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(slurp(out.path / "leg3.hpp") == slurp("generated/leg3.hpp"));
  CHECK(slurp(out.path / "leg3.cpp") == slurp("generated/leg3.cpp"));
}

}  // namespace test_model_parser
