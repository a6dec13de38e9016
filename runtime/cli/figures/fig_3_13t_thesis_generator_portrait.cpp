// Thesis Fig. 3.13 itself: the phase portrait of the semisimple two-leg
// stance under the thesis' eq. 3.106 generator (θ2c = f(φ0), written out as
// eq. B.2; thesis_b2_generator.hpp), drawn for the corrected model over eq.
// B.5's domain. The thesis draws a saddle near φ0 = 0.01 from its own origin;
// the generator was derived from the printed gravity row (centre of mass at
// the platform centre), so on the corrected model γ does not vanish along it
// and the portrait is what the model's own α, β, γ under that generator give.

#include <fmt/format.h>

#include "figures/figure_registry.hpp"
#include "figures/thesis_b2_generator.hpp"
#include "phase_report.hpp"
#include "semisimple.hpp"

namespace tripodyn::cli::figures {

// A named namespace, not an anonymous one: the figures compile as one unity
// unit (runtime/cli/CMakeLists.txt), where the files' helpers must not meet.
namespace fig_3_13t_thesis_generator_portrait {

using M = tripodyn::models::semisimple;

FigureOutput make(const FigureContext& ctx) {
  const M::Params p{};
  ThesisB2Generator b2 = thesis_b2_generator(p);
  const double origin = b2.origin, mid = origin + 0.5 * (b2.lo + b2.hi);
  PhaseRequest req;
  req.kind = ConstraintKind::given;
  req.coordinate = "theta2c";
  req.rate_range = std::array<double, 2>{-2.0, 2.0};
  // from rest across the domain, and the middle start of Fig. 4.11b with its +0.1 rad/s
  for (double f : {0.15, 0.35, 0.5, 0.65, 0.85}) req.starts.push_back({origin + b2.lo + f * (b2.hi - b2.lo), 0.0});
  req.starts.push_back({mid, 0.1});
  req.marks = {{mid, 0.0}, {mid, 0.1}};
  req.t_end = 2.0;
  req.out_dir = ctx.out_dir;
  req.prefix = "fig_3_13t_thesis_generator";
  req.title = "Fig. 3.13, corrected model: the thesis' eq. 3.106 (B.2) generator over eq. B.5's domain (the thesis' {/Symbol f}_0 = 0 at -0.441)";
  PhaseReport<M> rep(p, M::passive_coordinates[0], req, std::move(b2.constraint));
  FigureOutput o;
  o.numbers = rep.run();
  o.files = o.numbers["files"].get<std::vector<std::string>>();
  add_portrait_motion(o, M::name);
  o.numbers["thesis_origin_phi0"] = origin;
  o.numbers["domain_from_thesis_origin"] = {b2.lo, b2.hi};
  nlohmann::ordered_json eq = nlohmann::ordered_json::array();
  for (const auto& e : o.numbers["equilibria"])
    eq.push_back({{"type", e["type"]}, {"phi0_from_thesis_origin", e["s"].get<double>() - origin}});
  o.numbers["equilibria_from_thesis_origin"] = eq;
  o.summary = fmt::format("eq. B.2 on [{:.6f}, {:.6f}] from the thesis' origin; equilibria {}; alpha = 0 at {}", b2.lo,
                          b2.hi, eq.dump(), o.numbers["singular"].dump());
  return o;
}

TRIPODYN_FIGURE(fig_3_13t, {"3.13t", "semisimple under the thesis' eq. 3.106 (B.2) generator: the thesis' Fig. 3.13 itself", make});

}  // namespace fig_3_13t_thesis_generator_portrait

}  // namespace tripodyn::cli::figures
