// End-to-end tests of the `tripodyn` program: each case runs the real
// binary (TRIPODYN_EXE), parses its JSON/CSV output and checks it against
// expectations derived independently of the program:
//   * pendulum2: thesis eq. 3.17/3.18, D = diag(m, m d^2),
//     C qd = (-m d phi1dot^2, 2 m d ddot phi1dot), g = (m g cos phi1, -m g d sin phi1);
//   * leg3: the closed-form foot position (thesis eq. 3.4 shifted by r, as in docs/thesis-errata.md)
//     (x = r + rho cos q1, y = rho sin q1, z = -(d2 sin q2 + d3 sin(q2+q3)),
//     rho = d1 + d2 cos q2 + d3 cos(q2+q3)) and finite differences of it;
//   * consistency laws: D symmetric, tau = D qdd + C qd + g, C qd = C * qd,
//     energy conservation, impact laws (no energy gain, restitution).

#include <dirent.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "process_helpers.hpp"

namespace test_cli {

#ifndef TRIPODYN_EXE
#error "TRIPODYN_EXE must name the tripodyn binary"
#endif

using nlohmann::json;

namespace {

using tripodyn::test::Run;
using tripodyn::test::slurp;

/// Shell quoting, for the cases that need a shell (a redirection to /dev/full, timeout).
std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'')
      q.append("'\\''");
    else
      q.push_back(c);
  }
  q.push_back('\'');
  return q;
}

std::string scratch() { return tripodyn::test::program_scratch().string(); }

Run run(const std::vector<std::string>& args) { return tripodyn::test::run_program(TRIPODYN_EXE, args, scratch()); }

json run_json(const std::vector<std::string>& args) {
  const Run r = run(args);
  INFO("stderr: " << r.err);
  REQUIRE(r.status == 0);
  return json::parse(r.out);
}

std::string csv(const std::vector<double>& v) {
  std::string s;
  char buf[64];
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.17g", v[i]);
    if (i) s.push_back(',');
    s.append(buf);
  }
  return s;
}

std::vector<double> vec(const json& j) { return j.get<std::vector<double>>(); }
std::vector<std::vector<double>> mat(const json& j) { return j.get<std::vector<std::vector<double>>>(); }

std::vector<std::vector<double>> read_csv(const std::string& path, std::string* header) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  if (header) *header = line;
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

int files_in(const std::string& dir) {
  int n = 0;
  if (DIR* d = ::opendir(dir.c_str())) {
    while (const dirent* e = ::readdir(d))
      if (std::string(e->d_name) != "." && std::string(e->d_name) != "..") ++n;
    ::closedir(d);
  }
  return n;
}

/// leg3's foot, closed form (docs/model-definitions.md, leg3).
std::vector<double> leg3_foot(const std::vector<double>& q, double d2 = 0.4) {
  const double r = 0.12, d1 = 0.1, d3 = 0.4;
  const double rho = d1 + d2 * std::cos(q[1]) + d3 * std::cos(q[1] + q[2]);
  return {r + rho * std::cos(q[0]), rho * std::sin(q[0]), -(d2 * std::sin(q[1]) + d3 * std::sin(q[1] + q[2]))};
}

std::mt19937& rng() {
  static std::mt19937 g(20240611u);
  return g;
}
double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng()); }

}  // namespace

TEST_CASE("list shows every bundled model with coordinates, contacts and parameters", "[cli]") {
  const Run r = run({"list"});
  REQUIRE(r.status == 0);
  for (const char* s : {"leg3", "pendulum2", "tripod15", "tripod12", "semisimple", "foot_A", "phi1", "d2", "9.81"})
    CHECK(r.out.find(s) != std::string::npos);
  const json j = run_json({"list", "--json"});
  REQUIRE(j.is_array());
  bool seen_leg3 = false;
  for (const auto& m : j)
    if (m["name"] == "leg3") {
      seen_leg3 = true;
      CHECK(m["nq"] == 3);
      CHECK(m["coordinates"][0]["name"] == "q1");
      CHECK(m["contacts"][0]["name"] == "foot");
      bool d2 = false;
      for (const auto& p : m["parameters"])
        if (p["name"] == "d2") {
          d2 = true;
          CHECK(p["kind"] == "runtime");
          CHECK(p["value"].get<double>() == 0.4);
        }
      CHECK(d2);
    }
  CHECK(seen_leg3);
}

TEST_CASE("pendulum2 eval matches thesis eq. 3.17/3.18", "[cli]") {
  for (int trial = 0; trial < 4; ++trial) {
    const double m = trial < 2 ? 1.0 : 2.5, g = 9.81;
    const double d = uniform(0.3, 1.5), ph = uniform(-1.2, 1.2);
    const double dd = uniform(-1, 1), w = uniform(-2, 2), ddd = uniform(-1, 1), wd = uniform(-1, 1);
    std::vector<std::string> args{"eval",       "pendulum2", "--q",          csv({d, ph}), "--qd",
                                  csv({dd, w}), "--qdd",     csv({ddd, wd}), "--json"};
    if (trial >= 2) args.insert(args.end(), {"--param", "m=2.5"});
    const json j = run_json(args);
    INFO("trial " << trial << " d=" << d << " phi1=" << ph);
    CHECK(j["model"] == "pendulum2");
    const auto D = mat(j["D"]);
    CHECK(D[0][0] == Approx(m));
    CHECK(D[1][1] == Approx(m * d * d));
    CHECK(D[0][1] == Approx(0.0).margin(1e-14));
    CHECK(D[1][0] == Approx(0.0).margin(1e-14));
    const auto Cqd = vec(j["Cqd"]), gv = vec(j["g"]), tau = vec(j["tau"]);
    CHECK(Cqd[0] == Approx(-m * d * w * w));
    CHECK(Cqd[1] == Approx(2 * m * d * dd * w));
    CHECK(gv[0] == Approx(m * g * std::cos(ph)));
    CHECK(gv[1] == Approx(-m * g * d * std::sin(ph)));
    // Eq. 3.17 and 3.18 as written: m d'' - m d phi'^2 + m g cos phi = f, m d^2 phi'' + 2 m d d' phi' - m g d sin phi =
    // tau2.
    CHECK(tau[0] == Approx(m * ddd - m * d * w * w + m * g * std::cos(ph)));
    CHECK(tau[1] == Approx(m * d * d * wd + 2 * m * d * dd * w - m * g * d * std::sin(ph)));
    CHECK(j["kinetic"].get<double>() == Approx(0.5 * m * (dd * dd + d * d * w * w)));
    // C is not symmetric: its rows times qd must give Cqd (row-major nesting).
    const auto C = mat(j["C"]);
    CHECK(C[0][0] * dd + C[0][1] * w == Approx(Cqd[0]).margin(1e-12));
    CHECK(C[1][0] * dd + C[1][1] * w == Approx(Cqd[1]).margin(1e-12));
  }
}

TEST_CASE("leg3 eval: closed-form foot, symmetric D, tau = D qdd + C qd + g, J = dp/dq", "[cli]") {
  const std::vector<std::string> keys{"model", "q", "qd",  "qdd",     "D",         "C",
                                      "Cqd",   "g", "tau", "kinetic", "potential", "contacts"};
  for (int trial = 0; trial < 3; ++trial) {
    const std::vector<double> q{uniform(-1, 1), uniform(-1, 1), uniform(-1.5, 1.5)};
    const std::vector<double> qd{uniform(-2, 2), uniform(-2, 2), uniform(-2, 2)};
    const std::vector<double> qdd{uniform(-2, 2), uniform(-2, 2), uniform(-2, 2)};
    const json j = run_json({"eval", "leg3", "--q", csv(q), "--qd", csv(qd), "--qdd", csv(qdd), "--json"});
    INFO("trial " << trial);
    std::vector<std::string> got;
    for (auto it = j.begin(); it != j.end(); ++it) got.push_back(it.key());
    std::sort(got.begin(), got.end());
    std::vector<std::string> want = keys;
    std::sort(want.begin(), want.end());
    CHECK(got == want);
    CHECK(vec(j["q"]) == q);  // full precision round trip
    CHECK(vec(j["qd"]) == qd);

    const auto p = vec(j["contacts"]["foot"]["p"]);
    const auto pc = leg3_foot(q);
    for (int i = 0; i < 3; ++i) CHECK(p[i] == Approx(pc[i]).margin(1e-14));

    const auto D = mat(j["D"]);
    const auto Cqd = vec(j["Cqd"]), g = vec(j["g"]), tau = vec(j["tau"]);
    const auto C = mat(j["C"]);
    for (int i = 0; i < 3; ++i) {
      double s = Cqd[i] + g[i], cq = 0.0;
      for (int k = 0; k < 3; ++k) {
        CHECK(D[i][k] == Approx(D[k][i]).margin(1e-15));
        s += D[i][k] * qdd[k];
        cq += C[i][k] * qd[k];
      }
      CHECK(tau[i] == Approx(s).margin(1e-12));
      CHECK(cq == Approx(Cqd[i]).margin(1e-12));
    }
    double K = 0.0;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) K += 0.5 * qd[a] * D[a][b] * qd[b];
    CHECK(j["kinetic"].get<double>() == Approx(K));

    // J (3 rows x nq columns) against central differences of p, two eval calls per column,
    // and against the closed form's derivative in q1 (z does not depend on the hip yaw).
    const auto J = mat(j["contacts"]["foot"]["J"]);
    REQUIRE(J.size() == 3);
    REQUIRE(J[0].size() == 3);
    const double h = 1e-6;
    for (int k = 0; k < 3; ++k) {
      std::vector<double> qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      const auto pp = vec(run_json({"eval", "leg3", "--q", csv(qp), "--json"})["contacts"]["foot"]["p"]);
      const auto pm = vec(run_json({"eval", "leg3", "--q", csv(qm), "--json"})["contacts"]["foot"]["p"]);
      for (int i = 0; i < 3; ++i) CHECK(J[i][k] == Approx((pp[i] - pm[i]) / (2 * h)).margin(1e-8));
    }
    const double rho = 0.1 + 0.4 * std::cos(q[1]) + 0.4 * std::cos(q[1] + q[2]);
    CHECK(J[0][0] == Approx(-rho * std::sin(q[0])));
    CHECK(J[1][0] == Approx(rho * std::cos(q[0])));
    CHECK(J[2][0] == Approx(0.0).margin(1e-15));
  }
}

TEST_CASE("leg3 eval with --param d2=0.45 follows the closed form with d2 = 0.45", "[cli]") {
  const std::vector<double> q{0.3, -0.4, 0.9};
  const auto p0 = vec(run_json({"eval", "leg3", "--q", csv(q), "--json"})["contacts"]["foot"]["p"]);
  const auto p1 =
      vec(run_json({"eval", "leg3", "--q", csv(q), "--param", "d2=0.45", "--json"})["contacts"]["foot"]["p"]);
  const auto c0 = leg3_foot(q), c1 = leg3_foot(q, 0.45);
  for (int i = 0; i < 3; ++i) {
    CHECK(p0[i] == Approx(c0[i]).margin(1e-14));
    CHECK(p1[i] == Approx(c1[i]).margin(1e-14));
  }
  CHECK(std::abs(p1[0] - p0[0]) > 1e-3);
}

TEST_CASE("vectors may start with a minus sign", "[cli]") {
  const json a = run_json({"eval", "leg3", "--q", "-0.5,1.2,0", "--qd", "-1,-2,-3", "--json"});
  CHECK(vec(a["q"]) == std::vector<double>{-0.5, 1.2, 0.0});
  CHECK(vec(a["qd"]) == std::vector<double>{-1, -2, -3});
  const json b = run_json({"eval", "leg3", "--q=-0.5,1.2,0", "--json"});
  CHECK(vec(b["q"]) == std::vector<double>{-0.5, 1.2, 0.0});
  const auto p = vec(a["contacts"]["foot"]["p"]), c = leg3_foot({-0.5, 1.2, 0});
  for (int i = 0; i < 3; ++i) CHECK(p[i] == Approx(c[i]).margin(1e-14));
  // The readable table as well.
  const Run t = run({"eval", "leg3", "--q", "-0.5,1.2,0"});
  CHECK(t.status == 0);
  CHECK(t.out.find("foot") != std::string::npos);
}

TEST_CASE("bad input exits with code 2 and a one-line message", "[cli]") {
  const std::string out = scratch() + "/bad.csv";
  const std::string z15 = "0,0,0.6,0,0,0,0,0.5,1,0,0.5,1,0,0.5,1";
  struct Case {
    std::vector<std::string> args;
    std::vector<std::string> message_has;
  };
  const std::vector<Case> cases{
      {{"eval", "leg3", "--q", "0.1,nan,0"}, {"NaN"}},
      {{"eval", "leg3", "--q", "0.1,inf,0"}, {"finite"}},
      {{"eval", "leg3", "--q", "0.1,-inf,0"}, {"finite"}},
      {{"eval", "leg3", "--q", "1e400,0,0"}, {"finite"}},
      {{"eval", "leg3", "--q", "0.1,0.2"}, {"expected 3", "q1, q2, q3"}},
      {{"eval", "leg3", "--q", "0.1,0.2,0.3,0.4"}, {"expected 3", "q1, q2, q3"}},
      {{"eval", "pendulum2", "--q", "1,0.1", "--qd", "1"}, {"expected 2", "d, phi1"}},
      {{"eval", "leg3", "--q", "0.1,abc,0"}, {"'abc' is not a number"}},
      {{"eval", "leg3", "--q", "0.1,,0"}, {"empty"}},
      {{"eval", "leg3", "--q", ""}, {"empty"}},
      {{"eval", "nosuchmodel", "--q", "0"}, {"unknown model", "leg3", "tripod15"}},
      {{"eval", "leg3", "--q", "0,0,0", "--param", "d9=1"}, {"no parameter 'd9'", "d2"}},
      {{"eval", "leg3", "--q", "0,0,0", "--param", "d2"}, {"NAME=VALUE"}},
      {{"eval", "leg3", "--q", "0,0,0", "--param", "d2=nan"}, {"NaN"}},
      {{"eval", "leg3"}, {"--q"}},
      {{"eval", "leg3", "--q", "0,0,0", "--bogus"}, {"--bogus"}},
      {{}, {"subcommand"}},
      {{"frobnicate"}, {"unknown subcommand 'frobnicate'", "eval"}},
      {{"impact", "tripod15", "--q", z15, "--qd", z15, "--contacts", "foot_X"}, {"foot_X", "foot_A, foot_B, foot_C"}},
      {{"impact", "tripod15", "--q", z15, "--qd", z15, "--contacts", "foot_A,foot_A"}, {"twice"}},
      {{"impact", "tripod15", "--q", z15, "--qd", z15, "--contacts", "foot_A", "--e", "1.5"}, {"[0, 1]"}},
      {{"impact", "tripod15", "--q", z15, "--qd", z15, "--contacts", "foot_A", "--e", "-0.1"}, {"[0, 1]"}},
      {{"impact", "tripod15", "--q", z15, "--qd", z15, "--contacts", "foot_A", "--e", "nan"}, {"NaN"}},
      {{"impact", "tripod12", "--q", "0,0,0", "--qd", "0,0,0", "--contacts", "foot_B"}, {"expected 12"}},
      {{"impact", "tripod12", "--q", "0,0.8,0,0,0,0,0,0,0,0,0,0", "--qd", "0,0,0,0,0,0,0,0,0,0,0,0", "--contacts",
        "foot_D"},
       {"foot_D", "foot_B, foot_C"}},
      {{"simulate", "leg3", "--q0", "0,0,0", "--t", "1", "--dt", "0", "--out", out}, {"--dt"}},
      {{"simulate", "leg3", "--q0", "0,0,0", "--t", "1", "--dt", "-1e-3", "--out", out}, {"--dt"}},
      {{"simulate", "leg3", "--q0", "0,0,0", "--t", "1", "--dt", "nan", "--out", out}, {"--dt"}},
      {{"simulate", "leg3", "--q0", "0,0,0", "--t", "-1", "--out", out}, {"--t"}},
      {{"simulate", "leg3", "--q0", "0,0,0", "--t", "1", "--integrator", "leapfrog", "--out", out}, {"leapfrog"}},
      {{"simulate", "leg3", "--q0", "0,0,0", "--t", "1", "--rtol", "0", "--out", out}, {"--rtol"}},
      {{"simulate", "leg3", "--q0", "0,0,0", "--t", "1", "--force", "1,2", "--out", out}, {"--force", "expected 3"}},
      {{"simulate", "leg3", "--q0", "0,0,0", "--t", "1", "--out", scratch() + "/no/such/dir/x.csv"},
       {"does not exist"}},
      {{"simulate", "leg3", "--q0", "0,0,0", "--t", "1"}, {"--out"}},
  };
  for (const auto& c : cases) {
    std::string cmd;
    for (const auto& a : c.args) cmd += " " + a;
    INFO("tripodyn" << cmd);
    const Run r = run(c.args);
    INFO("stderr: " << r.err);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    REQUIRE(!r.err.empty());
    CHECK(r.err.find('\n') == r.err.size() - 1);  // one line
    for (const auto& s : c.message_has) CHECK(r.err.find(s) != std::string::npos);
  }
  std::ifstream bad(out);
  CHECK_FALSE(bad.good());  // no output file from a rejected run
}

TEST_CASE("simulate leg3 with dopri5 conserves the energy and writes the documented CSV", "[cli]") {
  const std::string dir = scratch() + "/sim_leg3";
  REQUIRE(std::system(("mkdir -p " + quote(dir)).c_str()) == 0);
  const std::string out = dir + "/traj.csv";
  const Run r = run({"simulate", "leg3", "--q0", "0.1,-0.5,1.2", "--qd0", "1,-1,2", "--t", "1", "--dt", "1e-3",
                     "--integrator", "dopri5", "--out", out});
  INFO(r.err);
  REQUIRE(r.status == 0);
  std::string header;
  const auto rows = read_csv(out, &header);
  CHECK(header == "t,q1,q2,q3,qd_q1,qd_q2,qd_q3,energy");
  REQUIRE(rows.size() == 1001);
  CHECK(rows.front()[0] == 0.0);
  CHECK(rows.back()[0] == Approx(1.0).margin(1e-12));
  CHECK(rows[1][0] == Approx(1e-3).margin(1e-15));
  CHECK(rows.front()[1] == 0.1);
  CHECK(rows.front()[4] == 1.0);
  const double E0 = rows.front()[7];
  double worst = 0.0;
  for (const auto& row : rows) worst = std::max(worst, std::abs(row[7] - E0) / std::abs(E0));
  CHECK(worst < 1e-6);
  CHECK(std::abs(rows.back()[1] - rows.front()[1]) > 1e-3);  // it moved
  CHECK(files_in(dir) == 1);                                 // no temporary left behind

  // A rejected run leaves the previous file untouched.
  const std::string before = slurp(out);
  CHECK(run({"simulate", "leg3", "--q0", "0.1,-0.5", "--t", "1", "--out", out}).status == 2);
  CHECK(slurp(out) == before);
  CHECK(files_in(dir) == 1);
}

TEST_CASE("simulate pendulum2: the rod reaching d = 0 stops with exit 3 and keeps the rows", "[cli]") {
  // q0 = (1, 0), at rest, f = 0: the mass falls straight down the rod,
  // d = 1 - g t^2 / 2, reaching d = 0 (D = diag(m, m d^2) singular) at sqrt(2/g) = 0.4515 s.
  const double g = 9.81, t_star = std::sqrt(2.0 / g);
  for (const char* integrator : {"euler", "rk4", "dopri5"}) {
    INFO(integrator);
    const std::string out = scratch() + "/p2_" + integrator + ".csv";
    const Run r = run({"simulate", "pendulum2", "--q0", "1,0", "--qd0", "0,0", "--t", "5", "--dt", "5e-4",
                       "--integrator", integrator, "--out", out});
    INFO(r.err);
    CHECK(r.status == 3);
    CHECK(r.err.find("singular") != std::string::npos);
    CHECK(r.err.find("phi1") != std::string::npos);
    CHECK(r.err.find("stopped at t = 0.45") != std::string::npos);
    std::string header;
    const auto rows = read_csv(out, &header);
    CHECK(header == "t,d,phi1,qd_d,qd_phi1,energy");
    REQUIRE(rows.size() > 800);
    CHECK(rows.back()[0] < t_star + 1e-3);
    CHECK(rows.back()[0] > t_star - 2e-3);
    for (const auto& row : rows) {
      CHECK(row[1] > 0.0);
      if (std::string(integrator) != "euler") CHECK(row[1] == Approx(1.0 - 0.5 * g * row[0] * row[0]).margin(1e-6));
    }
  }
  // --out - writes the same rows to standard output.
  const Run piped = run({"simulate", "pendulum2", "--q0", "1,0", "--qd0", "0,0", "--t", "5", "--dt", "5e-4",
                         "--integrator", "dopri5", "--out", "-"});
  CHECK(piped.status == 3);
  CHECK(piped.out == slurp(scratch() + "/p2_dopri5.csv"));

  // From phi1 = 0.1 the mass falls straight down past the pivot at d = sin(0.1):
  // D stays regular (pivot ratio d^2 >= 0.00997), the run completes...
  const std::string out = scratch() + "/p2_tilted.csv";
  const Run ok = run({"simulate", "pendulum2", "--q0", "1,0.1", "--t", "0.8", "--dt", "1e-3", "--out", out});
  INFO(ok.err);
  CHECK(ok.status == 0);
  // ...unless the pivot tolerance is above d_min^2: d^2 = 0.02 at t = 0.4271 s.
  const Run stop = run(
      {"simulate", "pendulum2", "--q0", "1,0.1", "--t", "0.8", "--dt", "1e-3", "--pivot-tol", "0.02", "--out", out});
  INFO(stop.err);
  CHECK(stop.status == 3);
  CHECK(stop.err.find("stopped at t = 0.427") != std::string::npos);
  const auto rows = read_csv(out, nullptr);
  REQUIRE(!rows.empty());
  CHECK(rows.back()[0] < 0.4272);
}

TEST_CASE("impact on tripod15: no energy gain, restitution of the normal velocity", "[cli]") {
  const std::vector<double> q{0.01, -0.02, 0.5, 0.1, 0.05, -0.03, 0.1, 0.5, 1.0, -0.1, 0.6, 0.9, 0.05, 0.4, 1.1};
  const std::vector<double> qd{0.1, 0, -0.5, 0, 0.1, 0, 0.2, 0, 0, 0, 0.1, 0, 0, 0, 0.3};
  const json ev = run_json({"eval", "tripod15", "--q", csv(q), "--json"});
  const auto foot_velocity = [&](const std::string& foot, const std::vector<double>& v) {
    const auto J = mat(ev["contacts"][foot]["J"]);
    std::vector<double> out(3, 0.0);
    for (int i = 0; i < 3; ++i)
      for (std::size_t k = 0; k < v.size(); ++k) out[i] += J[i][k] * v[k];
    return out;
  };
  for (const double e : {0.0, 0.5, 1.0}) {
    for (const std::string contacts : {"foot_A", "foot_A,foot_B", "foot_C,foot_A,foot_B"}) {
      INFO("e = " << e << ", contacts " << contacts);
      const json j = run_json(
          {"impact", "tripod15", "--q", csv(q), "--qd", csv(qd), "--contacts", contacts, "--e", csv({e}), "--json"});
      for (const char* k : {"qd_plus", "impulse", "contacts_after", "kinetic_before", "kinetic_after", "table_3_8"})
        CHECK(j.contains(k));
      const double Kb = j["kinetic_before"], Ka = j["kinetic_after"];
      double K = 0.0;
      const auto D = mat(ev["D"]);
      for (std::size_t a = 0; a < q.size(); ++a)
        for (std::size_t b = 0; b < q.size(); ++b) K += 0.5 * qd[a] * D[a][b] * qd[b];
      CHECK(Kb == Approx(K));
      // Never an energy gain; even e = 1 loses energy: the tangential (no-slip) velocity is stopped.
      CHECK(Ka <= Kb * (1 + 1e-12));
      const auto qp = vec(j["qd_plus"]);
      REQUIRE(qp.size() == q.size());
      REQUIRE(!j["active"].empty());
      for (const auto& foot : j["active"]) {
        const auto vb = foot_velocity(foot, qd), va = foot_velocity(foot, qp);
        INFO(foot.get<std::string>() << " v- = " << vb[2] << " v+ = " << va[2]);
        CHECK(vb[2] < 0.0);  // moving down at the impact
        CHECK(va[2] == Approx(-e * vb[2]).margin(1e-9));
        CHECK(va[0] == Approx(0.0).margin(1e-9));  // no slip
        CHECK(va[1] == Approx(0.0).margin(1e-9));
        CHECK(vec(j["impulse"][foot.get<std::string>()])[2] >= 0.0);
      }
      CHECK(j["table_3_8"].contains("row"));
      CHECK(j["table_3_8"].contains("description"));
    }
  }
}

TEST_CASE("impact on tripod12: foot A is a pinned foot", "[cli]") {
  const json j =
      run_json({"impact", "tripod12", "--q", "0.3,0.8,0.1,0.9,0.4,0.2,0.1,0.5,1.0,-0.1,0.5,1.0", "--qd",
                "0.1,0.2,0,0,0,0,0,0.3,0.5,0,-0.2,0.4", "--contacts", "foot_B,foot_C", "--e", "0.3", "--json"});
  const auto after = j["contacts_after"].get<std::vector<std::string>>();
  CHECK(std::find(after.begin(), after.end(), "foot_A") != after.end());
  CHECK(j["kinetic_after"].get<double>() <= j["kinetic_before"].get<double>());
  CHECK(j["table_3_8"]["row"].get<int>() >= 1);  // one-leg stance (A) with B, C landing: a row of Table 3.8
  CHECK_FALSE(j["impulse"].contains("foot_A"));
  CHECK(j["pinned_contacts"] == json::array({"foot_A"}));  // the model file's pinned_contacts

  // The readable form, and the help texts.
  const Run t = run({"impact", "tripod12", "--q", "0.3,0.8,0.1,0.9,0.4,0.2,0.1,0.5,1.0,-0.1,0.5,1.0", "--qd",
                     "0.1,0.2,0,0,0,0,0,0.3,0.5,0,-0.2,0.4", "--contacts", "foot_B,foot_C", "--e", "0.3"});
  CHECK(t.status == 0);
  CHECK(t.out.find("Table 3.8") != std::string::npos);
  for (const char* sub : {"eval", "simulate", "impact", "list"}) {
    const Run h = run({sub, "--help"});
    CHECK(h.status == 0);
    CHECK(h.out.find("Usage") != std::string::npos);
  }
}

TEST_CASE("a result that is not finite is exit 3, never null in the JSON nor -nan in the table", "[cli][hostile]") {
  const std::string big = "1e154,1e154,1e154";
  for (bool json_out : {true, false}) {
    std::vector<std::string> a{"eval", "leg3", "--q", "0.1,0.2,0.3", "--qd", big};
    if (json_out) a.push_back("--json");
    const Run r = run(a);
    INFO(r.err);
    CHECK(r.status == 3);
    CHECK(r.out.empty());
    CHECK(r.err.find("not a finite number") != std::string::npos);
    CHECK(r.err.find('\n') == r.err.size() - 1);
  }
  // a parameter whose dynamics overflow double precision
  const Run p = run({"eval", "leg3", "--q", "0.1,0.2,0.3", "--param", "d2=1e300", "--json"});
  CHECK(p.status == 3);
  CHECK(p.out.find("null") == std::string::npos);
  // impact at velocities whose kinetic energy overflows
  const std::string z15 = "0,0,0.6,0,0,0,0,0.5,1,0,0.5,1,0,0.5,1";
  const std::string v15 = "0,0,-1e200,0,0,0,0,0,0,0,0,0,0,0,0";
  const Run i = run({"impact", "tripod15", "--q", z15, "--qd", v15, "--contacts", "foot_A,foot_B,foot_C", "--json"});
  INFO(i.err);
  CHECK(i.status == 3);
  CHECK(i.out.find("null") == std::string::npos);
  // and a finite result is still exit 0 (the check looks at values, not at size)
  CHECK(run({"eval", "leg3", "--q", "0.1,0.2,0.3", "--qd", "1e3,1e3,1e3", "--json"}).status == 0);
}

TEST_CASE("--out refuses what renaming would replace, and an interrupted run leaves no temporary", "[cli][hostile]") {
  const std::string dir = scratch() + "/outs";
  REQUIRE(std::system(("mkdir -p " + quote(dir) + " && ln -sf target.csv " + quote(dir + "/link.csv")).c_str()) == 0);
  const std::vector<std::string> sim{"simulate", "leg3", "--q0", "0,0,0", "--t", "0.01", "--out"};
  auto with_out = [&](const std::string& o) {
    auto a = sim;
    a.push_back(o);
    return a;
  };
  const Run dev = run(with_out("/dev/null"));
  CHECK(dev.status == 2);
  CHECK(dev.err.find("not a regular file") != std::string::npos);
  const Run link = run(with_out(dir + "/link.csv"));
  CHECK(link.status == 2);
  CHECK(link.err.find("symbolic link") != std::string::npos);
  // standard output that cannot be written (a full disk) is an error, not success
  const std::string cmd = quote(TRIPODYN_EXE) + " simulate leg3 --q0 0,0,0 --t 1 --out - > /dev/full 2> " +
                          quote(dir + "/full.err");
  const int full = std::system(cmd.c_str());
  CHECK((WIFEXITED(full) && WEXITSTATUS(full) != 0));
  CHECK(slurp(dir + "/full.err").find("cannot write") != std::string::npos);
  // SIGTERM in the middle of a long run: the temporary beside the target is removed
  const std::string run_dir = scratch() + "/interrupted";
  REQUIRE(std::system(("mkdir -p " + quote(run_dir)).c_str()) == 0);
  const std::string long_run = "timeout -s TERM 1 " + quote(TRIPODYN_EXE) +
                               " simulate tripod15 --q0 0,0,0.6,0,0,0,0,0.5,1,0,0.5,1,0,0.5,1 --t 100000 --dt 0.1"
                               " --rtol 1e-12 --atol 1e-12 --out " + quote(run_dir + "/traj.csv") + " 2> /dev/null";
  const int status = std::system(long_run.c_str());
  CHECK((WIFEXITED(status) && WEXITSTATUS(status) == 124));  // timeout's code: it had to stop the run
  CHECK(files_in(run_dir) == 0);
}

TEST_CASE("simulate refuses runs beyond its budget and tolerances double precision cannot honour", "[cli][hostile]") {
  const std::string out = scratch() + "/budget.csv";
  struct Case {
    std::vector<std::string> args;
    std::string message_has;
  };
  const std::vector<Case> cases{
      {{"simulate", "leg3", "--q0", "0,0,0", "--t", "1", "--max-step", "1e-12", "--out", out}, "--max-steps"},
      {{"simulate", "leg3", "--q0", "0,0,0", "--t", "1", "--rtol", "1e-300", "--atol", "1e-300", "--out", out},
       "--rtol"},
      {{"simulate", "tripod15", "--q0", "0,0,0.6,0,0,0,0,0.5,1,0,0.5,1,0,0.5,1", "--t", "50000", "--dt", "1e-3",
        "--out", out},
       "GB"},
      {{"simulate", "leg3", "--q0", "0,0,0", "--t", "1", "--dt", "1e-4", "--integrator", "rk4", "--max-steps", "1000",
        "--out", out},
       "--max-steps"},
      {{"simulate", "leg3", "--q0", "0,0,0", "--t", "1", "--max-steps", "0", "--out", out}, "--max-steps"},
  };
  for (const auto& c : cases) {
    std::string cmd;
    for (const auto& a : c.args) cmd += " " + a;
    INFO("tripodyn" << cmd);
    const Run r = run(c.args);
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find(c.message_has) != std::string::npos);
  }
  CHECK_FALSE(std::ifstream(out).good());
  // A budget met during the run stops it with exit 3, keeping the rows before.
  const Run r = run({"simulate", "leg3", "--q0", "0.3,0.5,-1", "--t", "10", "--dt", "1e-2", "--rtol", "1e-12",
                     "--atol", "1e-12", "--max-steps", "50", "--out", out});
  INFO(r.err);
  CHECK(r.status == 3);
  CHECK(r.err.find("step budget") != std::string::npos);
  const auto rows = read_csv(out, nullptr);
  CHECK(!rows.empty());
  CHECK(rows.back()[0] < 10.0);
}

TEST_CASE("the singularity test is unit-invariant: a long rod is not singular", "[cli][hostile]") {
  // pendulum2 at d = 20000 m: D = diag(1, 4e8) kg, kg m^2, regular.
  const std::string out = scratch() + "/long_rod.csv";
  const Run r = run({"simulate", "pendulum2", "--q0", "20000,0.1", "--t", "0.01", "--dt", "1e-3", "--out", out});
  INFO(r.err);
  CHECK(r.status == 0);
  const auto rows = read_csv(out, nullptr);
  REQUIRE(rows.size() == 11);
  // free fall of the bob, whatever the coordinates: the rod shortens by g t^2 cos(phi) / 2 ... to first order
  CHECK(rows.back()[1] == Approx(20000.0 - 0.5 * 9.81 * 1e-4 * std::cos(0.1)).epsilon(1e-9));
}

TEST_CASE("gait and walk check their options first; a program built without the gait's runs says so", "[cli]") {
  const std::string out = scratch() + "/gait_runs.csv";
  // bad options: exit 2 in every build, before anything would run
  const Run dt = run({"gait", "tripod15", "--dt", "1"});
  CHECK(dt.status == 2);
  CHECK(dt.err.find("--dt") != std::string::npos);
  const Run steps = run({"walk", "tripod15", "--steps", "0", "--out", out});
  CHECK(steps.status == 2);
  CHECK(steps.err.find("--steps") != std::string::npos);
#if !TRIPODYN_CLI_GAIT_RUNS
  // the sanitized build (-DTRIPODYN_CLI_GAIT_RUNS=OFF): good options, then exit 2 naming the build option
  for (const std::vector<std::string>& args : {std::vector<std::string>{"gait", "tripod15", "--json"},
                                               std::vector<std::string>{"walk", "tripod15", "--steps", "1", "--out", out}}) {
    const Run r = run(args);
    INFO(args[0] << ": " << r.err);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find("TRIPODYN_CLI_GAIT_RUNS=OFF") != std::string::npos);
  }
  CHECK_FALSE(std::ifstream(out).good());
  // reproduce: the gait's figure fails (exit 3, as a figure that fails), saying why
  const Run fig = run({"reproduce", "--out", scratch() + "/gait_runs_figures", "--only", "gait"});
  CHECK(fig.status == 3);
  CHECK(fig.err.find("TRIPODYN_CLI_GAIT_RUNS=OFF") != std::string::npos);
#endif
}

}  // namespace test_cli
