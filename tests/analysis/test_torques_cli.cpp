// `tripodyn torques three-leg` end to end: the thesis' figure settings that
// describe an impossible stance are exit 2 with a message that says why and
// nothing written; a possible one writes the CSV and the three plots, and its
// CSV and JSON agree with closed forms computed here (eq. 3.74-3.75, 3.87).

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "process_helpers.hpp"

namespace test_torques_cli {

#ifndef TRIPODYN_EXE
#error "TRIPODYN_EXE must name the tripodyn binary"
#endif

namespace fs = std::filesystem;
using tripodyn::test::run;
using tripodyn::test::TempDir;

namespace {

std::vector<std::string> three_leg(std::vector<std::string> extra, const fs::path& out) {
  std::vector<std::string> a{TRIPODYN_EXE, "torques", "three-leg", "--steps", "200", "--out", out.string()};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

bool empty_or_missing(const fs::path& dir) { return !fs::exists(dir) || fs::is_empty(dir); }

}  // namespace

TEST_CASE("torques three-leg: a CoP outside the support triangle is exit 2, nothing written", "[analysis][cli]") {
  TempDir tmp;
  const fs::path out = tmp.path / "fig4_1";
  // Fig. 4.1-4.3 as captioned: h_C = 0.5 m < d_C = 0.566 m.
  const auto r = run(three_leg({"--hc", "0.5"}, out), tmp.path);
  CHECK(r.status == 2);
  CHECK(r.err.find("centre of pressure is outside the support triangle") != std::string::npos);
  CHECK(r.err.find("d_C = 0.566") != std::string::npos);
  CHECK(r.err.find("h_C = 0.5 m") != std::string::npos);
  CHECK(r.out.empty());
  CHECK(empty_or_missing(out));
}

TEST_CASE("torques three-leg: a foot out of reach is exit 2 naming the foot and the distance, nothing written", "[analysis][cli]") {
  TempDir tmp;
  const fs::path out = tmp.path / "fig4_4";
  fs::create_directory(out);
  const auto r = run(three_leg({"--theta2-0", "pi/3", "--hc", "1"}, out), tmp.path);
  CHECK(r.status == 2);
  CHECK(r.err.find("foot_A: target") != std::string::npos);
  CHECK(r.err.find("m from the hip-pitch joint, outside the leg's reach [0, 0.8] m") != std::string::npos);
  CHECK(empty_or_missing(out));
  // Bad numbers too.
  for (const auto& bad : std::vector<std::vector<std::string>>{{"--theta2-0", "pi/x"}, {"--steps", "0"},
                                                               {"--mass", "-1"}, {"--knee", "sideways"},
                                                               {"--leg-masses", "0.1,0.5"}}) {
    const auto b = run(three_leg(bad, out), tmp.path);
    CHECK(b.status == 2);
    CHECK(b.err.find(bad[0]) != std::string::npos);
    CHECK(empty_or_missing(out));
  }
}

TEST_CASE("torques three-leg: the thesis' back-leg computation of Fig. 4.4-4.6 against eq. 3.74-3.75 and 3.87", "[analysis][cli]") {
  TempDir tmp;
  const fs::path out = tmp.path / "fig4_4";
  const auto r = run(three_leg({"--theta2-0", "pi/3", "--hc", "1", "--back-leg-only", "--json"}, out), tmp.path);
  REQUIRE(r.status == 0);
  for (const char* f : {"three_leg.csv", "three_leg_distance.png", "three_leg_angles.png", "three_leg_torques.png"}) {
    CHECK(fs::exists(out / f));
    CHECK(fs::file_size(out / f) > 100);
  }
  // CSV: rows at t = k 2/200; columns by name.
  std::ifstream in(out / "three_leg.csv");
  std::string header;
  std::getline(in, header);
  std::vector<std::string> cols;
  std::stringstream hs(header);
  for (std::string c; std::getline(hs, c, ',');) cols.push_back(c);
  const auto idx = [&](const std::string& name) {
    for (std::size_t i = 0; i < cols.size(); ++i)
      if (cols[i] == name) return i;
    FAIL("no column " << name);
    return std::size_t{0};
  };
  const std::size_t it = idx("t"), i2 = idx("theta2_C"), i3 = idx("theta3_C"), id = idx("d_C_thesis"),
                    inc = idx("n_C_thesis"), ina = idx("n_A_thesis"), it2 = idx("tau_C2_thesis"), it3 = idx("tau_C3_thesis");
  double peak2 = 0, peak3 = 0;
  int rows = 0;
  for (std::string line; std::getline(in, line); ++rows) {
    std::vector<double> v;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) v.push_back(c.empty() ? NAN : std::stod(c));
    const double t = v[it], th2 = v[i2], th3 = v[i3];
    CHECK(th3 == Approx(M_PI / 3 + (M_PI / 6 - M_PI / 3) * t / 2));
    CHECK(0.4 * std::sin(th2) + 0.4 * std::sin(th2 + th3) == Approx(0.8 * std::sin(M_PI / 3)));  // eq. 3.44
    const double d = 0.12 + 0.1 + 0.4 * std::cos(th2) + 0.4 * std::cos(th2 + th3);
    CHECK(v[id] == Approx(d));
    CHECK(v[inc] == Approx(9.81 * (1 - d)));  // eq. 3.75, M = 1, h_C = 1
    CHECK(v[ina] == Approx(9.81 / 2 * d));    // eq. 3.74
    const double tau2 = 9.81 * (1 - d) * (0.4 * std::cos(th2) + 0.4 * std::cos(th2 + th3));
    const double tau3 = 9.81 * (1 - d) * 0.4 * std::cos(th2 + th3);
    CHECK(v[it2] == Approx(tau2).margin(1e-9));  // eq. 3.87 (motor sign)
    CHECK(v[it3] == Approx(tau3).margin(1e-9));
    peak2 = std::fmax(peak2, std::abs(tau2));
    peak3 = std::fmax(peak3, std::abs(tau3));
  }
  CHECK(rows == 201);
  // The last line of stdout is the JSON summary.
  const auto last = r.out.substr(r.out.rfind('\n', r.out.size() - 2) + 1);
  const auto j = nlohmann::json::parse(last);
  CHECK(j["methods"]["thesis"]["peak_tau"]["C2"].get<double>() == Approx(peak2));
  CHECK(j["methods"]["thesis"]["peak_tau"]["C3"].get<double>() == Approx(peak3));
  CHECK(j["motor_working_torque"].get<double>() == Approx(0.6734565));
  CHECK_FALSE(j["methods"].contains("full_static"));
}

}  // namespace test_torques_cli
