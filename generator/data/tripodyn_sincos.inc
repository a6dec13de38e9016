// sin and cos of N angles at once, each within 1 ulp of std::sin / std::cos:
// s[i], c[i] = sin(x[i]), cos(x[i]) for i < N (the three arrays do not overlap).
//
// Written so that g++ -O3 vectorises the lane loop with plain SSE2 (no
// branches, no calls, integer work done on the doubles' bit patterns), and
// free of any library: the generated code includes it verbatim, and the
// tests include this very file. Needs <bit>, <cmath> and <cstdint>.
//
// Per angle x (fdlibm's method, without its branches):
//   1. n = nearest integer to x 2/pi (the 1.5 2^52 shifter: its low bits
//      are n mod 4, the quadrant).
//   2. r = x - n pi/2 as a double-double rh + rl, Cody-Waite with pi/2 in
//      three parts: 33 bits (n p1 exact, x - n p1 exact by Sterbenz), 33
//      bits (n p2 exact, the subtraction by TwoSum), 53 bits. For |n| <=
//      2^16 the error of rh + rl is below 2^-104, i.e. below 2^-11 ulp of
//      r whenever |r| >= 2^-40.
//   3. sin(r), cos(r) by fdlibm's minimax polynomials on [-pi/4, pi/4]
//      (k_sin.c, k_cos.c: below 1 ulp, with the tail rl folded in).
//   4. the quadrant swaps sin and cos and flips signs, by bit masks.
// Lanes outside the fast path, |x| > 2^16 (and NaN, inf) or a cancellation
// |r| < 2^-40 next to a non-zero multiple of pi/2, are recomputed with
// std::sin / std::cos afterwards: rare, and exact to the library.

// Contracting a * b + c into one fused multiply-add would round differently
// from the polynomials tested (and differently on every ISA that has FMA):
// the kernel is compiled without contraction wherever it is compiled.
#if defined(__GNUC__) && !defined(__clang__)
#define TRIPODYN_SINCOS_EXACT __attribute__((optimize("fp-contract=off")))
#else
#define TRIPODYN_SINCOS_EXACT
#endif

template <int N>
TRIPODYN_SINCOS_EXACT inline void tripodyn_sincos(const double* __restrict x, double* __restrict s,
                                                  double* __restrict c) {
#if defined(__clang__)
#pragma clang fp contract(off)
#endif
  constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
  constexpr double kShifter = 0x1.8p52;         // x + kShifter - kShifter rounds x to an integer
  constexpr double kPio2_1 = 0x1.921fb544p+0;  // pi/2: first 33 bits
  constexpr double kPio2_2 = 0x1.0b4611a6p-34;  // next 33 bits
  constexpr double kPio2_2t = 0x1.3198a2e037073p-69;  // pi/2 - kPio2_1 - kPio2_2
  constexpr double kFastLimit = 0x1p16;         // |x| of the fast path
  constexpr double kTinyRemainder = 0x1p-40;    // below it (and n != 0) the reduction may lose bits
  constexpr std::uint64_t kMagnitude = ~(std::uint64_t{1} << 63);  // clears the sign bit
  // fdlibm k_sin.c: sin(r) = r + r^3 (S1 + r^2 S2 + ... + r^10 S6)
  constexpr double kS1 = -0x1.5555555555549p-3, kS2 = 0x1.111111110f8a6p-7, kS3 = -0x1.a01a019c161d5p-13,
                   kS4 = 0x1.71de357b1fe7dp-19, kS5 = -0x1.ae5e68a2b9cebp-26, kS6 = 0x1.5d93a5acfd57cp-33;
  // fdlibm k_cos.c: cos(r) = 1 - r^2/2 + r^4 (C1 + r^2 C2 + ... + r^10 C6)
  constexpr double kC1 = 0x1.555555555554cp-5, kC2 = -0x1.6c16c16c15177p-10, kC3 = 0x1.a01a019cb159p-16,
                   kC4 = -0x1.27e4f809c52adp-22, kC5 = 0x1.1ee9ebdb4b1c4p-29, kC6 = -0x1.8fae9be8838d4p-37;

  std::uint64_t use_library[N];  // 1: recompute with the library
  for (int i = 0; i < N; ++i) {
    const double xi = x[i];
    const double shifted = xi * kTwoOverPi + kShifter;
    const double n = shifted - kShifter;
    const std::uint64_t quadrant = std::bit_cast<std::uint64_t>(shifted);  // low two bits: n mod 4
    // r = x - n pi/2 = rh + rl
    const double a = xi - n * kPio2_1;
    const double b = n * kPio2_2;
    const double s1 = a - b;  // TwoSum(a, -b) = s1 + e1 exactly
    const double bv = s1 - a;
    const double e1 = (a - (s1 - bv)) + (-b - bv);
    const double tail = -(n * kPio2_2t - e1);  // written so that x = -0 gives rh = -0
    const double rh = s1 + tail;
    const double rl = tail - (rh - s1);
    // fdlibm's kernels on [-pi/4, pi/4]
    const double z = rh * rh, w = z * z, v = z * rh;
    const double ps = kS2 + z * (kS3 + z * kS4) + z * w * (kS5 + z * kS6);
    const double sin_r = rh - ((z * (0.5 * rl - v * ps) - rl) - v * kS1);
    const double pc = z * (kC1 + z * (kC2 + z * kC3)) + w * w * (kC4 + z * (kC5 + z * kC6));
    const double half_z = 0.5 * z, one_minus = 1.0 - half_z;
    const double cos_r = one_minus + (((1.0 - one_minus) - half_z) + (z * pc - rh * rl));
    // quadrant: odd swaps sin and cos; sin changes sign in quadrants 2, 3, cos in 1, 2
    const std::uint64_t swap = std::uint64_t{0} - (quadrant & 1);
    const std::uint64_t sin_bits = std::bit_cast<std::uint64_t>(sin_r), cos_bits = std::bit_cast<std::uint64_t>(cos_r);
    const std::uint64_t sin_sign = (quadrant & 2) << 62, cos_sign = ((quadrant + 1) & 2) << 62;
    s[i] = std::bit_cast<double>(((sin_bits & ~swap) | (cos_bits & swap)) ^ sin_sign);
    c[i] = std::bit_cast<double>(((cos_bits & ~swap) | (sin_bits & swap)) ^ cos_sign);
    // Comparisons of magnitudes as unsigned integers (the bit patterns of
    // non-negative doubles order like the doubles, NaN above inf): the top bit
    // of a - b is 1 exactly when a < b. A compare or a branch here would stop
    // g++'s vectoriser.
    const std::uint64_t x_bits = std::bit_cast<std::uint64_t>(xi) & kMagnitude;
    const std::uint64_t r_bits = std::bit_cast<std::uint64_t>(rh) & kMagnitude;
    const std::uint64_t n_bits = std::bit_cast<std::uint64_t>(n) & kMagnitude;
    const std::uint64_t outside = (std::bit_cast<std::uint64_t>(kFastLimit) - x_bits) >> 63;
    const std::uint64_t cancelled = ((r_bits - std::bit_cast<std::uint64_t>(kTinyRemainder)) >> 63) & ((0 - n_bits) >> 63);
    use_library[i] = outside | cancelled;
  }
  std::uint64_t any = 0;  // one branch for the usual case of none
  for (int i = 0; i < N; ++i) any |= use_library[i];
  if (!any) return;
  for (int i = 0; i < N; ++i) {
    if (use_library[i]) {
      s[i] = std::sin(x[i]);
      c[i] = std::cos(x[i]);
    }
  }
}

// The same kernel compiled for wider vectors, chosen once per process by
// what the CPU supports: AVX2 (4 lanes a register) and AVX-512 (8), beside
// the baseline SSE2 (2). The results are bit-identical on every path: each
// lane does the same IEEE operations in the same order (nothing is
// contracted into FMA, see TRIPODYN_SINCOS_EXACT), only more at a time.
// The project builds without -march, so without this the kernel would stay
// at SSE2's width.
// Define TRIPODYN_SINCOS_NO_AVX512 to leave the AVX-512 path out (some Intel
// parts lower their clock after 512-bit instructions).
#if defined(__GNUC__) && defined(__x86_64__)
template <int N>
TRIPODYN_SINCOS_EXACT __attribute__((target("avx2"))) void tripodyn_sincos_avx2(const double* __restrict x,
                                                                                double* __restrict s,
                                                                                double* __restrict c) {
  tripodyn_sincos<N>(x, s, c);
}

#if !defined(TRIPODYN_SINCOS_NO_AVX512)
template <int N>
TRIPODYN_SINCOS_EXACT __attribute__((target("avx512f"))) void tripodyn_sincos_avx512(const double* __restrict x,
                                                                                    double* __restrict s,
                                                                                    double* __restrict c) {
  tripodyn_sincos<N>(x, s, c);
}
#endif

/// 2: AVX-512, 1: AVX2, 0: SSE2 only (the CPU's and the OS's support, asked once).
inline int tripodyn_sincos_width() {
  static const int width = [] {
    __builtin_cpu_init();
#if !defined(TRIPODYN_SINCOS_NO_AVX512)
    if (__builtin_cpu_supports("avx512f")) return 2;
#endif
    return __builtin_cpu_supports("avx2") ? 1 : 0;
  }();
  return width;
}
#endif

/// tripodyn_sincos on the widest vectors this CPU has.
template <int N>
inline void tripodyn_sincos_widest(const double* __restrict x, double* __restrict s, double* __restrict c) {
#if defined(__GNUC__) && defined(__x86_64__)
  switch (tripodyn_sincos_width()) {
#if !defined(TRIPODYN_SINCOS_NO_AVX512)
    case 2: tripodyn_sincos_avx512<N>(x, s, c); return;
#endif
    case 1: tripodyn_sincos_avx2<N>(x, s, c); return;
    default: break;
  }
#endif
  tripodyn_sincos<N>(x, s, c);
}
