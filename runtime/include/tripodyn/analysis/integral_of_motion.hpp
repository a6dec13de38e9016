#pragma once
/// @file analysis/integral_of_motion.hpp
/// The integral of motion of the scalar robot equation (thesis eq. 2.29–2.30).
///
/// Maths. Along a solution, Y(s) = ṡ² obeys dY/ds = 2 s̈ = −2(β Y + γ)/α,
/// a linear first-order equation in s. With
///     B(s) = ∫_{s0}^{s} 2β(τ)/α(τ) dτ,     ψ(a, b) = exp(−∫_a^b 2β/α)  (eq. 2.30),
///     G(s) = ∫_{s0}^{s} e^{B(τ)} 2γ(τ)/α(τ) dτ = ∫_{s0}^{s} ψ(τ, s0) 2γ/α dτ,
/// its solution through (s0, ṡ0) is Y(s) = e^{−B(s)} (ṡ0² − G(s)), and
///     I(s, ṡ, s0, ṡ0) = ṡ² − ψ(s0, s) [ṡ0² − G(s)]        (eq. 2.29)
/// is zero along it. H(s, ṡ) = e^{B(s)} ṡ² + G(s) is constant along every
/// solution (H = ṡ0² at s0): its level sets are the phase curves, and
/// I = e^{−B}(H − ṡ0²).
///
/// Quadrature. B and G are tabulated once at nodes s0 + j h covering the
/// requested range (20-point Gauss–Legendre per panel, Boost.Math: exact
/// for polynomials of degree 39, so ~1e-15 on the short panels of smooth
/// integrands); a query integrates from the nearest node, the inner B(τ) of
/// G's integrand from that panel's start. Every integral spans at most one
/// panel, so the cost per query is about 420 evaluations of α, β, γ.

#include <algorithm>
#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "tripodyn/analysis/reduced_dynamics.hpp"

namespace tripodyn::analysis {

template <GeneratedModel M>
class IntegralOfMotion {
 public:
  /// Reference motion through (s0, ṡ0); queries in [lower, upper] (must contain s0 and lie in the constraint's domain).
  IntegralOfMotion(const ReducedDynamics<M>& rd, double s0, double sd0, double lower, double upper, int panels = 64)
      : rd_(rd), s0_(s0), sd0_(sd0) {
    const auto& c = rd.constraint();
    if (!(lower <= s0 && s0 <= upper)) throw std::invalid_argument("integral of motion: s0 outside [lower, upper]");
    if (!c.contains(lower) || !c.contains(upper))
      throw std::invalid_argument("integral of motion: range outside the constraint's domain");
    h_ = std::max((upper - lower) / panels, 1e-9);
    j_lo_ = -static_cast<int>(std::ceil((s0 - lower) / h_ - 1e-12));
    const int j_hi = static_cast<int>(std::ceil((upper - s0) / h_ - 1e-12));
    nodes_.resize(static_cast<std::size_t>(j_hi - j_lo_ + 1));
    node(0) = {s0, 0.0, 0.0};
    for (int j = 1; j <= j_hi; ++j) node(j) = advance(node(j - 1), node_s(j));
    for (int j = -1; j >= j_lo_; --j) node(j) = advance(node(j + 1), node_s(j));
    lower_ = lower;
    upper_ = upper;
  }

  double s0() const noexcept { return s0_; }
  double sd0() const noexcept { return sd0_; }

  /// B(s) and G(s).
  struct Terms {
    double s, B, G;
  };
  Terms terms(double s) const {
    if (!(s >= lower_ - 1e-12 && s <= upper_ + 1e-12))
      throw std::invalid_argument("integral of motion: s outside the tabulated range");
    int j = static_cast<int>(std::lround((s - s0_) / h_));
    j = std::clamp(j, j_lo_, j_lo_ + static_cast<int>(nodes_.size()) - 1);
    return advance(nodes_[static_cast<std::size_t>(j - j_lo_)], s);
  }
  /// ψ(s0, s) = e^{−B(s)}.
  double psi(double s) const { return std::exp(-terms(s).B); }
  /// ṡ² on the reference motion at s: e^{−B}(ṡ0² − G) (negative where the motion never reaches s).
  double speed_squared(double s) const {
    const Terms t = terms(s);
    return std::exp(-t.B) * (sd0_ * sd0_ - t.G);
  }
  /// I(s, ṡ, s0, ṡ0) of eq. 2.29.
  double value(double s, double sd) const {
    const Terms t = terms(s);
    return sd * sd - std::exp(-t.B) * (sd0_ * sd0_ - t.G);
  }
  /// H(s, ṡ) = e^{B} ṡ² + G: constant on every phase curve.
  double first_integral(double s, double sd) const {
    const Terms t = terms(s);
    return std::exp(t.B) * sd * sd + t.G;
  }

 private:
  Terms& node(int j) { return nodes_[static_cast<std::size_t>(j - j_lo_)]; }
  double node_s(int j) const { return s0_ + h_ * j; }

  double two_beta_over_alpha(double s) const {
    const ReducedCoefficients c = rd_.coefficients(s);
    return 2.0 * c.beta / c.alpha;
  }
  /// From the terms at a to the terms at b (one panel or less).
  Terms advance(const Terms& a, double b) const {
    using GL = boost::math::quadrature::gauss<double, 20>;
    if (b == a.s) return a;
    const auto B_at = [&](double tau) {
      return a.B + GL::integrate([&](double x) { return two_beta_over_alpha(x); }, a.s, tau);
    };
    const double B = B_at(b);
    const double dG = GL::integrate(
        [&](double tau) {
          const ReducedCoefficients c = rd_.coefficients(tau);
          return std::exp(B_at(tau)) * 2.0 * c.gamma / c.alpha;
        },
        a.s, b);
    return {b, B, a.G + dG};
  }

  const ReducedDynamics<M>& rd_;
  double s0_, sd0_, h_ = 0.0, lower_ = 0.0, upper_ = 0.0;
  int j_lo_ = 0;
  std::vector<Terms> nodes_;
};

}  // namespace tripodyn::analysis
