// `tripodyn gait`: the JSON's fields (exactly those documented) and their
// consistency — a fixed point (P(s*) = s* to the residual), stable with
// every multiplier inside the unit circle, the motor ratio from the torques
// and Table 3.10's 0.6734565 N m, the events a lift-off of foot C then its
// touchdown at the period, a section state in the canonical frame; the
// prototype's run and its files (the CSV's torques are the JSON's); the
// gait found with --jacobian differences is the variational default's; bad
// options exit 2 with a message and write nothing.

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "process_helpers.hpp"

namespace test_cli_gait {

#ifndef TRIPODYN_EXE
#error "TRIPODYN_EXE must name the tripodyn binary"
#endif

using json = nlohmann::ordered_json;  // keeps the keys in the order printed

namespace {

using tripodyn::test::Run;
using tripodyn::test::slurp;

std::string scratch() { return tripodyn::test::program_scratch().string(); }

Run gait(const std::vector<std::string>& args) {
  std::vector<std::string> all = {"gait"};
  all.insert(all.end(), args.begin(), args.end());
  return tripodyn::test::run_program(TRIPODYN_EXE, all, scratch());
}

json last_line_json(const std::string& out) {
  const auto end = out.find_last_not_of('\n');
  const auto start = out.find_last_of('\n', end);
  return json::parse(out.substr(start == std::string::npos ? 0 : start + 1, end - start));
}

/// The checks every gait's JSON passes.
void check_gait_json(const json& j) {
  const std::vector<std::string> fields{"periodic",           "residual",          "period_s",
                                        "step_length_m",      "heading_change_rad", "floquet_multipliers",
                                        "stable",             "max_abs_torque_Nm", "motor_limit_ratio",
                                        "min_normal_force_N", "max_friction_ratio", "energy_per_step_J",
                                        "cost_of_transport",  "section_state",     "events"};
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  CHECK(keys == fields);
  CHECK(j["periodic"] == true);
  CHECK(j["residual"].get<double>() < 1e-9);
  CHECK(j["stable"] == true);
  REQUIRE(j["floquet_multipliers"].size() == 15);
  for (const auto& m : j["floquet_multipliers"]) CHECK(std::hypot(m[0].get<double>(), m[1].get<double>()) < 1.0);
  const auto tau = j["max_abs_torque_Nm"].get<std::vector<double>>();
  REQUIRE(tau.size() == 15);
  for (int i = 0; i < 6; ++i) CHECK(tau[static_cast<std::size_t>(i)] == 0.0);  // the platform is passive
  const double worst = *std::max_element(tau.begin(), tau.end());
  CHECK(j["motor_limit_ratio"].get<double>() == Approx(worst / 0.6734565).epsilon(1e-12));
  CHECK(j["min_normal_force_N"].get<double>() > 0.0);
  CHECK(j["max_friction_ratio"].get<double>() > 0.0);
  CHECK(j["energy_per_step_J"].get<double>() > 0.0);
  // the gait steps in place: no finite cost of transport
  CHECK(j["step_length_m"].get<double>() < 1e-3);
  CHECK(j["cost_of_transport"].is_null());
  const auto q = j["section_state"]["q"].get<std::vector<double>>(), qd = j["section_state"]["qd"].get<std::vector<double>>();
  REQUIRE(q.size() == 15);
  REQUIRE(qd.size() == 15);
  CHECK(q[0] == 0.0);  // the canonical frame: platform over the origin, yaw 0
  CHECK(q[1] == 0.0);
  CHECK(q[3] == 0.0);
  REQUIRE(j["events"].size() == 2);
  CHECK(j["events"][0]["kind"] == "lift-off");
  CHECK(j["events"][0]["contacts"] == json({"foot_A", "foot_B"}));
  CHECK(j["events"][1]["kind"] == "touchdown");
  CHECK(j["events"][1]["contacts"] == json({"foot_A", "foot_B", "foot_C"}));
  CHECK(j["events"][1]["t"].get<double>() == j["period_s"].get<double>());
  CHECK(j["events"][0]["t"].get<double>() < j["period_s"].get<double>());
}

}  // namespace

TEST_CASE("gait tripod15 --json: the fields and their consistency", "[cli][gait]") {
  const Run r = gait({"tripod15", "--json"});
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("stable open-loop") != std::string::npos);
  check_gait_json(last_line_json(r.out));
}

TEST_CASE("gait tripod15 --prototype --out: the prototype's gait and its files", "[cli][gait]") {
  const std::string dir = scratch() + "/proto";
  const Run r = gait({"tripod15", "--prototype", "--out", dir, "--json"});
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("the prototype (M = 3 kg") != std::string::npos);
  const json j = last_line_json(r.out);
  check_gait_json(j);
  for (const char* f : {"/gait.csv", "/gait_tilt.png", "/gait_torques.png", "/gait_feet.png"}) CHECK(std::filesystem::exists(dir + f));
  // the CSV's largest |tau| of each coordinate is the JSON's
  std::ifstream csv(dir + "/gait.csv");
  std::string line;
  std::getline(csv, line);
  std::vector<std::string> header;
  for (std::stringstream ss(line); std::getline(ss, line, ',');) header.push_back(line);
  REQUIRE(header.size() == 2 + 45 + 6);
  const auto col = std::find(header.begin(), header.end(), "tau1") - header.begin();
  std::vector<double> worst(15, 0.0);
  int rows = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> cells;
    for (std::stringstream ss(line); std::getline(ss, line, ',');) cells.push_back(line);
    for (int i = 0; i < 15; ++i)
      worst[static_cast<std::size_t>(i)] =
          std::max(worst[static_cast<std::size_t>(i)], std::abs(std::stod(cells[static_cast<std::size_t>(col + i)])));
    ++rows;
  }
  CHECK(rows > 400);
  const auto tau = j["max_abs_torque_Nm"].get<std::vector<double>>();
  for (std::size_t i = 0; i < 15; ++i) CHECK(worst[i] == tau[i]);
}

TEST_CASE("gait tripod15 --jacobian differences: the gait found with the variational DP's", "[cli][gait]") {
  const Run v = gait({"tripod15", "--jacobian", "variational", "--json"});
  const Run d = gait({"tripod15", "--jacobian", "differences", "--json"});
  INFO(v.err << d.err);
  REQUIRE(v.status == 0);
  REQUIRE(d.status == 0);
  const json a = last_line_json(v.out), b = last_line_json(d.out);
  check_gait_json(a);
  check_gait_json(b);
  // two fixed points within Newton's 1e-9 of P(s) = s, the same orbit; DP by the two methods agrees to the
  // differences' noise (1e-5 steps: about 1e-5 an entry), and so do the multipliers that are not the hold's
  CHECK(a["residual"].get<double>() <= 1e-9);
  CHECK(b["residual"].get<double>() <= 1e-9);
  CHECK(a["period_s"].get<double>() == Approx(b["period_s"].get<double>()).margin(1e-7));
  CHECK(a["step_length_m"].get<double>() == Approx(b["step_length_m"].get<double>()).margin(1e-7));
  const auto qa = a["section_state"]["q"].get<std::vector<double>>(), qb = b["section_state"]["q"].get<std::vector<double>>();
  for (std::size_t i = 0; i < qa.size(); ++i) CHECK(qa[i] == Approx(qb[i]).margin(1e-7));
  const auto modulus = [](const json& m) { return std::hypot(m[0].get<double>(), m[1].get<double>()); };
  for (std::size_t i = 0; i < 4; ++i) {
    INFO("multiplier " << i);
    CHECK(modulus(a["floquet_multipliers"][i]) == Approx(modulus(b["floquet_multipliers"][i])).epsilon(1e-3));
  }
}

TEST_CASE("gait: bad options exit 2 with a message and write nothing", "[cli][gait]") {
  const std::string dir = scratch() + "/bad";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"leg3"}, "tripod15"},
      {{"no_such_model"}, "no_such_model"},
      {{"tripod15", "--param", "g=9"}, "g"},
      {{"tripod15", "--param", "M=-1"}, "--param M"},
      {{"tripod15", "--param", "M"}, "NAME=VALUE"},
      {{"tripod15", "--param", "foo=1"}, "foo"},
      {{"tripod15", "--gait", "phi_land=2"}, "phi_land"},
      {{"tripod15", "--gait", "nope=1"}, "nope"},
      {{"tripod15", "--gait", "kp=nan"}, "kp"},
      {{"tripod15", "--dt", "0"}, "--dt"},
      {{"tripod15", "--travel", "0"}, "--travel"},
      {{"tripod15", "--travel", "0.5"}, "--travel"},
      {{"tripod15", "--travel-direction", "0.1"}, "--travel"},
      {{"tripod15", "--travel", "0.003", "--travel-direction", "nan"}, "--travel-direction"},
      {{"tripod15", "--jacobian", "exact"}, "--jacobian"},
      {{"tripod15", "--jacobian", ""}, "--jacobian"},
  };
  for (const auto& [args, word] : cases) {
    std::vector<std::string> a = args;
    a.insert(a.end(), {"--out", dir});
    const Run r = gait(a);
    INFO(args.front() + (args.size() > 1 ? " " + args[1] + " " + args[2] : std::string()) + ": " + r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find(word) != std::string::npos);
    CHECK(r.out.empty());
    CHECK(!std::filesystem::exists(dir));
  }
}

TEST_CASE("gait tripod15 --travel: a period-3 orbit advancing L a step along the direction asked for", "[cli][gait][travel]") {
  const double L = 0.003, theta = -0.4084;  // the documented default direction
  const Run r = gait({"tripod15", "--travel", "0.003", "--json"});
  INFO(r.err);
  REQUIRE(r.status == 0);
  const json j = last_line_json(r.out);
  CHECK(j["periodic"] == true);
  CHECK(j["residual"].get<double>() < 1e-9);
  CHECK(j["stable"] == true);
  REQUIRE(j["floquet_multipliers"].size() == 15);
  for (const auto& m : j["floquet_multipliers"]) CHECK(std::hypot(m[0].get<double>(), m[1].get<double>()) < 1.0);
  // the advance and the turn: what was asked for (L a step, 3 L along theta a cycle, no turn)
  CHECK(j["step_length_m"].get<double>() == Approx(L).epsilon(1e-6));
  CHECK(std::abs(j["heading_change_rad"].get<double>()) < 1e-9);
  const json& t = j["travel"];
  REQUIRE(t["cycle_steps"] == 3);
  const auto T = t["cycle_translation_m"].get<std::vector<double>>();
  CHECK(T[0] == Approx(3 * L * std::cos(theta)).margin(1e-9));
  CHECK(T[1] == Approx(3 * L * std::sin(theta)).margin(1e-9));
  CHECK(std::abs(t["cycle_heading_change_rad"].get<double>()) < 1e-9);
  CHECK(!j["cost_of_transport"].is_null());
  CHECK(j["cost_of_transport"].get<double>() > 0.0);
  // three steps: their periods add to the orbit's, each a lift-off then a touchdown, the last at the period
  const auto periods = t["step_periods_s"].get<std::vector<double>>();
  REQUIRE(periods.size() == 3);
  CHECK(periods[0] + periods[1] + periods[2] == Approx(j["period_s"].get<double>()).epsilon(1e-12));
  REQUIRE(j["events"].size() == 6);
  double start = 0.0;
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(j["events"][2 * k]["kind"] == "lift-off");
    CHECK(j["events"][2 * k + 1]["kind"] == "touchdown");
    start += periods[k];
    CHECK(j["events"][2 * k + 1]["t"].get<double>() == Approx(start).epsilon(1e-12));
  }
  // the steps differ: each lands its foot elsewhere
  const auto offsets = t["landing_offsets_m"].get<std::vector<std::vector<double>>>();
  REQUIRE(offsets.size() == 3);
  CHECK(std::abs(offsets[0][0] - offsets[1][0]) > 1e-3);
}

}  // namespace test_cli_gait
