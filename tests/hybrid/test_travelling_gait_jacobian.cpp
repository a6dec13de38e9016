// The travelling gait's Newton Jacobian DF (gait/travelling_gait_jacobian.hpp: the chain rule through the
// three steps' variational equations, the landing offsets' columns by differences of gait_step) against
// central differences of the equations F themselves (gait/travelling_gait.hpp, travel_equations: 108 runs of
// the hybrid simulator, an independent computation), at the gait found with the variational DF; and that
// gait against what Newton with the differences would do from there: F = 0 evaluated again, the step the
// differences' Newton would take from it within ‖DF⁻¹‖‖F‖, DP₃ and the multipliers against central
// differences of the cycle map.
//
// Tolerance. The differences are Newton's own (FixedPointOptions::jacobian_step, h = 1e-5 max(1, |z_i|)).
// Each row block (P₃ − s in rad and rad/s, T in m, Δψ in rad) is compared with its own largest entry (33,
// 0.52, 0.85): each cycle's three steps carry the integrator's error (1e-10 tolerances, the adaptive steps
// changing with z: about 1e-9 a step), over 2h up to about 1e-4 of an entry, and the variational equations
// run at 1e-6 (travel_variational_options); the two agree to 6e-7 of each block's largest entry. So the
// tolerance is 1e-4 of it: a missing term is above it (the frames' turn acting on the later steps'
// translations is 2e-3 of the T block, the relabelled yaw's row 0.3 of the Δψ row, a term of 1e-2 in a
// step's DP 4e-4 of the P₃ block).
#include <catch2/catch.hpp>

#include <cmath>

#include "tripod15_gait.hpp"

namespace test_travelling_gait_jacobian {

namespace {

using W = tripodyn::models::tripod15;
namespace gait = tripodyn::gait;

gait::TravelOptions options(gait::GaitJacobian jacobian) {
  gait::TravelOptions opt;
  opt.step_length = 0.004;
  opt.direction = -0.4;
  opt.jacobian = jacobian;
  return opt;
}

const gait::TravellingGait& by_variational() {
  static const gait::TravellingGait g = gait::find_travelling_gait<W>(options(gait::GaitJacobian::variational));
  return g;
}

const Eigen::Vector2d& target() {
  static const Eigen::Vector2d T = [] {
    const gait::TravelOptions opt = options(gait::GaitJacobian::variational);
    return Eigen::Vector2d(3.0 * opt.step_length * Eigen::Vector2d(std::cos(opt.direction), std::sin(opt.direction)));
  }();
  return T;
}

/// Newton's central differences of F at the variational gait's z*.
const Eigen::MatrixXd& differences_at_solution() {
  static const Eigen::MatrixXd fd = [] {
    const gait::TravelOptions opt = options(gait::GaitJacobian::differences);
    const auto J = tripodyn::central_difference_jacobian(
        gait::travel_equations<W>(opt.base, target(), W::Params{}), by_variational().newton.x, opt.newton.jacobian_step);
    REQUIRE(J);
    return Eigen::MatrixXd(*J);
  }();
  return fd;
}

}  // namespace

TEST_CASE("travelling gait: DF from the variational equations is the equations' central differences, column by column",
          "[hybrid][gait][travel][variational]") {
  const gait::TravellingGait& v = by_variational();
  INFO(v.newton.reason);
  REQUIRE(v.newton.converged);
  const Eigen::VectorXd& z = v.newton.x;
  const gait::TravelOptions opt = options(gait::GaitJacobian::variational);
  const auto DF = gait::travel_jacobian<W>(z, opt.base);
  REQUIRE(DF);
  const Eigen::MatrixXd& fd = differences_at_solution();
  REQUIRE(fd.rows() == 18);
  INFO("variational\n" << *DF << "\ndifferences\n" << fd);
  // row blocks of their own units and sizes: P₃ − s (rad, rad/s), T (m), Δψ (rad)
  for (const auto& [first, rows] : {std::pair{0, 15}, std::pair{15, 2}, std::pair{17, 1}}) {
    const double scale = fd.middleRows(first, rows).cwiseAbs().maxCoeff();
    CHECK(scale > 0.1);  // not trivially small
    for (int i = 0; i < 18; ++i) {
      const double error = (DF->block(first, i, rows, 1) - fd.block(first, i, rows, 1)).cwiseAbs().maxCoeff();
      INFO("rows " << first << ".." << first + rows - 1 << ", column " << i << ": " << error / scale << " of " << scale);
      CHECK(error <= 1e-4 * scale);
    }
  }
  CHECK(fd.rightCols<3>().cwiseAbs().maxCoeff() > 1.0);  // the landing offsets' columns are not trivially small
}

TEST_CASE("travelling gait: the variational gait is where Newton with differences stays (F, its step, DP₃, "
          "multipliers)",
          "[hybrid][gait][travel][variational]") {
  const gait::TravellingGait& v = by_variational();
  INFO(v.newton.reason);
  REQUIRE(v.newton.converged);
  const gait::TravelOptions opt = options(gait::GaitJacobian::differences);
  const double tol = opt.newton.tolerance;
  CHECK(v.newton.residual <= tol);
  // F at z*, evaluated again: three steps of the hybrid simulator
  const auto F = gait::travel_equations<W>(opt.base, target(), W::Params{})(v.newton.x);
  REQUIRE(F);
  CHECK(F->norm() <= tol);
  // the step Newton with the differences would take from z*: within ‖DF⁻¹‖ ‖F‖ of it (F ≈ 0: a tiny step)
  const Eigen::MatrixXd& fd = differences_at_solution();
  const double inverse_norm = 1.0 / Eigen::JacobiSVD<Eigen::MatrixXd>(fd).singularValues().minCoeff();
  const Eigen::VectorXd delta = fd.colPivHouseholderQr().solve(-*F);
  INFO("‖DF⁻¹‖ = " << inverse_norm << ", ‖δ‖ = " << delta.norm());
  CHECK(delta.norm() <= 2.0 * inverse_norm * F->norm() + 1e-12);
  CHECK(delta.norm() <= 1e-6);
  REQUIRE(v.cycle.ok);
  CHECK((v.cycle.translation - target()).norm() <= 2 * tol);
  CHECK(std::abs(v.cycle.heading_change) <= 2 * tol);
  // DP₃: the product of the steps' variational DP against central differences of P₃ (h = 1e-5: 1e-4 an entry)
  const auto d = tripodyn::central_difference_jacobian(gait::cycle_map<W>(v.steps, W::Params{}),
                                                                 Eigen::VectorXd(v.section), opt.newton.jacobian_step);
  REQUIRE(d);
  REQUIRE(v.jacobian.rows() == 15);
  INFO("variational DP3\n" << v.jacobian << "\ndifferences DP3\n" << *d);
  CHECK((v.jacobian - *d).norm() <= 1e-4 * d->norm());
  const Eigen::VectorXcd multipliers = tripodyn::floquet_multipliers(*d);
  REQUIRE(v.multipliers.size() == 15);
  for (int i = 0; i < 3; ++i) {  // the three that are not the hold's (the eleven near 0 are ill-conditioned)
    INFO("multiplier " << i << ": " << v.multipliers(i) << " / " << multipliers(i));
    CHECK(std::abs(v.multipliers(i)) == Approx(std::abs(multipliers(i))).epsilon(1e-3));
  }
  for (int i = 0; i < 15; ++i) CHECK(std::abs(v.multipliers(i)) < 1.0);
}

}  // namespace test_travelling_gait_jacobian
