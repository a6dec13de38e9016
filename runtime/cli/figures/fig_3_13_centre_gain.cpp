// In place of thesis Fig. 3.13 (its motion generator came from the wrong
// model): the linear virtual constraint θ2c = π/6 + k1 (φ0 − φ0*) through
// the frozen equilibrium (θ1c = 0), the interval of gains k1 for which the
// equilibrium is a centre, and the portrait at a gain inside it, with the
// α = 0 lines that bound the closed orbits.

#include <fmt/format.h>

#include "figures/figure_registry.hpp"
#include "phase_report.hpp"
#include "semisimple.hpp"

namespace tripodyn::cli::figures {

// A named namespace, not an anonymous one: the figures compile as one unity
// unit (runtime/cli/CMakeLists.txt), where the files' helpers must not meet.
namespace fig_3_13_centre_gain {

FigureOutput make(const FigureContext& ctx) {
  using M = tripodyn::models::semisimple;
  PhaseRequest gains;
  gains.kind = ConstraintKind::linear;
  gains.coordinate = "theta2c";
  gains.through_equilibrium = true;
  gains.centre_gains = true;
  const auto interval = PhaseReport<M>(M::Params{}, M::passive_coordinates[0], gains).run();
  const double lo = interval["centre_interval"][0], hi = interval["centre_interval"][1];
  // a gain inside, twice the alpha = 0 end: the portrait around the centre
  const double k_alpha = std::fabs(lo) < std::fabs(hi) ? lo : hi;
  const double k = 2.0 * k_alpha;
  PhaseRequest req = gains;
  req.centre_gains = false;
  req.gain = k;
  const double s_star = interval["constraint"]["s_star"];
  req.range = std::array<double, 2>{s_star - 0.03, s_star + 0.03};
  req.starts = {{s_star + 0.002, 0.0}, {s_star + 0.004, 0.0}, {s_star + 0.006, 0.0}, {s_star + 0.008, 0.0}};
  req.t_end = 4.0;
  req.out_dir = ctx.out_dir;
  req.prefix = "fig_3_13_centre";
  req.title = fmt::format("In place of Fig. 3.13: {{/Symbol q}}_{{2c}} = {{/Symbol p}}/6 + k_1 ({{/Symbol f}}_0 - {{/Symbol f}}_0*), k_1 = {:.4g}: a centre", k);
  PhaseReport<M> rep(M::Params{}, M::passive_coordinates[0], req);
  FigureOutput o;
  auto portrait = rep.run();
  o.files = portrait["files"].get<std::vector<std::string>>();
  add_portrait_motion(o, M::name);
  o.numbers["centre_gains"] = interval;
  o.numbers["portrait"] = portrait;
  o.summary = fmt::format("centre for k1 in [{:.6g}, {:.6g}]; portrait at k1 = {:.4g}: {} equilibria, alpha = 0 at {}",
                          lo, hi, k, portrait["equilibria"].size(), portrait["singular"].dump());
  return o;
}

TRIPODYN_FIGURE(fig_3_13, {"3.13", "semisimple, linear constraint: the centre gains", make});

}  // namespace fig_3_13_centre_gain

}  // namespace tripodyn::cli::figures
