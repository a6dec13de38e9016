#pragma once
/// @file gait/travelling_gait.hpp
/// A kick-and-swing gait that travels (docs/gait.md): a period-3 orbit of the
/// return map, three steps (kick legs C, A, B of the first step's labelling)
/// with their own landing offsets, whose net motion over the three steps is a
/// translation of prescribed length and no turn.
///
/// A period-1 orbit cannot travel: its step is a rotation of the ground about
/// the feet's circumcentre (docs/gait.md). Over a cycle of three steps every
/// foot moves by the same vector D (the cycle's translation); if each stance
/// puts the platform over its feet's centroid, the k-th step's swing foot
/// lands w_k D (w = 1, 2/3, 1/3) from where the posture puts it relative to
/// the platform, D seen in step k's frame (turned by −k · 2π/3). So the cycle's
/// unknowns are the section state s, D (2) and a sideways trim e added to
/// every step's `step_side` (it sets the cycle's turn, as in the turning
/// gait): z = (s, D, e), 18 numbers, and Newton (analysis/newton_root) solves
///
///   F(z) = (P₃(P₂(P₁(s))) − s, T(z) − T*, Δψ(z)) = 0,
///
/// P_k the return map (gait_return_map.hpp) with step k's parameters, T the
/// platform's move over the three steps in the first step's frame, T* =
/// 3 L (cos θ, sin θ) for an advance L a step in the direction θ, and Δψ the
/// frame's turn over the cycle less 2π (three relabellings): the net heading
/// change. Newton's DF is the chain rule through the three steps' variational
/// equations (travelling_gait_jacobian.hpp), or central differences of F
/// (GaitJacobian::differences, 108 steps a Jacobian). The Floquet
/// multipliers are those of the three-step map's DP₃ at s* (the product of
/// the steps' DP, or central differences of P₃).

#include <array>
#include <cmath>
#include <numbers>
#include <optional>

#include <Eigen/Dense>

#include "tripodyn/analysis/fixed_point_newton.hpp"
#include "tripodyn/gait/gait_cycle.hpp"
#include "tripodyn/gait/gait_fixed_point.hpp"
#include "tripodyn/gait/gait_return_map.hpp"
#include "tripodyn/gait/travelling_gait_jacobian.hpp"

namespace tripodyn::gait {

/// The base step of the travelling gait: the friction-feasible one with the sideways offset's smoothstep
/// ending at the touchdown (as in the turning gait: the foot at rest sideways when it lands) and a stiffer
/// snap onto the constraint (kp_swing 2500 s⁻², kd_swing 100 s⁻¹; the friction gait's 1000 and 80 leave a
/// slow error mode of 65 ms in a swing of about 40 ms, and a landing offset moves the foot by 28 % of itself).
inline StepParameters travel_base_parameters() {
  StepParameters p = friction_gait_parameters();
  p.side_end = 1.0;
  p.kp_swing = 2500.0;
  p.kd_swing = 100.0;
  return p;
}

/// The direction of travel, rad, in the first step's frame (its kick leg C along +x), that makes the largest
/// sideways offset max_k w_k |sin(θ − k · 2π/3)| least: 0.397 |D| at −23.4°.
inline constexpr double travel_direction_least_side = -0.4084;

/// What to solve for.
struct TravelOptions {
  double step_length = 0.004;                       ///< L: the platform's advance a step, m (3 L a cycle)
  double direction = travel_direction_least_side;  ///< θ, rad, in the first step's frame
  StepParameters base = travel_base_parameters();
  int warmup_cycles = 3;  ///< cycles walked from rest (with the first guess of D) before Newton starts
  FixedPointOptions newton{1e-9, 12, 1e-5};
  GaitJacobian jacobian = GaitJacobian::variational;  ///< how DF (Newton's) and DP₃ (the multipliers') are computed
  VariationalOptions variational = travel_variational_options();  ///< the steps' variational equations
};

struct TravellingGait {
  FixedPointResult newton;     ///< on z = (s, D, e)
  CycleParameters steps{};     ///< the solved steps' parameters
  SectionCoordinates section = SectionCoordinates::Zero();  ///< s*, the first step's start
  Eigen::Vector2d foot_move{0, 0};  ///< D, m
  double side_trim = 0.0;           ///< e, m
  GaitCycle cycle;                  ///< the cycle from s*, measured
  Eigen::MatrixXd jacobian;         ///< DP₃ at s* (TravelOptions::jacobian)
  Eigen::VectorXcd multipliers;     ///< its eigenvalues, largest modulus first
};

/// F(z) of the header's comment for the target translation T*.
template <analysis::TripodModel M>
auto travel_equations(const StepParameters& base, const Eigen::Vector2d& target, const typename M::Params& params) {
  return [base, target, params](const Eigen::VectorXd& z) -> std::optional<Eigen::VectorXd> {
    const CycleParameters c = travel_cycle_parameters<M>(base, z.segment<2>(15), z(17));
    const GaitCycle g = gait_cycle<M>(SectionCoordinates(z.head<15>()), c, params);
    if (!g.ok) return std::nullopt;
    Eigen::VectorXd F(18);
    F << g.next - z.head<15>(), g.translation - target, g.heading_change;
    return F;
  };
}

/// The travelling gait: cycles walked from rest, then Newton on z = (s, D, e) (DF as opt.jacobian says); the
/// cycle from s* measured, DP₃ and its multipliers.
template <analysis::TripodModel M>
TravellingGait find_travelling_gait(const TravelOptions& opt = {}, const typename M::Params& params = typename M::Params{}) {
  TravellingGait g;
  const Eigen::Vector2d target = 3.0 * opt.step_length * Eigen::Vector2d(std::cos(opt.direction), std::sin(opt.direction));
  Eigen::VectorXd z(18);
  z << rest_section<M>(params), target, 0.0;  // every foot moves by the platform's move: D = T* at first
  for (int k = 0; k < opt.warmup_cycles; ++k) {
    const GaitCycle w = gait_cycle<M>(SectionCoordinates(z.head<15>()), travel_cycle_parameters<M>(opt.base, target, 0.0), params);
    if (!w.ok) break;
    z.head<15>() = w.next;
  }
  const auto F = travel_equations<M>(opt.base, target, params);
  const auto DF = [&](const Eigen::VectorXd& x) { return travel_jacobian<M>(x, opt.base, params, opt.variational); };
  g.newton = opt.jacobian == GaitJacobian::differences ? newton_root(F, z, opt.newton) : newton_root(F, DF, z, opt.newton);
  g.section = g.newton.x.head<15>();
  g.foot_move = g.newton.x.segment<2>(15);
  g.side_trim = g.newton.x(17);
  g.steps = travel_cycle_parameters<M>(opt.base, g.foot_move, g.side_trim);
  g.cycle = gait_cycle<M>(g.section, g.steps, params, true);
  if (!g.newton.converged) return g;
  const auto J = opt.jacobian == GaitJacobian::differences
                     ? central_difference_jacobian(cycle_map<M>(g.steps, params), Eigen::VectorXd(g.section),
                                                   opt.newton.jacobian_step)
                     : cycle_jacobian<M>(g.section, g.steps, params, opt.variational);
  if (J) {
    g.jacobian = *J;
    g.multipliers = floquet_multipliers(g.jacobian);
  }
  return g;
}

}  // namespace tripodyn::gait
