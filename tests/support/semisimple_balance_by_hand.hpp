#pragma once
// The semisimple model on its static-balance curve, by hand (no generated
// code). Every body turns about the A-B foot line (the world x axis) by the
// tilt phi0, and leg C's knee point mass also about its hip pitch axis
// (parallel to x for hip yaw 0), so the motion is planar in (y, z): with
// p the bodies' (y, z) at phi0 = 0 and R(phi0) the rotation about x,
//
//   D_pp(th) = I_plane + M |p_P|^2 + mk (|p_A|^2 + |p_B|^2 + |p_C(th)|^2),
//   D_pt(th) = mk (J p_C) . p_C',  D_tt = mk d2^2,  J (y, z) = (-z, y),
//
// none depending on phi0. On the balance curve phi0 = Psi(th) =
// atan2(sum m y, sum m z) the gravity row of phi0 vanishes, so the
// angular momentum about the foot line, H = D_pp phi0' + D_pt th', is
// conserved: th' = H / alpha(th) with alpha = D_pp Psi' + D_pt, and the time
// to reach th is the quadrature t = integral of alpha / H. The hip pitch
// torque is the th row of Lagrange's equations,
//   tau = D_pt phi0'' + D_tt th'' - (1/2) dD_pp/dth phi0'^2 + mk g dz'_C/dth.
// Params is the generated semisimple::Params.

#include <algorithm>
#include <cmath>

namespace tripodyn::test {

template <class Params>
struct SemisimpleBalanceByHand {
  const Params& p;

  double h() const { return p.d2 * std::sin(p.theta_s2) + p.d3 * std::sin(p.theta_s2 + p.theta_s3); }
  double rho() const {
    return p.r + p.d1 + p.d2 * std::cos(p.theta_s2) + p.d3 * std::cos(p.theta_s2 + p.theta_s3);
  }
  /// (y, z) at phi0 = 0 of a knee of a leg placed at psi with hip pitch th.
  void knee(double psi, double th, double& y, double& z) const {
    y = -rho() / 2 - (p.r + p.d1 + p.d2 * std::cos(th)) * std::cos(psi);
    z = h() - p.d2 * std::sin(th);
  }
  /// sum m y, sum m z at phi0 = 0.
  void moments(double th, double& my, double& mz) const {
    double y, z;
    my = -p.M * rho() / 2;
    mz = p.M * h();
    for (double psi : {2 * M_PI / 3, -2 * M_PI / 3}) {
      knee(psi, p.theta_s2, y, z);
      my += p.mk * y;
      mz += p.mk * z;
    }
    knee(0.0, th, y, z);
    my += p.mk * y;
    mz += p.mk * z;
  }
  /// The balancing tilt.
  double psi(double th) const {
    double my, mz;
    moments(th, my, mz);
    return std::atan2(my, mz);
  }
  double d_psi(double th, double e = 1e-5) const { return (psi(th + e) - psi(th - e)) / (2 * e); }
  double dd_psi(double th, double e = 1e-4) const { return (psi(th + e) - 2 * psi(th) + psi(th - e)) / (e * e); }

  double D_pp(double th) const {
    double I = p.M * (3 * p.r * p.r + p.t * p.t) / 12 + p.M * (rho() * rho() / 4 + h() * h());
    double y, z;
    for (double psi_ : {2 * M_PI / 3, -2 * M_PI / 3}) {
      knee(psi_, p.theta_s2, y, z);
      I += p.mk * (y * y + z * z);
    }
    knee(0.0, th, y, z);
    return I + p.mk * (y * y + z * z);
  }
  double D_pt(double th) const {
    double y, z;
    knee(0.0, th, y, z);
    const double dy = p.d2 * std::sin(th), dz = -p.d2 * std::cos(th);
    return p.mk * (-z * dy + y * dz);
  }
  double D_tt() const { return p.mk * p.d2 * p.d2; }
  /// The reduced inertia in the chart of th.
  double alpha(double th) const { return D_pp(th) * d_psi(th) + D_pt(th); }
  double d_alpha(double th, double e = 1e-4) const { return (alpha(th + e) - alpha(th - e)) / (2 * e); }

  /// Kinetic energy at (th, th') on the curve.
  double kinetic(double th, double thd) const {
    const double pd = d_psi(th) * thd;
    return 0.5 * (D_pp(th) * pd * pd + 2 * D_pt(th) * pd * thd + D_tt() * thd * thd);
  }
  /// Hip pitch torque at (th, th') on the curve, th'' from the conserved H = alpha th'.
  double torque(double th, double thd) const {
    const double H = alpha(th) * thd, a = alpha(th);
    const double thdd = -H * H * d_alpha(th) / (a * a * a);
    const double phi = psi(th), pd = d_psi(th) * thd, pdd = d_psi(th) * thdd + dd_psi(th) * thd * thd;
    const double e = 1e-5, dDpp = (D_pp(th + e) - D_pp(th - e)) / (2 * e);
    const double dz_world = std::sin(phi) * p.d2 * std::sin(th) + std::cos(phi) * (-p.d2 * std::cos(th));
    return D_pt(th) * pdd + D_tt() * thdd - 0.5 * dDpp * pd * pd + p.mk * p.g * dz_world;
  }
};

/// By hand: the first fold on the run from hip pitch th0 with rate thd0 (conserved H = alpha th'), the kinetic
/// energy there, and the largest |hip torque| over [0, t_end] (Simpson's rule for t = integral alpha / H dth).
struct BalanceRunByHand {
  double t_fold = NAN, th_fold = NAN, thd_fold = NAN, kinetic_fold = NAN, max_torque = 0, phi_fold = NAN;
};
template <class Params>
BalanceRunByHand balance_run_by_hand(const SemisimpleBalanceByHand<Params>& b, double th0, double thd0, double t_end) {
  BalanceRunByHand r;
  const double H = b.alpha(th0) * thd0, dth = (thd0 > 0 ? 1 : -1) * 2e-4;
  double th = th0, t = 0, dpsi_prev = b.d_psi(th0);
  r.max_torque = std::fabs(b.torque(th0, thd0));
  while (t < t_end) {
    const double th1 = th + dth;
    const double dt = dth / 6 * (b.alpha(th) + 4 * b.alpha(th + dth / 2) + b.alpha(th1)) / H;
    const double dpsi = b.d_psi(th1);
    if (std::isnan(r.t_fold) && (dpsi > 0) != (dpsi_prev > 0)) {
      // the fold between th and th1: bisect d_psi, then the time to it
      double lo = th, hi = th1;
      for (int i = 0; i < 60; ++i) {
        const double m = 0.5 * (lo + hi);
        ((b.d_psi(m) > 0) == (dpsi_prev > 0) ? lo : hi) = m;
      }
      const double f = 0.5 * (lo + hi), x = f - th;
      r.th_fold = f;
      r.t_fold = t + x / 6 * (b.alpha(th) + 4 * b.alpha(th + x / 2) + b.alpha(f)) / H;
      r.thd_fold = H / b.alpha(f);
      r.kinetic_fold = b.kinetic(f, r.thd_fold);
      r.phi_fold = b.psi(f);
    }
    th = th1;
    t += dt;
    dpsi_prev = dpsi;
    if (t <= t_end) r.max_torque = std::max(r.max_torque, std::fabs(b.torque(th, H / b.alpha(th))));
  }
  return r;
}

}  // namespace tripodyn::test
