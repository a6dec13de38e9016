#pragma once
/// @file ode_system.hpp
/// The first-order system x = (q, q̇), ẋ = (q̇, D^-1 (τ − C q̇ − g)) of
/// simulate (simulate.hpp) as odeint wants it: a std::array state (range
/// algebra, no allocation) and a right-hand side that records, instead of
/// throwing, the first singular or non-finite evaluation.

#include <array>
#include <cmath>
#include <cstddef>

#include <Eigen/Core>

#include "tripodyn/data.hpp"
#include "tripodyn/forward_dynamics.hpp"
#include "tripodyn/mass_matrix_factorization.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn::detail {

template <GeneratedModel M>
using OdeState = std::array<double, 2 * M::nq>;

/// The first failed evaluation of a right-hand side (odeint cannot be told to
/// stop from inside one): what, when, and the coordinate or foot it names.
struct FirstFailure {
  bool failed = false;
  Status fail_status = Status::ok;
  double fail_t = 0.0;
  int fail_index = -1;

  void fail(Status s, double t, int index) noexcept {
    if (failed) return;
    failed = true;
    fail_status = s;
    fail_t = t;
    fail_index = index;
  }
};

template <std::size_t N>
bool all_finite(const std::array<double, N>& x) noexcept {
  for (double v : x)
    if (!std::isfinite(v)) return false;
  return true;
}

/// Shared by the right-hand side (odeint copies systems by value) and the loop.
template <GeneratedModel M>
struct OdeContext : FirstFailure {
  Data<M>* data = nullptr;  ///< one workspace: a check at the state of the last evaluation reuses its factorisation
  const Vector<M>* tau = nullptr;
  PivotOptions pivot{};
  std::array<double, M::nq> reference_diagonal{};  ///< D_kk at the initial state (pivot.reference_diagonal)
  std::size_t evaluations = 0;
  FactorizationInfo check(const OdeState<M>& x) {
    const Vector<M> q = Eigen::Map<const Vector<M>>(x.data());
    return factorize_mass_matrix_for_solve<M>(*data, q, pivot);  // the pivots alone: D itself is not needed
  }
};

template <GeneratedModel M>
struct OdeRhs {
  OdeContext<M>* ctx;
  void operator()(const OdeState<M>& x, OdeState<M>& dxdt, double t) const {
    ++ctx->evaluations;
    const Vector<M> q = Eigen::Map<const Vector<M>>(x.data());
    const Vector<M> qd = Eigen::Map<const Vector<M>>(x.data() + M::nq);
    const FactorizationInfo info = forward_dynamics<M>(*ctx->data, q, qd, *ctx->tau, ctx->pivot);
    if (!info.ok() || !ctx->data->qdd.allFinite() || !qd.allFinite()) {
      ctx->fail(info.ok() ? Status::non_finite_state : info.status, t, info.index);
      dxdt.fill(0.0);
      return;
    }
    for (int k = 0; k < M::nq; ++k) {
      dxdt[static_cast<std::size_t>(k)] = x[static_cast<std::size_t>(M::nq + k)];
      dxdt[static_cast<std::size_t>(M::nq + k)] = ctx->data->qdd(k);
    }
  }
};

}  // namespace tripodyn::detail
