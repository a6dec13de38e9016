#pragma once
/// @file gait/step_controller_tangent.hpp
/// The kick-and-swing controller's own dependence on the state
/// (kick_and_swing_step.hpp), for the variational equations of a step
/// (gait_variational.hpp): δτ for the directions Φ = (δq, δq̇) of the
/// section's coordinates, and the controller's memory's tangent δm (the
/// start of the hold, settle_from = q(0), before the kick; the reference legs
/// A and B are held at, stance_reference at the lift-off, in the swing).
///
/// Analytic (the gait's controller: no distributed forces, no stance after
/// the step):
///  * hold and kick, τ = −k_p(t) (q − r) − k_d(t) q̇ + S(q) on the joints with
///    r = q(0) + b(t) (R(q) − q(0)) (b = 1 from the kick on), S the static
///    torques (with gravity_feedforward):
///    δτ = −k_p (δq − (1 − b) δm − b R′ δq) − k_d δq̇ + S′ δq. R′ = ∂R/∂q and
///    S′ = ∂S/∂q are central differences of stance_reference and
///    static_torques (kinematics, the legs' inverse kinematics and g alone,
///    step 1e-6);
///  * swing, τ_C solving L(q̈) = r(q, q̇) with L(v) = v_C − Φ′(φ) v_φ and
///    r = −k_p y − k_d ẏ + Φ″ φ̇² (y = q_C − Φ(φ)): differentiating at the
///    closed loop's q̈ = q̈(q, q̇, τ₀ + S_C τ_C),
///    L G δτ_C = δr + (∂Φ′/∂φ) δφ q̈_φ − L(∂q̈/∂q δq + ∂q̈/∂q̇ δq̇ + ∂q̈/∂τ δτ₀),
///    G = ∂q̈/∂τ_C; Φ′, Φ″ as the controller takes them (central differences of Φ with its step 1e-4), and
///    their φ-derivatives by the same differences one step further out.
/// Otherwise (distributed forces: no analytic derivative here): a central difference of τ along each direction (and the memory
/// moved with it), on a copy of the controller.

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "tripodyn/constrained_dynamics_tangent.hpp"
#include "tripodyn/gait/kick_and_swing_step.hpp"

namespace tripodyn::gait {

/// How the controller's dependence on the state enters the variational equations.
enum class ControllerTangent { analytic, differences };

/// Whether the controller has an analytic tangent with these parameters.
inline bool has_analytic_tangent(const StepParameters& p) {
  return !p.distribute_forces && !p.stance_after_step;
}

inline constexpr int section_dimension = 15;
/// nq x 15: a vector of the state's (or the controller's) tangent per section coordinate.
template <analysis::TripodModel M>
using SectionTangent = Eigen::Matrix<double, M::nq, section_dimension>;

/// ∂f/∂q of a map f: q ↦ R^nq by central differences (relative step 1e-6).
template <analysis::TripodModel M, class F>
Matrix<M> q_central_differences(F&& f, const Vector<M>& q) {
  Matrix<M> J;
  for (int i = 0; i < M::nq; ++i) {
    Vector<M> qp = q, qm = q;
    const double h = 1e-6 * std::max(1.0, std::abs(q(i)));
    qp(i) += h;
    qm(i) -= h;
    J.col(i) = (f(qp) - f(qm)) / (qp(i) - qm(i));
  }
  return J;
}

/// ∂(stance_reference)/∂q by central differences.
template <analysis::TripodModel M>
Matrix<M> stance_reference_jacobian(StepController<M>& control, const Vector<M>& q) {
  return q_central_differences<M>([&](const Vector<M>& x) { return control.stance_reference(x); }, q);
}

/// ∂(static_torques)/∂q by central differences.
template <analysis::TripodModel M>
Matrix<M> static_torques_jacobian(StepController<M>& control, const Vector<M>& q) {
  return q_central_differences<M>([&](const Vector<M>& x) { return control.static_torques(x); }, q);
}

/// δτ of the hold and the kick (three-leg stance before the swing); memory: δq(0).
template <analysis::TripodModel M>
SectionTangent<M> stance_tangent(StepController<M>& control, double t, const Vector<M>& q, const SectionTangent<M>& dq,
                                 const SectionTangent<M>& dqd, const SectionTangent<M>& memory) {
  const StepParameters& p = control.parameters();
  const SectionTangent<M> dR = stance_reference_jacobian(control, q) * dq;
  double kp = p.kp, kd = p.kd, b = 1.0;
  if (t < p.kick_start) {
    b = smoothstep(t / p.kick_start);
    kp = p.kp_land + b * (p.kp - p.kp_land);
    kd = p.kd_land + b * (p.kd - p.kd_land);
  }
  SectionTangent<M> T = -kp * (dq - (1 - b) * memory - b * dR) - kd * dqd;
  if (p.gravity_feedforward) T += static_torques_jacobian(control, q) * dq;  // zero on the platform's rows
  T.template topRows<6>().setZero();
  return T;
}

/// Φ′, Φ″ as the controller takes them and their derivatives in φ.
struct ConstraintSlopes {
  Eigen::Vector3d d1, d2, d1_dphi, d2_dphi;
};
template <analysis::TripodModel M>
ConstraintSlopes constraint_slopes(const StepController<M>& control, double phi) {
  const double h = 1e-4;  // the controller's step (StepController::swing)
  Eigen::Vector3d c[5];
  for (int k = 0; k < 5; ++k) c[k] = control.constraint(phi + (k - 2) * h);
  ConstraintSlopes s;
  s.d1 = (c[3] - c[1]) / (2 * h);
  s.d2 = (c[3] - 2 * c[2] + c[1]) / (h * h);
  s.d1_dphi = ((c[4] - c[2]) / (2 * h) - (c[2] - c[0]) / (2 * h)) / (2 * h);
  s.d2_dphi = ((c[4] - 2 * c[3] + c[2]) - (c[2] - 2 * c[1] + c[0])) / (2 * h * h * h);
  return s;
}

/// δτ of the swing at the closed loop's linearisation L (data: its factorisations, q̈); memory: δ(the held
/// reference).
template <analysis::TripodModel M>
SectionTangent<M> swing_tangent(const StepController<M>& control, const Data<M>& data, const Vector<M>& q,
                                const Vector<M>& qd, const ConstrainedLinearization<M>& L, const SectionTangent<M>& dq,
                                const SectionTangent<M>& dqd, const SectionTangent<M>& memory) {
  constexpr int C = leg_C<M>;
  const StepParameters& p = control.parameters();
  const ConstraintSlopes s = constraint_slopes(control, q(pitch));
  const double dphi = qd(pitch), qdd_phi = data.qdd(pitch);
  SectionTangent<M> T = -p.kp * (dq - memory) - p.kd * dqd;  // legs A and B held
  T.template topRows<6>().setZero();
  T.template middleRows<3>(C).setZero();
  SectionTangent<M> U;  // δq̈ with δτ_C = 0
  ForceDirections<M, section_dimension> dl;
  constrained_tangent<M, section_dimension>(data, L, dq, dqd, T, U, dl);
  Directions<M, 3> G, unit = Directions<M, 3>::Zero();  // G = ∂q̈/∂τ_C
  unit.template middleRows<3>(C).setIdentity();
  ForceDirections<M, 3> dl3;
  constrained_tangent<M, 3>(data, L, Directions<M, 3>::Zero(), Directions<M, 3>::Zero(), unit, G, dl3);
  const Eigen::Matrix3d LG = G.template middleRows<3>(C) - s.d1 * G.row(pitch);
  const auto dphi_j = dq.row(pitch);
  const auto ddphi_j = dqd.row(pitch);
  const Eigen::Matrix<double, 3, section_dimension> dy = dq.template middleRows<3>(C) - s.d1 * dphi_j;
  const Eigen::Matrix<double, 3, section_dimension> dyd =
      dqd.template middleRows<3>(C) - (s.d1_dphi * dphi) * dphi_j - s.d1 * ddphi_j;
  const Eigen::Matrix<double, 3, section_dimension> rhs =
      -p.kp_swing * dy - p.kd_swing * dyd + (s.d2_dphi * dphi * dphi) * dphi_j + (2 * dphi * s.d2) * ddphi_j +
      (s.d1_dphi * qdd_phi) * dphi_j - (U.template middleRows<3>(C) - s.d1 * U.row(pitch));
  T.template middleRows<3>(C) = LG.partialPivLu().solve(rhs);
  return T;
}

/// δτ by central differences of the controller `probe` along each direction, its memory (value: q(0) in
/// three-leg stance, the held reference in the swing) moved with it.
template <analysis::TripodModel M>
SectionTangent<M> differenced_tangent(StepController<M>& probe, double t, const Vector<M>& q, const Vector<M>& qd,
                                      Mode<M> mode, const SectionTangent<M>& dq, const SectionTangent<M>& dqd,
                                      const Vector<M>& memory_value, const SectionTangent<M>& memory) {
  const bool swing = mode != Mode<M>::all();
  SectionTangent<M> T;
  for (int j = 0; j < section_dimension; ++j) {
    const double size = std::max({dq.col(j).cwiseAbs().maxCoeff(), dqd.col(j).cwiseAbs().maxCoeff(),
                                  memory.col(j).cwiseAbs().maxCoeff()});
    if (!(size > 0.0)) {
      T.col(j).setZero();
      continue;
    }
    const double eps = 1e-6 / size;
    Vector<M> tau[2];
    for (int sgn = 0; sgn < 2; ++sgn) {
      const double e = sgn == 0 ? eps : -eps;
      const Vector<M> m = memory_value + e * memory.col(j);
      if (swing) probe.set_swing_hold_reference(m);
      else probe.settle_from(m);
      tau[sgn] = probe(t, q + e * dq.col(j), qd + e * dqd.col(j), mode);
    }
    T.col(j) = (tau[0] - tau[1]) / (2 * eps);
  }
  if (swing) probe.set_swing_hold_reference(memory_value);
  else probe.settle_from(memory_value);
  return T;
}

}  // namespace tripodyn::gait
