#pragma once
/// @file impact.hpp
/// The impact map (thesis eq. 2.22, eq. 3.28 for e = 0), the resolution of
/// which feet actually stay in contact, and the classification of the
/// outcome as a row of thesis Table 3.8.
///
/// ## Impact map at a fixed set S (impact_map)
///
/// Positions do not jump (q⁺ = q⁻, eq. 2.19). With J_S the stacked foot
/// Jacobians (contacts.hpp) and Λ the impulses on the feet (3 per foot,
/// world axes, z the ground normal):
///
///     [D    −J_Sᵀ] [q̇⁺]   [   D q̇⁻    ]
///     [J_S   0   ] [ Λ ] = [−E J_S q̇⁻ ],   E = blockdiag(diag(0, 0, e), ...)
///
/// i.e. D (q̇⁺ − q̇⁻) = J_Sᵀ Λ (momentum, eq. 2.21 / 3.24) and, per foot,
/// no slip tangentially (v⁺_x = v⁺_y = 0) and Newton's restitution
/// v⁺_z = −e v⁻_z normally (eq. 2.16), e ∈ [0, 1]; e = 0 is the perfectly
/// inelastic eq. 3.28. Solved by the Schur complement of
/// constrained_dynamics.hpp: with Y = D^-1 J_Sᵀ and A = J_S Y,
///
///     A Λ = −(I + E) J_S q̇⁻,   q̇⁺ = q̇⁻ + Y Λ.
///
/// A rank-deficient A (redundant feet) gives Status::singular_contact_constraints.
///
/// Energy. With v = J_S q̇⁻ and W = A^-1 (the apparent mass at the feet),
///
///     K⁺ − K⁻ = ½ ((E v)ᵀ W (E v) − vᵀ W v),
///
/// which is <= 0 for e = 0 (eq. 3.28 always dissipates) and for any
/// e ∈ [0, 1] when the feet approach along the normal (no tangential
/// velocity before the impact; e = 1 then conserves K). With tangential
/// pre-impact velocity, e > 0 and a W that couples tangential and normal
/// directions, Newton's restitution combined with no-slip can *raise* K
/// (a known defect of Newton's law in impacts with friction); the result
/// reports K before and after so callers can check.
///
/// ## Which feet take part (resolve_impact)
///
/// The caller names the feet in contact at the impact instant (the
/// candidates C). A candidate whose normal velocity v⁻_z < −velocity_tolerance
/// is impacting; the others are stance feet. A foot cannot be pulled down,
/// so the set S that takes the impulse is the largest subset of C with
///   * every foot in S: normal impulse Λ_z >= −impulse_tolerance, and
///   * every foot in C \ S: post-impact normal velocity v⁺_z >= −velocity_tolerance
///     (it does not penetrate the ground).
/// All 2^|C| subsets are tried (8 for a tripod), largest first; ties of the
/// largest size are counted (ImpactResult::consistent_sets > 1 means the
/// answer is not unique, the lowest bitmask wins). Feet of S that bounce
/// (v⁺_z > velocity_tolerance, only possible for e > 0) and feet outside S
/// leave the ground: contacts_after = {k ∈ S : v⁺_z <= velocity_tolerance}.
///
/// The outcome is classified as a row of thesis Table 3.8 (table_3_8.hpp).
///
/// D, its factorisation and the contact Jacobians come from Data<M>
/// (data.hpp) and are reused when data already holds them for q, e.g.
/// after forward_dynamics or constrained_dynamics at the same q.

#include <array>
#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "tripodyn/constrained_dynamics.hpp"
#include "tripodyn/contact_schur.hpp"
#include "tripodyn/contacts.hpp"
#include "tripodyn/data.hpp"
#include "tripodyn/mass_matrix_factorization.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/table_3_8.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

// ---------------------------------------------------------------------------
// Impact map at a fixed contact set
// ---------------------------------------------------------------------------

/// Result of impact_map: as constrained_dynamics'.
using ImpactMapResult = ConstrainedDynamicsResult;

namespace detail {

/// The impact map with D factorised and J_all filled: q̇⁺ and Λ for S.
template <GeneratedModel M>
ConstraintInfo impact_map_factored(Data<M>& data, const Vector<M>& qd_minus, ContactSet<M> S, double e,
                                   double relative_rank_tolerance) {
  select_contact_rows<M>(data.J_all, S, data.J);
  const ConstraintInfo info = data.schur.compute(data.factor, data.J, S, relative_rank_tolerance);
  data.Lambda.resize(3 * S.size());
  if (!info.ok()) return info;
  data.v_minus.noalias() = data.J * qd_minus;
  data.rhs = -data.v_minus;
  for (int i = 0; i < S.size(); ++i) data.rhs(3 * i + 2) *= 1.0 + e;  // −(I + E) v⁻
  data.schur.solve(data.rhs, data.Lambda);
  data.qd_plus = qd_minus;
  data.schur.add_DinvJt_times(data.factor, data.Lambda, data.qd_plus);
  return info;
}

/// D, its factorisation and the Jacobians of all contacts at q (reused if
/// data holds them).
template <GeneratedModel M>
FactorizationInfo prepare_impact(Data<M>& data, const Vector<M>& q, const PivotOptions& opt) {
  const FactorizationInfo info = factorize_mass_matrix(data, q, opt);
  compute_contact_jacobians(data, q);
  return info;
}

constexpr bool valid_restitution(double e) noexcept { return e >= 0.0 && e <= 1.0; }  // false for NaN

}  // namespace detail

/// The impact map (thesis eq. 2.22; eq. 3.28 for e = 0) with all feet in S
/// taking part: results in data.qd_plus and data.Lambda (3 per foot of S,
/// index order, world axes).
template <GeneratedModel M>
ImpactMapResult impact_map(Data<M>& data, const Vector<M>& q, const Vector<M>& qd_minus, ContactSet<M> S, double e,
                           const ConstraintOptions& opt = {}) {
  ImpactMapResult res;
  if (!detail::valid_restitution(e)) {
    res.status = Status::invalid_restitution;
    return res;
  }
  res.mass = detail::prepare_impact<M>(data, q, opt.mass);
  if (!res.mass.ok()) {
    static_cast<Outcome&>(res) = res.mass;
    return res;
  }
  res.constraints = detail::impact_map_factored<M>(data, qd_minus, S, e, opt.relative_rank_tolerance);
  static_cast<Outcome&>(res) = res.constraints;
  return res;
}

// ---------------------------------------------------------------------------
// Impact with resolution of the contact set
// ---------------------------------------------------------------------------

/// Options of resolve_impact.
struct ImpactOptions {
  double restitution = 0.0;            ///< e in [0, 1] (0: eq. 3.28)
  double velocity_tolerance = 1e-9;    ///< m/s: |v_z| below this is "at rest" on the ground
  double impulse_tolerance = 1e-9;     ///< N s: Λ_z >= −impulse_tolerance is "pushing"
  ConstraintOptions constraints{};
};

/// Result of resolve_impact (index: the failing pivot's coordinate for
/// singular_mass_matrix).
template <GeneratedModel M>
struct ImpactResult : Outcome {
  FactorizationInfo mass{};
  Vector<M> qd_plus = Vector<M>::Zero();  ///< velocities after the impact
  ContactSet<M> candidates{};             ///< feet in contact at the impact (given)
  ContactSet<M> impacting{};              ///< candidates with v⁻_z < −tol
  ContactSet<M> stance_before{};          ///< candidates \ impacting
  ContactSet<M> active{};                 ///< S: feet that take an impulse
  ContactSet<M> contacts_after{};         ///< S minus the feet that bounce (v⁺_z > tol)
  std::array<Vector3, M::n_contacts> impulse;          ///< Λ per contact (zero outside S), world axes
  std::array<Vector3, M::n_contacts> velocity_before;  ///< J_k q̇⁻ for every contact
  std::array<Vector3, M::n_contacts> velocity_after;   ///< J_k q̇⁺ for every contact
  double kinetic_energy_before = 0.0;  ///< ½ q̇⁻ᵀ D q̇⁻
  double kinetic_energy_after = 0.0;   ///< ½ q̇⁺ᵀ D q̇⁺
  int consistent_sets = 0;             ///< consistent subsets of the chosen size (> 1: not unique)
  int singular_sets = 0;               ///< subsets skipped because J_S D^-1 J_Sᵀ was singular
  Table38Outcome outcome{};            ///< classification (before, colliding, after)
};

/// Impact with the feet `candidates` in contact at the impact instant:
/// finds the consistent set S (largest first), applies the impact map at
/// S, and classifies the outcome (thesis Table 3.8).
template <GeneratedModel M>
ImpactResult<M> resolve_impact(Data<M>& data, const Vector<M>& q, const Vector<M>& qd_minus, ContactSet<M> candidates,
                               const ImpactOptions& opt = {}) {
  ImpactResult<M> r;
  for (auto& v : r.impulse) v.setZero();
  for (auto& v : r.velocity_before) v.setZero();
  for (auto& v : r.velocity_after) v.setZero();
  r.candidates = candidates;
  r.qd_plus = qd_minus;
  const double e = opt.restitution;
  if (!detail::valid_restitution(e)) {
    r.status = Status::invalid_restitution;
    return r;
  }
  if (candidates.size() > 16) {
    r.status = Status::invalid_argument;
    return r;
  }
  r.mass = detail::prepare_impact<M>(data, q, opt.constraints.mass);
  if (!r.mass.ok()) {
    static_cast<Outcome&>(r) = r.mass;
    return r;
  }
  const auto normal_velocity = [&](int k, const Vector<M>& qd) { return data.J_all.row(3 * k + 2).dot(qd); };
  r.kinetic_energy_before = 0.5 * qd_minus.dot(data.D * qd_minus);
  for (int k = 0; k < M::n_contacts; ++k)
    r.velocity_before[static_cast<std::size_t>(k)] = data.J_all.template middleRows<3>(3 * k) * qd_minus;
  for (int k : candidates)
    if (normal_velocity(k, qd_minus) < -opt.velocity_tolerance) r.impacting.insert(k);
  r.stance_before = candidates - r.impacting;

  // Subsets of the candidates, largest first (local bit i = i-th candidate).
  const int n = candidates.size();
  int chosen_size = -1;
  for (int size = n; size >= 0 && chosen_size < 0; --size) {
    for (std::uint32_t local = 0; local < (1u << n); ++local) {
      if (__builtin_popcount(local) != size) continue;
      ContactSet<M> S;
      for (int i = 0; i < n; ++i)
        if ((local >> i) & 1u) S.insert(candidates.index(i));
      const ConstraintInfo info =
          detail::impact_map_factored<M>(data, qd_minus, S, e, opt.constraints.relative_rank_tolerance);
      if (!info.ok()) {
        ++r.singular_sets;
        continue;
      }
      bool consistent = true;
      for (int i = 0; i < S.size(); ++i)
        if (data.Lambda(3 * i + 2) < -opt.impulse_tolerance) consistent = false;
      for (int k : candidates - S)
        if (normal_velocity(k, data.qd_plus) < -opt.velocity_tolerance) consistent = false;
      if (!consistent) continue;
      if (r.consistent_sets++ == 0) {
        chosen_size = size;
        r.active = S;
        r.qd_plus = data.qd_plus;
        int i = 0;
        for (int k : S) r.impulse[static_cast<std::size_t>(k)] = data.Lambda.template segment<3>(3 * i++);
      }
    }
  }
  if (chosen_size < 0) {
    r.status = Status::no_consistent_contact_set;
    r.qd_plus = qd_minus;
    return r;
  }
  r.kinetic_energy_after = 0.5 * r.qd_plus.dot(data.D * r.qd_plus);
  for (int k = 0; k < M::n_contacts; ++k)
    r.velocity_after[static_cast<std::size_t>(k)] = data.J_all.template middleRows<3>(3 * k) * r.qd_plus;
  r.contacts_after = r.active;
  for (int k : r.active)
    if (normal_velocity(k, r.qd_plus) > opt.velocity_tolerance) r.contacts_after.erase(k);
  // The model's pinned feet (tripod12's root foot A) are on the ground in all
  // three stances of the classification: bits n_contacts, n_contacts + 1, ...
  constexpr std::uint32_t pinned = ((1u << M::pinned_contacts.size()) - 1u) << M::n_contacts;
  r.outcome = classify_table_3_8(r.stance_before.mask() | pinned, candidates.mask() | pinned,
                                 r.contacts_after.mask() | pinned);
  return r;
}

}  // namespace tripodyn
