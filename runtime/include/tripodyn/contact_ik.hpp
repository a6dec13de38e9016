#pragma once
/// @file contact_ik.hpp
/// Inverse kinematics of contact points for any generated model: a damped
/// Newton (Levenberg–Marquardt) iteration on the generated contact
/// positions and Jacobians, with an iteration cap and a status for
/// non-convergence. For the insect leg the closed form of leg_ik.hpp is
/// exact and faster; this solver is for every other model and contact.
///
/// Maths. For contacts S with targets x*_k, the residual e(q) = x* − p_S(q)
/// (3|S|) is driven to zero over the coordinates marked free (the others
/// keep their value, e.g. a floating base). One step, with J the stacked
/// contact Jacobians restricted to the free columns:
///
///     (Jᵀ J + μ I) δ = Jᵀ e,   q ← q + δ   if |e(q + δ)| < |e(q)|,
///
/// μ divided by 3 after an accepted step (towards Gauss–Newton, quadratic
/// convergence near a regular solution), multiplied by 4 after a rejected
/// one (towards a short gradient step). The damping keeps the step finite
/// at singular configurations (a stretched knee) and for redundant
/// coordinates it gives the step of least norm. Stops when |e| <= tolerance
/// (converged), after max_iterations (max_iterations: the best q so far is
/// returned with its residual), or when μ exceeds max_damping with no
/// accepted step (stalled: a local minimum of |e|, e.g. a target out of
/// reach, where the foot is as close as it gets).

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "tripodyn/contacts.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

struct ContactIkOptions {
  int max_iterations = 100;
  double tolerance = 1e-12;       ///< on |e|, m
  double initial_damping = 1e-3;  ///< μ₀, relative to the largest diagonal entry of Jᵀ J
  double max_damping = 1e12;      ///< relative; beyond it the iteration has stalled
};

enum class ContactIkStatus : int {
  converged = 0,
  max_iterations,    ///< the cap was reached with |e| > tolerance
  stalled,           ///< no step reduces |e| (local minimum: out of reach or singular)
  invalid_argument,  ///< empty contact set, no free coordinate, non-finite input
};

constexpr const char* to_string(ContactIkStatus s) noexcept {
  switch (s) {
    case ContactIkStatus::converged: return "converged";
    case ContactIkStatus::max_iterations: return "not converged within the iteration cap";
    case ContactIkStatus::stalled: return "stalled at a local minimum of the position error (target out of reach?)";
    case ContactIkStatus::invalid_argument: return "invalid argument";
  }
  return "unknown";
}

template <GeneratedModel M>
struct ContactIkResult {
  ContactIkStatus status = ContactIkStatus::invalid_argument;
  Vector<M> q = Vector<M>::Zero();  ///< the best coordinates found
  double error = std::numeric_limits<double>::infinity();  ///< |e| at q, m
  int iterations = 0;
  constexpr bool ok() const noexcept { return status == ContactIkStatus::converged; }
};

/// Puts the contacts of S at `targets` (3|S|, stacked in S's order, world
/// axes) by moving the coordinates with free(i) != 0, from q0. `k`: the
/// model's constants (M::constants(params)).
template <GeneratedModel M>
ContactIkResult<M> solve_contact_ik(const typename M::Constants& k, ContactSet<M> S, const StackedVector<M>& targets,
                                    const Vector<M>& q0, const Eigen::Matrix<int, M::nq, 1>& free,
                                    const ContactIkOptions& opt = {}) {
  ContactIkResult<M> res;
  res.q = q0;
  if (S.empty() || targets.size() != 3 * S.size() || !free.any() || !q0.allFinite() || !targets.allFinite() ||
      opt.max_iterations < 0 || !(opt.tolerance >= 0.0))
    return res;
  Vector<M> mask;
  for (int i = 0; i < M::nq; ++i) mask(i) = free(i) ? 1.0 : 0.0;

  typename M::Trig t;
  StackedVector<M> p, e, e_try;
  StackedJacobian<M> J;
  const auto residual = [&](const Vector<M>& q, StackedVector<M>& out) {
    M::trig(q.data(), t);
    stacked_positions<M>(t, q, k, S, p);
    out = targets - p;
    return out.norm();
  };
  double err = residual(res.q, e);
  double mu = -1.0;  // set from Jᵀ J at the first step
  Matrix<M> A;
  Vector<M> g, delta, q_try;
  Eigen::LDLT<Matrix<M>> ldlt;
  res.status = ContactIkStatus::max_iterations;
  for (res.iterations = 0;; ++res.iterations) {
    if (err <= opt.tolerance) {
      res.status = ContactIkStatus::converged;
      break;
    }
    if (res.iterations >= opt.max_iterations) break;
    M::trig(res.q.data(), t);
    stacked_jacobian<M>(t, res.q, k, S, J);
    J = J * mask.asDiagonal();
    A.noalias() = J.transpose() * J;
    g.noalias() = J.transpose() * e;
    const double scale = std::fmax(A.diagonal().maxCoeff(), std::numeric_limits<double>::min());
    if (mu < 0.0) mu = opt.initial_damping * scale;
    bool accepted = false;
    while (!accepted) {
      Matrix<M> Ad = A;
      Ad.diagonal().array() += mu;
      ldlt.compute(Ad);
      delta = mask.asDiagonal() * ldlt.solve(g);
      q_try = res.q + delta;
      const double err_try = residual(q_try, e_try);
      if (err_try < err) {
        res.q = q_try;
        e = e_try;
        err = err_try;
        mu = std::fmax(mu / 3.0, 1e-15 * scale);
        accepted = true;
      } else {
        mu *= 4.0;
        if (mu > opt.max_damping * scale) break;
      }
    }
    if (!accepted) {
      res.status = ContactIkStatus::stalled;
      break;
    }
  }
  res.error = err;
  return res;
}

/// One contact `contact` to `target`, all coordinates free unless `free` is given.
template <GeneratedModel M>
ContactIkResult<M> solve_contact_ik(const typename M::Constants& k, int contact, const Vector3& target, const Vector<M>& q0,
                                    const ContactIkOptions& opt = {}) {
  StackedVector<M> x(3);
  x = target;
  return solve_contact_ik<M>(k, ContactSet<M>::of({contact}), x, q0, Eigen::Matrix<int, M::nq, 1>::Ones(), opt);
}

}  // namespace tripodyn
