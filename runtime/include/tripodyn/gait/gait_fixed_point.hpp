#pragma once
/// @file gait/gait_fixed_point.hpp
// The periodic kick-and-swing gait of a tripod as a fixed point of the
// step's return map (gait_return_map.hpp), found by Newton shooting
// (tripodyn/analysis/fixed_point_newton.hpp) from the section state a few
// steps started at rest in the stance posture land in; DP from the
// variational equations (gait_step_jacobian.hpp) or, for comparison, by
// central differences of the map (30 steps a Jacobian).
#include <optional>

#include <Eigen/Dense>

#include "tripodyn/analysis/fixed_point_newton.hpp"
#include "tripodyn/gait/gait_return_map.hpp"
#include "tripodyn/gait/gait_step_jacobian.hpp"

namespace tripodyn::gait {

/// P as a map of Eigen::VectorXd for the Newton solver (nullopt where the step fails).
template <analysis::TripodModel M>
auto gait_map(const StepParameters& p, const typename M::Params& params = typename M::Params{}) {
  return [p, params](const Eigen::VectorXd& s) -> std::optional<Eigen::VectorXd> {
    const GaitStep st = gait_step<M>(SectionCoordinates(s), p, params);
    if (!st.ok) return std::nullopt;
    return Eigen::VectorXd(st.next);
  };
}

/// DP as a map of Eigen::VectorXd for the Newton solver, from the variational equations (nullopt where they fail).
template <analysis::TripodModel M>
auto gait_jacobian_map(const StepParameters& p, const typename M::Params& params = typename M::Params{}) {
  return [p, params](const Eigen::VectorXd& s) -> std::optional<Eigen::MatrixXd> {
    const GaitStepJacobian j = gait_step_jacobian<M>(SectionCoordinates(s), p, params);
    if (!j.ok) return std::nullopt;
    return Eigen::MatrixXd(j.jacobian);
  };
}

/// The section state of the stance posture at rest (the initial guess's start).
template <analysis::TripodModel M>
SectionCoordinates rest_section(const typename M::Params& params = typename M::Params{}) {
  Vector<M> q0 = posture<M>(params), qd0 = Vector<M>::Zero();
  q0.template head<2>().setZero();
  return section_chart<M>(q0, qd0);
}

struct GaitFixedPoint {
  FixedPointResult newton;
  Eigen::VectorXcd multipliers;
  GaitStep step;  ///< the step from s*, measured
};

/// Newton from P^warmup_steps(rest), the fixed point's multipliers and its step (measured); p: the step's
/// parameters, params: the model's; jacobian: how DP (Newton's and the multipliers') is computed.
template <analysis::TripodModel M>
GaitFixedPoint find_gait_fixed_point(const StepParameters& p = gait_parameters(),
                                     const typename M::Params& params = typename M::Params{}, int warmup_steps = 4,
                                     const FixedPointOptions& opt = {},
                                     GaitJacobian jacobian = GaitJacobian::variational) {
  GaitFixedPoint g;
  SectionCoordinates s0 = rest_section<M>(params);
  for (int k = 0; k < warmup_steps; ++k) {  // a few steps of the gait itself: a start near its orbit
    const GaitStep st = gait_step<M>(s0, p, params);
    if (!st.ok) break;
    s0 = st.next;
  }
  g.newton = jacobian == GaitJacobian::differences
                 ? newton_fixed_point(gait_map<M>(p, params), Eigen::VectorXd(s0), opt)
                 : newton_fixed_point(gait_map<M>(p, params), gait_jacobian_map<M>(p, params), Eigen::VectorXd(s0), opt);
  if (g.newton.jacobian.size() > 0) g.multipliers = floquet_multipliers(g.newton.jacobian);
  g.step = gait_step<M>(SectionCoordinates(g.newton.x), p, params, true);
  return g;
}

}  // namespace tripodyn::gait
