#pragma once
/// @file hybrid/guards.hpp
/// The guard functions of the hybrid simulator: scalars of the state that
/// are >= 0 while the mode's flow is valid and cross below 0 at an event.
/// In mode S, at (t, q, q̇) with τ and λ from the flow's constrained
/// dynamics (hybrid/flow.hpp):
///
/// | guard            | for                     | value                      | event        |
/// |------------------|-------------------------|----------------------------|--------------|
/// | contact(k)       | free foot k             | height p_k,z(q)            | touchdown    |
/// | contact(k)       | stance foot k           | normal force λ_k,z + force_tolerance | lift-off |
/// | slip(k)          | stance foot k, μ finite | μ λ_k,z − ‖(λ_k,x, λ_k,y)‖ | slip (stop)  |
/// | lower(i), upper(i) | coordinate i          | q_i − q_min,i, q_max,i − q_i | joint limit (stop) |
/// | torque(i)        | coordinate i            | τ_max,i − |τ_i|            | torque limit (stop) |
/// | flight           | S empty                 | t_flight + max_flight_time − t | fall (stop) |
/// | height           | height_coordinate set   | q_h − min_height           | fall (stop)  |
/// | mass pivots      | always                  | min pivot ratio of D − relative_pivot_tolerance | singular (stop) |
/// | contact pivots   | S not empty             | min pivot ratio of J_S D^-1 J_Sᵀ − relative_rank_tolerance | singular (stop) |
///
/// The pivot ratios are those the factorisations report (sparse_ltdl.hpp,
/// contact_schur.hpp); their guards reach 0 where the flow's dynamics stops
/// being defined, so the run stops at a located time, not at the first
/// failing evaluation. A singular configuration is often passed through
/// (the ratio touches 0 and rises): the dip test of event_locator.hpp finds
/// those.
///
/// A guard that does not apply (a limit at infinity, slip of a free foot)
/// is +infinity. A guard fires only when armed: when it has been above its
/// arming threshold at an accepted state of the current mode (0, or
/// contact_height_tolerance for a free foot's height), so that a foot that
/// has just left the ground, at height 0, does not land at once.

#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "tripodyn/constrained_dynamics.hpp"
#include "tripodyn/contact_kinematics.hpp"
#include "tripodyn/data.hpp"
#include "tripodyn/hybrid/event.hpp"
#include "tripodyn/hybrid/hybrid_options.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

/// Where each guard sits in GuardValues.
template <GeneratedModel M>
struct GuardLayout {
  static constexpr int nc = M::n_contacts, nq = M::nq;
  static constexpr int contact(int k) noexcept { return k; }
  static constexpr int slip(int k) noexcept { return nc + k; }
  static constexpr int lower(int i) noexcept { return 2 * nc + i; }
  static constexpr int upper(int i) noexcept { return 2 * nc + nq + i; }
  static constexpr int torque(int i) noexcept { return 2 * nc + 2 * nq + i; }
  static constexpr int flight = 2 * nc + 3 * nq;
  static constexpr int height = flight + 1;
  static constexpr int mass_pivots = height + 1;
  static constexpr int contact_pivots = height + 2;
  static constexpr int size = height + 3;
};

template <GeneratedModel M>
using GuardValues = std::array<double, GuardLayout<M>::size>;
template <GeneratedModel M>
using GuardArming = std::array<bool, GuardLayout<M>::size>;

/// The event of guard j in mode S, and the foot or coordinate it concerns.
template <GeneratedModel M>
struct GuardEvent {
  EventKind kind;
  int index;
};

template <GeneratedModel M>
constexpr GuardEvent<M> guard_event(int j, Mode<M> S) noexcept {
  using L = GuardLayout<M>;
  if (j < L::nc) return {S.contains(j) ? EventKind::lift_off : EventKind::touchdown, j};
  if (j < L::lower(0)) return {EventKind::slip, j - L::nc};
  if (j < L::torque(0)) return {EventKind::joint_limit, (j - L::lower(0)) % L::nq};
  if (j < L::flight) return {EventKind::torque_limit, j - L::torque(0)};
  if (j < L::mass_pivots) return {EventKind::fall, -1};
  return {EventKind::singular, -1};
}

/// The guards at (t, q) in mode S that are functions of t and q alone: the free feet's heights, the joint
/// limits, the flight time, the platform's height. The others (the stance feet's normal forces, slip, the
/// torque limits, the pivot ratios) are left as they are in g.
template <GeneratedModel M>
void evaluate_kinematic_guards(Data<M>& data, double t, const Vector<M>& q, Mode<M> S, double t_flight,
                               const HybridOptions<M>& opt, GuardValues<M>& g) {
  using L = GuardLayout<M>;
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < L::nc; ++k)
    if (!S.contains(k)) g[L::contact(k)] = contact_position(data, q, k).z();
  for (int i = 0; i < L::nq; ++i) {
    g[L::lower(i)] = q(i) - opt.q_min(i);
    g[L::upper(i)] = opt.q_max(i) - q(i);
  }
  g[L::flight] = S.empty() ? t_flight + opt.max_flight_time - t : inf;
  g[L::height] = opt.height_coordinate >= 0 ? q(opt.height_coordinate) - opt.min_height : inf;
}

/// The guards at (t, q) in mode S; τ (tau), λ (data.lambda) and the
/// factorisations' outcome (cd) must be the flow's at this state
/// (FlowContext::evaluate). t_flight: when S became empty.
template <GeneratedModel M>
void evaluate_guards(Data<M>& data, double t, const Vector<M>& q, const Vector<M>& tau, Mode<M> S, double t_flight,
                     const ConstrainedDynamicsResult& cd, const HybridOptions<M>& opt, GuardValues<M>& g) {
  using L = GuardLayout<M>;
  constexpr double inf = std::numeric_limits<double>::infinity();
  g.fill(std::numeric_limits<double>::quiet_NaN());
  g[L::mass_pivots] = cd.mass.min_pivot_ratio - opt.relative_pivot_tolerance;
  g[L::contact_pivots] = S.empty() ? inf : cd.constraints.min_pivot_ratio - opt.relative_rank_tolerance;
  if (!cd.ok()) return;  // the rest is not defined: NaN, which the locator counts as crossed
  const bool friction = std::isfinite(opt.friction);
  for (int k = 0; k < L::nc; ++k) {
    g[L::slip(k)] = inf;
    const int r = S.rank(k);
    if (r < 0) continue;
    const auto f = data.lambda.template segment<3>(3 * r);
    g[L::contact(k)] = f.z() + opt.force_tolerance;  // >= 0: the foot pushes, as settle_mode keeps it
    if (friction) g[L::slip(k)] = opt.friction * f.z() - std::hypot(f.x(), f.y());
  }
  for (int i = 0; i < L::nq; ++i) g[L::torque(i)] = opt.tau_max(i) - std::abs(tau(i));
  evaluate_kinematic_guards<M>(data, t, q, S, t_flight, opt, g);
}

/// The smallest values, over a set of the flow's evaluations, of the guards that take the constrained
/// dynamics and do not stop the run by default: each stance foot's normal force (lift-off), the pivot
/// ratios of D and of J_S D^-1 J_Sᵀ (singular). +infinity where none was recorded.
template <GeneratedModel M>
struct DynamicGuardMinima {
  std::array<double, M::n_contacts + 2> value{};
  void reset() noexcept { value.fill(std::numeric_limits<double>::infinity()); }
  /// One evaluation's, in mode S (cd and data.lambda from it).
  void record(const Data<M>& data, Mode<M> S, const ConstrainedDynamicsResult& cd, const HybridOptions<M>& opt) {
    using L = GuardLayout<M>;
    for (int k = 0; k < L::nc; ++k)
      if (const int r = S.rank(k); r >= 0)
        value[static_cast<std::size_t>(k)] = std::fmin(value[static_cast<std::size_t>(k)], data.lambda(3 * r + 2) + opt.force_tolerance);
    value[L::nc] = std::fmin(value[L::nc], cd.mass.min_pivot_ratio - opt.relative_pivot_tolerance);
    if (!S.empty()) value[L::nc + 1] = std::fmin(value[L::nc + 1], cd.constraints.min_pivot_ratio - opt.relative_rank_tolerance);
  }
  /// The guard index (GuardLayout) of entry i.
  static constexpr int guard(int i) noexcept {
    return i < M::n_contacts ? GuardLayout<M>::contact(i) : i == M::n_contacts ? GuardLayout<M>::mass_pivots
                                                                               : GuardLayout<M>::contact_pivots;
  }
};

/// Arms every guard that is above its threshold in g (the flags of a new
/// mode start from none).
template <GeneratedModel M>
void arm_guards(const GuardValues<M>& g, Mode<M> S, const HybridOptions<M>& opt, GuardArming<M>& armed) {
  for (int j = 0; j < GuardLayout<M>::size; ++j) {
    const bool free_foot_height = j < M::n_contacts && !S.contains(j);
    const double threshold = free_foot_height ? opt.contact_height_tolerance : 0.0;
    if (g[static_cast<std::size_t>(j)] > threshold) armed[static_cast<std::size_t>(j)] = true;
  }
}

/// The first guard that stops the run and is already below 0 at a state
/// where a flow starts (a slip, a limit, a fall at once), or -1.
template <GeneratedModel M>
int violated_stop_guard(const GuardValues<M>& g) {
  for (int j = M::n_contacts; j < GuardLayout<M>::size; ++j)
    if (g[static_cast<std::size_t>(j)] < 0.0) return j;
  return -1;
}

}  // namespace tripodyn
