// Thesis Fig. 4.10: the phase portrait of the pushed pendulum2 (normalised
// arrows of the free dynamics after the push, and the four trajectories of
// Fig. 4.9), with the eq. 2.24 Euler error bound beside the measured error.

#include <fmt/format.h>

#include "figures/thesis_push.hpp"

namespace tripodyn::cli::figures {

// A named namespace, not an anonymous one: the figures compile as one unity
// unit (runtime/cli/CMakeLists.txt), where the files' helpers must not meet.
namespace fig_4_10_push_phase {

FigureOutput make(const FigureContext& ctx) {
  PushRequest req = thesis_push_request(ctx, "fig_4_10_push");
  req.plot_angle = false;
  FigureOutput o = run_thesis_push(req);
  std::string angles;
  for (const auto& f : o.numbers["forces"])
    angles += fmt::format(" {:g} N {:.3g} rad;", f["f"].get<double>(), f["euler_error"][1]["angle_at_t"].get<double>());
  angles.pop_back();
  const auto& e = o.numbers["forces"][2]["euler_error"];  // f = 8.9 N
  o.summary = fmt::format("Euler angle error at 5 s:{}; eq. 2.24 bound at 0.5 s {:.3g}, at 5 s {:.3g} (f = 8.9 N)", angles,
                          e[0]["bound_eq_2_24"].get<double>(), e[1]["bound_eq_2_24"].get<double>());
  return o;
}

TRIPODYN_FIGURE(fig_4_10, {"4.10", "pendulum2 push: phase portrait with normalised arrows", make});

}  // namespace fig_4_10_push_phase

}  // namespace tripodyn::cli::figures
