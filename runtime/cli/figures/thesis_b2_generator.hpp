#pragma once
/// @file thesis_b2_generator.hpp
/// The thesis' own motion generator, eq. 3.106 written out in App. B.2,
/// applied to the corrected semisimple model. Eq. B.2 solves the printed
/// gravity row eq. 3.105 (centre of mass assumed at the platform centre) for
/// the hip pitch,
///
///   θ2c = −φ + arccos(X(φ)),  X = [100√3 d2 m sin φ − 75√2 d2 m cos φ
///         + 50√2 m r cos φ − 25√6 d2 m cos φ − 50√6 m r cos φ
///         + 2√5163 M sin φ + 4√5163 m sin φ + 400 d1 m sin φ
///         + 200 m r cos φ] / (200 d2 m),
///
/// (the arccos is the inverse of eq. 3.105's d2 g m cos(φ0 + θ2c) term; the
/// printed eq. B.2 shows only its bracket), φ the thesis' tilt, measured from
/// the platform centre above the foot line (thesis_tilt_origin.hpp). Defined
/// where |X| ≤ 1: eq. B.5's [−0.0452, 0.1886].

#include <algorithm>
#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <cstdint>

#include "figures/thesis_tilt_origin.hpp"
#include "semisimple.hpp"
#include "tripodyn/analysis/virtual_constraint.hpp"

namespace tripodyn::cli::figures {

/// X(φ) = A sin φ + B cos φ of eq. B.2 with the model's d1, d2, r, knee mass m and platform mass M.
struct BracketB2 {
  double A, B;
  explicit BracketB2(const tripodyn::models::semisimple::Params& p) {
    const double m = p.mk, r3 = std::sqrt(3.0), r2 = std::sqrt(2.0), r6 = std::sqrt(6.0), b = std::sqrt(5163.0);
    const double a = 100 * r3 * p.d2 * m + 2 * b * p.M + 4 * b * m + 400 * p.d1 * m;
    const double c = -75 * r2 * p.d2 * m + 50 * r2 * m * p.r - 25 * r6 * p.d2 * m - 50 * r6 * m * p.r + 200 * m * p.r;
    A = a / (200 * p.d2 * m);
    B = c / (200 * p.d2 * m);
  }
  double operator()(double phi) const { return A * std::sin(phi) + B * std::cos(phi); }
  double derivative(double phi) const { return A * std::cos(phi) - B * std::sin(phi); }
};

/// θ2c = −φ + arccos X and its first two derivatives in φ (X″ = −X).
inline void theta_b2(const BracketB2& X, double phi, double& th, double& d1, double& d2) {
  const double x = std::clamp(X(phi), -1.0, 1.0), dx = X.derivative(phi);
  const double w = std::max(1e-300, 1 - x * x), r = std::sqrt(w);
  th = -phi + std::acos(x);
  d1 = -1 - dx / r;
  d2 = x / r - x * dx * dx / (w * r);
}

/// The end of eq. B.2's domain (|X| = 1) between a (inside) and b (outside).
inline double b2_domain_end(const BracketB2& X, double a, double b) {
  const double target = X(b) > 1 ? 1.0 : -1.0;
  std::uintmax_t it = 200;
  const auto r = boost::math::tools::toms748_solve([&](double x) { return X(x) - target; }, std::min(a, b),
                                                   std::max(a, b), boost::math::tools::eps_tolerance<double>(50), it);
  return 0.5 * (r.first + r.second);
}

/// Eq. B.2 as a virtual constraint of the semisimple model (θ1c = 0), with
/// its domain in the thesis' tilt and in the model's coordinates.
struct ThesisB2Generator {
  double origin;     ///< thesis_tilt_origin(): the model's φ0 of the thesis' φ = 0
  double lo, hi;     ///< eq. B.5's domain, thesis tilt
  analysis::VirtualConstraint<tripodyn::models::semisimple> constraint;
};

inline ThesisB2Generator thesis_b2_generator(const tripodyn::models::semisimple::Params& p) {
  using M = tripodyn::models::semisimple;
  const double origin = thesis_tilt_origin();
  const BracketB2 X(p);
  // eq. B.5's interval around 0: X(0) = B is inside, the ends are where |X| reaches 1
  const double lo = b2_domain_end(X, 0.0, -0.3), hi = b2_domain_end(X, 0.0, 0.5);
  const auto f = [X, origin](double s, Vector<M>& q, Vector<M>& dq, Vector<M>& ddq) {
    q[1] = 0.0;
    theta_b2(X, s - origin, q[2], dq[2], ddq[2]);
  };
  return {origin, lo, hi, analysis::VirtualConstraint<M>::user(0, f, lo + origin, hi + origin)};
}

}  // namespace tripodyn::cli::figures
