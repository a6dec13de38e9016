// Thesis Fig. 3.14 / eq. 3.112-3.113: the Lagrange motion generator
// θ2c(φ0) from θ2c = q_a at φ0 = s_a to q_b at s_b with curvature k3 (θ1c = 0),
// and the k3 the thesis could not find in closed form: the one for which a
// motion starting at rest at s_a ends at rest at s_b (the integral of motion
// returns to zero), found numerically; the portrait shows that motion.

#include <fmt/format.h>

#include "figures/figure_registry.hpp"
#include "phase_report.hpp"
#include "semisimple.hpp"

namespace tripodyn::cli::figures {

// A named namespace, not an anonymous one: the figures compile as one unity
// unit (runtime/cli/CMakeLists.txt), where the files' helpers must not meet.
namespace fig_3_14_lagrange_k3 {

// Ends: at s_a the leg's posture puts the frozen equilibrium behind the start
// (gravity starts the motion toward s_b), at s_b beyond the end (gravity
// brakes it); k3 shapes the way between.
constexpr double s_a = -0.50, q_a = 1.0, s_b = -0.33, q_b = 2.5;

FigureOutput make(const FigureContext& ctx) {
  using M = tripodyn::models::semisimple;
  PhaseRequest req;
  req.frozen = std::vector<double>{0.0, 0.0};
  req.kind = ConstraintKind::lagrange;
  req.coordinate = "theta2c";
  req.from = std::array<double, 2>{s_a, q_a};
  req.to = std::array<double, 2>{s_b, q_b};
  req.solve_k3 = true;
  req.starts = {{s_a, 0.0}};
  req.t_end = 2.5;  // about one lap of the closed orbit through both rests
  req.out_dir = ctx.out_dir;
  req.prefix = "fig_3_14_lagrange";
  req.title = fmt::format(
      "In place of Fig. 3.14: Lagrange motion generator (eq. 3.112), {{/Symbol q}}_{{2c}} from {:g} at {{/Symbol f}}_0 = {:g} "
      "to {:g} at {:g}, rest to rest",
      q_a, s_a, q_b, s_b);
  PhaseReport<M> rep(M::Params{}, M::passive_coordinates[0], req);
  FigureOutput o;
  o.numbers = rep.run();
  o.files = o.numbers["files"].get<std::vector<std::string>>();
  add_portrait_motion(o, M::name);
  o.summary = fmt::format("theta2c from {:g} at phi0 = {:g} to {:g} at {:g}: rest-to-rest k3 = {} ({} roots of the end "
                          "condition, valid ones reach s_b with alpha of one sign)",
                          q_a, s_a, q_b, s_b, o.numbers["k3"].dump(), o.numbers["k3_roots"].size());
  return o;
}

TRIPODYN_FIGURE(fig_3_14, {"3.14", "semisimple, Lagrange motion generator (eq. 3.112): rest-to-rest k3", make});

}  // namespace fig_3_14_lagrange_k3

}  // namespace tripodyn::cli::figures
