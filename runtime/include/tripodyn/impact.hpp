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
/// ## Thesis Table 3.8 (classify_table_3_8)
///
/// "Overview of the different outcomes of impact for the tripod. (+)
/// indicates exclusive or. Note that the indexing of each leg is not fixed."
///
///     | No. | Initial stance  | Stance when colliding  | Resulting stance       |
///     |-----|-----------------|------------------------|------------------------|
///     |  1  | Two-leg         | Three-leg              | Three-leg              |
///     |  2  | Two-leg, (A,B)  | Three-leg              | Two-leg, (A,B)         |
///     |  3  | Two-leg, (A,B)  | Three-leg              | Two-leg, (A(+)B, C)    |
///     |  4  | Two-leg, (A,B)  | Three-leg              | One-leg (C)            |
///     |  5  | Two-leg, (A,B)  | Three-leg              | One-leg (A(+)B)        |
///     |  6  | One-leg         | Three-leg              | Three-leg              |
///     |  7  | One-leg, (A)    | Three-leg              | Two-leg, (B,C)         |
///     |  8  | One-leg, (A)    | Three-leg              | Two-leg, (A, C(+)B)    |
///     |  9  | One-leg, (A)    | Three-leg              | One-leg, (A)           |
///     | 10  | One-leg, (A)    | Three-leg              | One-leg, (B(+)C)       |
///     | 11  | One-leg, (A)    | Two-leg, (A, B(+)C)    | One-leg, (A)           |
///     | 12  | One-leg, (A)    | Two-leg, (A, B(+)C)    | One-leg, (not A): the newly landed foot only |
///
/// The classification takes three sets of legs: B (stance before impact),
/// C (stance when colliding, B plus the landing feet) and R (resulting
/// stance), and is invariant under relabelling. A model with a permanently
/// pinned foot (tripod12, rooted at foot A, contacts foot_B and foot_C only)
/// passes that foot as a permanent stance leg
/// (ImpactOptions::permanent_stance, a bit >= n_contacts) so that it is in
/// all three sets. Outcomes the table does not list (e.g. one-leg stance,
/// one foot lands and stays: two-leg) are row 0 with a description that
/// says "not in Table 3.8".

#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>

#include <Eigen/Core>

#include "tripodyn/constrained_dynamics.hpp"
#include "tripodyn/contacts.hpp"
#include "tripodyn/model_concept.hpp"
#include "tripodyn/sparse_ltdl.hpp"
#include "tripodyn/types.hpp"

namespace tripodyn {

// ---------------------------------------------------------------------------
// Table 3.8 classification (pure, model-independent)
// ---------------------------------------------------------------------------

/// A set of legs (bit k = leg k); leg labels are arbitrary.
struct LegSet {
  std::uint32_t bits = 0;

  static constexpr LegSet of(std::initializer_list<int> legs) noexcept {
    LegSet s;
    for (int k : legs) s.bits |= 1u << k;
    return s;
  }
  constexpr int size() const noexcept { return __builtin_popcount(bits); }
  constexpr bool empty() const noexcept { return bits == 0; }
  constexpr bool contains(int k) const noexcept { return (bits >> k) & 1u; }
  constexpr bool is_subset_of(LegSet o) const noexcept { return (bits & ~o.bits) == 0; }
  constexpr LegSet operator|(LegSet o) const noexcept { return {bits | o.bits}; }
  constexpr LegSet operator&(LegSet o) const noexcept { return {bits & o.bits}; }
  constexpr LegSet operator-(LegSet o) const noexcept { return {bits & ~o.bits}; }
  constexpr bool operator==(const LegSet&) const noexcept = default;
};

/// A row of thesis Table 3.8 (1..12), or 0 for an outcome it does not list.
struct Table38Outcome {
  int row = 0;
  const char* description = "";
  constexpr bool in_table() const noexcept { return row > 0; }
};

/// Classify an impact outcome as a row of thesis Table 3.8.
/// @param before    stance before the impact (feet on the ground, not impacting)
/// @param colliding stance when colliding: `before` plus the landing feet
/// @param after     resulting stance
constexpr Table38Outcome classify_table_3_8(LegSet before, LegSet colliding, LegSet after) noexcept {
  if (!before.is_subset_of(colliding))
    return {0, "not in Table 3.8: invalid sets (the stance before impact must be part of the stance when colliding)"};
  if (!after.is_subset_of(colliding))
    return {0, "not in Table 3.8: invalid sets (the resulting stance must be part of the stance when colliding)"};
  if (colliding.size() > 3) return {0, "not in Table 3.8: more than three legs"};
  if (colliding == before) return {0, "not in Table 3.8: no foot lands (stance when colliding equals stance before)"};
  if (before.empty()) return {0, "not in Table 3.8: landing from flight (no stance foot before the impact)"};
  if (after.empty()) return {0, "not in Table 3.8: no foot stays on the ground (flight after the impact)"};
  const LegSet landed = colliding - before;
  const int nb = before.size(), nc = colliding.size(), na = after.size();
  const int kept = (after & before).size();    // old stance feet that stay
  const int stayed = (after & landed).size();  // landed feet that stay
  if (nb == 2 && nc == 3) {
    if (na == 3) return {1, "Table 3.8 row 1: two-leg stance, three-leg when colliding, three-leg stance"};
    if (na == 2 && kept == 2)
      return {2, "Table 3.8 row 2: two-leg stance (A,B), three-leg when colliding, two-leg stance (A,B)"};
    if (na == 2 && kept == 1 && stayed == 1)
      return {3, "Table 3.8 row 3: two-leg stance (A,B), three-leg when colliding, two-leg stance (A xor B, C)"};
    if (na == 1 && stayed == 1)
      return {4, "Table 3.8 row 4: two-leg stance (A,B), three-leg when colliding, one-leg stance (C)"};
    if (na == 1 && kept == 1)
      return {5, "Table 3.8 row 5: two-leg stance (A,B), three-leg when colliding, one-leg stance (A xor B)"};
  }
  if (nb == 1 && nc == 3) {
    if (na == 3) return {6, "Table 3.8 row 6: one-leg stance, three-leg when colliding, three-leg stance"};
    if (na == 2 && stayed == 2)
      return {7, "Table 3.8 row 7: one-leg stance (A), three-leg when colliding, two-leg stance (B,C)"};
    if (na == 2 && kept == 1 && stayed == 1)
      return {8, "Table 3.8 row 8: one-leg stance (A), three-leg when colliding, two-leg stance (A, C xor B)"};
    if (na == 1 && kept == 1)
      return {9, "Table 3.8 row 9: one-leg stance (A), three-leg when colliding, one-leg stance (A)"};
    if (na == 1 && stayed == 1)
      return {10, "Table 3.8 row 10: one-leg stance (A), three-leg when colliding, one-leg stance (B xor C)"};
  }
  if (nb == 1 && nc == 2) {
    if (na == 1 && kept == 1)
      return {11, "Table 3.8 row 11: one-leg stance (A), two-leg when colliding (A, B xor C), one-leg stance (A)"};
    if (na == 1 && stayed == 1)
      return {12,
              "Table 3.8 row 12: one-leg stance (A), two-leg when colliding (A, B xor C), one-leg stance on the "
              "newly landed foot only"};
    if (na == 2)
      return {0, "not in Table 3.8: one-leg stance, one foot lands and stays (two-leg stance after the impact)"};
  }
  if (nb == 2 && nc == 2) return {0, "not in Table 3.8: two-leg stance with no third leg"};
  return {0, "not in Table 3.8"};
}

// ---------------------------------------------------------------------------
// Impact map at a fixed contact set
// ---------------------------------------------------------------------------

/// Workspace of impact_map and resolve_impact.
template <GeneratedModel M>
struct ImpactData {
  typename M::Trig trig{};
  Matrix<M> D = Matrix<M>::Zero();
  MassMatrixFactorization<M> factor;
  StackedJacobian<M> J_all;   ///< Jacobians of all contacts of M (row block k = contact k)
  StackedJacobian<M> J;       ///< J_S
  StackedVector<M> v_minus;   ///< J_S q̇⁻
  StackedVector<M> rhs;       ///< −(I + E) J_S q̇⁻
  StackedVector<M> Lambda;    ///< impulses, 3 per foot of S
  ContactSchur<M> schur;
  Vector<M> qd_plus = Vector<M>::Zero();
};

/// Result of impact_map.
struct ImpactMapResult {
  Status status = Status::ok;
  FactorizationInfo mass{};
  ConstraintInfo constraints{};
  constexpr bool ok() const noexcept { return status == Status::ok; }
};

namespace detail {

template <GeneratedModel M>
void select_rows(const StackedJacobian<M>& J_all, ContactSet<M> S, StackedJacobian<M>& J) {
  J.resize(3 * S.size(), M::nq);
  int i = 0;
  for (int k : S) J.template middleRows<3>(3 * i++) = J_all.template middleRows<3>(3 * k);
}

/// The impact map with D factorised and J_all filled: q̇⁺ and Λ for S.
template <GeneratedModel M>
ConstraintInfo impact_map_factored(const Vector<M>& qd_minus, ContactSet<M> S, double e, ImpactData<M>& data,
                                   double relative_rank_tolerance) {
  select_rows<M>(data.J_all, S, data.J);
  const ConstraintInfo info = data.schur.compute(data.factor, data.J, S, relative_rank_tolerance);
  data.Lambda.resize(3 * S.size());
  if (!info.ok()) return info;
  data.v_minus.noalias() = data.J * qd_minus;
  data.rhs = -data.v_minus;
  for (int i = 0; i < S.size(); ++i) data.rhs(3 * i + 2) *= 1.0 + e;  // −(I + E) v⁻
  data.schur.solve(data.rhs, data.Lambda);
  data.qd_plus = qd_minus;
  data.qd_plus.noalias() += data.schur.DinvJt() * data.Lambda;
  return info;
}

template <GeneratedModel M>
FactorizationInfo prepare_impact(const typename M::Constants& k, const Vector<M>& q, ImpactData<M>& data,
                                 const PivotOptions& opt) {
  M::trig(q.data(), data.trig);
  M::mass_matrix(data.trig, q.data(), k, data.D.data());
  stacked_jacobian<M>(data.trig, q, k, ContactSet<M>::all(), data.J_all);
  return data.factor.factorize(data.D, opt);
}

constexpr bool valid_restitution(double e) noexcept { return e >= 0.0 && e <= 1.0; }  // false for NaN

}  // namespace detail

/// The impact map (thesis eq. 2.22; eq. 3.28 for e = 0) with all feet in S
/// taking part: results in data.qd_plus and data.Lambda (3 per foot of S,
/// index order, world axes).
template <GeneratedModel M>
ImpactMapResult impact_map(const typename M::Constants& k, const Vector<M>& q, const Vector<M>& qd_minus,
                           ContactSet<M> S, double e, ImpactData<M>& data, const ConstraintOptions& opt = {}) {
  ImpactMapResult res;
  if (!detail::valid_restitution(e)) {
    res.status = Status::invalid_restitution;
    return res;
  }
  res.mass = detail::prepare_impact<M>(k, q, data, opt.mass);
  if (!res.mass.ok()) {
    res.status = res.mass.status;
    return res;
  }
  res.constraints = detail::impact_map_factored<M>(qd_minus, S, e, data, opt.relative_rank_tolerance);
  res.status = res.constraints.status;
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
  /// Legs in contact for the whole impact that are not contacts of the
  /// model (e.g. tripod12's root foot A): bits >= n_contacts, added to the
  /// three sets of the Table 3.8 classification.
  LegSet permanent_stance{};
};

/// Result of resolve_impact.
template <GeneratedModel M>
struct ImpactResult {
  Status status = Status::ok;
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
  constexpr bool ok() const noexcept { return status == Status::ok; }
};

/// Impact with the feet `candidates` in contact at the impact instant:
/// finds the consistent set S (largest first), applies the impact map at
/// S, and classifies the outcome (thesis Table 3.8).
template <GeneratedModel M>
ImpactResult<M> resolve_impact(const typename M::Constants& k, const Vector<M>& q, const Vector<M>& qd_minus,
                               ContactSet<M> candidates, ImpactData<M>& data, const ImpactOptions& opt = {}) {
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
  r.mass = detail::prepare_impact<M>(k, q, data, opt.constraints.mass);
  if (!r.mass.ok()) {
    r.status = r.mass.status;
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
          detail::impact_map_factored<M>(qd_minus, S, e, data, opt.constraints.relative_rank_tolerance);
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
  const LegSet perm = opt.permanent_stance;
  r.outcome = classify_table_3_8(LegSet{r.stance_before.mask()} | perm, LegSet{candidates.mask()} | perm,
                                 LegSet{r.contacts_after.mask()} | perm);
  return r;
}

}  // namespace tripodyn
