#pragma once
/// @file derivatives.hpp
/// Derivatives of the dynamics, for the models that emit them
/// (DifferentiableModel: every model tripodyn-gen writes):
///
///   * inverse_dynamics_derivatives(data, q, q̇, q̈): ∂τ/∂q into data.dtau_dq
///     and ∂τ/∂q̇ into data.dtau_dqd, τ = D q̈ + C q̇ + g (Pinocchio's
///     `computeRNEADerivatives`; ∂τ/∂q̈ = D is mass_matrix);
///   * gravity_derivative(data, q): ∂g/∂q into data.dg_dq.
///
/// Both are the emitted functions with data's sines and cosines of q. For a
/// model without them the functions do not exist and Data<M> has no such
/// members; generic code asks `if constexpr (DifferentiableModel<M>)`.

#include "tripodyn/data.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

/// ∂τ/∂q and ∂τ/∂q̇ of inverse dynamics at (q, q̇, q̈) into data.dtau_dq, data.dtau_dqd.
template <DifferentiableModel M>
void inverse_dynamics_derivatives(Data<M>& data, const Vector<M>& q, const Vector<M>& qd, const Vector<M>& qdd) {
  compute_trig(data, q);
  M::inverse_dynamics_derivatives(data.trig, q.data(), qd.data(), qdd.data(), data.constants(), data.dtau_dq.data(),
                                  data.dtau_dqd.data());
}

/// ∂g/∂q at q into data.dg_dq.
template <DifferentiableModel M>
const Matrix<M>& gravity_derivative(Data<M>& data, const Vector<M>& q) {
  compute_trig(data, q);
  M::gravity_derivative(data.trig, q.data(), data.constants(), data.dg_dq.data());
  return data.dg_dq;
}

}  // namespace tripodyn
