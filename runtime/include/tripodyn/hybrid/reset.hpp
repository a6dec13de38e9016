#pragma once
/// @file hybrid/reset.hpp
/// The resets of the hybrid simulator: what the state and the mode become
/// at an event.
///
/// Touchdown (touchdown_candidates, then resolve_impact of impact.hpp): the
/// impact map with restitution e at the feet in contact at the impact
/// instant — the stance feet, the landing foot, and every other free foot
/// within contact_height_tolerance of the ground (feet landing together) —
/// with the new stance set resolved as in thesis Table 3.8: the largest
/// subset that takes no pulling impulse and leaves no foot penetrating;
/// its feet that bounce off (e > 0) leave. q does not jump; q̇⁺ is the map's.
///
/// Mode resolution (settle_mode), after every impact and lift-off and at
/// the start: the feet of a mode must push. Of the candidate set C, the
/// largest subset S (lowest bitmask among equals) is kept whose constrained
/// dynamics has λ_k,z >= −force_tolerance for every k in S and no downward
/// acceleration (J_k q̈ + J̇_k q̇)_z >= −force_tolerance·(1 m/N s²) of any
/// foot of C \ S that is released; the others lift off at once.

#include <cstdint>

#include "tripodyn/contact_kinematics.hpp"
#include "tripodyn/data.hpp"
#include "tripodyn/hybrid/flow.hpp"
#include "tripodyn/hybrid/hybrid_options.hpp"
#include "tripodyn/impact.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

/// The feet in contact at a touchdown of `foot` in mode S at q: S, the
/// foot, and the free feet within contact_height_tolerance of the ground.
template <GeneratedModel M>
Mode<M> touchdown_candidates(Data<M>& data, const Vector<M>& q, Mode<M> S, int foot, const HybridOptions<M>& opt) {
  Mode<M> c = S;
  c.insert(foot);
  for (int k = 0; k < M::n_contacts; ++k)
    if (!c.contains(k) && contact_position(data, q, k).z() <= opt.contact_height_tolerance) c.insert(k);
  return c;
}

/// resolve_impact's options from the hybrid simulator's.
template <GeneratedModel M>
ImpactOptions impact_options(const HybridOptions<M>& opt, const ConstraintOptions& constraints) {
  ImpactOptions io;
  io.restitution = opt.restitution;
  io.velocity_tolerance = opt.velocity_tolerance;
  io.impulse_tolerance = opt.force_tolerance;
  io.constraints = constraints;
  return io;
}

/// Result of settle_mode: the mode kept (ok), or why none is consistent.
template <GeneratedModel M>
struct SettledMode : Outcome {
  Mode<M> mode{};
};

namespace detail {

/// Whether S, evaluated just before in ctx (data.qdd, data.lambda), is
/// consistent: its feet push and no released foot of C accelerates down.
template <GeneratedModel M>
bool mode_consistent(Data<M>& data, const Vector<M>& q, const Vector<M>& qd, Mode<M> C, Mode<M> S, double tol) {
  for (int i = 0; i < S.size(); ++i)
    if (data.lambda(3 * i + 2) < -tol) return false;
  for (int k : C - S) {
    const double a_z = contact_jacobian(data, q, k).row(2).dot(data.qdd) + contact_jdot_qd(data, q, qd, k).z();
    if (a_z < -tol) return false;
  }
  return true;
}

}  // namespace detail

/// The largest consistent subset of C at (t, q, q̇) (see the file comment).
/// Leaves ctx.mode at the result and data.qdd, data.lambda its dynamics.
template <GeneratedModel M, class Controller>
SettledMode<M> settle_mode(detail::FlowContext<M, Controller>& ctx, double t, const Vector<M>& q,
                           const Vector<M>& qd, Mode<M> C, double force_tolerance) {
  SettledMode<M> out;
  const int n = C.size();
  if (n > 16) {
    out.status = Status::invalid_argument;
    return out;
  }
  for (int size = n; size >= 0; --size) {
    for (std::uint32_t local = 0; local < (1u << n); ++local) {
      if (__builtin_popcount(local) != size) continue;
      Mode<M> S;
      for (int i = 0; i < n; ++i)
        if ((local >> i) & 1u) S.insert(C.index(i));
      ctx.mode = S;
      const ConstrainedDynamicsResult r = ctx.evaluate(t, q, qd);
      if (r.status == Status::singular_contact_constraints) continue;  // a redundant set: a smaller one may do
      if (!r.ok()) {
        static_cast<Outcome&>(out) = r;
        return out;
      }
      if (detail::mode_consistent<M>(*ctx.data, q, qd, C, S, force_tolerance)) {
        out.mode = S;
        return out;
      }
    }
  }
  out.status = Status::no_consistent_contact_set;
  return out;
}

}  // namespace tripodyn
