#pragma once
/// @file linearization.hpp
/// Linearised forward dynamics of a generated model: the A and B of
/// d/dt (q, q̇) ≈ A (q, q̇) + B τ about a state, what a linearisation at an
/// equilibrium, an LQR or MPC controller, or the transverse linearisation
/// of a gait (thesis §6.1) needs.
///
/// Maths: forward dynamics q̈ = FD(q, q̇, τ) is the inverse of inverse
/// dynamics, ID(q, q̇, FD(q, q̇, τ)) = τ. Differentiating that identity
/// (∂ID/∂q̈ = D):
///
///     ∂q̈/∂q = −D⁻¹ ∂τ/∂q,   ∂q̈/∂q̇ = −D⁻¹ ∂τ/∂q̇,   ∂q̈/∂τ = D⁻¹,
///
/// with ∂τ/∂q, ∂τ/∂q̇ the emitted M::inverse_dynamics_derivatives at
/// (q, q̇, q̈ = FD). Then
///
///     A = [ 0        I       ]    B = [ 0   ]
///         [ ∂q̈/∂q   ∂q̈/∂q̇ ]        [ D⁻¹ ]
///
/// Steps: forward dynamics (trig, D, h, factorisation, solve), the emitted
/// derivatives, 3 nq solves with the same factorisation. Nothing allocated.

#include "tripodyn/forward_dynamics.hpp"

namespace tripodyn {

/// Workspace and results of linearized_forward_dynamics.
template <DifferentiableModel M>
struct LinearizationData {
  static constexpr int n = M::nq;
  Matrix<M> dtau_dq = Matrix<M>::Zero();           ///< ∂τ/∂q of inverse dynamics at (q, q̇, q̈)
  Matrix<M> dtau_dqd = Matrix<M>::Zero();          ///< ∂τ/∂q̇
  Matrix<M> dqdd_dq = Matrix<M>::Zero();           ///< ∂q̈/∂q = −D⁻¹ ∂τ/∂q
  Matrix<M> dqdd_dqd = Matrix<M>::Zero();          ///< ∂q̈/∂q̇ = −D⁻¹ ∂τ/∂q̇
  Matrix<M> dqdd_dtau = Matrix<M>::Zero();         ///< ∂q̈/∂τ = D⁻¹
  Eigen::Matrix<double, 2 * n, 2 * n> A = Eigen::Matrix<double, 2 * n, 2 * n>::Zero();  ///< ∂(q̇, q̈)/∂(q, q̇)
  Eigen::Matrix<double, 2 * n, n> B = Eigen::Matrix<double, 2 * n, n>::Zero();          ///< ∂(q̇, q̈)/∂τ
};

/// Forward dynamics at (q, q̇, τ) on `fd` (fd.qdd holds q̈; D and its
/// factorisation are reused if fd holds them for q) and its linearisation
/// into data.A, data.B. A singular mass matrix is returned as in
/// forward_dynamics, with A and B set to NaN.
template <DifferentiableModel M>
ForwardDynamicsResult linearized_forward_dynamics(Data<M>& fd, const Vector<M>& q, const Vector<M>& qd,
                                                  const Vector<M>& tau, LinearizationData<M>& data,
                                                  const PivotOptions& opt = {}) {
  constexpr int n = M::nq;
  const ForwardDynamicsResult info = forward_dynamics<M>(fd, q, qd, tau, opt);
  if (!info.ok()) {
    data.A.setConstant(std::numeric_limits<double>::quiet_NaN());
    data.B.setConstant(std::numeric_limits<double>::quiet_NaN());
    return info;
  }
  M::inverse_dynamics_derivatives(fd.trig, q.data(), qd.data(), fd.qdd.data(), fd.constants(), data.dtau_dq.data(),
                                  data.dtau_dqd.data());
  data.dqdd_dq = -data.dtau_dq;
  fd.factor.solve_in_place(data.dqdd_dq);
  data.dqdd_dqd = -data.dtau_dqd;
  fd.factor.solve_in_place(data.dqdd_dqd);
  data.dqdd_dtau.setIdentity();
  fd.factor.solve_in_place(data.dqdd_dtau);
  data.A.template topLeftCorner<n, n>().setZero();
  data.A.template topRightCorner<n, n>().setIdentity();
  data.A.template bottomLeftCorner<n, n>() = data.dqdd_dq;
  data.A.template bottomRightCorner<n, n>() = data.dqdd_dqd;
  data.B.template topRows<n>().setZero();
  data.B.template bottomRows<n>() = data.dqdd_dtau;
  return info;
}

}  // namespace tripodyn
