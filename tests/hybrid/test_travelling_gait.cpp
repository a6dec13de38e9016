// exploration
#include <catch2/catch.hpp>

#include <cmath>
#include <iostream>

#include "tripod15.hpp"
#include "tripodyn/gait/travelling_gait.hpp"
#include "tripodyn/gait/walk.hpp"
#include "tripodyn/tripodyn.hpp"

namespace {
using W = tripodyn::models::tripod15;
namespace gait = tripodyn::gait;
}  // namespace

TEST_CASE("explore", "[.explore]") {
  gait::TravelOptions opt;
  if (const char* e = std::getenv("TRAVEL_L")) opt.step_length = std::atof(e);
  if (const char* e = std::getenv("TRAVEL_DIR")) opt.direction = std::atof(e);
  if (const char* e = std::getenv("TRAVEL_PLAIN")) opt.base = gait::gait_parameters(), opt.base.side_end = 1.0;
  // first: what the geometric guess does
  {
    const Eigen::Vector2d T = 3 * opt.step_length * Eigen::Vector2d(std::cos(opt.direction), std::sin(opt.direction));
    const auto c = gait::travel_cycle_parameters<W>(opt.base, T, 0.0);
    gait::SectionCoordinates s = gait::rest_section<W>();
    for (int k = 0; k < 8; ++k) {
      const gait::GaitCycle g = gait::gait_cycle<W>(s, c, {});
      if (!g.ok) { std::cout << "fail " << g.reason << "\n"; break; }
      std::cout << "cycle " << k << " res " << (g.next - s).norm() << " T " << g.translation.transpose() << " dpsi " << g.heading_change << "\n";
      s = g.next;
    }
  }
  opt.newton.max_iterations = 12;
  const gait::TravellingGait g = gait::find_travelling_gait<W>(opt);
  std::cout << "newton " << g.newton.converged << " " << g.newton.reason << " it " << g.newton.iterations << " res " << g.newton.residual << "\n";
  std::cout.precision(10);
  std::cout << "z " << g.newton.x.transpose() << "\n";
  std::cout << "D " << g.foot_move.transpose() << " e " << g.side_trim << "\n";
  for (const auto& p : g.steps) std::cout << "step " << p.step << " side " << p.step_side << "\n";
  std::cout << "cycle ok " << g.cycle.ok << " T " << g.cycle.translation.transpose() << " |T| " << g.cycle.translation.norm() << " dpsi " << g.cycle.heading_change << " period " << g.cycle.period << "\n";
  for (const auto& st : g.cycle.steps) std::cout << " step: period " << st.period << " tr " << st.translation.transpose() << " yaw " << st.yaw_turn << " loss " << st.impact_loss << " tau " << st.max_abs_torque << " minN " << st.min_normal_force << " fr " << st.max_friction_ratio << "\n";
  for (int i = 0; i < g.multipliers.size(); ++i) std::cout << " mu " << g.multipliers(i) << " |" << std::abs(g.multipliers(i)) << "|\n";
}

namespace {
std::array<Eigen::Vector2d, 3> feet_of(const gait::SectionCoordinates& s) {
  tripodyn::Data<W> d;
  tripodyn::Vector<W> q, qd;
  REQUIRE(gait::section_lift<W>(s, q, qd, d));
  std::array<Eigen::Vector2d, 3> f;
  for (int k = 0; k < 3; ++k) f[k] = tripodyn::contact_position(d, q, k).head<2>();
  return f;
}
}  // namespace

TEST_CASE("explore one step", "[.explore1]") {
  gait::StepParameters base = gait::travel_base_parameters();
  if (const char* e = std::getenv("KP_SWING")) base.kp_swing = std::atof(e);
  if (const char* e = std::getenv("KD_SWING")) base.kd_swing = std::atof(e);
  if (const char* e = std::getenv("PHI_LAND")) base.phi_land = std::atof(e);
  if (const char* e = std::getenv("K_X")) base.k_x = std::atof(e);
  const gait::GaitFixedPoint fp = gait::find_gait_fixed_point<W>(base, {}, 6);
  const gait::SectionCoordinates s = fp.newton.x;
  std::cout << "fixed point " << fp.newton.converged << " res " << fp.newton.residual << " mu " << std::abs(fp.multipliers(0)) << " fr " << fp.step.max_friction_ratio << " tau " << fp.step.max_abs_torque << " period " << fp.step.period << "\n";
  const auto f0 = feet_of(s);
  std::cout << "feet0 " << f0[0].transpose() << " | " << f0[1].transpose() << " | " << f0[2].transpose() << "\n";
  for (double dx : {0.0, 0.01}) for (double dy : {0.0, 0.005}) {
    gait::StepParameters p = base;
    p.step += dx;
    p.step_side += dy;
    const gait::GaitStep st = gait::gait_step<W>(s, p, {}, true);
    if (!st.ok) { std::cout << "fail " << st.reason << "\n"; continue; }
    std::cout << " fr " << st.max_friction_ratio << " tau " << st.max_abs_torque << " minN " << st.min_normal_force << "\n";
    const auto f1 = feet_of(st.next);
    std::cout << "dx " << dx << " dy " << dy << " tr " << st.translation.transpose() << " yaw " << st.yaw_turn << "\n";
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d w = st.translation + Eigen::Rotation2Dd(st.yaw_turn) * f1[k];
      if (k == 1) std::cout << "  new foot " << k << " (old " << (k + 1) % 3 << ") at " << w.transpose() << " moved " << (w - f0[(k + 1) % 3]).transpose() << "\n";
    }
  }
}
