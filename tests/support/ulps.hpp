#pragma once
// Distance of two doubles in units in the last place, for the tests that
// bound an error in ulps (the sincos kernel, the generated trig).

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace tripodyn::test {

/// The number of doubles between a and b (their bit patterns ordered as
/// integers, so across zero too: the two zeros are 1 apart), 0 for two NaNs,
/// the maximum for a NaN and a number.
inline std::uint64_t ulps_apart(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return 0;
  if (std::isnan(a) || std::isnan(b)) return std::numeric_limits<std::uint64_t>::max();
  auto ordered = [](double x) {
    const auto bits = std::bit_cast<std::int64_t>(x);
    return bits < 0 ? std::numeric_limits<std::int64_t>::min() - bits : bits;
  };
  const std::int64_t d = ordered(a) - ordered(b);
  return static_cast<std::uint64_t>(d < 0 ? -d : d);
}

}  // namespace tripodyn::test
