#pragma once
/// @file gait/travelling_gait_jacobian.hpp
/// DF of the travelling gait's equations (travelling_gait.hpp)
/// F(z) = (P₃(s) − s, T(z) − T*, Δψ(z)), z = (s, D, e), by the chain rule
/// through the cycle's three steps (gait_cycle.hpp):
///
///   s₀ = s, ψ₀ = 0;  s_{k+1} = P_k(s_k; p_k),  ψ_{k+1} = ψ_k + y_k(s_k; p_k),
///   T = Σ_k R(ψ_k) t_k(s_k; p_k),
///
/// p_k = (step, step_side) of step k, affine in (D, e)
/// (landing_offset_sensitivity), t_k and y_k the step's translation and turn
/// (GaitStep). Along the cycle
///
///   ds_{k+1} = ∂P_k/∂s ds_k + ∂P_k/∂p dp_k,
///   dψ_{k+1} = dψ_k + ∂y_k/∂s ds_k + ∂y_k/∂p dp_k,
///   dT      += R(ψ_k) (∂t_k/∂s ds_k + ∂t_k/∂p dp_k) + R(ψ_k) J t_k dψ_k
///
/// (J the quarter turn: R′ = R J). ∂/∂s is the step's variational equations
/// (gait_step_jacobian: DP and motion_jacobian, the relabelling of the legs
/// and the canonical frame's rigid motion included); ∂/∂p central
/// differences of gait_step in the two landing offsets (four steps a step:
/// the variational equations carry the state's directions, not the swing
/// constraint's parameters). DP₃ is the product of the three steps' DP.

#include <cmath>
#include <numbers>
#include <optional>

#include <Eigen/Dense>

#include "tripodyn/gait/gait_cycle.hpp"
#include "tripodyn/gait/gait_step_jacobian.hpp"

namespace tripodyn::gait {

/// The landing offsets' difference step, m: the step's integration error (about 1e-9) over 2h is 5e-6,
/// the truncation h² |P‴| / 6 below 1e-8 (the offsets are about 1e-2 m).
inline constexpr double landing_offset_step = 1e-4;

/// ∂(P, translation x, y, yaw_turn)/∂(step, step_side) of one step from s (18 x 2), central differences of
/// gait_step; nullopt where a step fails.
template <analysis::TripodModel M>
std::optional<Eigen::Matrix<double, 18, 2>> landing_offset_jacobian(const SectionCoordinates& s, const StepParameters& p,
                                                                    const typename M::Params& params) {
  Eigen::Matrix<double, 18, 2> G;
  for (int j = 0; j < 2; ++j) {
    double StepParameters::*offset = j == 0 ? &StepParameters::step : &StepParameters::step_side;
    StepParameters a = p, b = p;
    a.*offset += landing_offset_step;
    b.*offset -= landing_offset_step;
    const GaitStep u = gait_step<M>(s, a, params), v = gait_step<M>(s, b, params);
    if (!u.ok || !v.ok) return std::nullopt;
    G.col(j) << u.next - v.next, u.translation - v.translation,
        std::remainder(u.yaw_turn - v.yaw_turn, 2.0 * std::numbers::pi);
    G.col(j) /= a.*offset - b.*offset;
  }
  return G;
}

/// The variational equations' tolerances for the travelling gait's steps: 1e-6. Its step's controller is
/// differenced (static torques, distributed forces), and at 1e-8 its tangent's rounding stalls dopri5's step
/// control (from an orbit's section: 118 000 right-hand sides, 12.7 s a step); at 1e-6 8 800 and 1.0 s, DP
/// within 2.4e-6 of its largest entry of the map's central differences (docs/gait.md).
inline VariationalOptions travel_variational_options() {
  VariationalOptions o;
  o.abs_tol = o.rel_tol = 1e-6;
  return o;
}

/// DP₃(s) of the cycle, the product of its steps' DP from the variational equations; nullopt where a step or
/// its tangent fails.
template <analysis::TripodModel M>
std::optional<Eigen::MatrixXd> cycle_jacobian(const SectionCoordinates& s, const CycleParameters& c,
                                              const typename M::Params& params = typename M::Params{},
                                              const VariationalOptions& opt = travel_variational_options()) {
  Eigen::MatrixXd DP = Eigen::MatrixXd::Identity(15, 15);
  SectionCoordinates x = s;
  for (const StepParameters& p : c) {
    const GaitStepJacobian J = gait_step_jacobian<M>(x, p, params, opt);
    if (!J.ok) return std::nullopt;
    DP = J.jacobian * DP;
    x = J.step.next;
  }
  return DP;
}

/// DF(z) of travel_equations (18 x 18) for the base step, by the chain rule of the file's comment; nullopt
/// where a step or its tangent fails.
template <analysis::TripodModel M>
std::optional<Eigen::MatrixXd> travel_jacobian(const Eigen::VectorXd& z, const StepParameters& base,
                                               const typename M::Params& params = typename M::Params{},
                                               const VariationalOptions& opt = travel_variational_options()) {
  using ToZ = Eigen::Matrix<double, 15, 18>;
  const CycleParameters c = travel_cycle_parameters<M>(base, z.segment<2>(15), z(17));
  ToZ S = ToZ::Identity();                                   // ds_k/dz
  Eigen::Matrix<double, 1, 18> dpsi = Eigen::Matrix<double, 1, 18>::Zero();  // dψ_k/dz
  Eigen::Matrix<double, 2, 18> dT = Eigen::Matrix<double, 2, 18>::Zero();
  SectionCoordinates s = z.head<15>();
  double psi = 0.0;
  for (int k = 0; k < cycle_steps; ++k) {
    const StepParameters& p = c[static_cast<std::size_t>(k)];
    const GaitStepJacobian J = gait_step_jacobian<M>(s, p, params, opt);
    if (!J.ok) return std::nullopt;
    const std::optional<Eigen::Matrix<double, 18, 2>> G = landing_offset_jacobian<M>(s, p, params);
    if (!G) return std::nullopt;
    Eigen::Matrix<double, 18, 15> of_s;  // (P, t, y) of step k against its start
    of_s << J.jacobian, J.motion_jacobian;
    Eigen::Matrix<double, 2, 18> dp = Eigen::Matrix<double, 2, 18>::Zero();
    dp.rightCols<3>() = landing_offset_sensitivity<M>(k);
    const Eigen::Matrix<double, 18, 18> d = of_s * S + *G * dp;  // (P, t, y) of step k against z
    const Eigen::Matrix2d R = Eigen::Rotation2Dd(psi).toRotationMatrix();
    const Eigen::Vector2d turned(-J.step.translation.y(), J.step.translation.x());  // J t_k
    dT += R * d.middleRows<2>(15) + (R * turned) * dpsi;
    dpsi += d.row(17);
    S = d.topRows<15>();
    psi += J.step.yaw_turn;
    s = J.step.next;
  }
  Eigen::MatrixXd DF(18, 18);
  DF << S - ToZ::Identity(), dT, dpsi;
  return DF;
}

}  // namespace tripodyn::gait
