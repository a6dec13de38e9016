// Thesis Fig. 3.12: the semi-simple two-leg stance with leg C frozen
// (θ1c = 0, θ2c = π/6, the stance legs' posture): an inverted pendulum about
// the A-B foot line, a saddle. The thesis draws it at φ0 = 0; the corrected
// model puts it where the centre of mass is above the foot line.

#include <fmt/format.h>

#include "figures/figure_registry.hpp"
#include "figures/thesis_tilt_origin.hpp"
#include "phase_report.hpp"
#include "semisimple.hpp"

namespace tripodyn::cli::figures {

// A named namespace, not an anonymous one: the figures compile as one unity
// unit (runtime/cli/CMakeLists.txt), where the files' helpers must not meet.
namespace fig_3_12_frozen_saddle {

FigureOutput make(const FigureContext& ctx) {
  using M = tripodyn::models::semisimple;
  PhaseRequest req;
  req.frozen = std::vector<double>{0.0, M_PI / 6};
  req.out_dir = ctx.out_dir;
  req.prefix = "fig_3_12_frozen";
  req.title = "Fig. 3.12, corrected model: semi-simple dynamics, leg C frozen at {/Symbol q}_{1c} = 0, {/Symbol q}_{2c} = {/Symbol p}/6 (a saddle)";
  PhaseReport<M> rep(M::Params{}, M::passive_coordinates[0], req);
  FigureOutput o;
  o.numbers = rep.run();
  o.files = o.numbers["files"].get<std::vector<std::string>>();
  add_portrait_motion(o, M::name);
  const nlohmann::ordered_json e = o.numbers["equilibria"].at(0);  // a copy: the inserts below move the elements
  const double origin = thesis_tilt_origin();
  o.numbers["thesis_origin_phi0"] = origin;
  o.numbers["saddle_from_thesis_origin"] = e["s"].get<double>() - origin;
  o.summary = fmt::format("one {} at phi0 = {:.6f} rad ({:.6f} from the thesis' origin), eigenvalues {}",
                          e["type"].get<std::string>(), e["s"].get<double>(), e["s"].get<double>() - origin,
                          e["eigenvalues"].dump());
  return o;
}

TRIPODYN_FIGURE(fig_3_12, {"3.12", "semisimple, leg C frozen: the saddle", make});

}  // namespace fig_3_12_frozen_saddle

}  // namespace tripodyn::cli::figures
