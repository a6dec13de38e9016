#pragma once
/// @file analysis/fixed_point_newton.hpp
/// Fixed points x* = P(x*) of a return map by Newton shooting (newton_root:
/// any square system, e.g. a fixed point with parameters as unknowns), its
/// Jacobian DP by central differences or from the caller (e.g. variational
/// equations, gait/gait_step_jacobian.hpp), and the Floquet multipliers (the
/// eigenvalues of DP at x*; a periodic orbit is stable when all of those
/// not fixed by a symmetry or a constraint lie inside the unit circle).
///
/// P is any callable x -> std::optional<Eigen::VectorXd> (nullopt: the map
/// is not defined there, e.g. a step that falls). Analysis code, not a hot
/// path: it allocates.

#include <algorithm>
#include <cmath>
#include <optional>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

namespace tripodyn {

/// DP(x) by central differences, column i from P(x ± h_i e_i) with
/// h_i = step · max(1, |x_i|): truncation error O(h²), rounding (and the
/// map's own error ε, e.g. an integrator's tolerance) O(ε / h). nullopt if
/// P is undefined at a sample.
template <class Map>
std::optional<Eigen::MatrixXd> central_difference_jacobian(Map&& P, const Eigen::VectorXd& x, double step) {
  const Eigen::Index n = x.size();
  Eigen::MatrixXd J(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double h = step * std::max(1.0, std::abs(x(i)));
    Eigen::VectorXd xp = x, xm = x;
    xp(i) += h;
    xm(i) -= h;
    const std::optional<Eigen::VectorXd> fp = P(xp), fm = P(xm);
    if (!fp || !fm) return std::nullopt;
    J.col(i) = (*fp - *fm) / (2.0 * h);
  }
  return J;
}

struct FixedPointOptions {
  double tolerance = 1e-9;     ///< stop when ‖P(x) − x‖ ≤ this
  int max_iterations = 12;
  double jacobian_step = 1e-5;  ///< central differences' relative step (central_difference_jacobian)
};

struct FixedPointResult {
  bool converged = false;
  const char* reason = "";
  Eigen::VectorXd x;          ///< the last iterate (x* if converged)
  double residual = 0.0;      ///< ‖P(x) − x‖ at x
  int iterations = 0;         ///< Newton steps taken
  Eigen::MatrixXd jacobian;   ///< DP at the last point it was computed (x* if converged and a step was taken)
  Eigen::VectorXd jacobian_at;  ///< that point
};

namespace detail {

/// Newton's method on F(z) = 0, the step δ from system(J) δ = −F(z) with J = jacobian(z) (kept in
/// res.jacobian; `jacobian_undefined` the reason where it is nullopt), halved while ‖F‖ does not
/// decrease (F undefined counts as not decreasing). With jacobian_first, J is computed before the
/// convergence test, so that the result holds J at the solution too; otherwise only where a step is taken.
template <class Residual, class Jacobian, class System>
FixedPointResult damped_newton(Residual&& F, Jacobian&& jacobian, System&& system, const Eigen::VectorXd& z0,
                               const FixedPointOptions& opt, bool jacobian_first, const char* jacobian_undefined) {
  FixedPointResult res;
  res.x = z0;
  std::optional<Eigen::VectorXd> fz = F(res.x);
  if (!fz) return res.reason = "the map is undefined at the initial point", res;
  if (fz->size() != z0.size()) return res.reason = "the system is not square", res;
  Eigen::VectorXd f = *fz;
  res.residual = f.norm();
  const auto update_jacobian = [&] {
    std::optional<Eigen::MatrixXd> J = jacobian(res.x);
    if (J) res.jacobian = std::move(*J), res.jacobian_at = res.x;
    return J.has_value();
  };
  for (;;) {
    if (jacobian_first && !update_jacobian()) return res.reason = jacobian_undefined, res;
    if (res.residual <= opt.tolerance) return res.converged = true, res.reason = "converged", res;
    if (res.iterations == opt.max_iterations) return res.reason = "no convergence within max_iterations", res;
    if (!jacobian_first && !update_jacobian()) return res.reason = jacobian_undefined, res;
    const Eigen::VectorXd delta = system(res.jacobian).colPivHouseholderQr().solve(-f);
    double a = 1.0;
    for (; a > 1e-3; a *= 0.5) {
      const Eigen::VectorXd z = res.x + a * delta;
      fz = F(z);
      if (fz && fz->norm() < res.residual) {
        res.x = z;
        f = *fz;
        res.residual = f.norm();
        break;
      }
    }
    ++res.iterations;
    if (!(a > 1e-3)) return res.reason = "the Newton step does not decrease the residual", res;
  }
}

}  // namespace detail

/// Newton's method on a square system F(z) = 0 (F: z -> std::optional<Eigen::VectorXd> of z's size), its
/// Jacobian by central differences, the step halved while ‖F‖ does not decrease. A fixed point with
/// parameters as unknowns is such a system: z = (x, θ), F(z) = (P(x; θ) − x, c(x, θ) − c*) with as many
/// conditions c as parameters θ (e.g. a prescribed step length or turn). res.jacobian is DF at the last
/// point it was computed (its leading block DP − I when F is written so).
template <class Fn>
FixedPointResult newton_root(Fn&& F, const Eigen::VectorXd& z0, const FixedPointOptions& opt = {}) {
  const auto jacobian = [&](const Eigen::VectorXd& z) { return central_difference_jacobian(F, z, opt.jacobian_step); };
  const auto system = [](const Eigen::MatrixXd& J) -> const Eigen::MatrixXd& { return J; };
  return detail::damped_newton(F, jacobian, system, z0, opt, false, "the map is undefined at a difference sample");
}

/// newton_root with DF(z) from `jacobian` (z -> std::optional<Eigen::MatrixXd>, nullopt where it is
/// undefined), e.g. a chain rule through variational equations.
template <class Fn, class Jacobian>
FixedPointResult newton_root(Fn&& F, Jacobian&& jacobian, const Eigen::VectorXd& z0, const FixedPointOptions& opt = {}) {
  const auto system = [](const Eigen::MatrixXd& J) -> const Eigen::MatrixXd& { return J; };
  return detail::damped_newton(F, jacobian, system, z0, opt, false, "the Jacobian is undefined at the iterate");
}

/// Newton's method on F(x) = P(x) − x: (DP − I) δ = −F, the same damped
/// Newton as newton_root, with DP (not DP − I) kept in res.jacobian and
/// computed at the last iterate too, for the Floquet multipliers.
/// DP(x) from `jacobian` (x -> std::optional<Eigen::MatrixXd>, nullopt where
/// it is undefined), e.g. the variational equations of the map's flow.
template <class Map, class Jacobian>
FixedPointResult newton_fixed_point(Map&& P, Jacobian&& jacobian, const Eigen::VectorXd& x0,
                                    const FixedPointOptions& opt = {}) {
  const auto residual = [&](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
    std::optional<Eigen::VectorXd> px = P(x);
    if (!px) return std::nullopt;
    return Eigen::VectorXd(*px - x);
  };
  const auto system = [](const Eigen::MatrixXd& DP) -> Eigen::MatrixXd {
    return DP - Eigen::MatrixXd::Identity(DP.rows(), DP.cols());
  };
  return detail::damped_newton(residual, jacobian, system, x0, opt, true,
                               "the map's Jacobian is undefined at the iterate (e.g. at a difference sample)");
}

/// newton_fixed_point with DP by central differences (FixedPointOptions::jacobian_step).
template <class Map>
FixedPointResult newton_fixed_point(Map&& P, const Eigen::VectorXd& x0, const FixedPointOptions& opt = {}) {
  const auto differences = [&P, &opt](const Eigen::VectorXd& x) -> std::optional<Eigen::MatrixXd> {
    return central_difference_jacobian(P, x, opt.jacobian_step);
  };
  return newton_fixed_point(P, differences, x0, opt);
}

/// The eigenvalues of DP, largest modulus first. A template, so that only a
/// file that calls it compiles Eigen's eigenvalue solver (4–5 s of compiler
/// CPU), not every file that includes the gait.
template <class Matrix>
Eigen::VectorXcd floquet_multipliers(const Matrix& DP) {
  Eigen::VectorXcd mu = Eigen::EigenSolver<Eigen::MatrixXd>(DP, false).eigenvalues();
  std::sort(mu.data(), mu.data() + mu.size(), [](auto a, auto b) { return std::abs(a) > std::abs(b); });
  return mu;
}

}  // namespace tripodyn
