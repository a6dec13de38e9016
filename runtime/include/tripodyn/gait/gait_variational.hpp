#pragma once
/// @file gait/gait_variational.hpp
/// DP, the Jacobian of the step's return map (gait_return_map.hpp), from the
/// variational equations of the hybrid flow (docs/gait.md, "Fixed point and
/// multipliers"):
///
///   Φ(0) = ∂lift/∂s; in each mode Φ̇ = [0 I; ∂q̈/∂q ∂q̈/∂q̇] Φ + [0; ∂q̈/∂τ] δτ,
///   integrated with the state (dopri5), ∂q̈/∂· the constrained dynamics'
///   linearisation (constrained_dynamics_tangent.hpp: the emitted ∂τ/∂q,
///   ∂τ/∂q̇ of inverse dynamics), δτ the controller's own dependence on the
///   state (step_controller_tangent.hpp);
///   at the lift-off of foot C (guard λ_n,C = 0) the saltation matrix
///   Φ⁺ = Φ⁻ + (f⁺ − f⁻) ∇g Φ⁻ / ġ, or Φ⁺ = Φ⁻ when the lift-off is the pull's
///   switch at kick_start + push_time (the guard jumps through 0 at a fixed
///   time, which no state moves);
///   at the touchdown (guard z_C = 0) the state at the event,
///   Φ_e = Φ⁻ − f⁻ (∇z_C Φ⁻) / (∇z_C f⁻), then the impact map's derivative;
///   DP = ∂(chart ∘ canonical ∘ relabel)/∂(q, q̇⁺) Φ⁺ (that last map, algebra
///   alone, by central differences, step 1e-6).
///
/// The events (times, states, the impulse's feet) are those of the hybrid
/// simulator's run of the step (gait_step's), each segment of the tangent's
/// integration restarted from the run's state there.

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>

#include <boost/numeric/odeint/integrate/integrate_adaptive.hpp>
#include <boost/numeric/odeint/stepper/generation.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <boost/numeric/odeint/util/odeint_error.hpp>

#include <Eigen/Dense>

#include "tripodyn/constrained_dynamics_tangent.hpp"
#include "tripodyn/gait/gait_return_map.hpp"
#include "tripodyn/gait/step_controller_tangent.hpp"

namespace tripodyn::gait {

/// Options of gait_step_jacobian.
struct VariationalOptions {
  /// analytic where the controller has it (has_analytic_tangent), else differences of the controller.
  ControllerTangent controller = ControllerTangent::analytic;
  double abs_tol = 1e-8, rel_tol = 1e-8;  ///< dopri5 on (x, Φ)
  double max_step = 1e-2;                   ///< s
};

/// P(s) and DP(s).
struct GaitStepJacobian {
  bool ok = false;
  const char* reason = "";
  GaitStep step{};                                                                 ///< P(s) and the step
  Eigen::Matrix<double, 15, 15> jacobian = Eigen::Matrix<double, 15, 15>::Zero();  ///< DP(s)
  /// ∂(translation x, y, yaw_turn)/∂s of the step (GaitStep's: the travelling gait's cycle composes them)
  Eigen::Matrix<double, 3, 15> motion_jacobian = Eigen::Matrix<double, 3, 15>::Zero();
  ControllerTangent controller = ControllerTangent::analytic;                      ///< the controller's tangent used
  std::size_t rhs_evaluations = 0;                                                 ///< of the variational system
};

/// s' = chart(canonical(relabel(q, q̇))): the state just after the touchdown in section coordinates.
template <analysis::TripodModel M>
SectionCoordinates landing_section(Vector<M> q, Vector<M> qd) {
  relabel<M>(q, qd);
  to_canonical_frame<M>(q, qd);
  return section_chart<M>(q, qd);
}

/// ∂s'/∂(q, q̇) of landing_section by central differences (15 x 2nq).
template <analysis::TripodModel M>
Eigen::Matrix<double, 15, 2 * M::nq> landing_section_jacobian(const Vector<M>& q, const Vector<M>& qd) {
  Eigen::Matrix<double, 15, 2 * M::nq> G;
  for (int i = 0; i < 2 * M::nq; ++i) {
    Vector<M> qp = q, qm = q, vp = qd, vm = qd;
    double& up = i < M::nq ? qp(i) : vp(i - M::nq);
    double& um = i < M::nq ? qm(i) : vm(i - M::nq);
    const double h = 1e-6 * std::max(1.0, std::abs(up));
    up += h;
    um -= h;
    G.col(i) = (landing_section<M>(qp, vp) - landing_section<M>(qm, vm)) / (up - um);
  }
  return G;
}

/// ∂(translation x, y, yaw_turn)/∂q of the step landing at q (gait_return_map's fill_step: the platform's x, y,
/// and the yaw of the relabelled frame), 3 x nq; the yaw's row by central differences (step 1e-6), its
/// difference taken modulo 2π.
template <analysis::TripodModel M>
Eigen::Matrix<double, 3, M::nq> landing_motion_jacobian(const Vector<M>& q) {
  Eigen::Matrix<double, 3, M::nq> G = Eigen::Matrix<double, 3, M::nq>::Zero();
  G(0, 0) = G(1, 1) = 1.0;
  const auto relabelled_yaw = [](Vector<M> x) {
    Vector<M> v = Vector<M>::Zero();
    relabel<M>(x, v);
    return x(3);
  };
  for (int i = 3; i < 6; ++i) {  // the yaw of R(ypr) Rz(α): the platform's Euler angles alone
    Vector<M> qp = q, qm = q;
    const double h = 1e-6 * std::max(1.0, std::abs(q(i)));
    qp(i) += h;
    qm(i) -= h;
    G(2, i) = std::remainder(relabelled_yaw(qp) - relabelled_yaw(qm), 2.0 * std::numbers::pi) / (qp(i) - qm(i));
  }
  return G;
}

/// ∂(q, q̇)/∂s of section_lift at its result (q, q̇): the joint angles and platform rates are s; height,
/// pitch and roll keep the feet on the ground (∂z_k/∂q δq = 0), the legs' rates keep them at rest
/// (J δq̇ + (∂J/∂q δq) q̇ = 0).
template <analysis::TripodModel M>
Eigen::Matrix<double, 2 * M::nq, 15> section_lift_jacobian(Data<M>& data, Data<M>& work, const Vector<M>& q,
                                                            const Vector<M>& qd) {
  Eigen::Matrix<double, 2 * M::nq, 15> T = Eigen::Matrix<double, 2 * M::nq, 15>::Zero();
  auto dq = T.template topRows<M::nq>();
  auto dqd = T.template bottomRows<M::nq>();
  for (int i = 0; i < 9; ++i) dq(section_positions<M>[static_cast<std::size_t>(i)], i) = 1.0;
  for (int i = 0; i < 6; ++i) dqd(i, 9 + i) = 1.0;
  const StackedJacobian<M> J = contact_jacobians(data, q);
  Eigen::Matrix3d dh;
  Eigen::Matrix<double, 3, 15> rhs = Eigen::Matrix<double, 3, 15>::Zero();
  for (int k = 0; k < 3; ++k) {
    for (int j = 0; j < 3; ++j) dh(k, j) = J(3 * k + 2, section_platform[static_cast<std::size_t>(j)]);
    rhs.row(k) = -J.row(3 * k + 2) * dq;
  }
  const Eigen::Matrix<double, 3, 15> dp = dh.partialPivLu().solve(rhs);
  for (int j = 0; j < 3; ++j) dq.row(section_platform[static_cast<std::size_t>(j)]) = dp.row(j);
  ContactSecondDerivatives<M> K;
  contact_second_derivatives(work, q, qd, K);
  Eigen::Matrix<double, 9, 15> r = -J.template leftCols<6>() * dqd.template topRows<6>();
  for (int i = 0; i < M::nq; ++i) r -= (K.dJ[static_cast<std::size_t>(i)] * qd) * dq.row(i);
  dqd.template bottomRows<9>() = J.template rightCols<9>().partialPivLu().solve(r);
  return T;
}

/// The variational system of one mode: y = (q, q̇, Φ), Φ (2nq x 15) column-major after the state.
template <analysis::TripodModel M>
struct StepTangentFlow {
  static constexpr int n = 2 * M::nq;
  using State = std::array<double, n * (1 + section_dimension)>;
  using Tangent = Eigen::Matrix<double, n, section_dimension>;

  StepTangentFlow(const StepParameters& p, const typename M::Params& params, bool analytic)
      : data(params), work(params), control(p, params), probe(p, params), analytic(analytic) {}

  Data<M> data, work;
  StepController<M> control, probe;  // the plant's controller; a copy the differences move
  bool analytic;
  Mode<M> mode = Mode<M>::all();
  Vector<M> memory_value = Vector<M>::Zero();  ///< q(0) in three-leg stance, the held reference in the swing
  SectionTangent<M> memory = SectionTangent<M>::Zero();
  ConstrainedLinearization<M> lin;
  bool failed = false;
  std::size_t evaluations = 0;

  /// δτ for the directions (dq, dqd) at the state whose constrained dynamics data and lin hold.
  SectionTangent<M> torque_tangent(double t, const Vector<M>& q, const Vector<M>& qd, const SectionTangent<M>& dq,
                                   const SectionTangent<M>& dqd) {
    if (!analytic) return differenced_tangent(probe, t, q, qd, mode, dq, dqd, memory_value, memory);
    if (mode == Mode<M>::all()) return stance_tangent(control, t, q, dq, dqd, memory);
    return swing_tangent(control, data, q, qd, lin, dq, dqd, memory);
  }

  /// τ, the constrained dynamics and its linearisation at (t, q, q̇); false if singular.
  bool evaluate(double t, const Vector<M>& q, const Vector<M>& qd) {
    Vector<M> tau;
    if (!control.torques_and_dynamics(data, t, q, qd, mode, ConstraintOptions{}, tau).ok() || !data.qdd.allFinite())
      return false;
    linearize_constrained_dynamics(data, work, q, qd, mode, lin);
    return true;
  }

  void operator()(const State& y, State& dy, double t) {
    ++evaluations;
    const Vector<M> q = Eigen::Map<const Vector<M>>(y.data()), qd = Eigen::Map<const Vector<M>>(y.data() + M::nq);
    const Eigen::Map<const Tangent> Phi(y.data() + n);
    if (!evaluate(t, q, qd)) {
      failed = true;
      dy.fill(0.0);
      return;
    }
    const SectionTangent<M> dq = Phi.template topRows<M::nq>(), dqd = Phi.template bottomRows<M::nq>();
    const SectionTangent<M> T = torque_tangent(t, q, qd, dq, dqd);
    Eigen::Map<Vector<M>>(dy.data()) = qd;
    Eigen::Map<Vector<M>>(dy.data() + M::nq) = data.qdd;
    Eigen::Map<Tangent> dPhi(dy.data() + n);
    SectionTangent<M> dqdd;
    ForceDirections<M, section_dimension> dlambda;
    constrained_tangent<M, section_dimension>(data, lin, dq, dqd, T, dqdd, dlambda);
    dPhi.template topRows<M::nq>() = dqd;
    dPhi.template bottomRows<M::nq>() = dqdd;
  }
};

namespace detail {

/// odeint copies the system: a pointer to the flow.
template <analysis::TripodModel M>
struct TangentRhs {
  StepTangentFlow<M>* flow;
  void operator()(const typename StepTangentFlow<M>::State& y, typename StepTangentFlow<M>::State& dy, double t) const {
    (*flow)(y, dy, t);
  }
};

template <analysis::TripodModel M>
typename StepTangentFlow<M>::State join_tangent(const Vector<M>& q, const Vector<M>& qd,
                                                const typename StepTangentFlow<M>::Tangent& Phi) {
  typename StepTangentFlow<M>::State y;
  Eigen::Map<Vector<M>>(y.data()) = q;
  Eigen::Map<Vector<M>>(y.data() + M::nq) = qd;
  Eigen::Map<typename StepTangentFlow<M>::Tangent>(y.data() + 2 * M::nq) = Phi;
  return y;
}

}  // namespace detail

/// Φ from t0 to t1 in the flow's mode, from (q, q̇, Φ) (state and Φ at t1 written back); false on failure.
template <analysis::TripodModel M>
bool integrate_tangent(StepTangentFlow<M>& flow, Vector<M>& q, Vector<M>& qd, typename StepTangentFlow<M>::Tangent& Phi,
                       double t0, double t1, const VariationalOptions& opt) {
  namespace odeint = boost::numeric::odeint;
  if (!(t1 > t0)) return true;
  auto y = detail::join_tangent<M>(q, qd, Phi);
  using State = typename StepTangentFlow<M>::State;
  auto stepper = odeint::make_controlled(opt.abs_tol, opt.rel_tol, opt.max_step, odeint::runge_kutta_dopri5<State>());
  try {
    odeint::integrate_adaptive(stepper, detail::TangentRhs<M>{&flow}, y, t0, t1, std::min(1e-5, t1 - t0));
  } catch (const odeint::odeint_error&) {
    return false;
  }
  if (flow.failed) return false;
  q = Eigen::Map<const Vector<M>>(y.data());
  qd = Eigen::Map<const Vector<M>>(y.data() + M::nq);
  Phi = Eigen::Map<const typename StepTangentFlow<M>::Tangent>(y.data() + 2 * M::nq);
  return true;
}

}  // namespace tripodyn::gait

