// The factorisation's helpers that every emitted mass_matrix_factorize and
// mass_matrix_solve call, included as the very file the models include
// (generated/tripodyn_factorization_support.hpp, which the generator writes
// from generator/data/tripodyn_factorization_support.inc), against the
// pivot test written out here from its definition (docs/generated-code.md):
// d_k <= tolerance H_kk, H_kk <= 0, d_k not finite, or H_kk <= tolerance
// reference[k] is singular. The same text compiled lane by lane (the struct
// that compilers without GCC's vector extensions get) must agree lane for
// lane, bit for bit.

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <tuple>
#include <type_traits>
#include <vector>

#include <catch2/catch.hpp>

#include "process_helpers.hpp"

#include "tripodyn_factorization_support.hpp"
namespace vectors = tripodyn::models;
#undef TRIPODYN_LTDL_VECTORS
#define TRIPODYN_LTDL_VECTORS 0
namespace lane_by_lane {
#include "tripodyn_factorization_support.inc"
}

namespace {

constexpr double kTolerance = 1e-10;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// The pivot test of one coordinate, from its definition.
bool singular_by_definition(double dk, double hkk, const double* ref) {
  const bool finite = !std::isnan(dk) && !std::isinf(dk);
  const bool regular = finite && dk > kTolerance * hkk && hkk > 0.0 && (!ref || hkk > kTolerance * *ref);
  return !regular;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// A pivot that passes, one that fails by each rule, and non-finite ones.
std::vector<std::pair<double, double>> pivots(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> h(1e-3, 1e3), ratio(1e-6, 1.0);
  std::vector<std::pair<double, double>> cases;
  for (int i = 0; i < 200; ++i) {
    const double hkk = h(rng);
    cases.push_back({ratio(rng) * hkk, hkk});
  }
  for (const auto& [dk, hkk] : std::vector<std::pair<double, double>>{
           {1e-11, 1.0}, {1e-10, 1.0}, {2e-10, 1.0}, {0.0, 1.0}, {-1.0, 2.0}, {1.0, 0.0}, {1.0, -1.0},
           {kNan, 1.0}, {kInf, 1.0}, {-kInf, 1.0}, {1.0, kNan}, {1.0, kInf}})
    cases.push_back({dk, hkk});
  return cases;
}

struct Factor {
  double min_pivot_ratio = 0.0, pivot = 0.0;
};

}  // namespace

TEST_CASE("factorisation support: the scalar pivot test is its definition, with its ratios", "[factorization]") {
  std::mt19937_64 rng(7);
  const double ref[1] = {3.0};
  for (const double* reference : {static_cast<const double*>(nullptr), ref}) {
    for (const auto& [dk, hkk] : pivots(rng)) {
      INFO("d_k " << dk << ", H_kk " << hkk << (reference ? ", reference 3" : ""));
      vectors::tripodyn_pivot_test p{kTolerance, reference};
      double inv = 0.0;
      const bool passes = vectors::tripodyn_pivot_passes(p, 0, dk, hkk, inv);
      CHECK(passes == !singular_by_definition(dk, hkk, reference));
      Factor f;
      if (passes) {
        CHECK(inv == 1.0 / dk);
        CHECK(vectors::tripodyn_regular(p, f) == -1);
        const double min_ratio = std::min(1.0, reference && hkk / 3.0 < 1.0 ? hkk / 3.0 : 1.0);
        CHECK(f.min_pivot_ratio == std::min(1.0 / std::max(1.0, hkk * (1.0 / dk)), min_ratio));
        CHECK(f.pivot == 0.0);
      } else {
        CHECK(vectors::tripodyn_singular(p, 0, dk, hkk, f) == 0);
        CHECK(same_bits(f.pivot, dk));
        CHECK(!(f.min_pivot_ratio > 1.0));
      }
    }
  }
}

template <int W>
void compare_lanes() {
  std::mt19937_64 rng(W);
  const auto cases = pivots(rng);
  std::uniform_int_distribution<std::size_t> pick(0, cases.size() - 1);
  using V = vectors::tripodyn_ltdl_vector<W>;
  using S = lane_by_lane::tripodyn_ltdl_vector<W>;
  static_assert(!std::is_class_v<V> && std::is_class_v<S>, "a vector of GCC's extensions, and the struct");
  for (int trial = 0; trial < 2000; ++trial) {
    vectors::tripodyn_lane_pivots_of<V> pv;
    lane_by_lane::tripodyn_lane_pivots_of<S> ps;
    bool singular_expected = false;
    double largest_expected[W];
    for (int r = 0; r < W; ++r) largest_expected[r] = 1.0;
    for (int step = 0; step < 3; ++step) {  // three pivots of each lane, as in a branch of three coordinates
      double dk[W], hkk[W];
      for (int r = 0; r < W; ++r) std::tie(dk[r], hkk[r]) = cases[trial < 1000 ? (trial * 3 + step + r) % 200 : pick(rng)];
      V dv, hv, inv_v;
      S ds, hs, inv_s;
      vectors::tripodyn_ltdl_load(dv, dk);
      vectors::tripodyn_ltdl_load(hv, hkk);
      lane_by_lane::tripodyn_ltdl_load(ds, dk);
      lane_by_lane::tripodyn_ltdl_load(hs, hkk);
      vectors::tripodyn_lane_pivot(pv, kTolerance, dv, hv, inv_v);
      lane_by_lane::tripodyn_lane_pivot(ps, kTolerance, ds, hs, inv_s);
      double out_v[W], out_s[W];
      vectors::tripodyn_ltdl_store(out_v, inv_v);
      lane_by_lane::tripodyn_ltdl_store(out_s, inv_s);
      for (int r = 0; r < W; ++r) {
        CHECK(same_bits(out_v[r], 1.0 / dk[r]));
        CHECK(same_bits(out_s[r], 1.0 / dk[r]));
        singular_expected = singular_expected || singular_by_definition(dk[r], hkk[r], nullptr);
        if (hkk[r] * (1.0 / dk[r]) > largest_expected[r]) largest_expected[r] = hkk[r] * (1.0 / dk[r]);
      }
    }
    REQUIRE(vectors::tripodyn_lane_any(pv.singular) == singular_expected);
    REQUIRE(lane_by_lane::tripodyn_lane_any(ps.singular) == singular_expected);
    for (int r = 0; r < W; ++r) {
      CHECK(same_bits(pv.max_inverse_ratio[r], largest_expected[r]));
      CHECK(same_bits(ps.max_inverse_ratio[r], largest_expected[r]));
    }
    vectors::tripodyn_pivot_test p_v{kTolerance, nullptr};
    lane_by_lane::tripodyn_pivot_test p_s{kTolerance, nullptr};
    vectors::tripodyn_lane_ratios(p_v, pv);
    lane_by_lane::tripodyn_lane_ratios(p_s, ps);
    CHECK(same_bits(p_v.max_inverse_ratio, p_s.max_inverse_ratio));
  }
}

TEST_CASE("factorisation support: the lanes' pivot test, as vectors and lane by lane, 2 and 4 wide", "[factorization]") {
  compare_lanes<2>();
  compare_lanes<4>();
}

TEST_CASE("factorisation support: the reference test on the lanes is the scalar one on each branch", "[factorization]") {
  const double reference[6] = {1.0, 2.0, 4.0, 8.0, 0.0, 16.0};
  const double hkk[4] = {0.5, 1e-11, 3.0, 2e-9};
  const int coordinate[4] = {0, 1, 2, 5};
  vectors::tripodyn_ltdl_vector<4> h;
  vectors::tripodyn_ltdl_load(h, hkk);
  vectors::tripodyn_pivot_test lanes{kTolerance, reference};
  bool singular = false;
  vectors::tripodyn_lane_reference(lanes, singular, h, coordinate);
  // lane 1: 1e-11 <= 1e-10 * 2
  CHECK(singular);
  // the smallest H_kk / reference[k]: 1e-11 / 2
  CHECK(lanes.min_ratio == 1e-11 / 2.0);
  vectors::tripodyn_pivot_test scalar{kTolerance, reference};
  bool scalar_singular = false;
  for (int r = 0; r < 4; ++r) {
    double inv = 0.0;
    // a pivot d_k = H_kk passes every test but the reference one
    scalar_singular = !vectors::tripodyn_pivot_passes(scalar, coordinate[r], hkk[r], hkk[r], inv) || scalar_singular;
  }
  CHECK(scalar_singular == singular);
  CHECK(scalar.min_ratio == lanes.min_ratio);
  // a zero reference is no reference for the ratio, but still one for the test
  const double zero_reference[1] = {0.0};
  vectors::tripodyn_pivot_test q{kTolerance, zero_reference};
  double inv = 0.0;
  CHECK(vectors::tripodyn_pivot_passes(q, 0, 1.0, 1.0, inv));
  CHECK(q.min_ratio == 1.0);
}

// Run from the repository root (ctest does).
TEST_CASE("factorisation support: the models' header holds the text verbatim, and no model's source repeats it",
          "[factorization]") {
  const std::string header = tripodyn::test::slurp("generated/tripodyn_factorization_support.hpp");
  const std::string text = tripodyn::test::slurp("generator/data/tripodyn_factorization_support.inc");
  REQUIRE(text.size() > 1000);
  CHECK(header.find(text) != std::string::npos);
  for (const char* model : {"leg3", "pendulum2", "semisimple", "tripod12", "tripod15"}) {
    INFO(model);
    const std::string source = tripodyn::test::slurp(std::string("generated/") + model + ".cpp");
    CHECK(source.find("#include \"tripodyn_factorization_support.hpp\"") != std::string::npos);
    CHECK(source.find("struct tripodyn_pivot_test") == std::string::npos);
  }
}
