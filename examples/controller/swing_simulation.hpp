#pragma once
// The swing controller at 1 kHz against the runtime's simulator of the
// "real" leg (its own Params: here masses 10 % off the controller's). The
// torque is held over each 1 ms period (zero-order hold) while the plant is
// integrated with RK4 in four steps.

#include <algorithm>
#include <vector>

#include "swing_leg_controller.hpp"
#include "tripodyn/simulate.hpp"

namespace tripodyn::examples {

struct SwingRun {
  double max_foot_error = 0;     ///< max over the control instants of |foot - desired|, m
  double final_foot_error = 0;   ///< at touch-down, m
  double max_torque = 0;         ///< largest |tau_i| applied, N m
  int steps = 0;                 ///< control periods simulated
  bool ok = true;                ///< every foot sample reachable, every period simulated
  std::vector<Vector<models::leg3>> joint_error;  ///< q_d - q at each control instant (filled if asked)
};

inline SwingRun run_swing(SwingLegController& controller, const models::leg3::Params& real, const SwingTrajectory& path,
                          double period = 1e-3, bool keep_joint_error = false) {
  using Vec3 = Vector<models::leg3>;
  SwingRun run;
  const auto start = controller.reference(path.at(0));  // start on the path, at its speed
  Vec3 q = start.q, qd = start.qd;
  Data<models::leg3> plant(real);
  SimulationOptions opt;
  opt.integrator = Integrator::rk4;
  opt.dt = period / 4;
  const int n = static_cast<int>(path.duration / period + 0.5);
  for (int k = 0; k < n; ++k) {
    const double t = k * period;
    const auto foot = path.at(t);
    const Vec3 tau = controller.torque(q, qd, foot);
    const auto& r = controller.last_reference();
    run.ok = run.ok && r.reachable;
    if (keep_joint_error) run.joint_error.push_back(r.q - q);
    run.max_foot_error = std::max(run.max_foot_error, (controller.foot(q) - foot.p).norm());
    run.max_torque = std::max(run.max_torque, tau.cwiseAbs().maxCoeff());
    const auto next = simulate<models::leg3>(plant, q, qd, tau, t, t + period, NoObserver{}, opt);
    if (!next.ok()) {
      run.ok = false;
      break;
    }
    q = next.q;
    qd = next.qd;
    ++run.steps;
  }
  run.final_foot_error = (controller.foot(q) - path.at(path.duration).p).norm();
  run.max_foot_error = std::max(run.max_foot_error, run.final_foot_error);
  return run;
}

/// The example's path: 0.2 m sideways, 5 cm high, in 0.5 s, the ground 0.3 m below the hip.
inline SwingTrajectory example_path() {
  SwingTrajectory path;
  path.p0 = Eigen::Vector3d(0.55, -0.1, -0.3);
  path.p1 = Eigen::Vector3d(0.55, 0.1, -0.3);
  path.dz = 0.05;
  path.duration = 0.5;
  return path;
}

/// The "real" leg: every mass 10 % heavier than the model says.
inline models::leg3::Params heavier_by_ten_percent(models::leg3::Params p) {
  p.m1 *= 1.1;
  p.m2 *= 1.1;
  p.m3 *= 1.1;
  return p;
}

}  // namespace tripodyn::examples
