// The limits of the model format (docs/model-format.md, "Limits"): a file at
// each limit is accepted, one step beyond it gives the limit's message. The
// files are made here, as they are too large to keep in bad_models/.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "tripodyn/gen/model_parser.hpp"

#include "process_helpers.hpp"

namespace test_limits {

using namespace tripodyn::gen;

namespace {

std::string errors(const std::string& text) {
  std::string s;
  for (const auto& d : parse_model_text(text, "in.yaml").diagnostics) s += d.format() + "\n";
  return s;
}

std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

// A serial chain of `nq` revolute links, one body each, plus `extra_frames`
// fixed frames at its end, `bodies` bodies in all (the extra ones on the last
// link), `contacts` contacts and `params` parameters (besides g).
std::string chain(std::size_t nq, std::size_t extra_frames = 0, std::size_t bodies = 0, std::size_t contacts = 1,
                  std::size_t params = 0) {
  std::string t = "model: chain\nparameters:\n  g: {value: 9.81}\n";
  for (std::size_t i = 0; i < params; ++i) t += "  p" + std::to_string(i) + ": {value: 1}\n";
  t += "coordinates:\n";
  for (std::size_t i = 0; i < nq; ++i) t += "  - q" + std::to_string(i) + "\n";
  t += "frames:\n";
  std::string parent = "world";
  for (std::size_t i = 0; i < nq; ++i) {
    const std::string name = std::string("L").append(std::to_string(i));
    t += "  - {name: " + name + ", parent: " + parent + ", theta: q" + std::to_string(i) + ", a: 0.1, alpha: " +
         (i % 2 ? "pi/2" : "-pi/2") + "}\n";
    parent = name;
  }
  for (std::size_t i = 0; i < extra_frames; ++i) {
    const std::string name = std::string("F").append(std::to_string(i));
    t += "  - {name: " + name + ", parent: " + parent + ", d: 0.01}\n";
    parent = name;
  }
  t += "bodies:\n";
  for (std::size_t i = 0; i < std::max(bodies, nq); ++i)
    t += "  - {name: b" + std::to_string(i) + ", frame: L" + std::to_string(std::min(i, nq - 1)) +
         ", mass: 1, com: [-0.05, 0, 0], inertia: {diag: [0.001, 0.002, 0.002]}}\n";
  t += "contacts:\n";
  for (std::size_t i = 0; i < contacts; ++i) t += "  - {name: c" + std::to_string(i) + ", frame: L" + std::to_string(nq - 1) + "}\n";
  return t;
}

// A large model within the limits: 32 coordinates in a chain, then fixed
// frames up to 256, 256 bodies (one on each frame), 64 contacts on the last frames.
std::string largest() {
  std::string t = chain(32, 256 - 32, 0, 0);
  t = t.substr(0, t.find("bodies:\n"));
  t += "bodies:\n";
  for (int i = 0; i < 256; ++i)
    t += "  - {name: b" + std::to_string(i) + ", frame: " + (i < 32 ? std::string("L").append(std::to_string(i)) : std::string("F").append(std::to_string(i - 32))) +
         ", mass: 1, com: [-0.05, 0, 0], inertia: {diag: [0.001, 0.002, 0.002]}}\n";
  t += "contacts:\n";
  for (int i = 0; i < 64; ++i) t += "  - {name: c" + std::to_string(i) + ", frame: F" + std::to_string(223 - i) + "}\n";
  return t;
}

std::string with_length(const std::string& expression, std::size_t n) { return expression + repeat(" ", n - expression.size()); }

}  // namespace

TEST_CASE("counts: at the limit accepted, one beyond refused", "[parser][limits]") {
  CHECK(errors(chain(64)) == "");
  // the coordinates are not read beyond the limit, so the frames' uses of them are reported too
  CHECK(errors(chain(65)).rfind("in.yaml:5:3: error: coordinates: 65 entries, more than the limit of 64\n", 0) == 0);
  CHECK(errors(chain(1, 255)) == "");
  CHECK(errors(chain(1, 256)) == "in.yaml:7:3: error: frames: 257 entries, more than the limit of 256\n");
  CHECK(errors(chain(1, 0, 256)) == "");
  CHECK(errors(chain(1, 0, 257)) == "in.yaml:9:3: error: bodies: 257 entries, more than the limit of 256\n");
  CHECK(errors(chain(1, 0, 0, 64)) == "");
  CHECK(errors(chain(1, 0, 0, 65)) == "in.yaml:11:3: error: contacts: 65 entries, more than the limit of 64\n");
  CHECK(errors(chain(1, 0, 0, 1, 999)) == "");  // 1000 with g
  CHECK(errors(chain(1, 0, 0, 1, 1000)).find("in.yaml:3:3: error: parameters: 1001 entries, more than the limit of 1000\n") !=
        std::string::npos);
}

TEST_CASE("lengths and depths: at the limit accepted, one beyond refused", "[parser][limits]") {
  auto with_a = [](const std::string& a) {
    return "model: p\nparameters:\n  g: {value: 9.81}\n  l: {value: 1}\ncoordinates: [q1]\nframes:\n"
           "  - {name: link, parent: world, theta: q1, a: \"" + a + "\"}\nbodies:\n  - {name: bob, frame: link, mass: 1}\n";
  };
  const std::string at = "in.yaml:7:47: error: frame 'link' a";
  CHECK(errors(with_a(with_length("l", 4000))) == "");
  CHECK(errors(with_a(with_length("l", 4001))) == at + " is too long (4001 characters; an expression has at most 4000)\n");
  CHECK(errors(with_a("l*" + std::string(63, '1') + "." + "/1" + std::string(63, '0'))) == "");  // a 64-character number
  CHECK(errors(with_a(repeat("(", 64) + "l" + repeat(")", 64))) == "");
  CHECK(errors(with_a(repeat("(", 65) + "l" + repeat(")", 65))) == "in.yaml:7:112: error: frame 'link' a: parentheses nest more than 64 deep\n");
  CHECK(errors(with_a(repeat("-", 8) + "l")) == "");
  CHECK(errors(with_a(repeat("-", 9) + "l")) == "in.yaml:7:56: error: frame 'link' a: more than 8 signs in a row\n");
  CHECK(errors(with_a("l^1024")) == "");
  CHECK(errors(with_a("l^(1/1024)")) == "");
  CHECK(errors(with_a("l^1025")) == at + ": 'l^1025': the exponent 1025 is too large (at most 1024)\n");
  CHECK(errors(with_a("l^(1/1025)")) == at + ": 'l^(1/1025)': the exponent 1/1025 is too large (at most 1024)\n");
  // powers combine: the written exponents are small, the one GiNaC makes is not
  CHECK(errors(with_a("(l^1000)^1000")) == at + ": '(l^1000)^1000': the exponent 1000000 is too large (at most 1024)\n");
  // an exact number while reading: 2^1000 has 1001 bits, (2^1000)^99 99 001, (2^1000)^100 100 001
  CHECK(errors(with_a("l*(2^1000)^99/(2^1000)^99")) == "");
  CHECK(errors(with_a("l*(2^1000)^100/(2^1000)^100")).find("is too large to compute exactly (more than 100000 bits)") != std::string::npos);
  const std::string name64(64, 'n'), name65(65, 'n');
  auto with_parameter = [](const std::string& name) {
    return "model: p\nparameters:\n  g: {value: 9.81}\n  " + name + ": {value: 0.5}\ncoordinates: [q1]\nframes:\n"
           "  - {name: link, parent: world, theta: q1, a: " + name + "}\nbodies:\n  - {name: bob, frame: link, mass: 1}\n";
  };
  CHECK(errors(with_parameter(name64)) == "");
  CHECK(errors(with_parameter(name65)) ==
        "in.yaml:4:3: error: parameter name '" + name65.substr(0, 60) + "...' is too long (65 characters; a name has at most 64)\n");
  auto nested = [](std::size_t depth) {  // the file itself is 2 deep where the extra key is
    return "model: p\nparameters:\n  g: {value: 9.81}\ncoordinates: [q1]\nframes:\n  - {name: link, parent: world, theta: q1, a: 1}\n"
           "bodies:\n  - {name: bob, frame: link, mass: 1}\nx: " + repeat("[", depth - 1) + repeat("]", depth - 1) + "\n";
  };
  CHECK(errors(nested(32)) == "in.yaml:9:1: error: unknown key 'x' in the model file (expected one of: model, description, parameters, derived, "
                              "coordinates, gravity, frames, bodies, contacts, pinned_contacts, legs, passive, posture, functions)\n");
  CHECK(errors(nested(33)) == "in.yaml:9:35: error: YAML collections nest more than 32 deep (a model file needs 5)\n");
}

TEST_CASE("the largest model the limits allow parses", "[parser][limits]") { CHECK(errors(largest()) == ""); }

// Hidden (minutes of derivation): run it by hand, timed from outside, e.g.
//   /usr/bin/time -v build/tests/generator/tripodyn_generator_tests "[largest]"
// docs/model-format.md ("Limits") has the measured time and memory.
TEST_CASE("the largest model the limits allow is generated", "[.][largest]") {
  tripodyn::test::TempDir scratch;
  std::ofstream(scratch.path / "largest.yaml") << largest();
  const auto r = tripodyn::test::run({TRIPODYN_GEN_EXE, "-q", (scratch.path / "largest.yaml").string(), "-o",
                                      (scratch.path / "out").string()},
                                     scratch.path);
  CHECK(r.status == 0);
  CHECK(r.err == "");
  CHECK(std::filesystem::file_size(scratch.path / "out" / "chain.cpp") > 0);
}

}  // namespace test_limits
