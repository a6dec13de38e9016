// The periodic kick-and-swing gait of tripod15 (tripodyn/gait/): the
// fixed point of the step's return map by Newton shooting from the section
// state of one step started at rest, its Floquet multipliers, and what a
// step of it does (--friction: the friction-feasible gait). Exit 0 if a
// fixed point was found.
#include <cstdio>
#include <string_view>

#include "tripod15_gait.hpp"

int main(int argc, char** argv) {
  using M = tripodyn::models::tripod15;
  using namespace tripodyn::gait;
  // --friction: the friction-feasible gait (docs/gait.md), Newton from six steps started at rest
  const bool friction = argc > 1 && std::string_view(argv[1]) == "--friction";
  const GaitFixedPoint g = friction ? find_gait_fixed_point<M>(friction_gait_parameters(), {}, 6) : find_gait_fixed_point<M>();
  std::printf("%s after %d Newton steps, residual %.3e\n", g.newton.reason, g.newton.iterations, g.newton.residual);
  std::printf("s* =");
  for (int i = 0; i < g.newton.x.size(); ++i) std::printf(" %.9f", g.newton.x(i));
  std::printf("\nperiod %.6f s, step translation (%.6f, %.6f) m, turn %.6f rad, impact loss %.6f J\n", g.step.period,
              g.step.translation.x(), g.step.translation.y(), g.step.yaw_turn, g.step.impact_loss);
  // three steps (A, B, C in turn): the translation turned by the relabelled frames' yaw, summed
  const Eigen::Rotation2Dd turn(g.step.yaw_turn);
  const Eigen::Vector2d cycle = g.step.translation + turn * g.step.translation + turn * turn * g.step.translation;
  std::printf("platform's own turn per step %.3e rad; over three steps the platform moves %.3e m\n",
              g.step.yaw_turn - relabelling_turn<M>(), cycle.norm());
  std::printf("max |tau| %.3f N m, min normal force %.3f N, max friction ratio %.4f\n", g.step.max_abs_torque,
              g.step.min_normal_force, g.step.max_friction_ratio);
  std::printf("Floquet multipliers (|mu|):\n");
  for (int i = 0; i < g.multipliers.size(); ++i)
    std::printf("  %+.6f %+.6fi  (%.6f)\n", g.multipliers(i).real(), g.multipliers(i).imag(), std::abs(g.multipliers(i)));
  return g.newton.converged ? 0 : 3;
}
