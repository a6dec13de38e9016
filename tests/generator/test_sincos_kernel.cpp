// The vectorised sincos that every generated M::trig uses, included here as
// the very file the models include (generated/tripodyn_sincos.hpp, which the
// generator writes from generator/data/tripodyn_sincos.inc): within 1 ulp of
// std::sin and std::cos everywhere, bit-exact signs of zero, NaN for NaN and
// infinities.

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "process_helpers.hpp"
#include "ulps.hpp"

#include "tripodyn_sincos.hpp"
namespace kernel = tripodyn::models;
// The same kernel with leg3's 3-angle block put together lane by lane, as
// compilers without __builtin_shufflevector build it (the text the generator
// writes into the header; the last test case checks that it does).
#undef TRIPODYN_SINCOS_SHUFFLE
#define TRIPODYN_SINCOS_SHUFFLE 0
namespace kernel_lane_by_lane {
#include "tripodyn_sincos.inc"
}

namespace {

using tripodyn::test::ulps_apart;

struct Comparison {
  std::uint64_t worst = 0;
  double worst_at = 0;
  long differing = 0;  ///< results not bit-identical to the library's
  long count = 0;
};

/// Runs the kernel on `angles` in blocks of N and compares with the library.
template <int N>
Comparison compare(const std::vector<double>& angles) {
  Comparison c;
  double x[N], s[N], co[N];
  for (std::size_t i0 = 0; i0 < angles.size(); i0 += N) {
    for (int i = 0; i < N; ++i) x[i] = angles[(i0 + static_cast<std::size_t>(i)) % angles.size()];
    kernel::tripodyn_sincos<N>(x, s, co);
    for (int i = 0; i < N; ++i) {
      for (const auto& [got, want] : {std::pair{s[i], std::sin(x[i])}, std::pair{co[i], std::cos(x[i])}}) {
        const std::uint64_t u = ulps_apart(got, want);
        if (u > c.worst) {
          c.worst = u;
          c.worst_at = x[i];
        }
        c.differing += u != 0;
        ++c.count;
      }
    }
  }
  return c;
}

}  // namespace

TEST_CASE("sincos kernel: within 1 ulp of the library on a dense grid and at random", "[sincos]") {
  std::vector<double> grid;
  SECTION("dense grid over [-4 pi, 4 pi]") {
    for (double x = -4 * M_PI; x <= 4 * M_PI; x += 1.0 / 65536) grid.push_back(x);
  }
  SECTION("uniform over the fast range [-2^16, 2^16]") {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-65536.0, 65536.0);
    for (int i = 0; i < 1'000'000; ++i) grid.push_back(u(rng));
  }
  SECTION("magnitudes from 1e-310 (subnormal) to 1e4, both signs") {
    for (double e = -310; e <= 4; e += 0.001) {
      grid.push_back(std::pow(10.0, e));
      grid.push_back(-std::pow(10.0, e));
    }
  }
  const Comparison c = compare<12>(grid);
  INFO("worst " << c.worst << " ulp at x = " << c.worst_at);
  CHECK(c.worst <= 1);
  CHECK(c.count == 2 * static_cast<long>(grid.size() + (12 - grid.size() % 12) % 12));
}

TEST_CASE("sincos kernel: is its own code, not a call of the library", "[sincos]") {
  // Were every lane taken by the library fallback, the tests above would
  // prove nothing about the polynomials: some last bits must differ.
  std::vector<double> grid;
  for (double x = -3; x <= 3; x += 1e-4) grid.push_back(x);
  const Comparison c = compare<4>(grid);
  CHECK(c.worst <= 1);
  CHECK(c.differing > 0);
  CHECK(c.differing < c.count / 10);
}

TEST_CASE("sincos kernel: multiples of pi/2 and their neighbours", "[sincos]") {
  // The range reduction's hardest inputs: x close to k pi/2, where x - k pi/2
  // cancels. The doubles nearest to k pi/2 and up to 8 ulps either side.
  std::vector<double> grid;
  for (int k = -45000; k <= 45000; ++k) {
    double x = k * (M_PI / 2);
    for (int step = 0; step < 8; ++step) x = std::nextafter(x, -INFINITY);
    for (int step = 0; step <= 16; ++step, x = std::nextafter(x, INFINITY)) grid.push_back(x);
  }
  const Comparison c = compare<8>(grid);
  INFO("worst " << c.worst << " ulp at x = " << c.worst_at);
  CHECK(c.worst <= 1);
}

TEST_CASE("sincos kernel: the reduction's Fast2Sum gives TwoSum's exact error everywhere in the fast path", "[sincos]") {
  // The kernel forms a - b (a = x - n p1, b = n p2, pi/2's first two parts)
  // and its rounding error with Fast2Sum: three operations instead of
  // TwoSum's six, two fewer on its chain. The file's comment argues that it
  // is exact even where |a| < |b|. Checked here, with the kernel's
  // constants, on the inputs where a is smallest (the doubles nearest to
  // every k pi/2 of the fast path and their neighbours) and at random.
  constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1, kShifter = 0x1.8p52;
  constexpr double kPio2_1 = 0x1.921fb544p+0, kPio2_2 = 0x1.0b4611a6p-34;
  long compared = 0, smaller_a = 0, differing = 0;
  const auto compare_at = [&](double x) {
    const double n = (x * kTwoOverPi + kShifter) - kShifter;
    const double a = x - n * kPio2_1, b = n * kPio2_2;
    const double s1 = a - b, bv = s1 - a;
    const double two_sum = (a - (s1 - bv)) + (-b - bv), fast_two_sum = -b - bv;
    differing += two_sum != fast_two_sum;
    smaller_a += std::fabs(a) < std::fabs(b);
    ++compared;
  };
  for (int k = -41721; k <= 41721; ++k) {  // |k pi/2| <= 2^16
    double x = k * (M_PI / 2);
    for (int step = 0; step < 4; ++step) x = std::nextafter(x, -INFINITY);
    for (int step = 0; step <= 8; ++step, x = std::nextafter(x, INFINITY)) compare_at(x);
  }
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-65536.0, 65536.0);
  for (int i = 0; i < 1'000'000; ++i) compare_at(u(rng));
  INFO(compared << " inputs, " << smaller_a << " with |a| < |b|");
  CHECK(smaller_a > 1000);  // the case the argument is about was reached
  CHECK(differing == 0);
}

TEST_CASE("sincos kernel: large |x| around and beyond the fast range equals the library", "[sincos]") {
  std::vector<double> grid;
  for (double x0 : {65536.0, 65536.5, 1e5, 1e6, 823550.0, 1e9, 1e15, 1e22, 0x1p1000, 1.7976931348623157e308}) {
    double x = x0;
    for (int step = 0; step < 20; ++step, x = std::nextafter(x, INFINITY)) {
      grid.push_back(x);
      grid.push_back(-x);
    }
  }
  const Comparison c = compare<4>(grid);
  INFO("worst " << c.worst << " ulp at x = " << c.worst_at);
  CHECK(c.worst <= 1);
}

TEST_CASE("sincos kernel: signed zeros, NaN and infinities, mixed with ordinary lanes", "[sincos]") {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  double x[8] = {-0.0, 0.0, nan, inf, -inf, 0.5, -2.0, 1e300};
  double s[8], c[8];
  kernel::tripodyn_sincos<8>(x, s, c);
  CHECK(std::bit_cast<std::uint64_t>(s[0]) == std::bit_cast<std::uint64_t>(-0.0));  // sin(-0) = -0
  CHECK(std::bit_cast<std::uint64_t>(s[1]) == std::bit_cast<std::uint64_t>(0.0));
  CHECK(c[0] == 1.0);
  CHECK(c[1] == 1.0);
  for (int i : {2, 3, 4}) {
    CHECK(std::isnan(s[i]));
    CHECK(std::isnan(c[i]));
  }
  CHECK(ulps_apart(s[5], std::sin(0.5)) <= 1);
  CHECK(ulps_apart(c[6], std::cos(-2.0)) <= 1);
  CHECK(s[7] == std::sin(1e300));
  CHECK(c[7] == std::cos(1e300));
}

TEST_CASE("sincos kernel: any block length, lanes independent", "[sincos]") {
  // Lane i's result does not depend on its neighbours (a block of 3, the
  // same angles in a block of 5 shifted by one).
  double x3[3] = {0.3, -1.7, 2.9}, s3[3], c3[3];
  double x5[5] = {1e10, 0.3, -1.7, 2.9, -0.0}, s5[5], c5[5];
  kernel::tripodyn_sincos<3>(x3, s3, c3);
  kernel::tripodyn_sincos<5>(x5, s5, c5);
  for (int i = 0; i < 3; ++i) {
    CHECK(std::bit_cast<std::uint64_t>(s3[i]) == std::bit_cast<std::uint64_t>(s5[i + 1]));
    CHECK(std::bit_cast<std::uint64_t>(c3[i]) == std::bit_cast<std::uint64_t>(c5[i + 1]));
    CHECK(ulps_apart(s3[i], std::sin(x3[i])) <= 1);
    CHECK(ulps_apart(c3[i], std::cos(x3[i])) <= 1);
  }
}

#if defined(__GNUC__) && defined(__x86_64__)
namespace {

/// Angles that exercise every branch of the kernel: a grid, random angles
/// in the fast range, neighbours of k pi/2, and the library-fallback lanes.
std::vector<double> angles_for_paths() {
  std::vector<double> a;
  for (double x = -4 * M_PI; x <= 4 * M_PI; x += 1.0 / 4096) a.push_back(x);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-65536.0, 65536.0);
  for (int i = 0; i < 100'000; ++i) a.push_back(u(rng));
  for (int k = -2000; k <= 2000; ++k) {
    const double x = k * (M_PI / 2);
    a.insert(a.end(), {std::nextafter(x, -INFINITY), x, std::nextafter(x, INFINITY)});
  }
  a.insert(a.end(), {-0.0, 0.0, std::numeric_limits<double>::quiet_NaN(), INFINITY, -INFINITY, 1e300, -1e22, 65536.5});
  return a;
}

/// Whether `kernel` gives the baseline's bits on every angle, in blocks of N.
template <int N, class Kernel>
bool same_bits_as_baseline(const std::vector<double>& angles, Kernel kernel) {
  double x[N], s[N], c[N], s0[N], c0[N];
  for (std::size_t i0 = 0; i0 < angles.size(); i0 += N) {
    for (int i = 0; i < N; ++i) x[i] = angles[(i0 + static_cast<std::size_t>(i)) % angles.size()];
    kernel(x, s, c);
    kernel::tripodyn_sincos<N>(x, s0, c0);
    for (int i = 0; i < N; ++i)
      if (std::bit_cast<std::uint64_t>(s[i]) != std::bit_cast<std::uint64_t>(s0[i]) ||
          std::bit_cast<std::uint64_t>(c[i]) != std::bit_cast<std::uint64_t>(c0[i]))
        return false;
  }
  return true;
}

template <int N>
void check_paths(const std::vector<double>& angles) {
  CHECK(same_bits_as_baseline<N>(angles, kernel::tripodyn_sincos_widest<N>));
  if (__builtin_cpu_supports("avx2")) {
    CHECK(same_bits_as_baseline<N>(angles, kernel::tripodyn_sincos_avx2<N>));
    CHECK(same_bits_as_baseline<N>(angles, kernel_lane_by_lane::tripodyn_sincos_avx2<N>));
  }
  if (__builtin_cpu_supports("avx512f")) {
    CHECK(same_bits_as_baseline<N>(angles, kernel::tripodyn_sincos_avx512<N>));
    CHECK(same_bits_as_baseline<N>(angles, kernel_lane_by_lane::tripodyn_sincos_avx512<N>));
  }
}

}  // namespace

TEST_CASE("sincos kernel: the AVX2 and AVX-512 paths give the baseline's bits", "[sincos]") {
  // M::trig calls tripodyn_sincos_widest; the accuracy tests above check the
  // baseline, so every wider path must reproduce it bit for bit.
  const int expected_width = __builtin_cpu_supports("avx512f") ? 2 : __builtin_cpu_supports("avx2") ? 1 : 0;
  CHECK(kernel::tripodyn_sincos_width() == expected_width);
  if (expected_width == 0) WARN("this CPU has neither AVX2 nor AVX-512: only the baseline path was run");
  const std::vector<double> angles = angles_for_paths();
  // Every way the wide paths split N angles into vectors: a scalar (1), one
  // full vector (2, 4, 8), one padded vector (3: leg3, semisimple), full
  // vectors with the last one overlapping the one before (5, 6, 12:
  // tripod15 and tripod12; 15), several full ones (16).
  check_paths<1>(angles);  // pendulum2
  check_paths<2>(angles);
  check_paths<3>(angles);
  check_paths<4>(angles);
  check_paths<5>(angles);
  check_paths<6>(angles);
  check_paths<8>(angles);
  check_paths<12>(angles);
  check_paths<15>(angles);
  check_paths<16>(angles);
}

TEST_CASE("sincos kernel: a lane that needs the library, in every position of a split block", "[sincos]") {
  // The wide paths hand the whole block to the baseline when one lane is
  // outside the fast path; in an overlapping split (12 angles: lanes 0-7
  // and 4-11) that lane may sit in either vector or in both.
  for (int bad = 0; bad < 12; ++bad) {
    double x[12], s[12], c[12];
    for (int i = 0; i < 12; ++i) x[i] = 0.3 * i - 1.7;
    x[bad] = 1e300;
    kernel::tripodyn_sincos_widest<12>(x, s, c);
    INFO("library lane " << bad);
    CHECK(s[bad] == std::sin(1e300));
    CHECK(c[bad] == std::cos(1e300));
    for (int i = 0; i < 12; ++i) {
      CHECK(ulps_apart(s[i], std::sin(x[i])) <= 1);
      CHECK(ulps_apart(c[i], std::cos(x[i])) <= 1);
    }
  }
}
#endif

// Run from the repository root (ctest does).
TEST_CASE("sincos kernel: the models' header holds the kernel's text verbatim", "[sincos]") {
  const std::string header = tripodyn::test::slurp("generated/tripodyn_sincos.hpp");
  const std::string kernel_text = tripodyn::test::slurp("generator/data/tripodyn_sincos.inc");
  REQUIRE(kernel_text.size() > 1000);
  CHECK(header.find(kernel_text) != std::string::npos);
}
