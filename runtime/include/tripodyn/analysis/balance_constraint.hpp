#pragma once
/// @file analysis/balance_constraint.hpp
/// The static-balance virtual constraint (the thesis' motion generator of
/// App. B.2, eq. B.2): one actuated coordinate q_c = Φ(s) chosen at every s
/// so that the passive row of the gravity vector vanishes,
///
///     γ(s) = g_s(Φ(s)) = 0     (the centre of mass over the foot line),
///
/// the other actuated coordinates frozen. The thesis solved its (wrong)
/// gravity row for θ2c in closed form with Maple; here the root is found
/// numerically from the generated gravity vector, on one branch: the root at
/// which ∂g_s/∂q_c has the sign it has at the reference point (s_ref, q_ref)
/// (normally the frozen posture's equilibrium, which lies on the curve).
///
/// Φ′ = −(∂g_s/∂s)/(∂g_s/∂q_c) by implicit differentiation with the emitted
/// gravity_derivative; Φ″ by a central difference of Φ′. The domain is the
/// interval around s_ref on which the branch exists: its ends are folds of
/// g_s(s, ·) (∂g_s/∂q_c = 0, where Φ′ is infinite), found by bisection on
/// "min_c g_s < 0 < max_c g_s". Outside the domain there is no balancing q_c.
/// Values are reported in (−π, π] (continuous along a branch that does not
/// cross ±π, as semisimple's θ2c branch through π/6 does not).
///
/// With γ ≡ 0 the reduced dynamics is α s̈ + β ṡ² = 0: every state at rest is
/// an equilibrium and ṡ never changes sign (ṡ(s) = ṡ0 e^{−∫β/α}).

#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/roots.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "tripodyn/analysis/posture_gravity.hpp"
#include "tripodyn/analysis/virtual_constraint.hpp"
#include "tripodyn/data.hpp"
#include "tripodyn/linearization.hpp"

namespace tripodyn::analysis {

/// s outside the balance curve's domain, or no balancing value at the reference.
struct BalanceDomainError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

template <DifferentiableModel M>
class BalanceCurve : public PostureGravity<M> {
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

  /// The branch through (s_ref, q_ref[coordinate]) if γ = 0 there, else the root nearest q_ref[coordinate] at s_ref;
  /// its domain searched inside [s_lo, s_hi].
  BalanceCurve(const typename M::Params& p, int passive, const Vec& q_ref, int coordinate, double s_ref, double s_lo,
               double s_hi)
      : Base(p, passive, q_ref, coordinate, "balance constraint") {
    if (!(s_lo <= s_ref && s_ref <= s_hi)) throw std::invalid_argument("balance constraint: s_ref outside [s_lo, s_hi]");
    // the branch: the sign of dg_s/dq_c at the root nearest q_ref at s_ref
    const auto roots = roots_at(s_ref);
    if (roots.empty())
      throw BalanceDomainError("balance constraint: no value of the constrained coordinate balances the model at s = " +
                               std::to_string(s_ref));
    double best = roots.front();
    for (double c : roots)
      if (std::fabs(wrap(c - q_ref[coordinate])) < std::fabs(wrap(best - q_ref[coordinate]))) best = c;
    sign_ = dg_dc(s_ref, best) > 0 ? 1 : -1;
    last_c_ = q_ref[coordinate] + wrap(best - q_ref[coordinate]);
    last_s_ = s_ref;
    lower_ = domain_end(s_ref, s_lo);
    upper_ = domain_end(s_ref, s_hi);
  }

  double lower() const noexcept { return lower_; }
  double upper() const noexcept { return upper_; }
  bool contains(double s) const noexcept { return s >= lower_ && s <= upper_; }

  /// Φ_c(s): the balancing value on the branch, continuous in s (Newton from the last value, bracketed fallback).
  double value(double s) const {
    if (!contains(s))
      throw BalanceDomainError("balance constraint: s = " + std::to_string(s) + " is outside the domain [" +
                               std::to_string(lower_) + ", " + std::to_string(upper_) + "]");
    double c = last_c_ + (s - last_s_) * slope_at(last_s_, last_c_);
    bool ok = false;
    for (int it = 0; it < 50 && std::isfinite(c); ++it) {
      const double d = dg_dc(s, c);
      if (d * sign_ <= 0) break;  // left the branch
      const double step = g_s(s, c) / d;
      c -= step;
      if (std::fabs(step) < 1e-15 * (1 + std::fabs(c))) {
        ok = true;
        break;
      }
    }
    if (!ok || dg_dc(s, c) * sign_ <= 0) c = bracketed(s);
    c = wrap(c);  // one representation, whatever the call history: (-pi, pi]
    last_s_ = s;
    last_c_ = c;
    return c;
  }

  /// Φ(s), Φ′(s), Φ″(s) as full coordinate vectors (the frozen coordinates at q_ref).
  void evaluate(double s, Vec& q, Vec& dq, Vec& ddq) const {
    const double c = value(s);
    q = configuration(s, c);
    dq.setZero();
    ddq.setZero();
    dq[coordinate_] = slope_at(s, c);
    // Φ″ by a central difference of Φ′ (one-sided near a domain end)
    const double h = 1e-5;
    const double a = std::max(lower_, s - h), b = std::min(upper_, s + h);
    const double ca = value(a), cb = value(b);
    ddq[coordinate_] = (slope_at(b, cb) - slope_at(a, ca)) / (b - a);
    last_s_ = s;
    last_c_ = c;
  }

  /// The constraint in the runtime's VirtualConstraint form (user kind, this domain). Callers check
  /// contains(s); an integrator's trial stage just past an end is evaluated at the end (its accepted
  /// step is then stopped as leaving the domain) instead of throwing.
  VirtualConstraint<M> constraint() const {
    auto self = std::make_shared<BalanceCurve>(*this);
    return VirtualConstraint<M>::user(
        passive_,
        [self](double s, Vec& q, Vec& dq, Vec& ddq) {
          Vec q1, d1, dd1;
          self->evaluate(std::clamp(s, self->lower_, self->upper_), q1, d1, dd1);
          for (int i = 0; i < M::nq; ++i)
            if (i != self->passive_) {
              q[i] = q1[i];
              dq[i] = d1[i];
              ddq[i] = dd1[i];
            }
        },
        lower_, upper_);
  }


 private:
  static double wrap(double x) { return std::remainder(x, 2 * M_PI); }

  double dg_dc(double s, double c) const { return gravity_jacobian(s, c)(passive_, coordinate_); }
  double slope_at(double s, double c) const {
    const Mat dg = gravity_jacobian(s, c);
    return -dg(passive_, passive_) / dg(passive_, coordinate_);
  }

  static constexpr int n_grid = 720;
  /// Every root of g_s(s, ·) on one period [−π, π), refined.
  std::vector<double> roots_at(double s) const {
    std::vector<double> r;
    double c0 = -M_PI, f0 = g_s(s, c0);
    for (int j = 1; j <= n_grid; ++j) {
      const double c1 = -M_PI + 2 * M_PI * j / n_grid, f1 = g_s(s, c1);
      if (f0 == 0) r.push_back(c0);
      else if ((f0 < 0) != (f1 < 0)) r.push_back(refine(s, c0, c1));
      c0 = c1;
      f0 = f1;
    }
    return r;
  }
  double refine(double s, double a, double b) const {
    std::uintmax_t it = 200;
    const auto [x0, x1] = boost::math::tools::toms748_solve([&](double c) { return g_s(s, c); }, a, b,
                                                            boost::math::tools::eps_tolerance<double>(52), it);
    return 0.5 * (x0 + x1);
  }
  struct Extrema {
    double c_min, f_min, c_max, f_max;
  };
  /// The minimum and maximum of g_s(s, ·) over one period (grid, then Brent's method).
  Extrema extrema(double s) const {
    double lo = INFINITY, hi = -INFINITY;
    int j_lo = 0, j_hi = 0;
    for (int j = 0; j < n_grid; ++j) {
      const double f = g_s(s, -M_PI + 2 * M_PI * j / n_grid);
      if (f < lo) lo = f, j_lo = j;
      if (f > hi) hi = f, j_hi = j;
    }
    const double dc = 2 * M_PI / n_grid;
    const auto polish = [&](int j, double sgn) {
      const double c = -M_PI + dc * j;
      return boost::math::tools::brent_find_minima([&](double x) { return sgn * g_s(s, x); }, c - dc, c + dc, 50);
    };
    const auto a = polish(j_lo, 1.0), b = polish(j_hi, -1.0);
    return {a.first, a.second, b.first, -b.second};
  }
  /// The root on the branch: between the minimum and the maximum of g_s(s, ·), on the side where g_s rises
  /// (sign_ > 0) or falls (sign_ < 0), so it is bracketed even next to a fold. Unwrapped next to the last value.
  double bracketed(double s) const {
    const Extrema e = extrema(s);
    if (!takes_both_signs(e))
      throw BalanceDomainError("balance constraint: no balancing value at s = " + std::to_string(s));
    double a = sign_ > 0 ? e.c_min : e.c_max, b = sign_ > 0 ? e.c_max : e.c_min;
    while (b <= a) b += 2 * M_PI;
    const double c = refine(s, a, b);
    return last_c_ + wrap(c - last_c_);
  }
  /// g_s(s, ·) takes both signs: a sinusoid-like row with two roots, one per branch.
  static bool takes_both_signs(const Extrema& e) { return e.f_min < 0 && e.f_max > 0; }
  /// The branch exists at s.
  bool exists(double s) const { return takes_both_signs(extrema(s)); }
  /// From s_ref (on the curve) toward `limit`: the last s at which the branch exists (to 1e-12), or limit.
  double domain_end(double s_ref, double limit) const {
    const int n = 200;
    double inside = s_ref;
    for (int i = 1; i <= n; ++i) {
      const double s = s_ref + (limit - s_ref) * i / n;
      if (!exists(s)) {
        double a = inside, b = s;  // exists(a), !exists(b)
        while (std::fabs(b - a) > 1e-12) {
          const double m = 0.5 * (a + b);
          (exists(m) ? a : b) = m;
        }
        return a;
      }
      inside = s;
    }
    return limit;
  }

  int sign_ = 1;
  double lower_ = 0, upper_ = 0;
  mutable double last_s_ = 0, last_c_ = 0;
};

}  // namespace tripodyn::analysis
