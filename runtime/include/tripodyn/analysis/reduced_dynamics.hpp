#pragma once
/// @file analysis/reduced_dynamics.hpp
/// The scalar robot equation of a model under a virtual constraint
/// (thesis eq. 2.28): with q = Φ(s), q̇ = Φ′ ṡ, q̈ = Φ′ s̈ + Φ″ ṡ², the rows of
/// D q̈ + C(q, q̇) q̇ + g = B u that no actuator reaches (B⊥ B = 0) give
///
///     α(s) s̈ + β(s) ṡ² + γ(s) = 0,
///     α = B⊥ D(Φ) Φ′,   β = B⊥ (D(Φ) Φ″ + C(Φ, Φ′) Φ′),   γ = B⊥ g(Φ).
///
/// One passive coordinate s = q[passive] and every other coordinate
/// actuated, so B = the other unit columns and B⊥ = e_sᵀ: α, β, γ are row s.
/// C(q, v) v is quadratic in v, so C(Φ, Φ′ ṡ) Φ′ ṡ = ṡ² C(Φ, Φ′) Φ′: the
/// generated coriolis_vector with qd = Φ′ gives it directly.
/// The actuated rows of the same equation are the torques the constraint
/// demands along a motion (torques()).
///
/// The model terms come from one Data<M> (data.hpp): D(Φ(s)) is computed
/// with the runtime's compute_mass_matrix, so calls at the same s reuse the
/// sines, cosines and D. The Data is a mutable workspace: a ReducedDynamics
/// is cheap to copy but not to be shared between threads.

#include <algorithm>
#include <cmath>
#include <limits>

#include "tripodyn/analysis/virtual_constraint.hpp"
#include "tripodyn/data.hpp"
#include "tripodyn/energy.hpp"
#include "tripodyn/forward_dynamics.hpp"
#include "tripodyn/linearization.hpp"

namespace tripodyn::analysis {

/// α, β, γ of eq. 2.28 at one s.
struct ReducedCoefficients {
  double alpha = 0.0, beta = 0.0, gamma = 0.0;
};

template <GeneratedModel M>
class ReducedDynamics {
 public:
  using Params = typename M::Params;
  using Vec = Vector<M>;
  using Mat = Matrix<M>;

  ReducedDynamics(const Params& p, VirtualConstraint<M> c) : data_(p), c_(std::move(c)) {}

  const VirtualConstraint<M>& constraint() const noexcept { return c_; }
  /// The model's workspace (parameters, constants, q-terms of the last s evaluated).
  Data<M>& data() const noexcept { return data_; }
  const Params& params() const noexcept { return data_.params(); }
  int passive() const noexcept { return c_.passive(); }

  /// α(s), β(s), γ(s). Precondition: constraint().contains(s).
  ReducedCoefficients coefficients(double s) const {
    Vec q, dq, ddq, cvv, g;
    c_.evaluate(s, q, dq, ddq);
    compute_mass_matrix(data_, q);  // trig and D of Φ(s), reused at the same s
    const auto& k = data_.constants();
    M::coriolis_vector(data_.trig, q.data(), dq.data(), k, cvv.data());
    M::gravity(data_.trig, q.data(), k, g.data());
    const int i = c_.passive();
    ReducedCoefficients r;
    r.alpha = data_.D.row(i).dot(dq);
    r.beta = data_.D.row(i).dot(ddq) + cvv[i];
    r.gamma = g[i];
    return r;
  }

  /// dγ/ds = (∂g/∂q Φ′)_s: exact from the emitted gravity_derivative when the
  /// model has it (DifferentiableModel), else central differences with one
  /// Richardson step, the step scaled by the constraint's speed |Φ′|∞ so that
  /// a steep constraint (a large gain) does not swamp it.
  double gamma_prime(double s) const {
    Vec q, dq, ddq;
    c_.evaluate(s, q, dq, ddq);
    if constexpr (DifferentiableModel<M>) {
      Mat dg;
      compute_trig(data_, q);
      M::gravity_derivative(data_.trig, q.data(), data_.constants(), dg.data());
      return dg.row(c_.passive()).dot(dq);  // dg is symmetric: row or column alike
    } else {
      double h = 1e-3 / std::max(1.0, dq.cwiseAbs().maxCoeff());
      h = std::min({h, (s - c_.lower()) / 2.0, (c_.upper() - s) / 2.0});
      if (!(h > 1e-9)) h = 1e-9;
      const auto d = [&](double step) { return (coefficients(s + step).gamma - coefficients(s - step).gamma) / (2.0 * step); };
      return (4.0 * d(h / 2.0) - d(h)) / 3.0;
    }
  }

  /// s̈ = −(β ṡ² + γ − u)/α with a generalized force u on s (NaN where α = 0).
  double acceleration(double s, double sd, double u = 0.0) const {
    const ReducedCoefficients r = coefficients(s);
    return -(r.beta * sd * sd + r.gamma - u) / r.alpha;
  }

  /// The full state on the constraint: q = Φ(s), q̇ = Φ′ ṡ, q̈ = Φ′ s̈ + Φ″ ṡ².
  void lift(double s, double sd, double sdd, Vec& q, Vec& qd, Vec& qdd) const {
    Vec dq, ddq;
    c_.evaluate(s, q, dq, ddq);
    qd = dq * sd;
    qdd = dq * sdd + ddq * sd * sd;
  }

  /// Generalized forces the motion (s, ṡ, s̈) on the constraint needs: τ =
  /// D q̈ + C q̇ + g on the lifted state. The actuated entries are the motor
  /// torques; the passive entry is the residual of eq. 2.28 (0 on a motion of
  /// the reduced dynamics).
  Vec torques(double s, double sd, double sdd) const {
    Vec q, qd, qdd, tau;
    lift(s, sd, sdd, q, qd, qdd);
    compute_trig(data_, q);
    M::inverse_dynamics(data_.trig, q.data(), qd.data(), qdd.data(), data_.constants(), tau.data());
    return tau;
  }

  /// K + P at the lifted state (s, ṡ).
  double energy(double s, double sd) const {
    Vec q, qd, qdd;
    lift(s, sd, 0.0, q, qd, qdd);
    return mechanical_energy(data_, q, qd);
  }
  /// P at Φ(s).
  double potential_energy(double s) const {
    Vec q, dq, ddq;
    c_.evaluate(s, q, dq, ddq);
    compute_trig(data_, q);
    return M::potential_energy(data_.trig, q.data(), data_.constants());
  }
  /// ‖J_k Φ′(s)‖: the speed of contact point k per unit ṡ (the lever arm of a
  /// force on it along its motion).
  double contact_lever(int contact, double s) const {
    Vec q, dq, ddq;
    c_.evaluate(s, q, dq, ddq);
    compute_contact_jacobians(data_, q);
    return (data_.J_all.template middleRows<3>(3 * contact) * dq).norm();
  }

 private:
  mutable Data<M> data_;
  VirtualConstraint<M> c_;
};

}  // namespace tripodyn::analysis
