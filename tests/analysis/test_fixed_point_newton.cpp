// Newton for square systems (newton_root, analysis/fixed_point_newton.hpp) on fixed points with a
// parameter as an unknown, against closed forms: a linear map (one Newton step, the linear system's
// solution) and the logistic map's fixed point 1 − 1/θ placed at 0.6 (θ = 2.5); and newton_fixed_point,
// the same damped Newton on P(x) − x, on the logistic map and a map of two variables.
#include <catch2/catch.hpp>

#include <cmath>
#include <optional>
#include <string>

#include <Eigen/Dense>

#include "tripodyn/analysis/fixed_point_newton.hpp"

namespace test_fixed_point_newton {

TEST_CASE("newton_root: a linear map's fixed point with a parameter fixed by a condition", "[analysis][newton]") {
  Eigen::Matrix3d A;
  A << 0.5, 0.1, -0.2, 0.0, 0.3, 0.4, 0.2, -0.1, 0.6;
  const Eigen::Vector3d b(1.0, -0.5, 0.25), c(0.1, 0.2, -0.3), w(1.0, 1.0, 1.0);
  const double L = 0.7;  // P(x; θ) = A x + b θ + c, condition w·x = L
  const auto F = [&](const Eigen::VectorXd& z) -> std::optional<Eigen::VectorXd> {
    Eigen::VectorXd f(4);
    f.head<3>() = A * z.head<3>() + b * z(3) + c - z.head<3>();
    f(3) = w.dot(z.head<3>()) - L;
    return f;
  };
  Eigen::Matrix4d K = Eigen::Matrix4d::Zero();  // [(A − I) b; wᵀ 0] (x, θ) = (−c, L)
  K.topLeftCorner<3, 3>() = A - Eigen::Matrix3d::Identity();
  K.topRightCorner<3, 1>() = b;
  K.bottomLeftCorner<1, 3>() = w.transpose();
  const Eigen::Vector4d expected = K.fullPivLu().solve(Eigen::Vector4d(-c(0), -c(1), -c(2), L));
  const tripodyn::FixedPointResult r = tripodyn::newton_root(F, Eigen::VectorXd::Zero(4));
  REQUIRE(r.converged);
  CHECK(r.iterations == 1);
  CHECK((r.x - expected).norm() < 1e-10);
  CHECK((r.jacobian - K).norm() < 1e-8);
}

TEST_CASE("newton_root: the logistic map's fixed point placed at 0.6 by its parameter", "[analysis][newton]") {
  // P(x; θ) = θ x (1 − x) has the fixed point x* = 1 − 1/θ: x* = 0.6 at θ = 2.5
  const auto F = [](const Eigen::VectorXd& z) -> std::optional<Eigen::VectorXd> {
    if (!(z(1) > 0.0)) return std::nullopt;
    return Eigen::Vector2d(z(1) * z(0) * (1 - z(0)) - z(0), z(0) - 0.6);
  };
  const tripodyn::FixedPointResult r = tripodyn::newton_root(F, Eigen::Vector2d(0.5, 2.0));
  REQUIRE(r.converged);
  CHECK(std::abs(r.x(0) - 0.6) < 1e-10);
  CHECK(std::abs(r.x(1) - 2.5) < 1e-9);
}

TEST_CASE("newton_root with a given Jacobian: the logistic map's fixed point at 0.6, DF kept where it was computed",
          "[analysis][newton]") {
  const auto F = [](const Eigen::VectorXd& z) -> std::optional<Eigen::VectorXd> {
    if (!(z(1) > 0.0)) return std::nullopt;
    return Eigen::Vector2d(z(1) * z(0) * (1 - z(0)) - z(0), z(0) - 0.6);
  };
  const auto DF = [](const Eigen::VectorXd& z) -> std::optional<Eigen::MatrixXd> {  // by hand
    Eigen::Matrix2d J;
    J << z(1) * (1 - 2 * z(0)) - 1, z(0) * (1 - z(0)), 1.0, 0.0;
    return Eigen::MatrixXd(J);
  };
  const tripodyn::FixedPointResult r = tripodyn::newton_root(F, DF, Eigen::Vector2d(0.5, 2.0));
  REQUIRE(r.converged);
  CHECK(std::abs(r.x(0) - 0.6) < 1e-10);
  CHECK(std::abs(r.x(1) - 2.5) < 1e-9);
  REQUIRE(r.jacobian_at.size() == 2);
  CHECK((r.jacobian - *DF(r.jacobian_at)).norm() == 0.0);  // the last DF and the point it is of
  CHECK((r.jacobian_at - r.x).norm() > 0.0);               // computed only where a step was taken
  const auto nowhere = [](const Eigen::VectorXd&) -> std::optional<Eigen::MatrixXd> { return std::nullopt; };
  const tripodyn::FixedPointResult u = tripodyn::newton_root(F, nowhere, Eigen::Vector2d(0.5, 2.0));
  CHECK_FALSE(u.converged);
  CHECK(std::string(u.reason) == "the Jacobian is undefined at the iterate");
}

TEST_CASE("newton_root: a system that is not square, or undefined at the start, is refused", "[analysis][newton]") {
  const auto three = [](const Eigen::VectorXd& z) -> std::optional<Eigen::VectorXd> { return Eigen::Vector3d(z(0), z(1), 0.0); };
  CHECK(std::string(tripodyn::newton_root(three, Eigen::Vector2d(1, 1)).reason) == "the system is not square");
  const auto nowhere = [](const Eigen::VectorXd&) -> std::optional<Eigen::VectorXd> { return std::nullopt; };
  const tripodyn::FixedPointResult r = tripodyn::newton_root(nowhere, Eigen::Vector2d(1, 1));
  CHECK_FALSE(r.converged);
  CHECK(std::string(r.reason) == "the map is undefined at the initial point");
}

TEST_CASE("newton_fixed_point: the logistic map's fixed point, DP kept at it, as newton_root finds it", "[analysis][newton]") {
  // P(x) = θ x (1 − x), θ = 2.5: x* = 1 − 1/θ = 0.6, DP(x*) = θ (1 − 2 x*) = 2 − θ = −0.5
  const double theta = 2.5;
  const auto P = [&](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
    return Eigen::VectorXd::Constant(1, theta * x(0) * (1 - x(0)));
  };
  const tripodyn::FixedPointResult r = tripodyn::newton_fixed_point(P, Eigen::VectorXd::Constant(1, 0.5));
  REQUIRE(r.converged);
  CHECK(r.residual <= 1e-9);
  CHECK(std::abs(r.x(0) - 0.6) <= r.residual / 1.5 + 1e-15);  // |F'(x*)| = |DP − 1| = 1.5
  REQUIRE(r.jacobian.size() == 1);
  CHECK(std::abs(r.jacobian(0, 0) - (2 - theta)) < 1e-9);  // DP at x*, not DP − I
  const auto F = [&](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> { return Eigen::VectorXd(*P(x) - x); };
  const tripodyn::FixedPointResult root = tripodyn::newton_root(F, Eigen::VectorXd::Constant(1, 0.5));
  REQUIRE(root.converged);
  CHECK(std::abs(root.x(0) - 0.6) <= root.residual / 1.5 + 1e-15);
}

TEST_CASE("newton_fixed_point: a map of two variables; undefined starts and difference samples refused", "[analysis][newton]") {
  // P(x, y) = (0.5 cos y, 0.5 sin x + 0.2): the fixed point from the scalar equation x = 0.5 cos(0.5 sin x + 0.2)
  const auto P = [](const Eigen::VectorXd& v) -> std::optional<Eigen::VectorXd> {
    if (v.norm() > 10.0) return std::nullopt;
    return Eigen::Vector2d(0.5 * std::cos(v(1)), 0.5 * std::sin(v(0)) + 0.2);
  };
  double x = 0.0;  // fixed-point iteration of the scalar equation, a contraction (|derivative| <= 0.25)
  for (int i = 0; i < 200; ++i) x = 0.5 * std::cos(0.5 * std::sin(x) + 0.2);
  const double y = 0.5 * std::sin(x) + 0.2;
  const tripodyn::FixedPointResult r = tripodyn::newton_fixed_point(P, Eigen::Vector2d(1.0, -1.0));
  REQUIRE(r.converged);
  CHECK(std::string(r.reason) == "converged");
  // ‖x − x*‖ <= ‖(DP − I)^-1‖ residual, below 1.4 · 1e-9 here
  CHECK(std::abs(r.x(0) - x) < 1.4e-9);
  CHECK(std::abs(r.x(1) - y) < 1.4e-9);
  Eigen::Matrix2d DP;  // at the fixed point: [[0, −0.5 sin y], [0.5 cos x, 0]]
  DP << 0.0, -0.5 * std::sin(y), 0.5 * std::cos(x), 0.0;
  CHECK((r.jacobian - DP).norm() < 1e-9);
  const Eigen::VectorXcd mu = tripodyn::floquet_multipliers(r.jacobian);
  CHECK(std::abs(std::abs(mu(0)) - std::sqrt(0.25 * std::sin(y) * std::cos(x))) < 1e-9);  // ±i sqrt(−DP01 DP10)
  CHECK(std::string(tripodyn::newton_fixed_point(P, Eigen::Vector2d(20.0, 0.0)).reason) ==
        "the map is undefined at the initial point");
  // 10 − 1e-6 from the origin: P is defined there, not at the difference sample beyond 10
  CHECK(std::string(tripodyn::newton_fixed_point(P, Eigen::Vector2d(10.0 - 1e-6, 0.0)).reason) ==
        "the map's Jacobian is undefined at the iterate (e.g. at a difference sample)");
  tripodyn::FixedPointOptions none;
  none.max_iterations = 0;
  CHECK(std::string(tripodyn::newton_fixed_point(P, Eigen::Vector2d(1.0, -1.0), none).reason) ==
        "no convergence within max_iterations");
}

}  // namespace test_fixed_point_newton
