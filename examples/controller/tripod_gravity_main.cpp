// tripod15 standing on its three feet, platform held at a pose: the leg
// torques that compensate gravity, and the foot forces they leave.

#include <cstdio>

#include "tripod_gravity_compensation.hpp"

int main() {
  using namespace tripodyn::examples;
  bool reachable = false;
  const TripodVector q = example_stance(reachable);
  if (!reachable) return 3;
  tripodyn::Data<Tripod> data;
  const GravityCompensation gc = gravity_compensation(data, q);
  std::printf("tripod15 on three feet, gravity compensation (residual %.1e):\n", gc.residual);
  const char* legs = "ABC";
  for (int leg = 0; leg < 3; ++leg)
    std::printf("  leg %c: tau = (% .4f, % .4f, % .4f) N m, foot force = (% .3f, % .3f, % .3f) N\n", legs[leg],
                gc.tau[6 + 3 * leg], gc.tau[7 + 3 * leg], gc.tau[8 + 3 * leg], gc.lambda[3 * leg], gc.lambda[3 * leg + 1],
                gc.lambda[3 * leg + 2]);
  return 0;
}
