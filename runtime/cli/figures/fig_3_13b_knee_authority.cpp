// Beside thesis Fig. 3.13: can a linear hip-pitch constraint through *any*
// static-balance point of semisimple give a centre with positive reduced
// inertia? Through a point (φb, θb) of the balance branch, θ2c = θb +
// k (φ0 − φb) gives α = D_φφ + k D_φθ and γ′ = ∂g_φ/∂φ0 + k ∂g_φ/∂θ2c; a
// centre needs γ′/α > 0. With D_φθ > 0 and ∂g_φ/∂θ2c < 0 (checked along the
// branch) α > 0 needs k > k_α = −D_φφ/D_φθ and γ′ > 0 needs k < k_γ =
// −(∂g_φ/∂φ0)/(∂g_φ/∂θ2c); both hold only if k_γ > k_α. The figure draws
// both gains along the whole branch: k_γ < k_α everywhere, so the centres
// ([k_γ, k_α]) all have α < 0.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "figures/figure_registry.hpp"
#include "plot_output.hpp"
#include "semisimple.hpp"
#include "tripodyn/analysis/regular_balance_curve.hpp"

namespace tripodyn::cli::figures {

// A named namespace, not an anonymous one: the figures compile as one unity
// unit (runtime/cli/CMakeLists.txt), where the files' helpers must not meet.
namespace fig_3_13b_knee_authority {

using M = tripodyn::models::semisimple;

FigureOutput make(const FigureContext& ctx) {
  const M::Params p{};
  Data<M> data(p);
  Vector<M> q;
  q << 0.0, 0.0, M_PI / 6;
  // the balance point of the frozen posture: the tilt that balances θ2c = π/6 (Newton on the gravity row)
  for (int it = 0; it < 50; ++it) {
    Vector<M> g;
    Matrix<M> dg;
    compute_trig(data, q);
    M::gravity(data.trig, q.data(), data.constants(), g.data());
    M::gravity_derivative(data.trig, q.data(), data.constants(), dg.data());
    q[0] -= g[0] / dg(0, 0);
  }
  const analysis::RegularBalanceCurve<M> curve(p, 0, q, 2);
  const auto up = curve.fold(1.0), down = curve.fold(-1.0);
  // the branch through π/6: θ2c from the upper fold (θ < π/6) to the lower fold
  const double th_a = up.coordinate < down.coordinate ? up.coordinate : up.coordinate - 2 * M_PI, th_b = down.coordinate;
  CsvTable t{{"theta2c", "phi0", "D_phi_theta", "dg_phi_dtheta2c", "k_alpha_zero", "k_gamma_zero"}, {}, {}, {}};
  double min_D = INFINITY, max_g = -INFINITY, min_ratio = INFINITY, th_ratio = 0;
  const int n = 400;
  for (int i = 1; i < n; ++i) {  // inside the folds (at them ∂g_φ/∂θ2c = 0)
    const double th = th_a + (th_b - th_a) * i / n;
    q[0] = curve.tilt(th);
    q[2] = th;
    compute_mass_matrix(data, q);
    Matrix<M> dg;
    M::gravity_derivative(data.trig, q.data(), data.constants(), dg.data());
    const double k_alpha = -data.D(0, 0) / data.D(0, 2), k_gamma = -dg(0, 0) / dg(0, 2);
    t.rows.push_back({th, q[0], data.D(0, 2), dg(0, 2), k_alpha, k_gamma});
    min_D = std::min(min_D, data.D(0, 2));
    max_g = std::max(max_g, dg(0, 2));
    if (k_gamma / k_alpha < min_ratio) min_ratio = k_gamma / k_alpha, th_ratio = th;
  }
  const std::string csv = ctx.path("fig_3_13b_knee_authority.csv"), png = ctx.path("fig_3_13b_knee_authority.png");
  write_csv(csv, t);
  write_png(png, fmt::format(
      "set title \"Linear hip-pitch gains through every static-balance point of the corrected model\"\n"
      "set xlabel '{{/Symbol f}}_0 at the balance point (rad)'\nset ylabel '-k (rad of hip pitch per rad of tilt)'\n"
      "set logscale y\nset grid\nset key outside bottom center horizontal\n"
      "plot {0} using 2:(-$5):(-$6) with filledcurves fc rgb '#f0d8d8' fs solid 0.5 noborder "
      "title 'centre, {{/Symbol a}} < 0 (k between k_{{/Symbol g}} and k_{{/Symbol a}})', "
      "{0} using 2:(-$5) with lines lw 2 lc 'blue' title 'k_{{/Symbol a}}: {{/Symbol a}} = 0', "
      "{0} using 2:(-$6) with lines lw 2 lc 'red' title 'k_{{/Symbol g}}: d{{/Symbol g}}/d{{/Symbol f}}_0 = 0'\n",
      gnuplot_file(csv)));
  FigureOutput o;
  o.files = {csv, png};
  o.numbers = {{"branch_theta2c", {th_a, th_b}},
               {"min_D_phi_theta", min_D},
               {"max_dg_phi_dtheta2c", max_g},
               {"min_k_gamma_over_k_alpha", min_ratio},
               {"at_theta2c", th_ratio}};
  o.summary = fmt::format("along the balance branch D_phi,theta2c >= {:.4f} > 0, dg_phi/dtheta2c <= {:.4f} < 0, "
                          "k_gamma/k_alpha >= {:.4f} > 1: no centre with alpha > 0",
                          min_D, max_g, min_ratio);
  return o;
}

TRIPODYN_FIGURE(fig_3_13b, {"3.13b", "semisimple: linear hip-pitch gains through every static-balance point", make});

}  // namespace fig_3_13b_knee_authority

}  // namespace tripodyn::cli::figures
