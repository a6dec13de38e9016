// Hostile input to the analysis commands of `tripodyn` (torques, push,
// phase-portrait, reproduce) and to eval's parameters: no string reaches
// gnuplot as script text, every count and range is bounded before any work,
// no NaN in an output of a successful run, bad input is exit 2 (never 1, the
// I/O class, nor a signal), outputs share one permission mode, and
// `reproduce --only` keeps the other figures' numbers, and torques replaces
// its CSV and plots all together or not at all.

#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "process_helpers.hpp"

namespace test_cli_hostile {

#ifndef TRIPODYN_EXE
#error "TRIPODYN_EXE must name the tripodyn binary"
#endif

namespace fs = std::filesystem;
using nlohmann::json;
using tripodyn::test::TempDir;

namespace {

/// Runs tripodyn in `cwd` (a scratch folder of its own for the captured output).
tripodyn::test::Run tripodyn_in(const fs::path& cwd, std::vector<std::string> args) {
  TempDir capture("tripodyn-hostile-io");
  args.insert(args.begin(), TRIPODYN_EXE);
  // the program runs in cwd: spawn through env -C (no shell)
  args.insert(args.begin(), {"/usr/bin/env", "-C", cwd.string()});
  return tripodyn::test::run(args, capture.path);
}

std::vector<fs::path> files_under(const fs::path& dir) {
  std::vector<fs::path> v;
  for (const auto& e : fs::recursive_directory_iterator(dir)) v.push_back(e.path());
  return v;
}

/// Whether a CSV holds a number that is not finite ("nan", "-nan", "inf").
bool holds_non_finite(const fs::path& csv) {
  static const std::regex bad("(^|,)-?(nan|inf)(,|$)", std::regex::icase);
  std::ifstream in(csv);
  for (std::string line; std::getline(in, line);)
    if (std::regex_search(line, bad)) return true;
  return false;
}

json last_json_line(const std::string& out) {
  const auto end = out.find_last_not_of('\n');
  if (end == std::string::npos) return json();
  const auto start = out.find_last_of('\n', end);
  return json::parse(out.substr(start == std::string::npos ? 0 : start + 1), nullptr, false);
}

}  // namespace

TEST_CASE("strings reach gnuplot as data: titles and paths run no command", "[cli][hostile]") {
  TempDir dir("tripodyn-hostile");
  fs::create_directory(dir.path / "pwned");
  // a backquoted command in a title (gnuplot substitutes backquotes in double-quoted strings)
  const auto t = tripodyn_in(dir.path, {"torques", "three-leg", "--steps", "10", "--out", "o", "--title", "`touch X`"});
  INFO(t.err);
  CHECK(t.status == 0);
  CHECK_FALSE(fs::exists(dir.path / "X"));
  CHECK(fs::exists(dir.path / "o" / "three_leg_torques.png"));
  // a newline and a command after it (one command a line in a gnuplot script)
  const auto p = tripodyn_in(dir.path, {"phase-portrait", "semisimple", "--frozen", "0,0.5235987755982988", "--out-dir",
                                        ".", "--title", "a\nsystem(\"touch Y\")\n'\"`touch Z`\"' @GPVAL_PWD"});
  INFO(p.err);
  CHECK(p.status == 0);
  CHECK_FALSE(fs::exists(dir.path / "Y"));
  CHECK_FALSE(fs::exists(dir.path / "Z"));
  CHECK(fs::exists(dir.path / "semisimple_phase.png"));
  // a folder whose name is one of gnuplot's pipes: '|command' for output, '<command' for data
  const auto o = tripodyn_in(dir.path, {"torques", "three-leg", "--steps", "10", "--out", "|touch pwned"});
  INFO(o.err);
  CHECK(o.status == 0);
  fs::create_directory(dir.path / "<touch pwned");
  const auto d = tripodyn_in(dir.path, {"push", "pendulum2", "--d", "0.9", "--phi0", "0.78", "--steps", "100",
                                        "--out-dir", "<touch pwned"});
  INFO(d.err);
  CHECK(d.status == 0);
  CHECK(files_under(dir.path / "pwned").empty());
  // a title of every byte value but NUL: rendered, nothing run
  std::string all_bytes;
  for (int c = 1; c < 256; ++c) all_bytes.push_back(static_cast<char>(c));
  const auto b = tripodyn_in(dir.path, {"torques", "three-leg", "--steps", "10", "--out", "b", "--title", all_bytes});
  INFO(b.err);
  CHECK(b.status == 0);
  // and no temporary left anywhere
  for (const auto& f : files_under(dir.path)) CHECK(f.filename().string().find(".tmp") == std::string::npos);
}

TEST_CASE("every output of a command has the same permissions", "[cli][hostile]") {
  TempDir dir("tripodyn-hostile");
  const auto r = tripodyn_in(dir.path, {"push", "pendulum2", "--d", "0.9", "--phi0", "0.78", "--steps", "100",
                                        "--out-dir", "."});
  INFO(r.err);
  REQUIRE(r.status == 0);
  std::set<fs::perms> modes;
  for (const auto& f : files_under(dir.path))
    if (f.extension() == ".png" || f.extension() == ".csv") modes.insert(fs::status(f).permissions());
  CHECK(modes.size() == 1);
}

TEST_CASE("count and range options are refused up front with the work they imply", "[cli][hostile]") {
  TempDir dir("tripodyn-hostile");
  struct Case {
    std::vector<std::string> args;
    std::string message_has;
  };
  const std::vector<Case> cases{
      {{"push", "pendulum2", "--d", "0.9", "--phi0", "0.78", "--steps", "10000000"}, "GB"},
      {{"push", "pendulum2", "--d", "0.9", "--phi0", "0.78", "--forces", "1", "--steps", "2000000", "--critical"},
       "--critical"},
      {{"torques", "three-leg", "--steps", "1000000", "--out", "t"}, "MB"},
      {{"phase-portrait", "semisimple", "--range", "-1e300,1e300", "--out-dir", "."}, "MB"},
      {{"phase-portrait", "semisimple", "--grid", "2000,2000", "--out-dir", "."}, "MB"},
      // beyond int: refused before it is converted (found by tripodyn_fuzz_cli_options under UBSan)
      {{"phase-portrait", "semisimple", "--grid", "1e300,5"}, "--grid: whole numbers NS,NSD, each in [2, 2000], got 1e300,5"},
      {{"phase-portrait", "semisimple", "--grid", "41,-3e9"}, "each in [2, 2000]"},
  };
  for (const auto& c : cases) {
    std::string cmd;
    for (const auto& a : c.args) cmd += " " + a;
    INFO("tripodyn" << cmd);
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = tripodyn_in(dir.path, c.args);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find(c.message_has) != std::string::npos);
    CHECK(sec < 10.0);  // refused before the work, not after it
  }
  CHECK(files_under(dir.path).empty());
  // an --only id given many times is made once
  std::vector<std::string> only{"reproduce", "--out", "r", "--only"};
  std::string ids = "4.10";
  for (int i = 0; i < 2000; ++i) ids += ",4.10";
  only.push_back(ids);
  const auto r = tripodyn_in(dir.path, only);
  INFO(r.err);
  CHECK(r.status == 0);
  CHECK(r.out.find("[1/1] Fig. 4.10") != std::string::npos);
}

TEST_CASE("a successful run writes no NaN: rows without a value are left out or empty, or the run fails", "[cli][hostile]") {
  TempDir dir("tripodyn-hostile");
  // the documented phase-portrait example: level sets exist only where the integral allows
  const auto p = tripodyn_in(dir.path, {"phase-portrait", "semisimple", "--frozen", "0,0.5235987755982988", "--out-dir", "."});
  INFO(p.err);
  REQUIRE(p.status == 0);
  // Fig. 4.4's setting: at t = 0 leg C's foot is straight below the hip (u = 0), its rates unbounded
  const auto t = tripodyn_in(dir.path, {"torques", "three-leg", "--theta2-0", "pi/3", "--hc", "1", "--back-leg-only",
                                        "--steps", "20", "--out", "t", "--json"});
  INFO(t.err);
  REQUIRE(t.status == 0);
  CHECK(t.out.find("null") == std::string::npos);
  const auto u = tripodyn_in(dir.path, {"push", "pendulum2", "--d", "0.9", "--phi0", "0.78", "--forces", "20",
                                        "--steps", "2000", "--out-dir", "."});
  INFO(u.err);
  REQUIRE(u.status == 0);
  int csvs = 0;
  for (const auto& f : files_under(dir.path))
    if (f.extension() == ".csv") {
      INFO(f);
      CHECK_FALSE(holds_non_finite(f));
      ++csvs;
    }
  CHECK(csvs >= 8);
  // the --solve-k3 example that --help prints gives a number
  const auto help = tripodyn_in(dir.path, {"phase-portrait", "--help"});
  const auto at = help.out.find("--solve-k3");
  REQUIRE(at != std::string::npos);
  const auto k = tripodyn_in(dir.path, {"phase-portrait", "semisimple", "--frozen", "0,0", "--constraint", "lagrange",
                                        "--coordinate", "theta2c", "--from", "-0.5,1", "--to", "-0.33,2.5", "--solve-k3",
                                        "--json"});
  INFO(k.err);
  CHECK(help.out.find("--frozen 0,0 --constraint lagrange --coordinate theta2c --from -0.5,1 --to -0.33,2.5") !=
        std::string::npos);
  REQUIRE(k.status == 0);
  CHECK(last_json_line(k.out)["k3"].is_number());
  // ends no rest-to-rest motion joins: an error, not "k3 = null"
  const auto none = tripodyn_in(dir.path, {"phase-portrait", "semisimple", "--constraint", "lagrange", "--coordinate",
                                           "theta2c", "--from", "-0.5,0.3", "--to", "-0.3,0.8", "--solve-k3", "--json"});
  CHECK(none.status == 3);
  CHECK(none.out.find("null") == std::string::npos);
  CHECK(none.err.find("--solve-k3") != std::string::npos);
  // a gain beyond double precision: bad input, not 195 "equilibria" of round-off
  const auto g = tripodyn_in(dir.path, {"phase-portrait", "semisimple", "--constraint", "linear", "--coordinate",
                                        "theta2c", "--through-equilibrium", "--gain", "1e300", "--json"});
  INFO(g.err);
  CHECK(g.status == 2);
  CHECK(g.err.find("--gain") != std::string::npos);
}

TEST_CASE("bad input is exit 2 in every analysis command, never the I/O class or a signal", "[cli][hostile]") {
  TempDir dir("tripodyn-hostile");
  const std::vector<std::vector<std::string>> bad{
      {"push", "pendulum2", "--d", "0.9", "--phi0", "1e300"},
      {"push", "pendulum2", "--d", "0.9", "--phi0", "0.78", "--forces", "-1"},
      {"push", "pendulum2", "--d", "0.9", "--phi0", "0.78", "--steps", "0"},
      {"torques", "three-leg", "--mass", "-1", "--out", "t"},
      {"torques", "three-leg", "--steps", "1e300", "--out", "t"},
      {"torques", "three-leg", "--lengths", "0,0.2,0.2", "--out", "t"},
      {"torques", "three-leg", "--lengths", "0.04,0.2", "--out", "t"},
      {"torques", "three-leg", "--lengths", "0.04,1e300,0.2", "--out", "t"},
      {"phase-portrait", "semisimple", "--grid", "1,1"},
      {"phase-portrait", "semisimple", "--t", "1e300"},
      {"phase-portrait", "semisimple", "--range", "1,0"},
      {"reproduce", "--out", "r", "--only", "9.99"},
      {"eval", "leg3", "--q", "0.1,0.2,0.3", "--param", "m1=-1"},
      {"eval", "semisimple", "--q", "0.1,0,0.5", "--param", "mk=-0.5"},
  };
  for (const auto& args : bad) {
    std::string cmd;
    for (const auto& a : args) cmd += " " + a;
    INFO("tripodyn" << cmd);
    const auto r = tripodyn_in(dir.path, args);
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find("error:") != std::string::npos);
  }
  CHECK(files_under(dir.path).empty());
  // values the analysis cannot carry through are the runtime's class (3) or bad input, never I/O
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"push", "pendulum2", "--d", "0.9", "--phi0", "0.78", "--h", "1e-300"},
           {"push", "pendulum2", "--d", "0.9", "--phi0", "0.78", "--phid0", "1e300"},
           {"phase-portrait", "semisimple", "--frozen", "1e300,1e300"}}) {
    const auto r = tripodyn_in(dir.path, args);
    INFO(args[0] << " " << args.back() << ": " << r.err);
    CHECK((r.status == 0 || r.status == 2 || r.status == 3));
  }
  // and a zero mass is still a model (a massless link)
  CHECK(tripodyn_in(dir.path, {"eval", "leg3", "--q", "0.1,0.2,0.3", "--param", "m1=0"}).status == 0);
}

TEST_CASE("reproduce --only keeps the numbers of the other figures in results.json", "[cli][hostile]") {
  TempDir dir("tripodyn-hostile");
  REQUIRE(tripodyn_in(dir.path, {"reproduce", "--out", "r", "--only", "4.9,4.10"}).status == 0);
  const auto r = tripodyn_in(dir.path, {"reproduce", "--out", "r", "--only", "4.10"});
  INFO(r.err);
  REQUIRE(r.status == 0);
  std::ifstream in(dir.path / "r" / "results.json");
  const json j = json::parse(in, nullptr, false);
  REQUIRE(j.is_object());
  CHECK(j.contains("4.9"));
  CHECK(j.contains("4.10"));
  // a results.json that is not one is not replaced
  { std::ofstream(dir.path / "r" / "results.json") << "my notes\n"; }
  const auto n = tripodyn_in(dir.path, {"reproduce", "--out", "r", "--only", "4.10"});
  CHECK(n.status == 2);
  CHECK(tripodyn::test::slurp(dir.path / "r" / "results.json") == "my notes\n");
}

TEST_CASE("dopri5 retries a trial step that overshoots into a non-finite state", "[cli][hostile]") {
  // one output interval of 1000 s: the first trial step is 1000 s long and overflows; the swing itself is bounded
  TempDir dir("tripodyn-hostile");
  const auto r = tripodyn_in(dir.path, {"simulate", "leg3", "--q0", "0.3,0.5,-1", "--t", "1000", "--dt", "1000",
                                        "--integrator", "dopri5", "--out", "s.csv"});
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto lines = tripodyn::test::lines_of(tripodyn::test::slurp(dir.path / "s.csv"));
  REQUIRE(lines.size() == 3);  // header, t = 0, t = 1000
  const auto energy = [](const std::string& row) { return std::stod(row.substr(row.find_last_of(',') + 1)); };
  CHECK(std::stod(lines[2].substr(0, lines[2].find(','))) == 1000.0);
  // no torque, no friction: the energy after 1000 s is the initial one (to the integrator's tolerance)
  CHECK(energy(lines[2]) == Approx(energy(lines[1])).epsilon(1e-5));
}

namespace {

/// The gnuplot that PATH finds (the one every plot here is drawn with).
fs::path real_gnuplot() {
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "/usr/bin:/bin";
  for (std::size_t start = 0; start <= path.size();) {
    const std::size_t end = std::min(path.find(':', start), path.size());
    const fs::path candidate = fs::path(path.substr(start, end - start)) / "gnuplot";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return {};
}

}  // namespace

TEST_CASE("torques writes its CSV and three plots as one set: a failure midway changes none of the old ones",
          "[cli][hostile][atomic]") {
  TempDir dir("tripodyn-set");
  const fs::path gnuplot = real_gnuplot();
  REQUIRE_FALSE(gnuplot.empty());
  // a gnuplot that draws the first plot and fails on the second
  fs::create_directory(dir.path / "bin");
  const fs::path fake = dir.path / "bin" / "gnuplot";
  tripodyn::test::spit(fake, "#!/bin/sh\nn=$(cat \"$0.calls\" 2>/dev/null || echo 0); n=$((n + 1)); echo $n > \"$0.calls\"\n"
             "if [ $n -ge 2 ]; then echo 'fails on purpose' >&2; exit 1; fi\nexec " + gnuplot.string() + " \"$@\"\n");
  fs::permissions(fake, fs::perms::owner_all);
  const std::vector<std::string> names{"three_leg.csv", "three_leg_distance.png", "three_leg_angles.png",
                                       "three_leg_torques.png"};
  fs::create_directory(dir.path / "o");
  for (const auto& n : names) tripodyn::test::spit(dir.path / "o" / n, "the set of an earlier run\n");
  const auto torques = [&](const std::string& path) {
    TempDir capture("tripodyn-set-io");
    return tripodyn::test::run({"/usr/bin/env", "-C", dir.path.string(), "PATH=" + path, TRIPODYN_EXE, "torques",
                                "three-leg", "--steps", "10", "--out", "o"},
                               capture.path);
  };
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "/usr/bin:/bin";
  const auto failed = torques((dir.path / "bin").string() + ":" + path);
  INFO(failed.err);
  CHECK(failed.status == 1);  // an I/O failure, reported
  CHECK(failed.err.find("fails on purpose") != std::string::npos);
  CHECK(tripodyn::test::slurp(dir.path / "bin" / "gnuplot.calls") == "2\n");  // one plot was drawn before it failed
  std::set<std::string> left;
  for (const auto& e : fs::directory_iterator(dir.path / "o")) left.insert(e.path().filename().string());
  CHECK(left == std::set<std::string>(names.begin(), names.end()));  // no staging folder or temporary left
  for (const auto& n : names) CHECK(tripodyn::test::slurp(dir.path / "o" / n) == "the set of an earlier run\n");
  // with the real gnuplot: all four replaced, nothing else left
  const auto done = torques(path);
  INFO(done.err);
  CHECK(done.status == 0);
  left.clear();
  for (const auto& e : fs::directory_iterator(dir.path / "o")) left.insert(e.path().filename().string());
  CHECK(left == std::set<std::string>(names.begin(), names.end()));
  for (const auto& n : names) CHECK(tripodyn::test::slurp(dir.path / "o" / n) != "the set of an earlier run\n");
  for (const auto& n : names)
    if (n.ends_with(".png")) CHECK(tripodyn::test::slurp(dir.path / "o" / n).rfind("\x89PNG", 0) == 0);
}

}  // namespace test_cli_hostile
