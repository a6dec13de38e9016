// Thesis Fig. 4.9: φ1(t) of pendulum2 (d = 0.9 m, m = 1) from φ1(0) = π/4 at
// rest, pushed perpendicular to the rod for 0.5 s with f = 8.7 … 8.95 N:
// the thesis' explicit Euler (h = 5e-4, 10 000 steps) beside dopri5.

#include <fmt/format.h>

#include "figures/thesis_push.hpp"
#include "tripodyn/analysis/push.hpp"

namespace tripodyn::cli::figures {

namespace {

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
  // the push pendulum with the whole tripod's mass: m d² φ̈ − m g d sin φ = −f d scales f* with m
  for (const auto& [mass, what] : {std::pair{4.3, "thesis platform 1 kg + the prototype's legs 3 x 1.1 kg"},
                                   std::pair{6.3, "models/prototype.urdf: platform 3 kg + legs 3 x 1.1 kg"}}) {
    using P = tripodyn::models::pendulum2;
    P::Params p{};
    p.m = mass;
    const analysis::ReducedDynamics<P> rd(p, analysis::VirtualConstraint<P>::frozen(1, Vector<P>(req.frozen[0], 0.0)));
    analysis::PushSetup su;
    su.s0 = req.s0;
    su.duration = req.duration;
    const double f = analysis::PushedPendulum<P>(rd, 0, su).critical_accurate(1.0, 1e-9).f_star;
    o.numbers["tripod_mass"].push_back(
        {{"mass", mass}, {"what", what}, {"f_star", f}, {"kick_torque_about_foot_line", f * req.frozen[0]}});
    o.summary += fmt::format("; {:g} kg: f* {:.2f} N, f* d {:.1f} N m", mass, f, f * req.frozen[0]);
  }
  return o;
}

}  // namespace

TRIPODYN_FIGURE(fig_4_09, {"4.9", "pendulum2 push: angle phi1(t), Euler vs dopri5", make});

}  // namespace tripodyn::cli::figures
