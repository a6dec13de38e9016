#pragma once
// The periodic kick-and-swing gait of tripod15 as a fixed point of the
// step's return map (gait_return_map.hpp), found by Newton shooting
// (tripodyn/analysis/fixed_point_newton.hpp) from the section state a few
// steps started at rest in the stance posture land in.
#include <optional>

#include <Eigen/Dense>

#include "gait_return_map.hpp"
#include "tripodyn/analysis/fixed_point_newton.hpp"

namespace kick_and_swing {

/// P as a map of Eigen::VectorXd for the Newton solver (nullopt where the step fails).
inline auto gait_map(const StepParameters& p) {
  return [p](const Eigen::VectorXd& s) -> std::optional<Eigen::VectorXd> {
    const GaitStep st = gait_step(SectionCoordinates(s), p);
    if (!st.ok) return std::nullopt;
    return Eigen::VectorXd(st.next);
  };
}

/// The section state of the stance posture at rest (the initial guess's start).
inline SectionCoordinates rest_section() {
  const Vec q = posture();
  Vec q0 = q, qd0 = Vec::Zero();
  q0.head<2>().setZero();
  return section_chart(q0, qd0);
}

struct GaitFixedPoint {
  tripodyn::FixedPointResult newton;
  Eigen::VectorXcd multipliers;
  GaitStep step;  ///< the step from s*, measured
};

/// Newton from P^warmup_steps(rest), the fixed point's multipliers and its step (measured); p: the step's parameters.
inline GaitFixedPoint find_gait_fixed_point(const StepParameters& p = gait_parameters(), int warmup_steps = 4,
                                            const tripodyn::FixedPointOptions& opt = {}) {
  GaitFixedPoint g;
  SectionCoordinates s0 = rest_section();
  for (int k = 0; k < warmup_steps; ++k) {  // a few steps of the gait itself: a start near its orbit
    const GaitStep st = gait_step(s0, p);
    if (!st.ok) break;
    s0 = st.next;
  }
  g.newton = tripodyn::newton_fixed_point(gait_map(p), Eigen::VectorXd(s0), opt);
  if (g.newton.jacobian.size() > 0) g.multipliers = tripodyn::floquet_multipliers(g.newton.jacobian);
  g.step = gait_step(SectionCoordinates(g.newton.x), p, true);
  return g;
}

}  // namespace kick_and_swing
