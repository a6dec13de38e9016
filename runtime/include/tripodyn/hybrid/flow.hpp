#pragma once
/// @file hybrid/flow.hpp
/// The flow of a mode: the constrained dynamics of its feet (λ from the KKT
/// system, constrained_dynamics.hpp) under the caller's controller
/// τ = u(t, q, q̇, mode), as the first-order system x = (q, q̇) that odeint
/// integrates (a std::array state: no allocation). The right-hand side
/// records the first singular or non-finite evaluation instead of throwing,
/// as simulate's does (ode_system.hpp).

#include <array>
#include <concepts>
#include <cstddef>

#include <Eigen/Core>

#include "tripodyn/constrained_dynamics.hpp"
#include "tripodyn/data.hpp"
#include "tripodyn/hybrid/event.hpp"
#include "tripodyn/hybrid/guards.hpp"
#include "tripodyn/hybrid/hybrid_options.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/ode_system.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

/// A controller of simulate_hybrid: τ = u(t, q, q̇, mode), all nq
/// generalized forces (zero on the passive coordinates). Called at every
/// evaluation of the flow and of the guards, so it must be a function of its
/// arguments (no state that changes between calls).
template <class U, class M>
concept HybridController = GeneratedModel<M> && requires(U& u, double t, const Vector<M>& q, Mode<M> mode) {
  { u(t, q, q, mode) } -> std::convertible_to<Vector<M>>;
};

/// A controller that also gives the constrained dynamics under its τ, where it has them at hand (a
/// computed torque solves the dynamics for its τ anyway; the dynamics is affine in τ):
/// u.torques_and_dynamics(data, t, q, q̇, mode, options, τ) sets τ = u(t, q, q̇, mode) and returns, with
/// data.qdd and data.lambda, what constrained_dynamics(data, q, q̇, τ, mode, options) would (up to rounding).
/// The flow and the guards then take them instead of solving again.
template <class U, class M>
concept DynamicsController =
    HybridController<U, M> && requires(U& u, Data<M>& data, double t, const Vector<M>& q, Mode<M> mode,
                                       const ConstraintOptions& opt, Vector<M>& tau) {
      { u.torques_and_dynamics(data, t, q, q, mode, opt, tau) } -> std::same_as<ConstrainedDynamicsResult>;
    };

/// The controller τ = 0.
template <GeneratedModel M>
struct ZeroTorque {
  Vector<M> operator()(double, const Vector<M>&, const Vector<M>&, Mode<M>) const { return Vector<M>::Zero(); }
};

namespace detail {

/// What the flow and the guards share: the workspace, the controller, the
/// current mode, the last evaluation's τ and the first failure.
template <GeneratedModel M, class Controller>
struct FlowContext : FirstFailure {
  Data<M>* data = nullptr;
  Controller* control = nullptr;
  Mode<M> mode{};
  ConstraintOptions constraints{};
  std::array<double, M::nq> reference_diagonal{};  ///< D_kk at the initial state (constraints.mass)
  Vector<M> tau = Vector<M>::Zero();               ///< τ of the last evaluation
  std::size_t evaluations = 0;
  const HybridOptions<M>* options = nullptr;
  /// The normal-force and pivot guards over the flow's evaluations since the last reset (a step's stages).
  DynamicGuardMinima<M> stage_minima{};

  /// The flow's last evaluation (FlowRhs), while nothing else has used data since: dopri5's last stage
  /// is at the end of its step, where the guards are evaluated next (first same as last).
  bool holds_flow_evaluation = false;
  double flow_t = 0.0;
  OdeState<M> flow_x{};
  ConstrainedDynamicsResult flow_result{};

  /// τ = u(t, q, q̇, mode) and the constrained dynamics in mode: data.qdd, data.lambda (the controller's
  /// where it gives them, DynamicsController).
  ConstrainedDynamicsResult evaluate(double t, const Vector<M>& q, const Vector<M>& qd) {
    holds_flow_evaluation = false;
    if constexpr (DynamicsController<Controller, M>) {
      return control->torques_and_dynamics(*data, t, q, qd, mode, constraints, tau);
    } else {
      tau = (*control)(t, q, qd, mode);
      return constrained_dynamics<M>(*data, q, qd, tau, mode, constraints);
    }
  }

  /// evaluate(t, x), or the flow's last evaluation where that was at (t, x) in this mode (the controller is
  /// a function of its arguments, so τ, data.qdd and data.lambda are what evaluate would give).
  ConstrainedDynamicsResult evaluate_or_reuse(double t, const OdeState<M>& x, const Vector<M>& q, const Vector<M>& qd) {
    if (holds_flow_evaluation && t == flow_t && x == flow_x) return flow_result;
    return evaluate(t, q, qd);
  }
};

/// The state x = (q, q̇) as two vectors.
template <GeneratedModel M>
void split_state(const OdeState<M>& x, Vector<M>& q, Vector<M>& qd) {
  q = Eigen::Map<const Vector<M>>(x.data());
  qd = Eigen::Map<const Vector<M>>(x.data() + M::nq);
}

template <GeneratedModel M>
OdeState<M> join_state(const Vector<M>& q, const Vector<M>& qd) {
  OdeState<M> x;
  Eigen::Map<Vector<M>>(x.data()) = q;
  Eigen::Map<Vector<M>>(x.data() + M::nq) = qd;
  return x;
}

/// ẋ = (q̇, q̈) of the current mode, as odeint calls it.
template <GeneratedModel M, class Controller>
struct FlowRhs {
  FlowContext<M, Controller>* ctx;
  void operator()(const OdeState<M>& x, OdeState<M>& dxdt, double t) const {
    ++ctx->evaluations;
    Vector<M> q, qd;
    split_state<M>(x, q, qd);
    const ConstrainedDynamicsResult r = ctx->evaluate(t, q, qd);
    ctx->holds_flow_evaluation = true;
    ctx->flow_t = t;
    ctx->flow_x = x;
    ctx->flow_result = r;
    if (ctx->options && r.ok()) ctx->stage_minima.record(*ctx->data, ctx->mode, r, *ctx->options);
    const Vector<M>& qdd = ctx->data->qdd;
    if (!r.ok() || !qdd.allFinite() || !qd.allFinite() || !ctx->tau.allFinite()) {
      ctx->fail(r.ok() ? Status::non_finite_state : r.status, t, r.index);
      dxdt.fill(0.0);
      return;
    }
    Eigen::Map<Vector<M>>(dxdt.data()) = qd;
    Eigen::Map<Vector<M>>(dxdt.data() + M::nq) = qdd;
  }
};

}  // namespace detail
}  // namespace tripodyn
