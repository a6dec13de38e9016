// leg3's swing foot under computed-torque control at 1 kHz, against the
// runtime's simulation of a leg whose masses are 10 % heavier than the
// controller's model. Prints the tracking error.

#include <cstdio>

#include "swing_simulation.hpp"

int main() {
  using namespace tripodyn::examples;
  const tripodyn::models::leg3::Params model;  // the model file's numbers
  SwingLegController controller(model);
  const SwingTrajectory path = example_path();
  const SwingRun exact = run_swing(controller, model, path);
  const SwingRun off = run_swing(controller, heavier_by_ten_percent(model), path);
  std::printf("swing leg, %d control steps at 1 kHz, foot 0.2 m sideways and 5 cm up in %.1f s\n", off.steps, path.duration);
  std::printf("  plant = model:           max foot error %.4f mm, at touch-down %.4f mm\n", 1e3 * exact.max_foot_error,
              1e3 * exact.final_foot_error);
  std::printf("  plant masses 10 %% heavy: max foot error %.4f mm, at touch-down %.4f mm, max torque %.2f N m\n",
              1e3 * off.max_foot_error, 1e3 * off.final_foot_error, off.max_torque);
  return exact.ok && off.ok ? 0 : 3;
}
