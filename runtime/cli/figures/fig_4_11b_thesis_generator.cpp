// The thesis' own motion generator of App. B.2 applied to the corrected
// semisimple model: eq. B.2 solves the printed gravity row eq. 3.105 (centre
// of mass assumed at the platform centre) for the hip pitch,
//
//   θ2c = −φ + arccos(X(φ)),  X = [100√3 d2 m sin φ − 75√2 d2 m cos φ
//         + 50√2 m r cos φ − 25√6 d2 m cos φ − 50√6 m r cos φ
//         + 2√5163 M sin φ + 4√5163 m sin φ + 400 d1 m sin φ
//         + 200 m r cos φ] / (200 d2 m),
//
// (the arccos is the inverse of eq. 3.105's d2 g m cos(φ0 + θ2c) term; the
// printed eq. B.2 shows only its bracket), φ the thesis' tilt, measured from
// the platform centre above the foot line (thesis_tilt_origin.hpp). Defined
// where |X| ≤ 1, eq. B.5's [−0.0452, 0.1886]. On the corrected model it does
// not balance (γ ≠ 0): the run from rest and the one with a positive rate
// run within a fraction of a second to a tilt inside the domain where the
// reduced inertia vanishes (the rate and the hip torque without bound): the
// tripod falls, as the thesis' own Fig. 4.12 and 4.15 show.

#include <fmt/format.h>

#include <algorithm>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <cstdint>

#include "figures/figure_registry.hpp"
#include "figures/thesis_tilt_origin.hpp"
#include "plot_output.hpp"
#include "semisimple.hpp"
#include "tripodyn/analysis/phase_portrait.hpp"

namespace tripodyn::cli::figures {

namespace {

using M = tripodyn::models::semisimple;

/// X(φ) = A sin φ + B cos φ of eq. B.2 with the model's d1, d2, r, knee mass m and platform mass M.
struct BracketB2 {
  double A, B;
};
BracketB2 coefficients_b2(const M::Params& p) {
  const double m = p.mk, r3 = std::sqrt(3.0), r2 = std::sqrt(2.0), r6 = std::sqrt(6.0), b = std::sqrt(5163.0);
  const double A = 100 * r3 * p.d2 * m + 2 * b * p.M + 4 * b * m + 400 * p.d1 * m;
  const double B = -75 * r2 * p.d2 * m + 50 * r2 * m * p.r - 25 * r6 * p.d2 * m - 50 * r6 * m * p.r + 200 * m * p.r;
  return {A / (200 * p.d2 * m), B / (200 * p.d2 * m)};
}
double bracket_b2(const M::Params& p, double phi) {
  const BracketB2 k = coefficients_b2(p);
  return k.A * std::sin(phi) + k.B * std::cos(phi);
}
/// θ2c = −φ + arccos X and its first two derivatives (X″ = −X).
void theta_b2(const M::Params& p, double phi, double& th, double& d1, double& d2) {
  const BracketB2 k = coefficients_b2(p);
  const double X = std::clamp(k.A * std::sin(phi) + k.B * std::cos(phi), -1.0, 1.0);
  const double dX = k.A * std::cos(phi) - k.B * std::sin(phi), w = std::max(1e-300, 1 - X * X), r = std::sqrt(w);
  th = -phi + std::acos(X);
  d1 = -1 - dX / r;
  d2 = X / r - X * dX * dX / (w * r);
}

/// The end of eq. B.2's domain (|X| = 1) between a (inside) and b (outside).
double domain_end(const M::Params& p, double a, double b) {
  const double target = std::fabs(bracket_b2(p, b)) > 1 && bracket_b2(p, b) > 0 ? 1.0 : -1.0;
  std::uintmax_t it = 200;
  const auto r = boost::math::tools::toms748_solve([&](double x) { return bracket_b2(p, x) - target; }, std::min(a, b),
                                                   std::max(a, b), boost::math::tools::eps_tolerance<double>(50), it);
  return 0.5 * (r.first + r.second);
}

FigureOutput make(const FigureContext& ctx) {
  const M::Params p{};
  const double origin = thesis_tilt_origin();
  // eq. B.5's interval around 0, by a scan for |X| <= 1 and root refinement
  const double lo = domain_end(p, 0.0, -0.3), hi = domain_end(p, 0.0, 0.5);
  const auto f = [p, origin](double s, Vector<M>& q, Vector<M>& dq, Vector<M>& ddq) {
    q[1] = 0.0;
    theta_b2(p, s - origin, q[2], dq[2], ddq[2]);
  };
  const analysis::ReducedDynamics<M> rd(p, analysis::VirtualConstraint<M>::user(0, f, lo + origin, hi + origin));
  CsvTable t{{"run", "t", "phi0_from_thesis_origin", "phi0_rate", "theta2c"}, {}, {}, {}};
  nlohmann::ordered_json runs = nlohmann::ordered_json::array();
  const double s0 = origin + 0.5 * (lo + hi);
  double max_gamma = 0;
  for (int i = 0; i <= 200; ++i) max_gamma = std::max(max_gamma, std::fabs(rd.coefficients(origin + lo + (hi - lo) * i / 200).gamma));
  for (double rate : {0.0, 0.1}) {
    analysis::TrajectoryOptions o;
    o.t_end = 5.0;
    o.dt = 2e-3;
    o.abs_tol = o.rel_tol = 1e-10;
    // run until the reduced inertia has fallen to 5 % of its start (it vanishes inside the domain, where dθ2c/dφ0
    // grows like arccos' slope: there the rate and the torque grow without bound), or to a domain end
    const double a = origin + lo + 1e-3, b = origin + hi - 1e-3, alpha0 = rd.coefficients(s0).alpha;
    const auto tr = analysis::integrate_reduced(rd, s0, rate, o, analysis::NoForce{}, [&](double, double s, double) {
      return s < a || s > b || std::fabs(rd.coefficients(s).alpha) < 0.05 * std::fabs(alpha0);
    });
    for (const auto& x : tr.samples) {
      Vector<M> q, dq, ddq;
      rd.constraint().evaluate(x.s, q, dq, ddq);
      t.rows.push_back({rate, x.t, x.s - origin, x.sd, q[2]});
    }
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
  FigureOutput o;
  o.files = {csv, png};
  o.numbers = {{"domain_from_thesis_origin", {lo, hi}}, {"max_abs_gamma", max_gamma}, {"start_from_thesis_origin", s0 - origin},
               {"runs", runs}};
  o.summary = fmt::format("eq. B.2 defined on [{:.6f}, {:.6f}] (thesis: [-0.045208, 0.188602]); on the corrected model "
                          "max |gamma| {:.3f} N m; from rest {} at t = {:.3f} s, with +0.1 rad/s at t = {:.3f} s",
                          lo, hi, max_gamma, runs[0]["stop"].get<std::string>(), runs[0]["t_stop"].get<double>(),
                          runs[1]["t_stop"].get<double>());
  return o;
}

}  // namespace

TRIPODYN_FIGURE(fig_4_11b, {"4.11b", "semisimple under the thesis' own eq. B.2 generator (corrected model): it falls", make});

}  // namespace tripodyn::cli::figures
