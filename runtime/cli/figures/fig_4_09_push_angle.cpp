// Thesis Fig. 4.9: φ1(t) of pendulum2 (d = 0.9 m, m = 1) from φ1(0) = π/4 at
// rest, pushed perpendicular to the rod for 0.5 s with f = 8.7 … 8.95 N:
// the thesis' explicit Euler (h = 5e-4, 10 000 steps) beside dopri5.

#include <fmt/format.h>

#include <stdexcept>

#include "figures/thesis_push.hpp"
#include "tripod15_rt.hpp"
#include "tripodyn/analysis/kick_torques.hpp"
#include "tripodyn/analysis/motor_table.hpp"
#include "tripodyn/analysis/push.hpp"

namespace tripodyn::cli::figures {

// A named namespace, not an anonymous one: the figures compile as one unity
// unit (runtime/cli/CMakeLists.txt), where the files' helpers must not meet.
namespace fig_4_09_push_angle {

FigureOutput make(const FigureContext& ctx) {
  PushRequest req = thesis_push_request(ctx, "fig_4_09_push");
  req.critical = true;
  req.plot_phase = false;
  FigureOutput o = run_thesis_push(req);
  const auto& r = o.numbers;
  std::string crosses;
  for (const auto& f : r["forces"])
    crosses += fmt::format(" {:g} N: {}/{};", f["f"].get<double>(), f["euler_crosses"].get<bool>() ? "over" : "back",
                           f["dopri5_crosses"].get<bool>() ? "over" : "back");
  o.summary = fmt::format("f* = {:.6f} N (Euler), {:.6f} N (dopri5); Euler/dopri5:{}", r["f_star"]["euler"].get<double>(),
                          r["f_star"]["dopri5"].get<double>(), crosses);
  o.summary.pop_back();
  // the push pendulum with the whole tripod's mass: m d² φ̈ − m g d sin φ = −f d scales f* with m; the kick that
  // gives its moment f* d about the A-B foot line, as leg C's joint torques at the stance posture (kick_torques.hpp)
  using R = tripodyn::models::tripod15_rt;
  R::Params thesis{}, prototype{};
  prototype.M = 3.0;  // models/prototype.urdf: 3 kg platform, links 0.04/0.2/0.2 m
  prototype.d1 = 0.04;
  prototype.d2 = prototype.d3 = 0.2;
  for (const auto& [robot, what] : {std::pair{thesis, "thesis platform 1 kg + the prototype's legs 3 x 1.1 kg"},
                                    std::pair{prototype, "models/prototype.urdf: platform 3 kg + legs 3 x 1.1 kg"}}) {
    using P = tripodyn::models::pendulum2;
    const double mass = robot.M + 3 * (robot.m1 + robot.m2 + robot.m3);
    P::Params p{};
    p.m = mass;
    const analysis::ReducedDynamics<P> rd(p, analysis::VirtualConstraint<P>::frozen(1, Vector<P>(req.frozen[0], 0.0)));
    analysis::PushSetup su;
    su.s0 = req.s0;
    su.duration = req.duration;
    const double f = analysis::PushedPendulum<P>(rd, 0, su).critical_accurate(1.0, 1e-9).f_star;
    const double moment = f * req.frozen[0];
    const analysis::KickTorques kick = analysis::kick_torques<R>(robot, moment);
    if (!kick.ok()) throw std::runtime_error("kick torques: " + kick.message);
    const double worst = kick.tau.cwiseAbs().maxCoeff();
    o.numbers["tripod_mass"].push_back(
        {{"mass", mass}, {"what", what}, {"f_star", f}, {"kick_torque_about_foot_line", moment},
         {"kick", {{"foot_line_distance", kick.foot_line_distance}, {"normal_force_foot_C", kick.normal_force},
                   {"leg_C_torques", {kick.tau(0), kick.tau(1), kick.tau(2)}},
                   {"max_abs_over_T1", worst / analysis::max_working_torque()}}}});
    o.summary += fmt::format("; {:g} kg: f* {:.2f} N, f* d {:.1f} N m, foot C n = {:.1f} N, leg C tau = ({:.2f}, {:.2f}, {:.2f}) N m",
                             mass, f, moment, kick.normal_force, kick.tau(0), kick.tau(1), kick.tau(2));
  }
  return o;
}

TRIPODYN_FIGURE(fig_4_09, {"4.9", "pendulum2 push: angle phi1(t), Euler vs dopri5", make});

}  // namespace fig_4_09_push_angle

}  // namespace tripodyn::cli::figures
