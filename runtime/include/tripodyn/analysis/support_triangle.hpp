#pragma once
/// @file support_triangle.hpp
/// Normal forces of a three-leg stance from the centre of pressure in the
/// support triangle (thesis §3.1.2, eq. 3.9, 3.74–3.75).
///
/// Maths. Feet at p_A, p_B, p_C on level ground (their x, y), a vertical
/// load W (the weight, plus any vertical inertial force) whose line of
/// action meets the ground at the centre of pressure c. Statics of the
/// vertical forces and of the moments about two horizontal axes gives three
/// equations for the three normal forces, solved by the barycentric
/// coordinates of c:
///
///     n_i = W w_i,   w_i = area(c, p_j, p_k) / area(p_i, p_j, p_k),   Σ w_i = 1,
///
/// which is the thesis' eq. 3.9, n_i = W (1 − d_i / h_i): h_i is the height
/// of the triangle at corner i (its distance to the opposite side) and d_i
/// the distance from corner i to the parallel of that side through c,
/// measured towards the side. The thesis sets n_i = 0 for d_i >= h_i; but a
/// foot cannot pull on the ground, so with some w_i < 0 the CoP is outside
/// the triangle and no three-leg stance carries the load: that is reported
/// (Status outside), not clipped.

#include <array>
#include <cmath>

#include <Eigen/Core>

namespace tripodyn::analysis {

/// Outcome of normal_forces_from_cop.
enum class SupportStatus : int {
  ok = 0,
  outside,     ///< the CoP is outside the triangle: some w_i < −tolerance
  degenerate,  ///< the feet are (nearly) collinear
};

constexpr const char* to_string(SupportStatus s) noexcept {
  switch (s) {
    case SupportStatus::ok: return "ok";
    case SupportStatus::outside: return "centre of pressure outside the support triangle";
    case SupportStatus::degenerate: return "degenerate support triangle (collinear feet)";
  }
  return "unknown";
}

/// Barycentric weights, normal forces and the thesis' distances d_i, h_i.
struct SupportForces {
  SupportStatus status = SupportStatus::ok;
  std::array<double, 3> weight{};  ///< w_i (sum 1)
  std::array<double, 3> normal{};  ///< n_i = W w_i, upward force of the ground on foot i
  std::array<double, 3> height{};  ///< h_i: corner i to the opposite side
  std::array<double, 3> depth{};   ///< d_i = h_i (1 − w_i): corner i to the parallel through the CoP
  int worst = -1;                  ///< foot with the smallest weight (the side the CoP left is opposite it)
  constexpr bool ok() const noexcept { return status == SupportStatus::ok; }
};

/// n_i of eq. 3.9 for feet (x, y) `feet`, centre of pressure `cop` and load
/// `load` (N). Weights down to −tolerance count as on the boundary.
inline SupportForces normal_forces_from_cop(const std::array<Eigen::Vector2d, 3>& feet, const Eigen::Vector2d& cop,
                                            double load, double tolerance = 1e-12) {
  SupportForces s;
  const auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
  const double area2 = cross(feet[1] - feet[0], feet[2] - feet[0]);  // twice the signed area
  double longest = 0.0;
  for (int i = 0; i < 3; ++i) longest = std::fmax(longest, (feet[(i + 1) % 3] - feet[i]).norm());
  if (!(std::abs(area2) > 1e-12 * longest * longest)) {
    s.status = SupportStatus::degenerate;
    return s;
  }
  double wmin = 2.0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d& pj = feet[(i + 1) % 3];
    const Eigen::Vector2d& pk = feet[(i + 2) % 3];
    s.weight[i] = cross(pj - cop, pk - cop) / area2;
    s.normal[i] = load * s.weight[i];
    s.height[i] = std::abs(area2) / (pk - pj).norm();
    s.depth[i] = s.height[i] * (1.0 - s.weight[i]);
    if (s.weight[i] < wmin) {
      wmin = s.weight[i];
      s.worst = i;
    }
  }
  if (wmin < -tolerance) s.status = SupportStatus::outside;
  return s;
}

}  // namespace tripodyn::analysis
