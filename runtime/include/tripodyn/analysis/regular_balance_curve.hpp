#pragma once
/// @file analysis/regular_balance_curve.hpp
/// The static-balance curve g_s(s, q_c) = 0 (balance_constraint.hpp) in the
/// chart of the constrained coordinate: s = Ψ(q_c), the tilt at which the
/// centre of mass is over the pivot line for that q_c. The chart by s
/// (BalanceCurve) has folds where ∂g_s/∂q_c = 0: there q_c′(s) is infinite,
/// the reduced inertia α = (D Φ′)_s with it, and a motion cannot be
/// continued. In this chart the same curve is regular wherever ∂g_s/∂s ≠ 0
/// (on the upright branch of a tilt about a fixed line ∂g_s/∂s = −m g l,
/// l the centre of mass' distance from the line): Ψ′ = −(∂g_s/∂q_c)/(∂g_s/∂s) is finite,
/// the folds are just the points Ψ′ = 0 where s turns back, and
///
///     α = D_ss Ψ′ + D_sc,   β = (D Φ″ + C(Φ, Φ′) Φ′)_s,   γ = g_s = 0
///
/// stay finite through them, so a motion runs through the fold.
///
/// Ψ is found by Newton's method in s from the last value (bracketed scan
/// as fallback), on the branch where ∂g_s/∂s has the sign it has at the
/// reference; Ψ″ by a central difference of Ψ′. q_c is an angle: Ψ is
/// 2π-periodic in it and the domain is the whole line.

#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "tripodyn/analysis/posture_gravity.hpp"
#include "tripodyn/analysis/virtual_constraint.hpp"
#include "tripodyn/data.hpp"
#include "tripodyn/linearization.hpp"

namespace tripodyn::analysis {

template <DifferentiableModel M>
class RegularBalanceCurve : public PostureGravity<M> {
  using Base = PostureGravity<M>;
  using Base::coordinate_;
  using Base::data_;
  using Base::passive_;
  using Base::q_;
  using Base::configuration;
  using Base::gravity_jacobian;

 public:
  using Vec = Vector<M>;
  using Mat = Matrix<M>;
  using Base::g_s;

  /// The branch through (q_ref[passive], q_ref[coordinate]), which must balance the model (γ = 0 there to 1e-9 of
  /// the gravity row's scale); the other actuated coordinates frozen at q_ref.
  RegularBalanceCurve(const typename M::Params& p, int passive, const Vec& q_ref, int coordinate)
      : Base(p, passive, q_ref, coordinate, "regular balance curve") {
    const double s = q_ref[passive], c = q_ref[coordinate];
    const double scale = std::fabs(gravity_jacobian(s, c)(passive_, passive_)) + 1.0;
    if (!(std::fabs(g_s(s, c)) <= 1e-9 * scale))
      throw std::invalid_argument("regular balance curve: the reference posture is not statically balanced");
    sign_ = dg_ds(s, c) > 0 ? 1 : -1;
    last_c_ = c;
    last_s_ = s;
  }


  /// Ψ(c): the balancing tilt, continuous in c.
  double tilt(double c) const {
    double s = last_s_ + (c - last_c_) * slope_at(last_s_, last_c_);
    if (!std::isfinite(s)) s = last_s_;
    bool ok = false;
    for (int it = 0; it < 50; ++it) {
      const double d = dg_ds(s, c);
      if (!(d * sign_ > 0)) break;  // left the branch
      const double step = g_s(s, c) / d;
      s -= step;
      if (std::fabs(step) < 1e-15 * (1 + std::fabs(s))) {
        ok = true;
        break;
      }
    }
    if (!ok || !(dg_ds(s, c) * sign_ > 0)) s = bracketed(c);
    last_c_ = c;
    last_s_ = s;
    return s;
  }
  /// Ψ′(c) = ds/dc on the curve.
  double tilt_slope(double c) const { return slope_at(tilt(c), c); }

  /// Φ(c), Φ′(c), Φ″(c) as full coordinate vectors (q[coordinate] = c, q[passive] = Ψ(c)).
  void evaluate(double c, Vec& q, Vec& dq, Vec& ddq) const {
    const double s = tilt(c);
    q = q_;
    q[passive_] = s;
    q[coordinate_] = c;
    dq.setZero();
    ddq.setZero();
    dq[coordinate_] = 1.0;
    dq[passive_] = slope_at(s, c);
    const double h = 1e-5;  // Ψ″ by a central difference of Ψ′
    ddq[passive_] = (tilt_slope(c + h) - tilt_slope(c - h)) / (2 * h);
    last_c_ = c;
    last_s_ = s;
  }

  /// The curve as a constraint parametrised by the coordinate (VirtualConstraint::user_chart, the whole line).
  VirtualConstraint<M> constraint() const {
    auto self = std::make_shared<RegularBalanceCurve>(*this);
    return VirtualConstraint<M>::user_chart(
        passive_, coordinate_,
        [self](double c, Vec& q, Vec& dq, Vec& ddq) { self->evaluate(c, q, dq, ddq); },
        -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
  }

  /// A fold: where Ψ has its maximum (sgn = +1) or minimum (sgn = −1) over one period of c.
  struct Fold {
    double coordinate, tilt;
  };
  Fold fold(double sgn) const {
    const int n = 720;
    int best = 0;
    double fbest = -INFINITY;
    for (int j = 0; j < n; ++j) {
      const double f = sgn * tilt(-M_PI + 2 * M_PI * j / n);
      if (f > fbest) fbest = f, best = j;
    }
    const double dc = 2 * M_PI / n, c = -M_PI + dc * best;
    const auto r = boost::math::tools::brent_find_minima([&](double x) { return -sgn * tilt(x); }, c - dc, c + dc, 52);
    return {r.first, tilt(r.first)};
  }


 private:
  double dg_ds(double s, double c) const { return gravity_jacobian(s, c)(passive_, passive_); }
  double slope_at(double s, double c) const {
    const Mat dg = gravity_jacobian(s, c);
    return -dg(passive_, coordinate_) / dg(passive_, passive_);
  }
  /// The root on the branch by a scan of s over one period around the last value, refined with TOMS 748.
  double bracketed(double c) const {
    const int n = 720;
    double a = last_s_ - M_PI, fa = g_s(a, c);
    for (int j = 1; j <= n; ++j) {
      const double b = last_s_ - M_PI + 2 * M_PI * j / n, fb = g_s(b, c);
      if ((fa < 0) != (fb < 0) && (fb - fa) * sign_ > 0) {
        std::uintmax_t it = 200;
        const auto r = boost::math::tools::toms748_solve([&](double x) { return g_s(x, c); }, a, b, fa, fb,
                                                         boost::math::tools::eps_tolerance<double>(52), it);
        return 0.5 * (r.first + r.second);
      }
      a = b;
      fa = fb;
    }
    throw std::runtime_error("regular balance curve: no balancing tilt at " + std::to_string(c));
  }

  int sign_ = -1;
  mutable double last_s_ = 0, last_c_ = 0;
};

}  // namespace tripodyn::analysis
