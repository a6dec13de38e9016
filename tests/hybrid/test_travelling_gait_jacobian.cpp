// The travelling gait's Newton Jacobian DF (gait/travelling_gait_jacobian.hpp: the chain rule through the
// three steps' variational equations, the landing offsets' columns by differences of gait_step) against
// central differences of the equations F themselves (gait/travelling_gait.hpp, travel_equations: 108 runs of
// the hybrid simulator, an independent computation), and the gait found with it against the gait found with
// the differences: the same residual, s*, period, stride and multipliers.
//
// Tolerance. The differences are Newton's own (FixedPointOptions::jacobian_step, h = 1e-5 max(1, |z_i|)),
// taken at the last point the differences search computed them. Each row block (P₃ − s in rad and rad/s, T in
// m, Δψ in rad) is compared with its own largest entry (33, 0.52, 0.85): each cycle's three steps carry the
// integrator's error (1e-10 tolerances, the adaptive steps changing with z: about 1e-9 a step), over 2h up to
// about 1e-4 of an entry, and the variational equations run at 1e-6 (travel_variational_options); the two
// agree to 6e-7 of each block's largest entry. So the tolerance is 1e-4 of it: a missing term is above it
// (the frames' turn acting on the later steps' translations is 2e-3 of the T block, the relabelled yaw's row
// 0.3 of the Δψ row, a term of 1e-2 in a step's DP 4e-4 of the P₃ block).
#include <catch2/catch.hpp>

#include <cmath>

#include "tripod15_gait.hpp"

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

const gait::TravellingGait& by_differences() {
  static const gait::TravellingGait g = gait::find_travelling_gait<W>(options(gait::GaitJacobian::differences));
  return g;
}

}  // namespace

TEST_CASE("travelling gait: DF from the variational equations is the equations' central differences, column by column",
          "[hybrid][gait][travel][variational]") {
  const gait::TravellingGait& d = by_differences();
  INFO(d.newton.reason);
  REQUIRE(d.newton.iterations > 0);
  REQUIRE(d.newton.jacobian.rows() == 18);
  const Eigen::VectorXd& z = d.newton.jacobian_at;
  const gait::TravelOptions opt = options(gait::GaitJacobian::variational);
  const auto DF = gait::travel_jacobian<W>(z, opt.base);
  REQUIRE(DF);
  const Eigen::MatrixXd& fd = d.newton.jacobian;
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

TEST_CASE("travelling gait: found with the variational DF as with differences (residual, s*, period, stride, "
          "multipliers)",
          "[hybrid][gait][travel][variational]") {
  const gait::TravellingGait& v = by_variational();
  const gait::TravellingGait& d = by_differences();
  INFO(v.newton.reason << " / " << d.newton.reason);
  REQUIRE(v.newton.converged);
  REQUIRE(d.newton.converged);
  const double tol = options(gait::GaitJacobian::variational).newton.tolerance;
  CHECK(v.newton.residual <= tol);
  CHECK(d.newton.residual <= tol);
  // two solutions of F = 0 with ‖F‖ ≤ 1e-9 each: to first order ‖z_v − z_d‖ ≤ ‖DF⁻¹‖ (‖F_v‖ + ‖F_d‖)
  const double inverse_norm = 1.0 / Eigen::JacobiSVD<Eigen::MatrixXd>(d.newton.jacobian).singularValues().minCoeff();
  INFO("‖DF⁻¹‖ = " << inverse_norm << ", ‖z_v − z_d‖ = " << (v.newton.x - d.newton.x).norm());
  CHECK((v.newton.x - d.newton.x).norm() <= 2.0 * inverse_norm * (v.newton.residual + d.newton.residual));
  REQUIRE(v.cycle.ok);
  REQUIRE(d.cycle.ok);
  CHECK(v.cycle.period == Approx(d.cycle.period).margin(1e-7));
  CHECK((v.cycle.translation - d.cycle.translation).norm() <= 2 * tol);
  CHECK(std::abs(v.cycle.heading_change - d.cycle.heading_change) <= 2 * tol);
  // DP₃: the product of the steps' variational DP against central differences of P₃ (h = 1e-5: 1e-4 an entry)
  REQUIRE(v.jacobian.rows() == 15);
  REQUIRE(d.jacobian.rows() == 15);
  INFO("variational DP3\n" << v.jacobian << "\ndifferences DP3\n" << d.jacobian);
  CHECK((v.jacobian - d.jacobian).norm() <= 1e-4 * d.jacobian.norm());
  REQUIRE(v.multipliers.size() == 15);
  REQUIRE(d.multipliers.size() == 15);
  for (int i = 0; i < 3; ++i) {  // the three that are not the hold's (the eleven near 0 are ill-conditioned)
    INFO("multiplier " << i << ": " << v.multipliers(i) << " / " << d.multipliers(i));
    CHECK(std::abs(v.multipliers(i)) == Approx(std::abs(d.multipliers(i))).epsilon(1e-3));
  }
  for (int i = 0; i < 15; ++i) CHECK(std::abs(v.multipliers(i)) < 1.0);
}
