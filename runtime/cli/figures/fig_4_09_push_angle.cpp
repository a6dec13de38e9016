// Thesis Fig. 4.9: φ1(t) of pendulum2 (d = 0.9 m, m = 1) from φ1(0) = π/4 at
// rest, pushed perpendicular to the rod for 0.5 s with f = 8.7 … 8.95 N:
// the thesis' explicit Euler (h = 5e-4, 10 000 steps) beside dopri5.

#include <fmt/format.h>

#include "figures/thesis_push.hpp"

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
  return o;
}

}  // namespace

TRIPODYN_FIGURE(fig_4_09, {"4.9", "pendulum2 push: angle phi1(t), Euler vs dopri5", make});

}  // namespace tripodyn::cli::figures
