#pragma once
/// @file gait/step_feedback.hpp
/// A step-to-step correction of the kick-and-swing gait (thesis §6.1,
/// feedback; docs/gait.md): at each step's start the deviation e = s − s*
/// of the section state from the gait's fixed point sets three of the
/// step's parameters,
///
///   π = π* + Δπ,  Δπ = −K e  (each offset clamped to its bound),
///   π = (push: the kick's hip-pitch torque, N m; phi_land: the landing
///        tilt, rad; step: how far out the swing foot lands, m).
///
/// The return map linearised at (s*, π*), e_{k+1} = A e_k + B Δπ_k, has A =
/// DP from the variational equations (gait/gait_step_jacobian.hpp; or by
/// central differences of the return map) and B = ∂P/∂π by central
/// differences of the return map (gait/gait_return_map.hpp). K is the discrete LQR gain of (A, B) for the cost
/// Σ eᵀ e + Δπᵀ R Δπ, R = r diag(1/π_scale²): the Riccati iteration
/// X ← Q + Aᵀ X A − Aᵀ X B (R + Bᵀ X B)⁻¹ Bᵀ X A to a fixed point,
/// K = (R + Bᵀ X B)⁻¹ Bᵀ X A. The closed loop's multipliers are the
/// eigenvalues of A − B K.

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "tripodyn/analysis/fixed_point_newton.hpp"
#include "tripodyn/gait/gait_return_map.hpp"
#include "tripodyn/gait/gait_step_jacobian.hpp"

namespace tripodyn::gait {

/// The parameters the correction sets, in the order of Δπ.
inline constexpr int n_feedback_parameters = 3;
using FeedbackOffsets = Eigen::Matrix<double, n_feedback_parameters, 1>;

/// p with the offsets d added to (push, phi_land, step).
inline StepParameters with_offsets(StepParameters p, const FeedbackOffsets& d) {
  p.push += d(0);
  p.phi_land += d(1);
  p.step += d(2);
  return p;
}

/// The correction: π = π* − K (s − s*), clamped to ±max_offset.
struct StepFeedback {
  SectionCoordinates s_star = SectionCoordinates::Zero();
  StepParameters nominal{};
  Eigen::Matrix<double, n_feedback_parameters, 15> K = Eigen::Matrix<double, n_feedback_parameters, 15>::Zero();
  FeedbackOffsets max_offset{5.0, 0.01, 0.03};  ///< N m, rad, m: the step stays near the gait's

  FeedbackOffsets offsets(const SectionCoordinates& s) const {
    const FeedbackOffsets d = -K * (s - s_star);
    return d.cwiseMax(-max_offset).cwiseMin(max_offset);
  }
  StepParameters parameters(const SectionCoordinates& s) const { return with_offsets(nominal, offsets(s)); }
};

/// The return map linearised at (s*, π*): e_{k+1} = A e_k + B Δπ_k.
struct StepLinearisation {
  bool ok = false;
  const char* reason = "";
  Eigen::Matrix<double, 15, 15> A = Eigen::Matrix<double, 15, 15>::Zero();  ///< DP at s*
  Eigen::Matrix<double, 15, n_feedback_parameters> B = Eigen::Matrix<double, 15, n_feedback_parameters>::Zero();
};

/// A from the variational equations (or by central differences of the return map, with the fixed point's
/// steps), B by central differences of the return map.
template <analysis::TripodModel M>
StepLinearisation linearise_step(const SectionCoordinates& s_star, const StepParameters& p,
                                 const typename M::Params& params = typename M::Params{},
                                 GaitJacobian jacobian = GaitJacobian::variational) {
  StepLinearisation L;
  if (jacobian == GaitJacobian::variational) {
    const GaitStepJacobian j = gait_step_jacobian<M>(s_star, p, params);
    if (!j.ok) return L.reason = j.reason, L;
    L.A = j.jacobian;
  }
  for (int i = 0; i < 15 && jacobian == GaitJacobian::differences; ++i) {
    const double h = 1e-5 * std::max(1.0, std::abs(s_star(i)));
    SectionCoordinates sp = s_star, sm = s_star;
    sp(i) += h;
    sm(i) -= h;
    const GaitStep a = gait_step<M>(sp, p, params), b = gait_step<M>(sm, p, params);
    if (!a.ok || !b.ok) return L.reason = "a step near s* fails", L;
    L.A.col(i) = (a.next - b.next) / (2 * h);
  }
  const FeedbackOffsets h_pi{0.05, 2e-5, 5e-5};  // N m, rad, m
  for (int j = 0; j < n_feedback_parameters; ++j) {
    FeedbackOffsets dp = FeedbackOffsets::Zero();
    dp(j) = h_pi(j);
    const GaitStep a = gait_step<M>(s_star, with_offsets(p, dp), params), b = gait_step<M>(s_star, with_offsets(p, -dp), params);
    if (!a.ok || !b.ok) return L.reason = "a step with a changed parameter fails", L;
    L.B.col(j) = (a.next - b.next) / (2 * h_pi(j));
  }
  L.ok = true;
  return L;
}

/// The discrete LQR gain of (A, B) for Σ eᵀ Q e + Δπᵀ R Δπ (the Riccati iteration to a relative change of
/// 1e-12; iterations 0 if it did not get there in 10 000).
struct LqrGain {
  Eigen::Matrix<double, n_feedback_parameters, 15> K = Eigen::Matrix<double, n_feedback_parameters, 15>::Zero();
  int iterations = 0;
};
/// A template (on the number of parameters), so that only a file that calls it compiles its products and LDLT.
template <int n_parameters = n_feedback_parameters>
LqrGain discrete_lqr(const Eigen::Matrix<double, 15, 15>& A, const Eigen::Matrix<double, 15, n_parameters>& B,
                     const Eigen::Matrix<double, 15, 15>& Q, const Eigen::Matrix3d& R) {
  static_assert(n_parameters == n_feedback_parameters);
  LqrGain g;
  Eigen::Matrix<double, 15, 15> X = Q;
  for (int it = 1; it <= 10000; ++it) {
    const Eigen::Matrix3d S = R + B.transpose() * X * B;
    const Eigen::Matrix<double, 3, 15> K = S.ldlt().solve(B.transpose() * X * A);
    const Eigen::Matrix<double, 15, 15> next = Q + A.transpose() * X * (A - B * K);
    const double change = (next - X).norm();
    X = 0.5 * (next + next.transpose());
    if (change <= 1e-12 * X.norm()) {
      g.iterations = it;
      break;
    }
  }
  g.K = (R + B.transpose() * X * B).ldlt().solve(B.transpose() * X * A);
  return g;
}

/// The linearisation, the gain and the multipliers open and closed loop.
struct StepFeedbackDesign {
  bool ok = false;
  const char* reason = "";
  StepFeedback feedback{};
  StepLinearisation linear{};
  Eigen::VectorXcd open_loop_multipliers, closed_loop_multipliers;
  int riccati_iterations = 0;
};

/// The scales of Δπ in R: an offset of this size costs as much as a unit deviation of s.
inline FeedbackOffsets feedback_scales() { return {2.0, 1.0, 1.0}; }

/// Designs the correction at the fixed point s* of the gait with parameters p (gait_step<M> gives P);
/// r weighs the parameters' offsets against the deviation (Q = I, R = r diag(1/feedback_scales²)).
template <analysis::TripodModel M>
StepFeedbackDesign design_step_feedback(const SectionCoordinates& s_star, const StepParameters& p, double r = 1.0,
                                        const typename M::Params& params = typename M::Params{}) {
  StepFeedbackDesign d;
  d.feedback.s_star = s_star;
  d.feedback.nominal = p;
  d.linear = linearise_step<M>(s_star, p, params);
  if (!d.linear.ok) return d.reason = d.linear.reason, d;
  const Eigen::Matrix3d R = r * feedback_scales().cwiseInverse().cwiseAbs2().asDiagonal();
  const LqrGain g = discrete_lqr(d.linear.A, d.linear.B, Eigen::Matrix<double, 15, 15>::Identity(), R);
  d.feedback.K = g.K;
  d.riccati_iterations = g.iterations;
  d.open_loop_multipliers = floquet_multipliers(Eigen::MatrixXd(d.linear.A));
  d.closed_loop_multipliers = floquet_multipliers(Eigen::MatrixXd(d.linear.A - d.linear.B * d.feedback.K));
  d.ok = g.iterations > 0;
  if (!d.ok) d.reason = "the Riccati iteration did not converge";
  return d;
}

}  // namespace tripodyn::gait
