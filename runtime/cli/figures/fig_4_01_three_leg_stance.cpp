// Thesis Fig. 4.1-4.8: the three-leg stance while the back leg moves the
// platform (eq. 3.43-3.46), by `tripodyn torques three-leg`
// (docs/three-leg-stance.md). Each entry runs this same program's
// torques command (one process per figure set: the command owns its CSV,
// plots and checks) and keeps its JSON numbers. The captions' settings:
//   4.1-4.3  theta2_0 = pi/6, theta3_0 = pi/3; the caption's h_C = 0.5 puts the CoP outside the
//            support triangle (the command refuses it), so the triangle the legs stand on
//   4.3c     as 4.1 on the caption's h_C = 0.5, the thesis' own computation with foot C pulling (n_C < 0)
//   4.4-4.6  theta2_0 = theta3_0 = pi/3, h_C = 1 (the caption), the thesis' own computation (leg C only)
//   4.4s     as 4.4 with h_C = 0.5, what the thesis' saved Fig. 4.4-4.6 show (n_C < 0 after t = 1.21 s)
//   4.7      as 4.4 with the extra 1 N in -x
//   4.8      as 4.4 with M = 0.5
//   4.4sw    as 4.4s, the whole robot beside the thesis' method (its static CoP stays inside)
//   4.4b     theta2_0 = pi/3 on a triangle legs A and B can keep (h_C = 0.65, A-B 0.6): whole robot
//   4.1h     as 4.1 with M = 0.5 (what halving the platform mass buys on the thesis' model)
//   4.1p     as 4.1 on the prototype as models/prototype.urdf describes it: M = 3 kg, links 0.04/0.2/0.2 m
//   4.1ph    as 4.1p with M = 1.5 kg

#include <fcntl.h>
#include <fmt/format.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "figures/figure_registry.hpp"
#include "figures/motion_page.hpp"
#include "model_registry.hpp"
#include "tripod15_rt.hpp"
#include "viewer/motion_csv.hpp"

extern char** environ;

namespace tripodyn::cli::figures {

// A named namespace, not an anonymous one: the figures compile as one unity
// unit (runtime/cli/CMakeLists.txt), where the files' helpers must not meet.
namespace fig_4_01_three_leg_stance {

/// Runs this executable with `args`; returns its stdout, throws with its stderr on failure.
std::string run_self(const std::vector<std::string>& args) {
  char out_name[] = "/tmp/tripodyn-figure-XXXXXX", err_name[] = "/tmp/tripodyn-figure-XXXXXX";
  const int out_fd = ::mkstemp(out_name), err_fd = ::mkstemp(err_name);
  if (out_fd < 0 || err_fd < 0) throw std::runtime_error("cannot create a temporary file for the torques command");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out_fd, 1);
  posix_spawn_file_actions_adddup2(&actions, err_fd, 2);
  std::vector<std::string> argv_s{"/proc/self/exe"};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = ::posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  if (rc == 0) ::waitpid(pid, &status, 0);
  ::close(out_fd);
  ::close(err_fd);
  const auto slurp = [](const char* p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  };
  const std::string out = slurp(out_name), err = slurp(err_name);
  ::unlink(out_name);
  ::unlink(err_name);
  if (rc != 0) throw std::runtime_error(fmt::format("cannot run the torques command: {}", std::strerror(rc)));
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(fmt::format("torques command failed: {}", err));
  return out;
}

/// The viewer page of a run on other link lengths ("d1,d2,d3"): the CSV's coordinates and feet's forces drawn
/// with tripod15_rt's links at those lengths.
MotionPage page_at_lengths(const std::string& base, const std::string& title, const std::string& lengths) {
  using R = tripodyn::models::tripod15_rt;
  R::Params p{};
  if (std::sscanf(lengths.c_str(), "%lf,%lf,%lf", &p.d1, &p.d2, &p.d3) != 3)
    throw std::logic_error("three-leg figure: --lengths " + lengths);
  const Motion m = read_motion_csv(base + ".csv", find_model("tripod15"), find_model("tripod15").posture());
  std::vector<Vector<R>> q;
  for (const auto& row : m.q) q.push_back(row);
  return motion_page<R>(base + ".html", title + fmt::format(" (links {} m)", lengths), p, m.t, std::move(q), m.forces);
}

/// One figure set: `tripodyn torques three-leg ARGS --out DIR --prefix PREFIX --title TITLE --json`.
FigureOutput three_leg(const FigureContext& ctx, const std::string& prefix, const std::string& title,
                       std::vector<std::string> args) {
  args.insert(args.begin(), {"torques", "three-leg"});
  for (const auto& a : {std::string("--out"), ctx.out_dir, std::string("--prefix"), prefix, std::string("--title"), title,
                        std::string("--json")})
    args.push_back(a);
  const std::string out = run_self(args);
  const auto end = out.find_last_not_of('\n');
  const auto start = out.find_last_of('\n', end);
  FigureOutput o;
  o.numbers = nlohmann::ordered_json::parse(out.substr(start == std::string::npos ? 0 : start + 1, end - start));
  const std::string base = ctx.path(prefix);
  o.files = {base + ".csv", base + "_distance.png", base + "_angles.png", base + "_torques.png"};
  // a viewer page: tripod15's own links, or (--lengths, baked in tripod15) tripod15_rt's at the run's lengths
  const auto lengths = std::find(args.begin(), args.end(), "--lengths");
  if (lengths == args.end())
    o.motions = {{"tripod15", base + ".csv"}};
  else
    o.pages.push_back(page_at_lengths(base, title, *std::next(lengths)));
  const double motor = o.numbers["motor_working_torque"];
  std::string peaks;
  for (const auto& [method, m] : o.numbers["methods"].items()) {
    double worst = 0.0;
    for (const auto& [joint, v] : m["peak_tau"].items()) worst = std::max(worst, v.get<double>());
    peaks += fmt::format("{}{} {:.3f} N m ({:.2f} T1)", peaks.empty() ? "" : ", ", method, worst, worst / motor);
  }
  o.summary = fmt::format("peak |tau|: {}", peaks);
  return o;
}

FigureOutput fig_4_1(const FigureContext& ctx) {
  return three_leg(ctx, "fig_4_01_three_leg", "Fig. 4.1-4.3 (stance triangle)", {"--theta2-0", "pi/6"});
}
FigureOutput fig_4_1h(const FigureContext& ctx) {
  return three_leg(ctx, "fig_4_01h_three_leg", "Fig. 4.1-4.3, M = 0.5 kg", {"--theta2-0", "pi/6", "--mass", "0.5"});
}
constexpr const char* prototype_lengths = "0.04,0.2,0.2";  // models/prototype.urdf: hip link, thigh, shank
FigureOutput fig_4_1p(const FigureContext& ctx) {
  return three_leg(ctx, "fig_4_01p_three_leg", "Fig. 4.1-4.3 on the prototype (3 kg, 0.2 m links)",
                   {"--theta2-0", "pi/6", "--mass", "3", "--lengths", prototype_lengths});
}
FigureOutput fig_4_1ph(const FigureContext& ctx) {
  return three_leg(ctx, "fig_4_01ph_three_leg", "Fig. 4.1-4.3 on the prototype, M = 1.5 kg",
                   {"--theta2-0", "pi/6", "--mass", "1.5", "--lengths", prototype_lengths});
}
FigureOutput fig_4_4(const FigureContext& ctx) {
  return three_leg(ctx, "fig_4_04_three_leg", "Fig. 4.4-4.6", {"--theta2-0", "pi/3", "--hc", "1", "--back-leg-only"});
}
FigureOutput fig_4_3c(const FigureContext& ctx) {
  return three_leg(ctx, "fig_4_03c_three_leg", "Fig. 4.3, the caption's h_C = 0.5 (foot C pulls)",
                   {"--theta2-0", "pi/6", "--hc", "0.5", "--back-leg-only", "--allow-pull"});
}
FigureOutput fig_4_4s(const FigureContext& ctx) {
  return three_leg(ctx, "fig_4_04s_three_leg", "Fig. 4.4-4.6 as saved (h_C = 0.5)",
                   {"--theta2-0", "pi/3", "--hc", "0.5", "--back-leg-only", "--allow-pull"});
}
FigureOutput fig_4_4sw(const FigureContext& ctx) {
  return three_leg(ctx, "fig_4_04sw_three_leg", "Fig. 4.4-4.6 at h_C = 0.5, whole robot",
                   {"--theta2-0", "pi/3", "--hc", "0.5", "--allow-pull"});
}
FigureOutput fig_4_4b(const FigureContext& ctx) {
  return three_leg(ctx, "fig_4_04b_three_leg", "Fig. 4.4-4.6, whole robot (h_C = 0.65, A-B 0.6)",
                   {"--theta2-0", "pi/3", "--hc", "0.65", "--ab-width", "0.6"});
}
FigureOutput fig_4_7(const FigureContext& ctx) {
  return three_leg(ctx, "fig_4_07_three_leg", "Fig. 4.7 (extra 1 N in -x)",
                   {"--theta2-0", "pi/3", "--hc", "1", "--back-leg-only", "--push", "-1"});
}
FigureOutput fig_4_8(const FigureContext& ctx) {
  return three_leg(ctx, "fig_4_08_three_leg", "Fig. 4.8 (M = 0.5 kg)",
                   {"--theta2-0", "pi/3", "--hc", "1", "--back-leg-only", "--mass", "0.5"});
}

TRIPODYN_FIGURE(fig_4_01, {"4.1", "three-leg stance, pi/6, pi/3 on the stance triangle: CoP distance, angles, torques", fig_4_1});
TRIPODYN_FIGURE(fig_4_01h, {"4.1h", "three-leg stance as 4.1 with M = 0.5 kg", fig_4_1h});
TRIPODYN_FIGURE(fig_4_01p, {"4.1p", "three-leg stance as 4.1 on the prototype (models/prototype.urdf: 3 kg, 0.2 m links)", fig_4_1p});
TRIPODYN_FIGURE(fig_4_01ph, {"4.1ph", "three-leg stance as 4.1p with M = 1.5 kg", fig_4_1ph});
TRIPODYN_FIGURE(fig_4_04, {"4.4", "three-leg stance, pi/3, pi/3, h_C = 1, the thesis' method (leg C)", fig_4_4});
TRIPODYN_FIGURE(fig_4_03c, {"4.3c", "three-leg stance as 4.1 on the caption's h_C = 0.5, the thesis' method, foot C pulling", fig_4_3c});
TRIPODYN_FIGURE(fig_4_04s, {"4.4s", "three-leg stance as 4.4 with h_C = 0.5, as the thesis' saved plots", fig_4_4s});
TRIPODYN_FIGURE(fig_4_04sw, {"4.4sw", "three-leg stance as 4.4s, the whole robot beside the thesis' method", fig_4_4sw});
TRIPODYN_FIGURE(fig_4_04b, {"4.4b", "three-leg stance, pi/3, pi/3 on a reachable triangle, whole robot", fig_4_4b});
TRIPODYN_FIGURE(fig_4_07, {"4.7", "three-leg stance as 4.4 with an extra 1 N in -x", fig_4_7});
TRIPODYN_FIGURE(fig_4_08, {"4.8", "three-leg stance as 4.4 with M = 0.5 kg", fig_4_8});

}  // namespace fig_4_01_three_leg_stance

}  // namespace tripodyn::cli::figures
