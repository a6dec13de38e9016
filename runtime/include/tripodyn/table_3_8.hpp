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
/// has that foot in all three sets: resolve_impact adds M::pinned_contacts
/// as bits n_contacts, n_contacts + 1, ... Outcomes the table does not list (e.g. one-leg stance,
/// one foot lands and stays: two-leg) are row 0 with a description that
/// says "not in Table 3.8".

#include <cstdint>

namespace tripodyn {

/// A set of legs is a bit mask, bit k = leg k (labels are arbitrary): the
/// mask() of a ContactSet<M>, with any pinned feet as bits >= n_contacts.
namespace table_3_8_detail {
constexpr int size(std::uint32_t s) noexcept { return __builtin_popcount(s); }
constexpr bool subset(std::uint32_t a, std::uint32_t b) noexcept { return (a & ~b) == 0; }
}  // namespace table_3_8_detail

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
constexpr Table38Outcome classify_table_3_8(std::uint32_t before, std::uint32_t colliding, std::uint32_t after) noexcept {
  using table_3_8_detail::size, table_3_8_detail::subset;
  if (!subset(before, colliding))
    return {0, "not in Table 3.8: invalid sets (the stance before impact must be part of the stance when colliding)"};
  if (!subset(after, colliding))
    return {0, "not in Table 3.8: invalid sets (the resulting stance must be part of the stance when colliding)"};
  if (size(colliding) > 3) return {0, "not in Table 3.8: more than three legs"};
  if (colliding == before) return {0, "not in Table 3.8: no foot lands (stance when colliding equals stance before)"};
  if (before == 0) return {0, "not in Table 3.8: landing from flight (no stance foot before the impact)"};
  if (after == 0) return {0, "not in Table 3.8: no foot stays on the ground (flight after the impact)"};
  const std::uint32_t landed = colliding & ~before;
  const int nb = size(before), nc = size(colliding), na = size(after);
  const int kept = size(after & before);    // old stance feet that stay
  const int stayed = size(after & landed);  // landed feet that stay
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
