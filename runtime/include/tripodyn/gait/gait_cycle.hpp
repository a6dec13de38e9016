#pragma once
/// @file gait/gait_cycle.hpp
/// A cycle of three kick-and-swing steps (kick legs C, A, B of the first
/// step's labelling), each with its own landing offsets, as the travelling
/// gait walks it (travelling_gait.hpp, docs/gait.md): the steps' parameters
/// from the cycle's foot move D and sideways trim e, and the three return
/// maps composed with the frames between them (step k's translation is in
/// its own start's canonical frame, which the earlier steps' turns have
/// turned).

#include <array>
#include <cmath>
#include <numbers>
#include <optional>

#include <Eigen/Dense>

#include "tripodyn/gait/gait_return_map.hpp"

namespace tripodyn::gait {

/// Steps in the travelling gait's cycle.
inline constexpr int cycle_steps = 3;
/// The three steps' parameters, in the order they are walked.
using CycleParameters = std::array<StepParameters, cycle_steps>;

/// w_k of step k: the share of the cycle's foot move D its swing foot lands ahead of the posture (1, 2/3, 1/3).
inline double cycle_weight(int k) { return 1.0 - static_cast<double>(k) / cycle_steps; }

/// ∂(step, step_side)/∂(D, e) of step k (travel_cycle_parameters): w_k Rz(−k α) for D, (0, 1) for e.
template <analysis::TripodModel M>
Eigen::Matrix<double, 2, 3> landing_offset_sensitivity(int k) {
  Eigen::Matrix<double, 2, 3> C;
  C.leftCols<2>() = cycle_weight(k) * Eigen::Rotation2Dd(-k * relabelling_turn<M>()).toRotationMatrix();
  C.col(2) << 0.0, 1.0;
  return C;
}

/// The three steps' parameters: base with step k's landing offset w_k Rz(−k α) D added to (step, step_side)
/// and e to step_side; α the relabelling's turn (2π/3).
template <analysis::TripodModel M>
CycleParameters travel_cycle_parameters(const StepParameters& base, const Eigen::Vector2d& D, double side_trim) {
  CycleParameters c;
  for (int k = 0; k < cycle_steps; ++k) {
    const Eigen::Vector2d d = cycle_weight(k) * (Eigen::Rotation2Dd(-k * relabelling_turn<M>()) * D);
    StepParameters& p = c[static_cast<std::size_t>(k)];
    p = base;
    p.step = base.step + d.x();
    p.step_side = base.step_side + d.y() + side_trim;
  }
  return c;
}

/// Three steps from the section, composed.
struct GaitCycle {
  bool ok = false;
  const char* reason = "";
  std::array<GaitStep, cycle_steps> steps{};
  SectionCoordinates next = SectionCoordinates::Zero();  ///< P₃(P₂(P₁(s)))
  Eigen::Vector2d translation{0, 0};  ///< the platform's move over the three steps, in the first step's frame, m
  double heading_change = 0.0;        ///< the frame's turn over the three steps less 2π, rad
  double period = 0.0;                ///< the three steps' time, s
};

/// The cycle from s: step k from the section state step k − 1 lands in, the frames composed (step k's
/// translation is in its own start's canonical frame, which is turned by the earlier steps' yaw_turn).
template <analysis::TripodModel M>
GaitCycle gait_cycle(const SectionCoordinates& s, const CycleParameters& c,
                     const typename M::Params& params = typename M::Params{}, bool measure = false,
                     double friction = HybridOptions<M>::inf) {
  GaitCycle out;
  SectionCoordinates x = s;
  double turn = 0.0;
  for (int k = 0; k < cycle_steps; ++k) {
    const GaitStep st = gait_step<M>(x, c[static_cast<std::size_t>(k)], params, measure, friction);
    if (!st.ok) return out.reason = st.reason, out;
    out.steps[static_cast<std::size_t>(k)] = st;
    out.translation += Eigen::Rotation2Dd(turn) * st.translation;
    turn += st.yaw_turn;
    out.period += st.period;
    x = st.next;
  }
  out.next = x;
  out.heading_change = std::remainder(turn, 2.0 * std::numbers::pi);
  out.ok = true;
  return out;
}

/// P₃ as a map of Eigen::VectorXd (nullopt where a step fails).
template <analysis::TripodModel M>
auto cycle_map(const CycleParameters& c, const typename M::Params& params = typename M::Params{}) {
  return [c, params](const Eigen::VectorXd& s) -> std::optional<Eigen::VectorXd> {
    const GaitCycle g = gait_cycle<M>(SectionCoordinates(s), c, params);
    if (!g.ok) return std::nullopt;
    return Eigen::VectorXd(g.next);
  };
}

}  // namespace tripodyn::gait
