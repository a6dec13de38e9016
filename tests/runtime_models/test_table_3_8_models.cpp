// Thesis Table 3.8 on the generated tripods: every outcome that can occur
// for the tripod is produced by at least one test state (docs/impacts.md).
//
// States are built standing: the feet are placed on the ground plane z = 0
// by choosing the leg angles and solving for the platform orientation and
// height (tripod15) or the knees of legs B and C (tripod12). The stance feet
// are at rest (all three velocity components), the landing feet move down
// with a tangential part, and the rest of the motion (rolling about the
// stance feet, moving legs) is random. A seeded, bounded search over such
// states runs resolve_impact; every outcome it reports is re-derived
// independently (dense KKT solve, consistency and maximality of the set,
// the resulting stance) and classified here from the table itself.
//
// Thesis Table 3.8 ("(+) indicates exclusive or. Note that the indexing of
// each leg is not fixed."):
//   No. | Initial stance | Stance when colliding | Resulting stance
//    1  | Two-leg        | Three-leg             | Three-leg
//    2  | Two-leg (A,B)  | Three-leg             | Two-leg (A,B)
//    3  | Two-leg (A,B)  | Three-leg             | Two-leg (A(+)B, C)
//    4  | Two-leg (A,B)  | Three-leg             | One-leg (C)
//    5  | Two-leg (A,B)  | Three-leg             | One-leg (A(+)B)
//    6  | One-leg        | Three-leg             | Three-leg
//    7  | One-leg (A)    | Three-leg             | Two-leg (B,C)
//    8  | One-leg (A)    | Three-leg             | Two-leg (A, C(+)B)
//    9  | One-leg (A)    | Three-leg             | One-leg (A)
//   10  | One-leg (A)    | Three-leg             | One-leg (B(+)C)
//   11  | One-leg (A)    | Two-leg (A, B(+)C)    | One-leg (A)
//   12  | One-leg (A)    | Two-leg (A, B(+)C)    | One-leg (not A: the newly landed foot)
#include <array>
#include <catch2/catch.hpp>
#include <cstdio>
#include <set>
#include <string>

#include "runtime_models_support.hpp"
#include "tripodyn/impact.hpp"

namespace test_table_3_8_models {

using namespace tripodyn;
using namespace tripodyn::rtm;

namespace {

/// The table as data: (initial stance size, colliding size, old stance feet
/// that stay, landed feet that stay) of each row. Leg labels do not matter.
struct RowKey {
  int before, colliding, kept, stayed;
  auto operator<=>(const RowKey&) const = default;
};
constexpr std::array<RowKey, 12> kTable{{
    {2, 3, 2, 1},  // 1: three-leg after
    {2, 3, 2, 0},  // 2: (A,B) after, C left again
    {2, 3, 1, 1},  // 3: (A xor B, C)
    {2, 3, 0, 1},  // 4: (C)
    {2, 3, 1, 0},  // 5: (A xor B)
    {1, 3, 1, 2},  // 6: three-leg
    {1, 3, 0, 2},  // 7: (B,C)
    {1, 3, 1, 1},  // 8: (A, C xor B)
    {1, 3, 1, 0},  // 9: (A)
    {1, 3, 0, 1},  // 10: (B xor C)
    {1, 2, 1, 0},  // 11: (A)
    {1, 2, 0, 1},  // 12: the newly landed foot
}};

int table_row(std::uint32_t before, std::uint32_t colliding, std::uint32_t after) {
  const std::uint32_t landed = colliding & ~before;
  const RowKey key{__builtin_popcount(before), __builtin_popcount(colliding), __builtin_popcount(after & before),
                   __builtin_popcount(after & landed)};
  for (std::size_t i = 0; i < kTable.size(); ++i)
    if (kTable[i] == key) return static_cast<int>(i) + 1;
  return 0;
}

/// Rows in which a landing foot stays on the ground, and rows in which none does.
const std::set<int> kLanderStays{1, 3, 4, 6, 7, 8, 10, 12};
const std::set<int> kNoLanderStays{2, 5, 9, 11};

template <class M>
std::string names(std::uint32_t mask, const char* extra = nullptr) {
  std::string s;
  if (extra) s = extra;
  for (int k : members(mask)) {
    if (!s.empty()) s += ",";
    s += M::contact_names[static_cast<std::size_t>(k)];
  }
  return s.empty() ? "-" : s;
}

struct Sample {
  int row = 0;
  double e = 0;
  std::uint32_t before = 0, colliding = 0, after = 0, active = 0;
  std::string q, qd;
  int trial = -1;
};

/// One impact scenario: stance feet at rest, landing feet moving down.
template <class M>
struct Scenario {
  Vector<M> q, qd;
  std::uint32_t stance = 0, landing = 0;
};

/// Raise the foot `k` of a standing state by changing its leg's hip pitch
/// (index `pitch`) until it is at least 2 cm above the ground; false if
/// neither direction works.
template <class M>
bool lift_foot(Vector<M>& q, int k, int pitch) {
  for (double dq : {-0.3, 0.3, -0.6, 0.6}) {
    Vector<M> t = q;
    t(pitch) += dq;
    if (Eval<M>(t).pos(k).z() > 0.02) {
      q = t;
      return true;
    }
  }
  return false;
}

/// kind 0: two stance feet, one lands; kind 1: one stance foot, two land at
/// once (the second one slower by a random factor: 1, 0.1 or 0.03); kind 2:
/// one stance foot, one lands, the third is in the air (not a candidate).
template <class M>
bool make_scenario(int kind, Rng& r, Scenario<M>& s, const std::array<int, 3>& legs) {
  constexpr bool t15 = std::is_same_v<M, tripod15>;
  s.q = [&] {
    if constexpr (t15)
      return random_standing_tripod15(r);
    else
      return random_standing_tripod12(r);
  }();
  // legs: the labels of (first stance, second, third) among the model's contacts;
  // for tripod12, contacts 0, 1 are B, C and the first stance foot is A (pinned).
  std::vector<int> stance, land;
  if constexpr (t15) {
    if (kind == 0) stance = {legs[0], legs[1]}, land = {legs[2]};
    if (kind == 1) stance = {legs[0]}, land = {legs[1], legs[2]};
    if (kind == 2) stance = {legs[0]}, land = {legs[1]};
  } else {
    if (kind == 0) stance = {legs[0]}, land = {legs[1]};
    if (kind == 1) stance = {}, land = {legs[0], legs[1]};
    if (kind == 2) stance = {}, land = {legs[0]};
  }
  if (kind == 2) {
    const int up = t15 ? legs[2] : legs[1];
    const int pitch = 7 + 3 * up;  // that leg's hip pitch: q8, q11, q14 (tripod15); q8, q11 (tripod12)
    if (!lift_foot<M>(s.q, up, pitch)) return false;
  }
  std::vector<int> feet = stance;
  feet.insert(feet.end(), land.begin(), land.end());
  VectorXd target = VectorXd::Zero(3 * static_cast<Eigen::Index>(feet.size()));
  for (std::size_t i = stance.size(); i < feet.size(); ++i) {
    static constexpr std::array<double, 3> kSlower{1.0, 0.1, 0.03};
    const double factor = i == stance.size() ? 1.0 : kSlower[static_cast<std::size_t>(std::min(2.0, r.u(0, 3)))];
    target.segment<3>(3 * static_cast<Eigen::Index>(i)) = factor * Vector3(r.u(-2, 2), r.u(-2, 2), -r.u(0.05, 1.0));
  }
  s.qd = velocity_with_foot_velocities<M>(s.q, feet, target, r);
  s.stance = 0;
  s.landing = 0;
  for (int k : stance) s.stance |= 1u << k;
  for (int k : land) s.landing |= 1u << k;
  return true;
}

/// Searches `n` seeded scenarios of each kind with e in {0, 0.5}; checks
/// every outcome independently; returns the first sample of each row.
template <class M>
std::array<Sample, 13> search(int n, std::uint64_t seed, std::uint32_t pinned_bit, const char* pinned_name,
                              int& resolved, int& none) {
  Rng r(seed);
  Data<M> data;
  std::array<Sample, 13> first{};
  std::array<std::array<int, 3>, 6> perms{{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (int trial = 0; trial < 3 * n; ++trial) {
    const int kind = trial % 3;
    std::array<int, 3> legs = perms[static_cast<std::size_t>(std::min(5.0, r.u(0, 6)))];
    if constexpr (!std::is_same_v<M, tripod15>) {
      // Only B (0) and C (1) are contacts; legs[0..1] is their order.
      legs = r.u(0, 1) < 0.5 ? std::array<int, 3>{0, 1, -1} : std::array<int, 3>{1, 0, -1};
    }
    Scenario<M> s;
    if (!make_scenario<M>(kind, r, s, legs)) continue;
    const std::uint32_t cand = s.stance | s.landing;
    const Eval<M> ev(s.q);
    for (double e : {0.0, 0.5}) {
      ImpactOptions opt;
      opt.restitution = e;
      const auto res = resolve_impact<M>(data, s.q, s.qd, ContactSet<M>::from_mask(cand), opt);
      INFO(M::name << " kind " << kind << " e " << e << " q = " << csv(s.q) << " qd = " << csv(s.qd));
      if (res.status == Status::no_consistent_contact_set) {
        ++none;
        continue;
      }
      REQUIRE(res.ok());
      ++resolved;
      CHECK(res.impacting.mask() == s.landing);
      CHECK(res.stance_before.mask() == s.stance);
      const std::uint32_t S = res.active.mask();
      // Independent: S is consistent, no larger subset is, and the feet that
      // stay are those of S at rest after the impact.
      ReferenceImpact ref;
      CHECK(reference_consistent<M>(s.q, s.qd, cand, S, e, 1e-7, &ref));
      for (std::uint32_t T = 0; T <= cand; ++T)
        if ((T & ~cand) == 0 && __builtin_popcount(T) > __builtin_popcount(S))
          CHECK_FALSE(reference_consistent<M>(s.q, s.qd, cand, T, e, -1e-7));
      std::uint32_t after = 0;
      for (int k : members(S))
        if (ev.J(k).row(2).dot(ref.qd_plus) <= 1e-7) after |= 1u << k;
      CHECK(after == res.contacts_after.mask());
      // The claims of docs/impacts.md. e = 0: every foot of S is at rest
      // after the impact, and S holds a landing foot. e > 0: the landing
      // feet of S bounce off, so only old stance feet stay.
      if (e == 0.0) {
        CHECK(after == S);
        CHECK((S & s.landing) != 0);
      } else {
        CHECK(after == (S & s.stance));
      }
      const int row = table_row(s.stance | pinned_bit, cand | pinned_bit, after | pinned_bit);
      CHECK(row == res.outcome.row);
      if (row > 0) {
        if (e == 0.0) CHECK(kLanderStays.count(row) == 1);
        if (e > 0.0) CHECK(kNoLanderStays.count(row) == 1);
      }
      Sample& f = first[static_cast<std::size_t>(row)];
      if (f.trial < 0) {
        f = Sample{row, e, s.stance, cand, after, S, csv(s.q), csv(s.qd), trial};
        std::printf("  %s row %2d (e = %.1f, trial %4d): stance {%s} lands {%s} -> impulse at {%s}, after {%s}\n",
                    M::name, row, e, trial, names<M>(s.stance, pinned_name).c_str(), names<M>(s.landing).c_str(),
                    names<M>(S).c_str(), names<M>(after, pinned_name).c_str());
      }
    }
  }
  return first;
}

/// The CLI command that reproduces each sample (docs/impacts.md).
template <class M>
void print_commands(const std::array<Sample, 13>& first) {
  for (int row = 1; row <= 12; ++row) {
    const Sample& f = first[static_cast<std::size_t>(row)];
    if (f.trial < 0) continue;
    std::printf("row %d: tripodyn impact %s --q %s --qd %s --contacts %s --e %g --json\n", row, M::name, f.q.c_str(),
                f.qd.c_str(), names<M>(f.colliding).c_str(), f.e);
  }
}

}  // namespace

TEST_CASE("Table 3.8: every row occurs on tripod15 (three free feet)", "[table38]") {
  int resolved = 0, none = 0;
  std::printf("Table 3.8 search on tripod15 (first state found per row):\n");
  const auto first = search<tripod15>(400, 38, 0, nullptr, resolved, none);
  std::printf("tripod15: %d impacts resolved, %d without a consistent contact set\n", resolved, none);
  print_commands<tripod15>(first);
  for (int row = 1; row <= 12; ++row) {
    INFO("Table 3.8 row " << row);
    CHECK(first[static_cast<std::size_t>(row)].trial >= 0);
  }
  // Rows needing e = 0 were found with e = 0, those needing e > 0 with e > 0.
  for (int row : kLanderStays) CHECK(first[static_cast<std::size_t>(row)].e == 0.0);
  for (int row : kNoLanderStays) CHECK(first[static_cast<std::size_t>(row)].e > 0.0);
}

TEST_CASE("Table 3.8 on tripod12: foot A pinned, the rows in which A stays", "[table38]") {
  // Foot A is the root of tripod12: it is passed as a pinned leg
  // (a bit past the model's contacts) and is in all three sets. It never
  // leaves, so rows 4, 7, 10 and 12 (the one stance foot, or both, leave)
  // cannot occur; all others can.
  int resolved = 0, none = 0;
  std::printf("Table 3.8 search on tripod12 (foot A pinned):\n");
  const std::uint32_t A = 1u << tripod12::n_contacts;
  const auto first = search<tripod12>(400, 12, A, "foot_A", resolved, none);
  std::printf("tripod12: %d impacts resolved, %d without a consistent contact set\n", resolved, none);
  print_commands<tripod12>(first);
  for (int row : {4, 7, 10, 12}) CHECK(first[static_cast<std::size_t>(row)].trial < 0);
  for (int row : {1, 2, 3, 5, 6, 8, 9, 11}) {
    INFO("Table 3.8 row " << row);
    CHECK(first[static_cast<std::size_t>(row)].trial >= 0);
  }
}

TEST_CASE("stance feet at rest alone take no impulse: a lone landing foot cannot be left out", "[table38]") {
  // The step behind "with e = 0 a landing foot stays": if S holds only feet
  // at rest, -(I + E) J_S qd- = 0, so Lambda = 0 and qd+ = qd-, and the
  // landing feet would go on into the ground.
  Rng r(3838);
  Data<tripod15> data;
  for (int trial = 0; trial < 10; ++trial) {
    Scenario<tripod15> s;
    REQUIRE(make_scenario<tripod15>(0, r, s, {0, 1, 2}));
    for (double e : {0.0, 0.5, 1.0}) {
      REQUIRE(impact_map<tripod15>(data, s.q, s.qd, ContactSet<tripod15>::from_mask(s.stance), e).ok());
      CHECK(VectorXd(data.Lambda).norm() <= 1e-9);
      CHECK((data.qd_plus - s.qd).norm() <= 1e-9);
      CHECK(Eval<tripod15>(s.q).J(2).row(2).dot(data.qd_plus) < 0.0);  // foot C still moving down
    }
  }
}

}  // namespace test_table_3_8_models
