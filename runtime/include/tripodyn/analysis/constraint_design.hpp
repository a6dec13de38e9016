#pragma once
/// @file analysis/constraint_design.hpp
/// Answers to the thesis' open questions of §3.2.5 on a model with one
/// passive coordinate s:
///
/// Centre gains. The linear constraint q_c = q_c0 + k (s − s*) through an
/// equilibrium s* of the frozen posture keeps s* an equilibrium (Φ(s*) is the
/// frozen posture, so γ(s*) = 0 for every k). At s*, Φ′ = e_s + k e_c and
/// Φ″ = 0, so α and γ′ are affine in k:
///     α(s*; k)  = D_ss + k D_sc,
///     γ′(s*; k) = ∂g_s/∂s + k ∂g_s/∂q_c.
/// The equilibrium is a centre iff (γ′/α)(k) > 0 (phase_portrait.hpp), i.e.
/// between or outside the two roots k_γ = −γ′₀/γ′₁ (γ′ = 0: degenerate,
/// eigenvalues 0) and k_α = −α₀/α₁ (α = 0: the reduced dynamics is singular,
/// the eigenvalues ±i√(γ′/α) grow without bound). The two affine pieces are
/// read off the reduced dynamics at k = 0 and k = 1.
///
/// Lagrange k3. For the corrected eq. 3.112 from (s_a, q_a) to (s_b, q_b), a
/// motion from rest at s_a ends at rest at s_b iff ṡ²(s_b) = e^{−B}(0 − G(s_b))
/// = 0 (integral_of_motion.hpp), i.e. G(s_b; k3) = 0, while ṡ² > 0 inside
/// (it gets there) and α keeps its sign (no singular point on the way). The
/// roots of G(s_b; k3) are bracketed by a scan of k3 and refined by TOMS 748.

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "tripodyn/analysis/integral_of_motion.hpp"
#include "tripodyn/analysis/phase_portrait.hpp"

namespace tripodyn::analysis {

struct CentreGains {
  double alpha0 = 0, alpha1 = 0;  ///< α(s*; k) = alpha0 + alpha1 k
  double gp0 = 0, gp1 = 0;        ///< γ′(s*; k) = gp0 + gp1 k
  double k_gamma = NAN;           ///< γ′(s*) = 0 there
  double k_alpha = NAN;           ///< α(s*) = 0 there
  bool bounded = false;           ///< the centre gains form the bounded interval [lo, hi]
  bool any = false;               ///< some gain gives a centre
  double lo = NAN, hi = NAN;      ///< the interval (bounded), or the gap between the two unbounded pieces
};

template <GeneratedModel M>
CentreGains centre_gains(const typename M::Params& p, int passive, const Vector<M>& q_frozen, int coordinate,
                         double s_star) {
  CentreGains g;
  const ReducedDynamics<M> r0(p, VirtualConstraint<M>::linear(passive, q_frozen, coordinate, 0.0, s_star));
  const ReducedDynamics<M> r1(p, VirtualConstraint<M>::linear(passive, q_frozen, coordinate, 1.0, s_star));
  g.alpha0 = r0.coefficients(s_star).alpha;
  g.alpha1 = r1.coefficients(s_star).alpha - g.alpha0;
  g.gp0 = gamma_derivative(r0, s_star);
  g.gp1 = gamma_derivative(r1, s_star) - g.gp0;
  g.k_gamma = g.gp1 != 0 ? -g.gp0 / g.gp1 : NAN;
  g.k_alpha = g.alpha1 != 0 ? -g.alpha0 / g.alpha1 : NAN;
  const double lead = g.gp1 * g.alpha1;  // (γ′α)(k) = lead k² + ...: its sign outside the roots
  if (std::isfinite(g.k_gamma) && std::isfinite(g.k_alpha)) {
    g.lo = std::min(g.k_gamma, g.k_alpha);
    g.hi = std::max(g.k_gamma, g.k_alpha);
    g.any = g.lo < g.hi;
    g.bounded = lead < 0;
  } else {
    g.any = true;  // one factor constant: a half line (reported unbounded)
  }
  return g;
}

/// Static balance: the values of s at which some q_c in [c_lo, c_hi] makes γ = 0 (the others frozen).
template <GeneratedModel M>
std::vector<std::pair<double, double>> static_balance_ranges(const typename M::Params& p, int passive,
                                                             const Vector<M>& q_frozen, int coordinate, double s_lo,
                                                             double s_hi, double c_lo, double c_hi, int n_s = 601,
                                                             int n_c = 361) {
  std::vector<std::pair<double, double>> ranges;
  bool in = false;
  for (int i = 0; i < n_s; ++i) {
    const double s = s_lo + (s_hi - s_lo) * i / (n_s - 1);
    double gmin = INFINITY, gmax = -INFINITY;
    for (int j = 0; j < n_c; ++j) {
      Vector<M> q = q_frozen;
      q[coordinate] = c_lo + (c_hi - c_lo) * j / (n_c - 1);
      const ReducedDynamics<M> r(p, VirtualConstraint<M>::frozen(passive, q));
      const double gam = r.coefficients(s).gamma;
      gmin = std::min(gmin, gam);
      gmax = std::max(gmax, gam);
    }
    const bool ok = gmin <= 0 && gmax >= 0;
    if (ok && !in) ranges.push_back({s, s});
    if (ok) ranges.back().second = s;
    in = ok;
  }
  return ranges;
}

struct K3Solution {
  double k3 = NAN;
  double residual = NAN;          ///< ṡ²(s_b) on the motion from rest at s_a
  double min_speed_squared = NAN;  ///< min ṡ² inside (s_a, s_b): > 0, the motion gets there
  bool valid = false;             ///< reaches s_b, α of one sign on the way
};

template <GeneratedModel M>
std::vector<K3Solution> solve_k3(const typename M::Params& p, int passive, const Vector<M>& q_frozen, int coordinate,
                                 double s_a, double q_a, double s_b, double q_b, double k3_lo, double k3_hi,
                                 int n_scan = 161) {
  const auto rd_for = [&](double k3) {
    return ReducedDynamics<M>(p, VirtualConstraint<M>::lagrange(passive, q_frozen, coordinate, s_a, q_a, s_b, q_b, k3));
  };
  const double lo = std::min(s_a, s_b), hi = std::max(s_a, s_b);
  const auto end_value = [&](double k3) {
    const auto rd = rd_for(k3);
    const IntegralOfMotion<M> I(rd, s_a, 0.0, lo, hi, 16);
    return I.terms(s_b).G;  // ṡ²(s_b) = −e^{−B} G: zero iff G = 0
  };
  std::vector<K3Solution> out;
  double prev_k = k3_lo, prev_v = end_value(k3_lo);
  for (int i = 1; i < n_scan; ++i) {
    const double k = k3_lo + (k3_hi - k3_lo) * i / (n_scan - 1);
    const double v = end_value(k);
    // a sign change between finite values (alpha = 0 inside makes G infinite: no root there)
    if (std::isfinite(prev_v) && std::isfinite(v) && (prev_v < 0) != (v < 0)) {
      K3Solution s;
      s.k3 = refine_root(end_value, prev_k, k, prev_v, v);
      // a sign change through a pole of G (alpha = 0 on the way for some k3 between) is no root
      const double at_root = std::isfinite(s.k3) ? end_value(s.k3) : NAN;
      if (!(std::fabs(at_root) <= 1e-8 * std::max(std::fabs(prev_v), std::fabs(v)))) {
        prev_k = k;
        prev_v = v;
        continue;
      }
      const auto rd = rd_for(s.k3);
      const IntegralOfMotion<M> I(rd, s_a, 0.0, lo, hi, 16);
      s.residual = I.speed_squared(s_b);
      s.min_speed_squared = INFINITY;
      for (int j = 1; j < 200; ++j) s.min_speed_squared = std::min(s.min_speed_squared, I.speed_squared(s_a + (s_b - s_a) * j / 200.0));
      const EquilibriumScan scan = find_equilibria(rd, lo, hi, 401);
      s.valid = scan.singular.empty() && s.min_speed_squared > 0 && std::isfinite(s.k3);
      out.push_back(s);
    }
    prev_k = k;
    prev_v = v;
  }
  return out;
}

}  // namespace tripodyn::analysis
