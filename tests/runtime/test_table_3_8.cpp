// Thesis Table 3.8 (outcomes of impact for the tripod), copied from the thesis:
//   No. | Initial stance | Stance when colliding | Resulting stance
//    1  | Two-leg        | Three-leg             | Three-leg
//    2  | Two-leg (A,B)  | Three-leg             | Two-leg (A,B)
//    3  | Two-leg (A,B)  | Three-leg             | Two-leg (A xor B, C)
//    4  | Two-leg (A,B)  | Three-leg             | One-leg (C)
//    5  | Two-leg (A,B)  | Three-leg             | One-leg (A xor B)
//    6  | One-leg        | Three-leg             | Three-leg
//    7  | One-leg (A)    | Three-leg             | Two-leg (B,C)
//    8  | One-leg (A)    | Three-leg             | Two-leg (A, C xor B)
//    9  | One-leg (A)    | Three-leg             | One-leg (A)
//   10  | One-leg (A)    | Three-leg             | One-leg (B xor C)
//   11  | One-leg (A)    | Two-leg (A, B xor C)  | One-leg (A)
//   12  | One-leg (A)    | Two-leg (A, B xor C)  | One-leg (the newly landed foot)
// "Note that the indexing of each leg is not fixed": every case is checked
// under all six relabellings of the legs.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>

#include "tripodyn/impact.hpp"

using tripodyn::classify_table_3_8;

namespace {

constexpr int A = 0, B = 1, C = 2;

struct Case {
  std::array<int, 3> before;  // -1 = unused slot
  std::array<int, 3> colliding;
  std::array<int, 3> after;
  int row;
};

/// The legs as a bit mask (bit k = leg k), relabelled by perm.
std::uint32_t make(const std::array<int, 3>& legs, const std::array<int, 3>& perm) {
  std::uint32_t s = 0;
  for (int k : legs)
    if (k >= 0) s |= 1u << perm[static_cast<std::size_t>(k)];
  return s;
}

constexpr int X = -1;
const Case cases[] = {
    {{A, B, X}, {A, B, C}, {A, B, C}, 1},
    {{A, B, X}, {A, B, C}, {A, B, X}, 2},
    {{A, B, X}, {A, B, C}, {A, C, X}, 3},
    {{A, B, X}, {A, B, C}, {B, C, X}, 3},
    {{A, B, X}, {A, B, C}, {C, X, X}, 4},
    {{A, B, X}, {A, B, C}, {A, X, X}, 5},
    {{A, B, X}, {A, B, C}, {B, X, X}, 5},
    {{A, X, X}, {A, B, C}, {A, B, C}, 6},
    {{A, X, X}, {A, B, C}, {B, C, X}, 7},
    {{A, X, X}, {A, B, C}, {A, C, X}, 8},
    {{A, X, X}, {A, B, C}, {A, B, X}, 8},
    {{A, X, X}, {A, B, C}, {A, X, X}, 9},
    {{A, X, X}, {A, B, C}, {B, X, X}, 10},
    {{A, X, X}, {A, B, C}, {C, X, X}, 10},
    {{A, X, X}, {A, B, X}, {A, X, X}, 11},
    {{A, X, X}, {A, C, X}, {A, X, X}, 11},
    {{A, X, X}, {A, B, X}, {B, X, X}, 12},
    {{A, X, X}, {A, C, X}, {C, X, X}, 12},
    // Not in the table.
    {{A, X, X}, {A, B, X}, {A, B, X}, 0},  // one foot lands and stays: two-leg
    {{A, B, X}, {A, B, C}, {X, X, X}, 0},  // everything leaves: flight
    {{X, X, X}, {A, X, X}, {A, X, X}, 0},  // landing from flight
    {{A, B, X}, {A, B, X}, {A, B, X}, 0},  // nothing lands
    {{A, X, X}, {A, B, X}, {C, X, X}, 0},  // invalid: C was not colliding
    {{A, B, X}, {A, C, X}, {A, X, X}, 0},  // invalid: B left before colliding
};

}  // namespace

TEST_CASE("Table 3.8: every row, under every relabelling of the legs", "[table38]") {
  std::array<int, 3> perm{0, 1, 2};
  int n_perm = 0;
  do {
    ++n_perm;
    for (const Case& c : cases) {
      const auto out = classify_table_3_8(make(c.before, perm), make(c.colliding, perm), make(c.after, perm));
      INFO("row " << c.row << ": " << out.description);
      CHECK(out.row == c.row);
      CHECK(out.in_table() == (c.row > 0));
      const std::string d = out.description;
      if (c.row > 0)
        CHECK(d.find("Table 3.8 row " + std::to_string(c.row) + ":") == 0);
      else
        CHECK(d.find("not in Table 3.8") == 0);
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  CHECK(n_perm == 6);
}

TEST_CASE("Table 3.8: a permanently pinned foot (tripod12 rooted at foot A)", "[table38]") {
  // tripod12's contacts are foot_B (bit 0) and foot_C (bit 1); foot A is the
  // root, always on the ground: pass it as a third leg, bit 2, in all three sets.
  const std::uint32_t fA = 1u << 2, fB = 1u << 0, fC = 1u << 1;
  CHECK(classify_table_3_8(fA, fA | fB, fA).row == 11);          // B lands and bounces off
  CHECK(classify_table_3_8(fA, fA | fC | fB, fA | fB | fC).row == 6);
  CHECK(classify_table_3_8(fA | fB, fA | fB | fC, fA | fB).row == 2);
  CHECK(classify_table_3_8(fA | fB, fA | fB | fC, fA | fC).row == 3);
  CHECK(classify_table_3_8(fA | fB, fA | fB | fC, fA).row == 5);
  const auto two = classify_table_3_8(fA, fA | fC, fA | fC);
  CHECK(two.row == 0);
  CHECK(std::string(two.description).find("one foot lands and stays") != std::string::npos);
}

TEST_CASE("Table 3.8 classification is constexpr", "[table38]") {
  STATIC_REQUIRE(classify_table_3_8(0b011, 0b111, 0b100).row == 4);
  STATIC_REQUIRE(classify_table_3_8(0b010, 0b111, 0b101).row == 7);
  STATIC_REQUIRE(classify_table_3_8(0b1111, 0b1111, 0).row == 0);
}
