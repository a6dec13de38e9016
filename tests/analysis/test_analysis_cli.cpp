// The JSON contracts of `tripodyn push` and `tripodyn phase-portrait`
// (the last line of stdout), and their bad input: a clear error,
// exit code 2, nothing written. The expected numbers are computed here
// without the analysis layer: the critical push from the energy condition
// and a hand-written Algorithm 1 (pendulum_push_closed_form.hpp), the frozen
// semisimple saddle from its centre of mass and inertia about the foot line
// (semisimple_by_hand.hpp), and the centre-gain interval's ends -D_00/D_02
// (alpha = 0) and -g'_phi/g'_theta (gamma' = 0) from the generated D and
// central differences of the generated g.

#include <catch2/catch.hpp>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pendulum_push_closed_form.hpp"
#include "process_helpers.hpp"
#include "semisimple.hpp"
#include "semisimple_balance_by_hand.hpp"
#include "semisimple_by_hand.hpp"

namespace test_analysis_cli {

#ifndef TRIPODYN_EXE
#error "TRIPODYN_EXE must name the tripodyn binary"
#endif

using nlohmann::json;
using tripodyn::test::TempDir;

namespace {

struct Result {
  int status;
  std::string out, err;
  json last;
};

Result run_tripodyn(std::vector<std::string> args) {
  TempDir scratch("tripodyn-analysis-cli");
  args.insert(args.begin(), TRIPODYN_EXE);
  const auto r = tripodyn::test::run(args, scratch.path);
  Result res{r.status, r.out, r.err, json()};
  const auto end = r.out.find_last_not_of('\n');
  if (end != std::string::npos) {
    const auto start = r.out.find_last_of('\n', end);
    const std::string line = r.out.substr(start == std::string::npos ? 0 : start + 1, end - (start == std::string::npos ? 0 : start + 1) + 1);
    res.last = json::parse(line, nullptr, false);
  }
  return res;
}

bool empty_dir(const std::filesystem::path& p) { return std::filesystem::directory_iterator(p) == std::filesystem::directory_iterator(); }

}  // namespace

TEST_CASE("push contract: f_star of Euler and dopri5", "[analysis][cli]") {
  const auto r = run_tripodyn({"push", "pendulum2", "--d", "0.9", "--phi0", "0.7853981633974483", "--duration", "0.5", "--critical", "--json"});
  INFO(r.err);
  REQUIRE(r.status == 0);
  REQUIRE(r.last.is_object());
  const double fe = r.last["f_star"]["euler"], fa = r.last["f_star"]["dopri5"];
  const tripodyn::test::PendulumPush closed_form{};  // d = 0.9, m = 1, g = 9.81, phi0 = pi/4, T = 0.5
  CHECK(fa == Approx(closed_form.critical_push()).margin(1e-6));
  CHECK(fe == Approx(closed_form.critical_push_euler(1e-10)).margin(1e-6));
  // the forces of Fig. 4.9: below f* the pendulum falls back, above it tips over
  for (const auto& f : r.last["forces"]) {
    const double F = f["f"];
    CHECK(f["dopri5_crosses"].get<bool>() == (F > fa));
    CHECK(f["euler_crosses"].get<bool>() == (F > fe));
  }
}

TEST_CASE("phase-portrait contract: leg C frozen gives one saddle", "[analysis][cli]") {
  const auto r = run_tripodyn({"phase-portrait", "semisimple", "--frozen", "0,0.5235987755982988", "--json"});
  INFO(r.err);
  REQUIRE(r.status == 0);
  REQUIRE(r.last["equilibria"].size() == 1);
  const auto& e = r.last["equilibria"][0];
  CHECK(e["type"] == "saddle");
  REQUIRE(e["eigenvalues"].size() == 2);
  CHECK(e["eigenvalues"][0].is_number());
  CHECK(e["eigenvalues"][0].get<double>() == Approx(-e["eigenvalues"][1].get<double>()));
  const auto by_hand = tripodyn::test::semisimple_frozen_by_hand(tripodyn::models::semisimple::Params{}, M_PI / 6);
  CHECK(e["s"].get<double>() == Approx(by_hand.phi0).epsilon(1e-9));
  CHECK(std::fabs(e["eigenvalues"][0].get<double>()) == Approx(by_hand.rate).epsilon(1e-7));
}

TEST_CASE("phase-portrait contract: centre gains of the linear constraint", "[analysis][cli]") {
  const auto r = run_tripodyn({"phase-portrait", "semisimple", "--constraint", "linear", "--coordinate", "theta2c",
                           "--through-equilibrium", "--centre-gains", "--json"});
  INFO(r.err);
  REQUIRE(r.status == 0);
  REQUIRE(r.last["centre_interval"].size() == 2);
  const double lo = r.last["centre_interval"][0], hi = r.last["centre_interval"][1];
  // the ends by hand, at the frozen equilibrium s* (theta1c = 0, theta2c = pi/6)
  using M = tripodyn::models::semisimple;
  const double s_star = tripodyn::test::semisimple_frozen_by_hand(M::Params{}, M_PI / 6).phi0;
  const M::Constants k = M::constants(M::Params{});
  const auto generated = [&](const Eigen::Vector3d& q, Eigen::Matrix3d& D, Eigen::Vector3d& g) {
    M::Trig t;
    M::trig(q.data(), t);
    M::mass_matrix(t, q.data(), k, D.data());
    M::gravity(t, q.data(), k, g.data());
  };
  const Eigen::Vector3d q(s_star, 0.0, M_PI / 6);
  Eigen::Matrix3d D;
  Eigen::Vector3d g;
  generated(q, D, g);
  const auto dg0 = [&](int j) {  // d g_phi0 / d q_j, central difference
    const double h = 1e-6;
    Eigen::Matrix3d Dp, Dm;
    Eigen::Vector3d gp, gm;
    generated(q + h * Eigen::Vector3d::Unit(j), Dp, gp);
    generated(q - h * Eigen::Vector3d::Unit(j), Dm, gm);
    return (gp[0] - gm[0]) / (2 * h);
  };
  const double k_alpha = -D(0, 0) / D(0, 2), k_gamma = -dg0(0) / dg0(2);
  CHECK(lo == Approx(std::min(k_alpha, k_gamma)).epsilon(1e-6));
  CHECK(hi == Approx(std::max(k_alpha, k_gamma)).epsilon(1e-6));
  CHECK(r.last["ends"]["lo"]["gain"].get<double>() == lo);
  CHECK(r.last["ends"]["hi"]["gain"].get<double>() == hi);
  // which end is which: alpha = 0 at k_alpha, gamma' = 0 at k_gamma
  const std::string what_alpha = r.last["ends"][k_alpha < k_gamma ? "lo" : "hi"]["what"];
  const std::string what_gamma = r.last["ends"][k_alpha < k_gamma ? "hi" : "lo"]["what"];
  CHECK(what_alpha.rfind("alpha(s*) = 0", 0) == 0);
  CHECK(what_gamma.rfind("gamma'(s*) = 0", 0) == 0);
  // the default gain 0 lies outside: a saddle; a gain inside gives a centre with [re, im] eigenvalue pairs
  CHECK(r.last["equilibria"].at(0)["type"] == "saddle");
  const double mid = 0.5 * (lo + hi);
  const auto c = run_tripodyn({"phase-portrait", "semisimple", "--constraint", "linear", "--coordinate", "theta2c",
                           "--through-equilibrium", "--gain", std::to_string(mid), "--range",
                               std::to_string(s_star - 0.0005) + "," + std::to_string(s_star + 0.0005), "--json"});
  REQUIRE(c.status == 0);
  bool centre = false;
  for (const auto& e : c.last["equilibria"])
    if (e["type"] == "centre") {
      centre = true;
      CHECK(e["eigenvalues"][0].is_array());
      CHECK(e["eigenvalues"][0][0].get<double>() == 0.0);
    }
  CHECK(centre);
}

TEST_CASE("analysis commands: bad input is exit 2 with nothing written", "[analysis][cli]") {
  TempDir out("tripodyn-analysis-out");
  const std::string dir = out.path.string();
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases{
      {{"phase-portrait", "semisimple", "--frozen", "0,0.5,0.1", "--out-dir", dir}, "--frozen: expected 2 values"},
      {{"phase-portrait", "leg3", "--out-dir", dir}, "has no passive coordinate"},
      {{"phase-portrait", "tripod15", "--out-dir", dir}, "6 passive coordinates"},
      {{"phase-portrait", "semisimple", "--constraint", "lagrange", "--coordinate", "theta2c", "--from", "-0.5,0.3",
        "--to", "-0.3,0.8", "--k3", "1", "--range", "-0.6,-0.3", "--out-dir", dir},
       "leaves the constraint's domain"},
      {{"phase-portrait", "semisimple", "--constraint", "lagrange", "--coordinate", "theta2c", "--from", "-0.5,0.3",
        "--to", "-0.3,0.8", "--k3", "1", "--start", "-0.2,0", "--out-dir", dir},
       "outside the constraint's domain"},
      {{"phase-portrait", "semisimple", "--constraint", "linear", "--coordinate", "phi0", "--through-equilibrium", "--out-dir", dir},
       "is the passive coordinate"},
      {{"phase-portrait", "semisimple", "--constraint", "linear", "--coordinate", "knee", "--through-equilibrium", "--out-dir", dir},
       "has no coordinate 'knee'"},
      {{"phase-portrait", "semisimple", "--constraint", "spline", "--out-dir", dir}, "unknown kind 'spline'"},
      {{"phase-portrait", "semisimple", "--centre-gains", "--out-dir", dir}, "belong to --constraint linear"},
      {{"push", "pendulum2", "--phi0", "0.7", "--out-dir", dir}, "missing --d VALUE"},
      {{"push", "pendulum2", "--d", "0.9", "--phi1", "0.2", "--phi0", "0.7", "--out-dir", dir}, "is the passive coordinate"},
      {{"push", "leg3", "--phi0", "0.7", "--out-dir", dir}, "has no passive coordinate"},
      {{"push", "pendulum2", "--d", "0.9", "--phi0", "0.7", "--steps", "1.5", "--out-dir", dir}, "--steps"},
      {{"reproduce", "--out", dir, "--only", "9.99"}, "no figure '9.99'"},
      // the balance curve exists only for phi0 in [-0.533, -0.248]
      {{"phase-portrait", "semisimple", "--constraint", "balance", "--coordinate", "theta2c", "--start", "-0.1,0", "--out-dir", dir},
       "outside the constraint's domain"},
      {{"phase-portrait", "semisimple", "--constraint", "balance", "--coordinate", "theta2c", "--range", "-0.6,-0.3", "--out-dir", dir},
       "leaves the constraint's domain"},
      {{"phase-portrait", "semisimple", "--constraint", "balance", "--out-dir", dir}, "--coordinate: the constrained coordinate is required"},
      // pendulum2's posture has the rod length 0: no inertia in phi1
      {{"phase-portrait", "pendulum2", "--out-dir", dir}, "mass matrix is singular in phi1"},
      {{"push", "pendulum2", "--d", "0", "--phi0", "0.7", "--critical", "--out-dir", dir}, "mass matrix is singular in phi1"},
  };
  for (const auto& c : cases) {
    const auto r = run_tripodyn(c.args);
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find(c.message) != std::string::npos);
    CHECK(r.err.find('\n') == r.err.size() - 1);  // one line
    CHECK(empty_dir(out.path));
  }
}

TEST_CASE("phase-portrait writes its CSV and PNG", "[analysis][cli]") {
  TempDir out("tripodyn-analysis-out");
  const auto r = run_tripodyn({"phase-portrait", "semisimple", "--out-dir", out.path.string(), "--json"});
  INFO(r.err);
  REQUIRE(r.status == 0);
  REQUIRE(r.last["files"].size() >= 2);
  for (const auto& f : r.last["files"]) {
    const std::string path = f.get<std::string>(), text = tripodyn::test::slurp(path);
    INFO(path);
    if (path.size() > 4 && path.substr(path.size() - 4) == ".png")
      CHECK(text.rfind("\x89PNG", 0) == 0);
    else
      CHECK(tripodyn::test::lines_of(text).size() >= 2);  // a header and at least one row
  }
  CHECK(r.last["files"][0].get<std::string>().find(".png") != std::string::npos);
  // nothing but the listed files (no temporaries left behind)
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(out.path)) ++n;
  CHECK(n == r.last["files"].size());
}

TEST_CASE("reproduce: a progress line per figure, every listed file written, nothing else", "[analysis][cli]") {
  TempDir out("tripodyn-reproduce-out");
  const std::string dir = (out.path / "figures").string();  // created by reproduce
  const auto r = run_tripodyn({"reproduce", "--out", dir, "--only", "3.12,3.13b,3.13t,4.9,4.11b,4.14", "--json"});
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("[1/6] Fig. 3.12") != std::string::npos);
  CHECK(r.out.find("[2/6] Fig. 3.13b") != std::string::npos);
  CHECK(r.out.find("[3/6] Fig. 3.13t") != std::string::npos);
  CHECK(r.out.find("[4/6] Fig. 4.9") != std::string::npos);
  CHECK(r.out.find("[5/6] Fig. 4.11b") != std::string::npos);
  CHECK(r.out.find("[6/6] Fig. 4.14") != std::string::npos);
  REQUIRE(r.last.contains("3.12"));
  REQUIRE(r.last.contains("4.9"));
  std::size_t listed = 1;  // results.json
  for (const auto& [id, fig] : r.last.items())
    for (const auto& f : fig["files"]) {
      CHECK(std::filesystem::file_size(f.get<std::string>()) > 0);
      ++listed;
    }
  std::size_t present = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++present;
  CHECK(present == listed);
  // the numbers it keeps are the commands' own: the push figure's f* is the contract's
  const double f_star = r.last["4.9"]["numbers"]["f_star"]["dopri5"];
  CHECK(f_star == Approx(tripodyn::test::PendulumPush{}.critical_push()).margin(1e-6));
  // with the whole tripod's mass: f/m is all the pendulum's equation sees, so f* = m times the 1 kg closed form
  for (const auto& t : r.last["4.9"]["numbers"]["tripod_mass"]) {
    const double mass = t["mass"].get<double>();
    INFO("mass " << mass);
    CHECK(t["f_star"].get<double>() == Approx(mass * tripodyn::test::PendulumPush{}.critical_push()).epsilon(1e-8));
    CHECK(t["kick_torque_about_foot_line"].get<double>() == Approx(0.9 * t["f_star"].get<double>()).epsilon(1e-12));
    // the kick at foot C, vertical, at the symmetric stance (theta2 = pi/6, theta3 = pi/3: the shank vertical): the
    // foot line is 1.5 (r + d1 + d2 cos(pi/6)) from foot C, and only the hip pitch has an arm, d2 cos(pi/6)
    const bool prototype = mass > 5;
    const double d1 = prototype ? 0.04 : 0.1, d2 = prototype ? 0.2 : 0.4, arm = d2 * std::cos(M_PI / 6);
    const double n = 0.9 * t["f_star"].get<double>() / (1.5 * (0.12 + d1 + arm));
    CHECK(t["kick"]["normal_force_foot_C"].get<double>() == Approx(n).epsilon(1e-10));
    CHECK(std::abs(t["kick"]["leg_C_torques"][1].get<double>()) == Approx(n * arm).epsilon(1e-10));
    CHECK(std::abs(t["kick"]["leg_C_torques"][2].get<double>()) < 1e-9 * n);
  }
  CHECK(r.last["4.9"]["numbers"]["tripod_mass"][0]["f_star"].get<double>() == Approx(38.28).margin(0.01));

  // the thesis' origin of the tilt: the platform centre above the foot line, atan2(-rho/2, h) in the model's tilt
  const tripodyn::models::semisimple::Params p{};
  const tripodyn::test::SemisimpleBalanceByHand<tripodyn::models::semisimple::Params> hand{p};
  const double origin = std::atan2(-hand.rho() / 2, hand.h());
  CHECK(r.last["3.12"]["numbers"]["thesis_origin_phi0"].get<double>() == Approx(origin).margin(1e-9));
  CHECK(r.last["3.12"]["numbers"]["saddle_from_thesis_origin"].get<double>() ==
        Approx(tripodyn::test::semisimple_frozen_by_hand(p, M_PI / 6).phi0 - origin).margin(1e-9));
  CHECK(origin == Approx(-0.441).margin(1e-3));
  CHECK(hand.rho() / 2 == Approx(0.283).margin(1e-3));

  // Fig. 4.14: the tilts the prototype's hip pitch limit (models/prototype.urdf) can hold, by hand
  const auto& b = r.last["4.14"]["numbers"];
  const std::string urdf = tripodyn::test::slurp("models/prototype.urdf");
  const auto joint = urdf.find("name=\"C_hip_pitch\"");
  REQUIRE(joint != std::string::npos);
  const auto limit = urdf.find("upper=\"", joint);
  const double upper = std::stod(urdf.substr(limit + 7));
  CHECK(b["hip_pitch_limit"].get<double>() == upper);
  double lo = INFINITY, hi = -INFINITY;
  for (int j = 0; j <= 100000; ++j) {
    const double phi = hand.psi(-upper + 2 * upper * j / 100000);
    lo = std::min(lo, phi);
    hi = std::max(hi, phi);
  }
  CHECK(b["reachable_phi0"][0].get<double>() == Approx(lo).margin(1e-6));
  CHECK(b["reachable_phi0"][1].get<double>() == Approx(hi).margin(1e-6));
  CHECK(hi == Approx(-0.343).margin(1e-3));
  CHECK(b["domain_from_thesis_origin"][0].get<double>() == Approx(-0.092).margin(1e-3));
  CHECK(b["domain_from_thesis_origin"][1].get<double>() == Approx(0.193).margin(1e-3));

  // Fig. 3.13b: along the whole balance branch, by hand (g_phi = g (my cos phi - mz sin phi) about the foot line):
  // d g_phi/d phi0 = -g (my sin phi + mz cos phi), d g_phi/d theta2c = g mk d2 sin(theta2c + phi0)
  const auto& k = r.last["3.13b"]["numbers"];
  double min_D = INFINITY, max_g = -INFINITY, min_ratio = INFINITY;
  const double th_a = k["branch_theta2c"][0].get<double>(), th_b = k["branch_theta2c"][1].get<double>();
  CHECK(th_b == Approx(0.533).margin(1e-3));  // the lower fold (the frozen equilibrium, pi/6, lies just inside)
  CHECK(th_a == Approx(-2.894).margin(1e-3));
  for (int i = 1; i < 4000; ++i) {
    const double th = th_a + (th_b - th_a) * i / 4000, phi = hand.psi(th);
    double my, mz;
    hand.moments(th, my, mz);
    const double g_phi = -p.g * (my * std::sin(phi) + mz * std::cos(phi)), g_th = p.g * p.mk * p.d2 * std::sin(th + phi);
    const double k_alpha = -hand.D_pp(th) / hand.D_pt(th), k_gamma = -g_phi / g_th;
    min_D = std::min(min_D, hand.D_pt(th));
    max_g = std::max(max_g, g_th);
    min_ratio = std::min(min_ratio, k_gamma / k_alpha);
  }
  CHECK(min_D > 0);
  CHECK(max_g < 0);
  CHECK(k["min_D_phi_theta"].get<double>() > 0);
  CHECK(k["max_dg_phi_dtheta2c"].get<double>() < 0);
  CHECK(k["min_k_gamma_over_k_alpha"].get<double>() == Approx(min_ratio).epsilon(1e-4));
  CHECK(min_ratio == Approx(1.354).margin(1e-3));

  // Fig. 4.11b: the thesis' eq. B.2 on the corrected model. Its domain is the thesis' own eq. B.5 (Maple's numbers);
  // it does not balance the corrected model, and both runs leave the domain within the 5 s
  const auto& b2 = r.last["4.11b"]["numbers"];
  CHECK(b2["domain_from_thesis_origin"][0].get<double>() == Approx(-0.04520849592).margin(1e-8));
  CHECK(b2["domain_from_thesis_origin"][1].get<double>() == Approx(0.1886019406).margin(1e-8));
  CHECK(b2["max_abs_gamma"].get<double>() > 0.1);
  for (const auto& run : b2["runs"]) {
    CHECK(run["stop"] == "stopped by the caller's condition");  // within 1e-3 rad of a domain end
    CHECK(run["t_stop"].get<double>() < 5.0);
  }

  // Fig. 3.13t: the thesis' Fig. 3.13, its eq. B.2 generator's portrait. Eq. B.2 written out here (thesis App. B.2,
  // theta2c = -x + acos X(x), x the thesis' tilt); by hand, the equilibrium is where the centre of mass is over the
  // foot line (g_phi = 0) and alpha = D_pp + D_pt dtheta2c/dphi0 vanishes where the planar inertias say
  const auto& t13 = r.last["3.13t"]["numbers"];
  const double m = p.mk, sq3 = std::sqrt(3.0), sq2 = std::sqrt(2.0), sq6 = std::sqrt(6.0), b5163 = std::sqrt(5163.0);
  const auto theta_b2 = [&](double x) {
    const double X = ((100 * sq3 * p.d2 * m + 2 * b5163 * p.M + 4 * b5163 * m + 400 * p.d1 * m) * std::sin(x) +
                      (-75 * sq2 * p.d2 * m + 50 * sq2 * m * p.r - 25 * sq6 * p.d2 * m - 50 * sq6 * m * p.r + 200 * m * p.r) *
                          std::cos(x)) / (200 * p.d2 * m);
    return -x + std::acos(X);
  };
  const auto g_phi = [&](double phi) {
    double my, mz;
    hand.moments(theta_b2(phi - origin), my, mz);
    return my * std::cos(phi) - mz * std::sin(phi);  // moment of the weight about the foot line, over g
  };
  const auto alpha_phi = [&](double phi) {
    const double e = 1e-6, th = theta_b2(phi - origin);
    return hand.D_pp(th) + hand.D_pt(th) * (theta_b2(phi - origin + e) - theta_b2(phi - origin - e)) / (2 * e);
  };
  const auto root = [](auto f, double a, double c) {
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (a + c);
      ((f(a) < 0) == (f(mid) < 0) ? a : c) = mid;
    }
    return 0.5 * (a + c);
  };
  REQUIRE(t13["equilibria"].size() == 1);
  CHECK(t13["equilibria"][0]["type"] == "saddle");
  const double saddle = root(g_phi, origin - 0.04, origin + 0.1);
  CHECK(t13["equilibria"][0]["s"].get<double>() == Approx(saddle).margin(1e-7));
  CHECK(t13["equilibria_from_thesis_origin"][0]["phi0_from_thesis_origin"].get<double>() == Approx(0.0344).margin(1e-4));
  REQUIRE(t13["singular"].size() == 1);
  CHECK(t13["singular"][0].get<double>() == Approx(root(alpha_phi, origin + 0.1, origin + 0.18)).margin(1e-5));
}

TEST_CASE("phase-portrait --constraint balance: gamma = 0 on the static-balance curve, its domain the extreme balancing tilts",
          "[analysis][cli]") {
  const auto r = run_tripodyn({"phase-portrait", "semisimple", "--constraint", "balance", "--coordinate", "theta2c", "--json"});
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.last["constraint"]["kind"] == "balance");
  CHECK(r.last["every_rest_state_is_equilibrium"] == true);
  CHECK(r.last["max_abs_gamma"].get<double>() < 1e-9);
  CHECK(r.last["equilibria"].empty());
  // the domain's ends by hand: the smallest and largest tilt at which some leg C pitch puts the centre of mass
  // over the foot line (a fine scan of the pitch, no generated code)
  const tripodyn::models::semisimple::Params p{};
  double lo = INFINITY, hi = -INFINITY;
  for (int j = 0; j < 200000; ++j) {
    const double phi = tripodyn::test::semisimple_frozen_by_hand(p, -M_PI + 2 * M_PI * j / 200000).phi0;
    lo = std::min(lo, phi);
    hi = std::max(hi, phi);
  }
  const auto& d = r.last["constraint"]["domain"];
  CHECK(d[0].get<double>() == Approx(lo).margin(1e-6));
  CHECK(d[1].get<double>() == Approx(hi).margin(1e-6));
  // the frozen equilibrium (theta2c = pi/6) is on the curve, at the lower end
  CHECK(d[0].get<double>() == Approx(tripodyn::test::semisimple_frozen_by_hand(p, M_PI / 6).phi0).margin(1e-4));

  // the run through the fold (30 % into the band, tilt rate +0.1, 5 s) against the conserved angular momentum
  // about the foot line (a quadrature by hand, no ODE solver)
  const auto& run = r.last["fold_run"];
  CHECK(run["duration"].get<double>() == 5.0);
  const double s0 = run["start"][0].get<double>();
  CHECK(s0 == Approx(lo + 0.3 * (hi - lo)).margin(1e-6));
  CHECK(run["start"][1].get<double>() == 0.1);
  const tripodyn::test::SemisimpleBalanceByHand<tripodyn::models::semisimple::Params> hand{p};
  // the start's hip pitch by hand: the root of psi(th) = s0 on the branch through pi/6 (th in [-2.8, pi/6])
  double a = -2.8, b = M_PI / 6;
  for (int i = 0; i < 100; ++i) {
    const double m = 0.5 * (a + b);
    ((hand.psi(m) - s0) * (hand.psi(b) - s0) > 0 ? b : a) = m;
  }
  const double th0 = 0.5 * (a + b);
  const auto h = tripodyn::test::balance_run_by_hand(hand, th0, 0.1 / hand.d_psi(th0), 5.0);
  INFO("by hand: fold at " << h.t_fold << " s, rate " << h.thd_fold << ", K " << h.kinetic_fold << ", max |tau| "
                           << h.max_torque);
  const auto& f = r.last["fold"];
  CHECK(f["t"].get<double>() == Approx(h.t_fold).margin(1e-6));
  CHECK(f["phi0"].get<double>() == Approx(hi).margin(1e-6));
  CHECK(f["theta2c_rate"].get<double>() == Approx(h.thd_fold).epsilon(1e-6));
  CHECK(f["kinetic_energy"].get<double>() == Approx(h.kinetic_fold).epsilon(1e-6));
  CHECK(r.last["max_abs_torque_theta2c"].get<double>() == Approx(h.max_torque).epsilon(2e-3));
  CHECK(r.last["phi0_reverses"] == true);
  // the numbers the text quotes
  CHECK(h.t_fold == Approx(1.3857).margin(1e-4));
  CHECK(h.kinetic_fold == Approx(1.5315).margin(1e-4));
  CHECK(h.max_torque == Approx(8.09).margin(0.01));
}

}  // namespace test_analysis_cli
