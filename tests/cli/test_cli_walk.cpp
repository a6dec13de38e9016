// `tripodyn walk` end to end: the real binary (TRIPODYN_EXE) walks tripod15,
// and its two tables are checked from the files alone:
//   * every row satisfies the constrained equations of motion,
//     D(q) q̈ + C(q, q̇) q̇ + g(q) = τ + Σ_{k∈S} J_k(q)ᵀ F_k and
//     J_k q̈ + J̇_k q̇ = 0 for the stance feet S of its mode, with D, C q̇, g,
//     J_k, J̇_k q̇ computed here from the generated model (not by the CLI);
//     the platform takes no torque, a free foot no force;
//   * the kick foot turns C, A, B as the relabelling says, each step lifting
//     it off and landing it on three feet;
//   * each touchdown row equals `tripodyn impact` at its q and q̇⁻ with the
//     feet in contact then (q̇⁺, kinetic energy before and after, the feet
//     after);
//   * a walk that falls exits 3 and says why; bad options exit 2.
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>


#include "process_helpers.hpp"
#include "tripod15.hpp"
#include "tripodyn/tripodyn.hpp"

namespace test_cli_walk {

#ifndef TRIPODYN_EXE
#error "TRIPODYN_EXE must name the tripodyn binary"
#endif

using nlohmann::json;
using M = tripodyn::models::tripod15;
using Vec = tripodyn::Vector<M>;

namespace {

using tripodyn::test::Run;
using tripodyn::test::slurp;

std::string scratch() { return tripodyn::test::program_scratch().string(); }

Run run(const std::vector<std::string>& args) { return tripodyn::test::run_program(TRIPODYN_EXE, args, scratch()); }

/// A CSV as its header and rows of cells, with the column index of a name.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    throw std::runtime_error("no column " + name);
  }
  double num(std::size_t row, const std::string& name) const { return std::stod(rows[row][col(name)]); }
  const std::string& cell(std::size_t row, const std::string& name) const { return rows[row][col(name)]; }
};

std::vector<std::string> split(const std::string& line, char sep = ',') {
  std::vector<std::string> cells(1);
  for (char c : line) {
    if (c == sep)
      cells.emplace_back();
    else
      cells.back() += c;
  }
  return cells;
}

Table read_table(const std::string& path) {
  std::ifstream in(path);
  Table t;
  std::string line;
  REQUIRE(std::getline(in, line));
  t.header = split(line);
  while (std::getline(in, line)) {
    t.rows.push_back(split(line));
    REQUIRE(t.rows.back().size() == t.header.size());
  }
  return t;
}

/// Row `r`'s vector of the columns prefix + coordinate name.
Vec coords(const Table& t, std::size_t r, const std::string& prefix) {
  Vec v;
  for (int i = 0; i < M::nq; ++i) v(i) = t.num(r, prefix + M::coordinate_names[static_cast<std::size_t>(i)]);
  return v;
}

int contact_index(const std::string& name) {
  for (int k = 0; k < M::n_contacts; ++k)
    if (name == M::contact_names[static_cast<std::size_t>(k)]) return k;
  return -1;
}

std::vector<int> feet_of(const std::string& mode) {
  std::vector<int> v;
  if (mode.empty()) return v;
  for (const auto& n : split(mode, '+')) v.push_back(contact_index(n));
  return v;
}

/// A walk of `steps` steps from the stance posture at rest, written into the scratch folder (once per name).
const std::string& walk_files(int steps) {
  static std::map<int, std::string> done;
  if (auto it = done.find(steps); it != done.end()) return it->second;
  const std::string out = scratch() + "/walk" + std::to_string(steps) + ".csv";
  const Run r = run({"walk", "tripod15", "--steps", std::to_string(steps), "--dt", "0.002", "--out", out});
  INFO(r.err);
  REQUIRE(r.status == 0);
  return done[steps] = out;
}

std::string events_of(const std::string& csv) { return csv.substr(0, csv.size() - 4) + "_events.csv"; }

}  // namespace

TEST_CASE("walk: every row satisfies the constrained equations of motion of its stance feet", "[cli][walk]") {
  const Table t = read_table(walk_files(3));
  REQUIRE(t.rows.size() > 300);
  tripodyn::Data<M> d;
  double worst_dynamics = 0.0, worst_constraint = 0.0;
  std::size_t two_leg_rows = 0;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const Vec q = coords(t, r, ""), qd = coords(t, r, "qd_"), qdd = coords(t, r, "qdd_"), tau = coords(t, r, "tau_");
    const std::vector<int> stance = feet_of(t.cell(r, "mode"));
    two_leg_rows += stance.size() == 2;
    CHECK(tau.head<6>().norm() == 0.0);  // the floating base is not actuated
    const Vec lhs = tripodyn::mass_matrix(d, q) * qdd + tripodyn::coriolis_times_velocity(d, q, qd) + tripodyn::gravity(d, q);
    Vec rhs = tau;
    for (int k = 0; k < M::n_contacts; ++k) {
      const std::string f = std::string("F_") + M::contact_names[static_cast<std::size_t>(k)] + "_";
      const Eigen::Vector3d F(t.num(r, f + "x"), t.num(r, f + "y"), t.num(r, f + "z"));
      if (std::find(stance.begin(), stance.end(), k) == stance.end()) {
        CHECK(F.norm() == 0.0);
        continue;
      }
      const auto J = tripodyn::contact_jacobian(d, q, k);
      rhs += J.transpose() * F;
      worst_constraint = std::max(worst_constraint, (J * qdd + tripodyn::contact_jdot_qd(d, q, qd, k)).cwiseAbs().maxCoeff());
      CHECK(std::abs(tripodyn::contact_position(d, q, k).z()) < 1e-6);  // a stance foot is on the ground
    }
    worst_dynamics = std::max(worst_dynamics, (lhs - rhs).cwiseAbs().maxCoeff());
  }
  INFO("worst |D qdd + C qd + g - tau - J^T F| = " << worst_dynamics << ", worst |J qdd + Jdot qd| = " << worst_constraint);
  CHECK(worst_dynamics < 1e-8);
  CHECK(worst_constraint < 1e-8);
  CHECK(two_leg_rows > 10);
}

TEST_CASE("walk: the kick foot turns C, A, B, each step a lift-off then a touchdown on three feet", "[cli][walk]") {
  const Table e = read_table(events_of(walk_files(3)));
  REQUIRE(e.rows.size() == 6);
  const char* kick[3] = {"foot_C", "foot_A", "foot_B"};
  for (std::size_t s = 0; s < 3; ++s) {
    const std::size_t lift = 2 * s, land = 2 * s + 1;
    CHECK(e.cell(lift, "step") == std::to_string(s));
    CHECK(e.cell(lift, "kind") == "lift-off");
    CHECK(e.cell(lift, "foot") == kick[s]);
    CHECK(e.cell(land, "kind") == "touchdown");
    CHECK(e.cell(land, "foot") == kick[s]);
    CHECK(feet_of(e.cell(land, "after")).size() == 3);
    CHECK(e.num(land, "kinetic_after") < e.num(land, "kinetic_before"));  // e = 0: the impact loses energy
  }
  // the rows' step column and time agree with the events: step s+1 starts at step s's touchdown
  const Table t = read_table(walk_files(3));
  for (std::size_t r = 1; r < t.rows.size(); ++r)
    if (t.cell(r, "step") != t.cell(r - 1, "step")) {
      const int s = std::stoi(t.cell(r, "step"));
      CHECK(t.num(r, "t") == e.num(static_cast<std::size_t>(2 * s - 1), "t"));
    }
}

TEST_CASE("walk: each touchdown row is the impact map of tripodyn impact at the same state", "[cli][walk]") {
  const Table e = read_table(events_of(walk_files(3)));
  int impacts = 0;
  for (std::size_t r = 0; r < e.rows.size(); ++r) {
    if (e.cell(r, "kind") != "touchdown") continue;
    ++impacts;
    std::string q, qd;
    for (int i = 0; i < M::nq; ++i) {
      const std::string n = M::coordinate_names[static_cast<std::size_t>(i)];
      q += (i ? "," : "") + e.cell(r, n);
      qd += (i ? "," : "") + e.cell(r, "qd_before_" + n);
    }
    const std::string contacts = e.cell(r, "before") + "," + e.cell(r, "foot");
    std::string list = contacts;
    for (char& c : list)
      if (c == '+') c = ',';
    const Run run_impact = run({"impact", "tripod15", "--q", q, "--qd", qd, "--contacts", list, "--json"});
    INFO(run_impact.err);
    REQUIRE(run_impact.status == 0);
    const json j = json::parse(run_impact.out);
    const std::vector<double> qd_plus = j["qd_plus"].get<std::vector<double>>();
    const Vec walk_plus = coords(e, r, "qd_after_");
    for (int i = 0; i < M::nq; ++i) CHECK(qd_plus[static_cast<std::size_t>(i)] == Approx(walk_plus(i)).margin(1e-9));
    CHECK(j["kinetic_before"].get<double>() == Approx(e.num(r, "kinetic_before")).epsilon(1e-12));
    CHECK(j["kinetic_after"].get<double>() == Approx(e.num(r, "kinetic_after")).epsilon(1e-9));
    CHECK(j["contacts_after"].size() == feet_of(e.cell(r, "after")).size());
    for (const auto& [name, lam] : j["impulse"].items()) {
      const std::string c = "Lambda_" + name + "_";
      CHECK(lam[2].get<double>() == Approx(e.num(r, c + "z")).margin(1e-9));
    }
  }
  CHECK(impacts == 3);
}

TEST_CASE("walk: a platform floor above the stance height is a fall: exit 3, the reason, the rows kept", "[cli][walk]") {
  const std::string out = scratch() + "/fall.csv";
  const Run r = run({"walk", "tripod15", "--steps", "2", "--min-height", "0.595", "--out", out, "--json"});
  CHECK(r.status == 3);
  CHECK(r.err.find("fall") != std::string::npos);
  const Table t = read_table(out);
  CHECK(!t.rows.empty());
  const json j = json::parse(r.out.substr(r.out.rfind('{', r.out.size() - 2)));
  CHECK(j["walked"] == false);
  CHECK(j["steps_walked"] == 0);
}

TEST_CASE("walk: bad options exit 2 with a message and write nothing", "[cli][walk]") {
  const std::string out = scratch() + "/bad.csv";
  const std::vector<std::vector<std::string>> cases{
      {"walk", "tripod15", "--steps", "0", "--out", out},
      {"walk", "tripod15", "--steps", "2.5", "--out", out},
      {"walk", "tripod15", "--steps", "abc", "--out", out},
      {"walk", "pendulum2", "--steps", "1", "--out", out},
      {"walk", "tripod15", "--steps", "1", "--dt", "0", "--out", out},
      {"walk", "tripod15", "--steps", "1", "--friction", "-1", "--out", out},
      {"walk", "tripod15", "--steps", "1", "--perturb", "0.05", "--perturb-direction", "sideways", "--out", out},
      {"walk", "tripod15", "--steps", "1", "--perturb-direction", "pitch,-pitch", "--out", out},
      {"walk", "tripod15", "--steps", "1", "--from-gait", "--q0", "0,0,0.6,0,0,0,0,0.5,1,0,0.5,1,0,0.5,1", "--out", out},
      {"walk", "tripod15", "--steps", "1", "--qd0", "0,0,0,0,0,0,0,0,0,0,0,0,0,0,0", "--out", out},
      {"walk", "tripod15", "--steps", "1", "--q0", "1,2,3", "--out", out},
      {"walk", "tripod15", "--steps", "1", "--feedback", "--out", out},
      {"walk", "tripod15", "--steps", "1", "--travel", "0.003", "--out", out},
      {"walk", "tripod15", "--steps", "1", "--from-gait", "--travel", "0.003", "--feedback", "--out", out},
      {"walk", "tripod15", "--steps", "1", "--from-gait", "--travel", "-1", "--out", out},
      {"walk", "tripod15", "--steps", "1", "--from-gait", "--travel-direction", "0.1", "--out", out},
      {"walk", "tripod15", "--steps", "1", "--param", "m=2", "--out", out},
      {"walk", "tripod15", "--steps", "1", "--out", scratch() + "/no/such/folder/w.csv"},
      {"walk", "tripod15", "--steps", "1000000", "--dt", "1e-5", "--out", out},
      {"walk", "tripod15", "--steps", "1", "--plot", "/tmp/elsewhere.png", "--out", out},
      {"walk", "tripod15", "--out", out},
  };
  for (const auto& args : cases) {
    const Run r = run(args);
    INFO(args[2] << " " << (args.size() > 3 ? args[3] : "") << " " << (args.size() > 5 ? args[4] + " " + args[5] : "")
                 << ": " << r.err);
    CHECK(r.status == 2);
    CHECK(!r.err.empty());
    CHECK(std::ifstream(out).good() == false);
  }
  // a start whose feet are not on the ground is refused by the simulator's check, as a usage error too
  const Run r = run({"walk", "tripod15", "--steps", "1", "--q0", "0,0,0.7,0,0,0,0,0.5236,1.0472,0,0.5236,1.0472,0,0.5236,1.0472",
                     "--out", out});
  CHECK(r.status == 2);
  CHECK(r.err.find("ground") != std::string::npos);
}

TEST_CASE("walk --from-gait --travel: 30 steps move the platform ten cycles of 3 L along the direction asked for",
          "[cli][walk][travel]") {
  const double L = 0.003, theta = 0.5;
  const std::string out = scratch() + "/travel.csv";
  const Run r = run({"walk", "tripod15", "--steps", "30", "--from-gait", "--travel", "0.003", "--travel-direction", "0.5",
                     "--dt", "0.02", "--out", out, "--json"});
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto end = r.out.find_last_not_of('\n');
  const auto start = r.out.find_last_of('\n', end);
  const nlohmann::json j = nlohmann::json::parse(r.out.substr(start == std::string::npos ? 0 : start + 1));
  CHECK(j["steps_walked"] == 30);
  CHECK(j["travel"]["step_length_m"].get<double>() == Approx(L).epsilon(1e-6));
  // every step starts on the orbit's section state of its place in the cycle
  for (const auto& d : j["section_deviation"]) CHECK(d.get<double>() < 1e-7);
  const auto p0 = j["platform_start"].get<std::vector<double>>(), p1 = j["platform_end"].get<std::vector<double>>();
  CHECK(p1[0] - p0[0] == Approx(30 * L * std::cos(theta)).margin(1e-6));
  CHECK(p1[1] - p0[1] == Approx(30 * L * std::sin(theta)).margin(1e-6));
  CHECK(p1[2] == Approx(p0[2]).margin(1e-9));
  CHECK(j["distance_m"].get<double>() == Approx(30 * L).epsilon(1e-4));
  // the touchdowns (events table): each is the one three steps before moved by 3 L along theta, with the same yaw
  // (the walk's frame is the robot's, never reset); the last one's yaw is the start's
  const Table e = read_table(events_of(out));
  std::vector<std::size_t> down;
  for (std::size_t i = 0; i < e.rows.size(); ++i)
    if (e.rows[i][e.col("kind")] == "touchdown") down.push_back(i);
  REQUIRE(down.size() == 30);
  for (std::size_t k = 0; k + 3 < down.size(); ++k) {
    INFO("touchdown " << k);
    CHECK(e.num(down[k + 3], "q1") - e.num(down[k], "q1") == Approx(3 * L * std::cos(theta)).margin(1e-7));
    CHECK(e.num(down[k + 3], "q2") - e.num(down[k], "q2") == Approx(3 * L * std::sin(theta)).margin(1e-7));
    CHECK(e.num(down[k + 3], "q4") == Approx(e.num(down[k], "q4")).margin(1e-8));
  }
  const Table t = read_table(out);
  CHECK(e.num(down.back(), "q4") == Approx(t.num(0, "q4")).margin(1e-8));
}

}  // namespace test_cli_walk
