// `tripodyn view`: bad input writes nothing ([input]); the page in headless
// Chromium ([browser], hidden: its own ctest entry, exit 77 = skipped without chromium): loads without a console error, draws a non-blank
// canvas, and moving its time slider puts leg3's foot where the closed-form
// forward kinematics (thesis eq. 3.4 shifted by r, docs/thesis-errata.md)
// and `tripodyn eval --json` put it, at the CSV's own coordinates.

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "process_helpers.hpp"

namespace test_viewer {

#ifndef TRIPODYN_EXE
#error "TRIPODYN_EXE must name the tripodyn binary"
#endif
#ifndef TRIPODYN_CHROMIUM
#define TRIPODYN_CHROMIUM ""
#endif

using nlohmann::json;

namespace {

using tripodyn::test::Run;
using tripodyn::test::slurp;

std::string scratch() { return tripodyn::test::program_scratch().string(); }

Run run(const std::string& program, const std::vector<std::string>& args) {
  return tripodyn::test::run_program(program, args, scratch());
}

void write_file(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// leg3's foot at q (models/leg3.yaml's defaults).
std::array<double, 3> leg3_foot(double q1, double q2, double q3) {
  const double r = 0.12, d1 = 0.1, d2 = 0.4, d3 = 0.4;
  const double rho = d1 + d2 * std::cos(q2) + d3 * std::cos(q2 + q3);
  return {r + rho * std::cos(q1), rho * std::sin(q1), -(d2 * std::sin(q2) + d3 * std::sin(q2 + q3))};
}

std::vector<std::vector<double>> csv_rows(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

std::string simulate_leg3() {
  const std::string csv = scratch() + "/leg3.csv";
  if (!std::filesystem::exists(csv)) {
    const Run r = run(TRIPODYN_EXE, {"simulate", "leg3", "--q0", "0.3,-0.4,0.9", "--t", "0.6", "--dt", "0.02", "--out", csv});
    REQUIRE(r.status == 0);
  }
  return csv;
}

}  // namespace

TEST_CASE("view: bad input is an error and writes nothing", "[input]") {
  const std::string page = scratch() + "/bad.html";
  const auto refused = [&](const std::vector<std::string>& args, const std::string& says) {
    const Run r = run(TRIPODYN_EXE, args);
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find(says) != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(page));
  };
  refused({"view", "leg3", scratch() + "/none.csv", "--out", page}, "cannot open");
  write_file(scratch() + "/cols.csv", "t,a,b\n0,1,2\n");
  refused({"view", "leg3", scratch() + "/cols.csv", "--out", page}, "no column is a coordinate of model leg3");
  write_file(scratch() + "/nan.csv", "t,q1,q2,q3\n0,0,0,0\n0.1,nan,0,0\n");
  refused({"view", "leg3", scratch() + "/nan.csv", "--out", page}, "nan.csv:3: column q1: 'nan' is NaN, expected a finite number");
  // a cell is read as the command line's numbers are (parse_number), its place named
  write_file(scratch() + "/inf.csv", "t,q1,q2,q3\n0,0,1e999,0\n");
  refused({"view", "leg3", scratch() + "/inf.csv", "--out", page},
          "inf.csv:2: column q2: '1e999' is not finite (overflow or infinity), expected a finite number");
  write_file(scratch() + "/text.csv", "t,q1,q2,q3\n0,0,0,0.5rad\n");
  refused({"view", "leg3", scratch() + "/text.csv", "--out", page}, "text.csv:2: column q3: '0.5rad' is not a number");
  write_file(scratch() + "/empty.csv", "t,q1,q2,q3\n0,0,0,0\n0.1, ,0,0\n");
  refused({"view", "leg3", scratch() + "/empty.csv", "--out", page}, "empty.csv:3: column q1: empty value, expected a number");
  write_file(scratch() + "/time.csv", "t,q1,q2,q3\n-inf,0,0,0\n");
  refused({"view", "leg3", scratch() + "/time.csv", "--out", page},
          "time.csv:2: column t: '-inf' is not finite (overflow or infinity), expected a finite number");
  write_file(scratch() + "/back.csv", "t,q1\n0.2,0\n0.1,0\n");
  refused({"view", "leg3", scratch() + "/back.csv", "--out", page}, "back.csv:3: t = 0.1 is before");
  refused({"view", "nosuchmodel", simulate_leg3(), "--out", page}, "nosuchmodel");
}

TEST_CASE("view: a cell that underflows to a denormal is a number, as on the command line", "[input]") {
  write_file(scratch() + "/tiny.csv", "t,q1,q2,q3\n0,5e-324,0,0\n1,0,-4.9e-324,0\n");
  const Run r = run(TRIPODYN_EXE, {"view", "leg3", scratch() + "/tiny.csv", "--out", scratch() + "/tiny.html"});
  INFO(r.err);
  CHECK(r.status == 0);
}

TEST_CASE("view: the page holds the CSV's poses, coordinates it lacks at the posture", "[input]") {
  write_file(scratch() + "/part.csv", "t,q2\n0,0.5\n1,0.7\n");
  const std::string page = scratch() + "/part.html";
  const Run r = run(TRIPODYN_EXE, {"view", "leg3", scratch() + "/part.csv", "--out", page});
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("held at the posture: q1, q3") != std::string::npos);
  const std::string html = slurp(page);
  CHECK(html.find("MIT licence") != std::string::npos);
  CHECK(html.find("<script src") == std::string::npos);  // nothing fetched at view time
  CHECK(html.find("\"held_at_posture\":[\"q1\",\"q3\"]") != std::string::npos);
}

TEST_CASE("view: --max-rows keeps every k-th row and the last", "[input]") {
  const std::string csv = simulate_leg3(), page = scratch() + "/thin.html";  // 31 rows, t = 0, 0.02, .., 0.6
  const Run r = run(TRIPODYN_EXE, {"view", "leg3", csv, "--max-rows", "10", "--out", page});
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("(9 rows of 31") != std::string::npos);  // k = ceil(30 / 9) = 4: rows 0, 4, .., 28, then 30
  const std::string html = slurp(page);
  const auto at = html.find("\"t\":[");
  REQUIRE(at != std::string::npos);
  const auto times = json::parse(html.substr(at + 4, html.find(']', at) - at - 3)).get<std::vector<double>>();
  REQUIRE(times.size() == 9);
  CHECK(times[1] == Approx(0.08));
  CHECK(times.back() == Approx(0.6));
  CHECK(run(TRIPODYN_EXE, {"view", "leg3", csv, "--max-rows", "1", "--out", page}).status == 2);
}

TEST_CASE("view: torques' three-leg CSV gives all of tripod15's coordinates and the feet's forces", "[input]") {
  const std::string dir = scratch() + "/stance", page = scratch() + "/stance.html";
  const Run torques = run(TRIPODYN_EXE, {"torques", "three-leg", "--steps", "20", "--out", dir});
  INFO(torques.err);
  REQUIRE(torques.status == 0);
  const Run r = run(TRIPODYN_EXE, {"view", "tripod15", dir + "/three_leg.csv", "--out", page});
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("held at the posture") == std::string::npos);
  const std::string html = slurp(page);
  const auto at = html.find("\"F_max\":");
  REQUIRE(at != std::string::npos);
  // the CSV's feet carry the robot's weight (models/tripod15.yaml: M 1 kg, legs 3 x 1.1 kg; slow motion: the
  // accelerations add little), and the page's scale is the largest foot force of the CSV
  std::ifstream in(dir + "/three_leg.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) names.push_back(c);
  const auto col = [&](const std::string& n) { return std::size_t(std::find(names.begin(), names.end(), n) - names.begin()); };
  double largest = 0;
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    cells.resize(names.size());
    double fz = 0;
    for (const char* foot : {"foot_A", "foot_B", "foot_C"}) {
      double f[3];
      for (int k = 0; k < 3; ++k) f[k] = std::stod(cells[col(std::string("F_") + foot + "_" + "xyz"[k])]);
      fz += f[2];
      largest = std::max(largest, std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]));
    }
    CHECK(std::abs(fz - 4.3 * 9.81) < 0.05 * 4.3 * 9.81);
    ++rows;
  }
  CHECK(rows == 21);
  CHECK(std::abs(std::stod(html.substr(at + 8)) - largest) < 1e-9 * largest);
}

TEST_CASE("view: headless Chromium shows leg3's foot where the kinematics put it", "[.][browser]") {
  const std::string chromium = TRIPODYN_CHROMIUM;
  if (chromium.empty() || !std::filesystem::exists(chromium)) {
    WARN("chromium not found at configure time: the browser test is skipped (apt-get install chromium)");
    std::exit(77);
  }
  const std::string csv = simulate_leg3(), page = scratch() + "/leg3.html";
  const Run view = run(TRIPODYN_EXE, {"view", "leg3", csv, "--out", page});
  INFO(view.err);
  REQUIRE(view.status == 0);
  const Run browser = run(chromium, {"--headless=new", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                                     "--enable-logging=stderr", "--v=0", "--user-data-dir=" + scratch() + "/profile",
                                     "--window-size=800,600", "--virtual-time-budget=4000", "--dump-dom",
                                     "file://" + page + "#selftest"});
  INFO(browser.err);
  REQUIRE(browser.status == 0);
  CHECK(browser.err.find("CONSOLE") == std::string::npos);  // no console message of the page, no uncaught error
  const auto begin = browser.out.find("<pre id=\"selftest\">"), end = browser.out.find("</pre>", begin);
  REQUIRE(begin != std::string::npos);
  REQUIRE(end != std::string::npos);
  const json result = json::parse(browser.out.substr(begin + 19, end - begin - 19));
  const auto rows = csv_rows(csv);
  REQUIRE(result["rows"] == rows.size());
  CHECK(result["distinct_colours"].get<int>() >= 3);  // the canvas is not blank
  REQUIRE(result["feet"].size() == 3);
  for (const auto& f : result["feet"]) {
    const auto& row = rows[f["row"].get<std::size_t>()];
    CHECK(std::abs(f["t"].get<double>() - row[0]) < 1e-12);
    const auto expected = leg3_foot(row[1], row[2], row[3]);
    char q[128];
    std::snprintf(q, sizeof q, "%.17g,%.17g,%.17g", row[1], row[2], row[3]);
    const Run eval = run(TRIPODYN_EXE, {"eval", "leg3", "--q", q, "--json"});
    REQUIRE(eval.status == 0);
    const auto p = json::parse(eval.out)["contacts"]["foot"]["p"].get<std::vector<double>>();
    for (std::size_t i = 0; i < 3; ++i) {
      CHECK(std::abs(f["hook"][i].get<double>() - expected[i]) < 1e-9);
      CHECK(std::abs(f["shown"][i].get<double>() - expected[i]) < 1e-6);  // the sphere drawn there (float32)
      CHECK(std::abs(p[i] - expected[i]) < 1e-9);
    }
  }
}

TEST_CASE("reproduce writes a viewer page beside a motion's CSV", "[input]") {
  const std::string dir = scratch() + "/figures";
  REQUIRE(::mkdir(dir.c_str(), 0755) == 0);
  const Run r = run(TRIPODYN_EXE, {"reproduce", "--out", dir, "--only", "4.1"});
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);
  const json results = json::parse(slurp(dir + "/results.json"));
  const auto files = results["4.1"]["files"].get<std::vector<std::string>>();
  const std::string page = dir + "/fig_4_01_three_leg.html";
  CHECK(std::find(files.begin(), files.end(), page) != files.end());
  const std::string html = slurp(page);
  CHECK(html.find("window.TRIPODYN_MOTION = {\"model\":\"tripod15\"") != std::string::npos);
}

namespace {

/// The JSON a page hands its player (window.TRIPODYN_MOTION).
json page_motion(const std::string& page) {
  const std::string html = slurp(page);
  const std::string mark = "window.TRIPODYN_MOTION = ";
  const auto begin = html.find(mark);
  REQUIRE(begin != std::string::npos);
  const auto end = html.find(";\n</script>", begin);
  REQUIRE(end != std::string::npos);
  return json::parse(html.substr(begin + mark.size(), end - begin - mark.size()));
}

std::array<double, 3> origin(const json& m, std::size_t row, const std::string& frame) {
  const auto& names = m["frames"];
  const auto f = std::size_t(std::find(names.begin(), names.end(), frame) - names.begin());
  REQUIRE(f < names.size());
  const auto& T = m["T"][row];
  return {T[12 * f + 9].get<double>(), T[12 * f + 10].get<double>(), T[12 * f + 11].get<double>()};
}

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

}  // namespace

TEST_CASE("reproduce writes a viewer page for every motion it computes", "[input]") {
  const std::string dir = scratch() + "/motions";
  REQUIRE(::mkdir(dir.c_str(), 0755) == 0);
  const Run r = run(TRIPODYN_EXE, {"reproduce", "--out", dir, "--only", "3.12,4.1p,4.9,4.11b,4.12,4.14"});
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);
  const json results = json::parse(slurp(dir + "/results.json"));
  const auto listed = [&](const std::string& id, const std::string& name) {
    const auto files = results[id]["files"].get<std::vector<std::string>>();
    INFO(id << ": " << name);
    CHECK(std::find(files.begin(), files.end(), dir + "/" + name) != files.end());
    const json m = page_motion(dir + "/" + name);
    CHECK(m["t"].size() <= 500);  // thinned
    return m;
  };
  {  // a phase portrait: its first trajectory, the frozen leg at its frozen posture
    const json m = listed("3.12", "fig_3_12_frozen_trajectories.html");
    CHECK(m["model"] == "semisimple");
    CHECK(m["held_at_posture"].empty());  // the trajectories' CSV has every coordinate
    const auto rows = csv_rows(dir + "/fig_3_12_frozen_trajectories.csv");  // trajectory,t,phi0,_rate,_accel,theta1c,theta2c
    REQUIRE(rows.size() > 10);
    for (const auto& row : rows) {
      CHECK(row[5] == 0.0);  // Fig. 3.12: theta1c = 0, theta2c = pi/6
      CHECK(std::abs(row[6] - M_PI / 6) < 1e-15);
    }
  }
  {  // the push: one page a force, the rod's tip where phi1 of the dopri5 run puts it
    const auto rows = csv_rows(dir + "/fig_4_09_push_trajectories.csv");  // t, then per force: euler, rate, dopri5, rate
    const double forces[] = {8.7, 8.8, 8.9, 8.95};
    const char* names[] = {"8.7", "8.8", "8.9", "8.95"};
    for (int i = 0; i < 4; ++i) {
      const json m = listed("4.9", std::string("fig_4_09_push_f") + names[i] + ".html");
      CHECK(m["model"] == "pendulum2");
      INFO("f = " << forces[i]);
      for (std::size_t k = 0; k < m["t"].size(); k += 37) {
        const double t = m["t"][k];
        const auto row = std::find_if(rows.begin(), rows.end(), [&](const auto& x) { return std::abs(x[0] - t) < 1e-9; });
        REQUIRE(row != rows.end());
        const double phi = (*row)[3 + 4 * static_cast<std::size_t>(i)], d = 0.9;  // the rod at d = 0.9 m, turned by phi1 about x
        const auto& p = m["P"][k];
        CHECK(std::abs(p[0].get<double>()) < 1e-12);
        CHECK(std::abs(p[1].get<double>() + d * std::sin(phi)) < 1e-9);
        CHECK(std::abs(p[2].get<double>() - d * std::cos(phi)) < 1e-9);
      }
    }
  }
  {  // the prototype's stance: tripod15_rt's links at the prototype's lengths
    const json m = listed("4.1p", "fig_4_01p_three_leg.html");
    CHECK(m["model"] == "tripod15_rt");
    CHECK(m.contains("F"));  // the feet's forces, from the CSV
    for (std::size_t k : {std::size_t(0), m["t"].size() - 1}) {  // models/prototype.urdf: links 0.04, 0.2, 0.2 m
      CHECK(std::abs(distance(origin(m, k, "C_mount"), origin(m, k, "C_hip")) - 0.04) < 1e-12);
      CHECK(std::abs(distance(origin(m, k, "C_hip"), origin(m, k, "C_thigh")) - 0.2) < 1e-12);
      CHECK(std::abs(distance(origin(m, k, "C_thigh"), origin(m, k, "C_shank")) - 0.2) < 1e-12);
    }
  }
  {  // the balance runs: the CSV's motion, one page a start rate, the thesis generator's runs
    CHECK(listed("4.12", "fig_4_12_phi0.html")["held_at_posture"] == json::array({"theta1c"}));
    listed("4.12", "fig_4_12_phi0_tilt_chart.html");
    for (const char* rate : {"0.05", "0.1", "0.2"}) listed("4.14", std::string("fig_4_14_balance_phase_rate") + rate + ".html");
    for (const char* rate : {"0", "0.1"}) listed("4.11b", std::string("fig_4_11b_thesis_generator_rate") + rate + ".html");
  }
}

}  // namespace test_viewer
