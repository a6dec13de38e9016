// Normal forces from the centre of pressure (support_triangle.hpp, thesis
// eq. 3.9): against the thesis' distance form n_i = W (1 - d_i/h_i) computed
// here from point-line distances, against the statics of the three forces
// (vertical sum and moments about the CoP), and on a CoP outside the
// triangle or collinear feet.

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <random>

#include "tripodyn/analysis/support_triangle.hpp"

namespace test_support_triangle {

using Eigen::Vector2d;
using tripodyn::analysis::normal_forces_from_cop;
using tripodyn::analysis::SupportStatus;

namespace {

/// Distance from point x to the line through a and b.
double line_distance(const Vector2d& a, const Vector2d& b, const Vector2d& x) {
  const Vector2d d = (b - a).normalized();
  const Vector2d v = x - a;
  return std::abs(v.x() * d.y() - v.y() * d.x());
}

}  // namespace

TEST_CASE("eq. 3.9: n_i = W (1 - d_i / h_i) with d_i, h_i from point-line distances", "[analysis][support]") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0), w(0.0, 1.0);
  for (int n = 0; n < 200; ++n) {
    std::array<Vector2d, 3> feet{Vector2d(u(rng), u(rng)), Vector2d(u(rng), u(rng)), Vector2d(u(rng), u(rng))};
    const double area = std::abs((feet[1] - feet[0]).x() * (feet[2] - feet[0]).y() -
                                 (feet[1] - feet[0]).y() * (feet[2] - feet[0]).x());
    if (area < 0.05) continue;
    // A CoP inside: a convex combination.
    double a = w(rng), b = w(rng), c = w(rng);
    const double s = a + b + c;
    const Vector2d cop = (a * feet[0] + b * feet[1] + c * feet[2]) / s;
    const double W = 9.81 * (0.5 + w(rng));
    const auto f = normal_forces_from_cop(feet, cop, W);
    REQUIRE(f.ok());
    for (int i = 0; i < 3; ++i) {
      const Vector2d& pj = feet[(i + 1) % 3];
      const Vector2d& pk = feet[(i + 2) % 3];
      const double h = line_distance(pj, pk, feet[i]);
      const double d = h - line_distance(pj, pk, cop);  // corner i to the parallel through the CoP
      CHECK(f.height[i] == Approx(h).epsilon(1e-12));
      CHECK(f.depth[i] == Approx(d).margin(1e-12));
      CHECK(f.normal[i] == Approx(W * (1.0 - d / h)).margin(1e-12));
    }
    // Statics: the forces carry W and have no moment about the CoP.
    CHECK(f.normal[0] + f.normal[1] + f.normal[2] == Approx(W).epsilon(1e-13));
    Vector2d moment = Vector2d::Zero();
    for (int i = 0; i < 3; ++i) moment += f.normal[i] * (feet[i] - cop);
    CHECK(moment.norm() < 1e-12 * W);
  }
}

TEST_CASE("eq. 3.74-3.75: the thesis' back-leg case of an isosceles triangle", "[analysis][support]") {
  // Foot C at x = 0.6, feet A, B on x = 0.6 - h_c; CoP on the axis at d from C.
  const double hc = 0.85, d = 0.3, W = 9.81;
  const std::array<Vector2d, 3> feet{Vector2d(0.6 - hc, 0.5), Vector2d(0.6 - hc, -0.5), Vector2d(0.6, 0.0)};
  const auto f = normal_forces_from_cop(feet, Vector2d(0.6 - d, 0.0), W);
  REQUIRE(f.ok());
  CHECK(f.normal[2] == Approx(W * (1 - d / hc)));  // eq. 3.75
  CHECK(f.normal[0] == Approx(W / 2 * d / hc));    // eq. 3.74
  CHECK(f.normal[1] == Approx(W / 2 * d / hc));
  CHECK(f.depth[2] == Approx(d));
  CHECK(f.height[2] == Approx(hc));
  // Centroid of an equilateral triangle: a third each.
  const std::array<Vector2d, 3> eq{Vector2d(1, 0), Vector2d(-0.5, std::sqrt(3) / 2), Vector2d(-0.5, -std::sqrt(3) / 2)};
  const auto c = normal_forces_from_cop(eq, Vector2d(0, 0), 3.0);
  for (double n : c.normal) CHECK(n == Approx(1.0));
  // On a corner: that foot carries everything; on a side: the opposite foot nothing.
  const auto corner = normal_forces_from_cop(eq, eq[1], 3.0);
  REQUIRE(corner.ok());
  CHECK(corner.normal[1] == Approx(3.0));
  const auto side = normal_forces_from_cop(eq, (eq[1] + eq[2]) / 2, 3.0);
  REQUIRE(side.ok());
  CHECK(side.normal[0] == Approx(0.0).margin(1e-12));
}

TEST_CASE("a CoP outside the triangle is an error naming the unloaded side, not a clipped force", "[analysis][support]") {
  const double hc = 0.5;
  const std::array<Vector2d, 3> feet{Vector2d(0.6 - hc, 0.5), Vector2d(0.6 - hc, -0.5), Vector2d(0.6, 0.0)};
  // The thesis' Fig. 4.1 case: d_C = 0.566 > h_C = 0.5, beyond side A-B.
  const auto f = normal_forces_from_cop(feet, Vector2d(0.6 - 0.566, 0.0), 9.81);
  CHECK(f.status == SupportStatus::outside);
  CHECK(f.worst == 2);  // foot C would have to pull
  CHECK(f.normal[2] == Approx(9.81 * (1 - 0.566 / 0.5)));
  CHECK(f.normal[2] < 0.0);
  // Beyond the side A-C: foot B would pull.
  const auto g = normal_forces_from_cop(feet, Vector2d(0.3, 0.6), 9.81);
  CHECK(g.status == SupportStatus::outside);
  CHECK(g.worst == 1);
  // Collinear feet.
  const std::array<Vector2d, 3> line{Vector2d(0, 0), Vector2d(1, 0), Vector2d(2, 0)};
  CHECK(normal_forces_from_cop(line, Vector2d(1, 0), 1.0).status == SupportStatus::degenerate);
}

}  // namespace test_support_triangle
