#pragma once
/// @file table_3_8.hpp
/// The classification of an impact outcome as a row of thesis Table 3.8
/// (pure, model-independent; resolve_impact in impact.hpp calls it).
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
/// passes that foot as a pinned leg
/// (ImpactOptions::pinned, a bit >= n_contacts) so that it is in all three
/// sets. Outcomes the table does not list (e.g. one-leg stance,
/// one foot lands and stays: two-leg) are row 0 with a description that
/// says "not in Table 3.8".

#include <cstdint>
#include <initializer_list>

namespace tripodyn {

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

}  // namespace tripodyn
