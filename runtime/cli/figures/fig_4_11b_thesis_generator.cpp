// Thesis Fig. 4.11-4.16 with the thesis' own motion generator (App. B.2,
// thesis_b2_generator.hpp) applied to the corrected semisimple model, as
// time runs. On the corrected model it does not balance (γ ≠ 0): the run
// from rest and the one with a positive rate run within a fraction of a
// second to a tilt inside the domain where the reduced inertia vanishes (the
// rate and the hip torque without bound): the tripod falls, as the thesis'
// own Fig. 4.12 and 4.15 show.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "figures/figure_registry.hpp"
#include "figures/motion_page.hpp"
#include "figures/thesis_b2_generator.hpp"
#include "plot_output.hpp"
#include "semisimple.hpp"
#include "tripodyn/analysis/phase_portrait.hpp"

namespace tripodyn::cli::figures {

// A named namespace, not an anonymous one: the figures compile as one unity
// unit (runtime/cli/CMakeLists.txt), where the files' helpers must not meet.
namespace fig_4_11b_thesis_generator {

using M = tripodyn::models::semisimple;

FigureOutput make(const FigureContext& ctx) {
  const M::Params p{};
  const ThesisB2Generator b2 = thesis_b2_generator(p);
  const double origin = b2.origin, lo = b2.lo, hi = b2.hi;
  const analysis::ReducedDynamics<M> rd(p, b2.constraint);
  CsvTable t{{"run", "t", "phi0_from_thesis_origin", "phi0_rate", "theta2c"}, {}, {}, {}};
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  const double s0 = origin + 0.5 * (lo + hi);
  double max_gamma = 0;
  for (int i = 0; i <= 200; ++i) max_gamma = std::max(max_gamma, std::fabs(rd.coefficients(origin + lo + (hi - lo) * i / 200).gamma));
  FigureOutput o;
  for (double rate : {0.0, 0.1}) {
    analysis::TrajectoryOptions opt;
    opt.t_end = 5.0;
    opt.dt = 2e-3;
    opt.abs_tol = opt.rel_tol = 1e-10;
    // run until the reduced inertia has fallen to 5 % of its start (it vanishes inside the domain, where dθ2c/dφ0
    // grows like arccos' slope: there the rate and the torque grow without bound), or to a domain end
    const double a = origin + lo + 1e-3, b = origin + hi - 1e-3, alpha0 = rd.coefficients(s0).alpha;
    const auto tr = analysis::integrate_reduced(rd, s0, rate, opt, analysis::NoForce{}, [&](double, double s, double) {
      return s < a || s > b || std::fabs(rd.coefficients(s).alpha) < 0.05 * std::fabs(alpha0);
    });
    std::vector<double> times;
    std::vector<Vector<M>> qs;
    for (const auto& x : tr.samples) {
      Vector<M> q, dq, ddq;
      rd.constraint().evaluate(x.s, q, dq, ddq);
      t.rows.push_back({rate, x.t, x.s - origin, x.sd, q[2]});
      times.push_back(x.t);
      qs.push_back(q);
    }
    o.pages.push_back(motion_page<M>(ctx.path("fig_4_11b_thesis_generator_rate" + file_number(rate) + ".html"),
                                     fmt::format("Fig. 4.11b: semisimple under the thesis' eq. B.2 generator, start rate {:g} rad/s", rate),
                                     p, std::move(times), std::move(qs)));
    t.block_ends.push_back(t.rows.size() - 1);
    runs.push_back({{"rate0", rate}, {"stop", analysis::to_string(tr.stop)}, {"t_stop", tr.t_stop},
                    {"phi0_end_from_thesis_origin", tr.samples.back().s - origin},
                    {"alpha_end_over_start", rd.coefficients(tr.samples.back().s).alpha / alpha0}});
  }
  const std::string csv = ctx.path("fig_4_11b_thesis_generator.csv"), png = ctx.path("fig_4_11b_thesis_generator.png");
  write_csv(csv, t);
  write_png(png, fmt::format(
      "set title \"The thesis' eq. B.2 generator on the corrected model: {{/Symbol f}}_0(t) from the middle of its domain\"\n"
      "set xlabel 't (s)'\nset ylabel '{{/Symbol f}}_0 from the thesis origin (rad)'\nset grid\n"
      "set key outside bottom center horizontal\nset yrange [{}:{}]\n"
      "plot {} using ($1==0?$2:1/0):3 with lines lw 2 lc 'blue' title 'from rest', "
      "{} using ($1>0?$2:1/0):3 with lines lw 2 lc 'dark-green' title 'initial rate +0.1 rad/s', "
      "{} with lines dt 2 lc 'red' title 'ends of eq. B.5 (|X| = 1)', {} with lines dt 2 lc 'red' notitle\n",
      lo - 0.03, hi + 0.03, gnuplot_file(csv), gnuplot_file(csv), lo, hi));
  o.files.insert(o.files.begin(), {csv, png});
  o.numbers = {{"domain_from_thesis_origin", {lo, hi}}, {"max_abs_gamma", max_gamma}, {"start_from_thesis_origin", s0 - origin},
               {"runs", runs}};
  o.summary = fmt::format("eq. B.2 defined on [{:.6f}, {:.6f}] (thesis: [-0.045208, 0.188602]); on the corrected model "
                          "max |gamma| {:.3f} N m; from rest {} at t = {:.3f} s, with +0.1 rad/s at t = {:.3f} s",
                          lo, hi, max_gamma, runs[0]["stop"].get<std::string>(), runs[0]["t_stop"].get<double>(),
                          runs[1]["t_stop"].get<double>());
  return o;
}

TRIPODYN_FIGURE(fig_4_11b, {"4.11b", "semisimple under the thesis' own eq. B.2 generator (corrected model): it falls", make});

}  // namespace fig_4_11b_thesis_generator

}  // namespace tripodyn::cli::figures
