// sin and cos of N angles at once, each within 1 ulp of std::sin / std::cos:
// s[i], c[i] = sin(x[i]), cos(x[i]) for i < N (the three arrays do not overlap).
//
// Written so that g++ -O3 vectorises the lane loop with plain SSE2 (no
// branches, no calls, integer work done on the doubles' bit patterns), and
// free of any library: the generator writes it verbatim into the header
// tripodyn_sincos.hpp of each folder it generates models into, which the
// models' sources include, and the tests include that very file. Needs
// <bit>, <cmath> and <cstdint>.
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
// g++ also schedules it before register allocation (off by default on
// x86-64), which interleaves the independent vectors' chains of dependent
// operations instead of running them one after the other: on AVX2 (Zen 3),
// 12 angles 50 -> 35 - 40 ns, 15 angles 63 -> 44 - 50; the same operations,
// so the same bits.
#if defined(__GNUC__) && !defined(__clang__)
#define TRIPODYN_SINCOS_EXACT __attribute__((optimize("fp-contract=off", "schedule-insns", "sched-pressure")))
#else
#define TRIPODYN_SINCOS_EXACT
#endif

/// One angle per lane: V is double (one lane) or a GCC vector of doubles, U
/// the unsigned 64-bit integers of the same lanes. use_library is all ones
/// in the lanes that the library must recompute, zero elsewhere.
template <class V, class U>
[[gnu::always_inline]] TRIPODYN_SINCOS_EXACT inline void tripodyn_sincos_lanes(const V& xi, V& s, V& c, U& use_library) {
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
  constexpr std::uint64_t kZero = 0, kOne = 1, kTwo = 2;
  // fdlibm k_sin.c: sin(r) = r + r^3 (S1 + r^2 S2 + ... + r^10 S6)
  constexpr double kS1 = -0x1.5555555555549p-3, kS2 = 0x1.111111110f8a6p-7, kS3 = -0x1.a01a019c161d5p-13,
                   kS4 = 0x1.71de357b1fe7dp-19, kS5 = -0x1.ae5e68a2b9cebp-26, kS6 = 0x1.5d93a5acfd57cp-33;
  // fdlibm k_cos.c: cos(r) = 1 - r^2/2 + r^4 (C1 + r^2 C2 + ... + r^10 C6)
  constexpr double kC1 = 0x1.555555555554cp-5, kC2 = -0x1.6c16c16c15177p-10, kC3 = 0x1.a01a019cb159p-16,
                   kC4 = -0x1.27e4f809c52adp-22, kC5 = 0x1.1ee9ebdb4b1c4p-29, kC6 = -0x1.8fae9be8838d4p-37;

  const V shifted = xi * kTwoOverPi + kShifter;
  const V n = shifted - kShifter;
  const U quadrant = __builtin_bit_cast(U, shifted);  // low two bits: n mod 4
  // r = x - n pi/2 = rh + rl
  const V a = xi - n * kPio2_1;
  const V b = n * kPio2_2;
  // s1 + e1 = a - b exactly, by Fast2Sum: exact when |a| >= |b|, and
  // otherwise (|a| < |b| <= 2^-17, so n != 0 and |x| > pi/4) a - b is
  // itself exact (a is a multiple of 2^-53, b of 2^-66, their difference
  // below 2^-16: 51 bits at most), so e1 = 0. Either way e1 is the exact
  // error, what TwoSum's six operations gave: the same bits, two dependent
  // operations shorter.
  const V s1 = a - b;
  const V bv = s1 - a;
  const V e1 = -b - bv;
  // rh = s1 - c, c = n pi/2's third part (x = -0: -0 - 0 = -0), its error
  // by Fast2Sum again (|s1| >= |c| unless |r| < 2^-52, which the library
  // recomputes, see `cancelled`), and e1 added to the tail, not first to s1:
  // rh waits for s1 alone, three dependent operations sooner than
  // s1 + (e1 - c) (llvm-mca, Zen 3: leg3's trig 92 -> 80 cycles). rh + rl is
  // r to the same 2^-104; rh may differ from that sum's rounding by an ulp,
  // which the tail carries, so the results can differ in the last bit.
  const V c3 = n * kPio2_2t;
  const V rh = s1 - c3;
  const V rl = ((s1 - rh) - c3) + e1;
  // fdlibm's kernels on [-pi/4, pi/4]
  const V z = rh * rh, w = z * z, v = z * rh;
  const V ps = kS2 + z * (kS3 + z * kS4) + z * w * (kS5 + z * kS6);
  const V sin_r = rh - ((z * (0.5 * rl - v * ps) - rl) - v * kS1);
  const V pc = z * (kC1 + z * (kC2 + z * kC3)) + w * w * (kC4 + z * (kC5 + z * kC6));
  const V half_z = 0.5 * z, one_minus = 1.0 - half_z;
  const V cos_r = one_minus + (((1.0 - one_minus) - half_z) + (z * pc - rh * rl));
  // quadrant: odd swaps sin and cos; sin changes sign in quadrants 2, 3, cos in 1, 2
  const U swap = kZero - (quadrant & kOne);
  const U sin_bits = __builtin_bit_cast(U, sin_r), cos_bits = __builtin_bit_cast(U, cos_r);
  const U sin_sign = (quadrant & kTwo) << 62, cos_sign = ((quadrant + kOne) & kTwo) << 62;
  s = __builtin_bit_cast(V, ((sin_bits & ~swap) | (cos_bits & swap)) ^ sin_sign);
  c = __builtin_bit_cast(V, ((cos_bits & ~swap) | (sin_bits & swap)) ^ cos_sign);
  // Comparisons of magnitudes as unsigned integers (the bit patterns of
  // non-negative doubles order like the doubles, NaN above inf): the top bit
  // of a - b is 1 exactly when a < b. A compare or a branch here would stop
  // g++'s vectoriser in the lane loop below.
  const U x_bits = __builtin_bit_cast(U, xi) & kMagnitude;
  const U r_bits = __builtin_bit_cast(U, rh) & kMagnitude;
  const U n_bits = __builtin_bit_cast(U, n) & kMagnitude;
  const U outside = (std::bit_cast<std::uint64_t>(kFastLimit) - x_bits) >> 63;
  const U cancelled = ((r_bits - std::bit_cast<std::uint64_t>(kTinyRemainder)) >> 63) & ((kZero - n_bits) >> 63);
  use_library = kZero - (outside | cancelled);
}

/// The baseline: the lanes one by one, in a loop that g++ -O3 vectorises
/// with plain SSE2; the lanes outside the fast path recomputed by the
/// library. The reference every wider path reproduces bit for bit.
template <int N>
TRIPODYN_SINCOS_EXACT inline void tripodyn_sincos(const double* __restrict x, double* __restrict s,
                                                  double* __restrict c) {
  std::uint64_t use_library[N];  // all ones: recompute with the library
  for (int i = 0; i < N; ++i) tripodyn_sincos_lanes(x[i], s[i], c[i], use_library[i]);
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

// The same lanes on wider vectors, chosen once per process by what the CPU
// supports: AVX2 (4 lanes a register) and AVX-512 (8), beside the baseline
// SSE2 (2). The results are bit-identical on every path: each lane does the
// same IEEE operations in the same order (nothing is contracted into FMA,
// see TRIPODYN_SINCOS_EXACT), only more at a time. The project builds
// without -march, so without this the kernel would stay at SSE2's width.
// Define TRIPODYN_SINCOS_NO_AVX512 to leave the AVX-512 path out (some Intel
// parts lower their clock after 512-bit instructions).
#if defined(__GNUC__) && defined(__x86_64__)
typedef double tripodyn_sincos_d2 __attribute__((vector_size(16)));
typedef double tripodyn_sincos_d4 __attribute__((vector_size(32)));
typedef double tripodyn_sincos_d8 __attribute__((vector_size(64)));
typedef std::uint64_t tripodyn_sincos_u2 __attribute__((vector_size(16)));
typedef std::uint64_t tripodyn_sincos_u4 __attribute__((vector_size(32)));
typedef std::uint64_t tripodyn_sincos_u8 __attribute__((vector_size(64)));
template <int W>
struct tripodyn_sincos_vector;
template <>
struct tripodyn_sincos_vector<2> {
  using V = tripodyn_sincos_d2;
  using U = tripodyn_sincos_u2;
};
template <>
struct tripodyn_sincos_vector<4> {
  using V = tripodyn_sincos_d4;
  using U = tripodyn_sincos_u4;
};
template <>
struct tripodyn_sincos_vector<8> {
  using V = tripodyn_sincos_d8;
  using U = tripodyn_sincos_u8;
};

// Whether a partial block can be put together with __builtin_shufflevector
// (define it 0 to leave that out).
#if !defined(TRIPODYN_SINCOS_SHUFFLE) && defined(__has_builtin)
#if __has_builtin(__builtin_shufflevector)  // g++ 12 and later, clang
#define TRIPODYN_SINCOS_SHUFFLE 1
#endif
#endif
#if !defined(TRIPODYN_SINCOS_SHUFFLE)
#define TRIPODYN_SINCOS_SHUFFLE 0
#endif

/// Lanes [I0, I0 + W) of the N angles (zeros pad the lanes at N and above)
/// in one vector; nonzero if one of them needs the library. A partial block
/// is put together in the register, not copied into a padded array on the
/// stack: its vector load would wait for the copy's scalar stores (leg3's 3
/// angles on AVX-512: 28 ns that way, against 20 on an SSE2 pair plus a
/// scalar lane and 14 on one vector of 4 read lane by lane). The one
/// partial block there is, 3 angles in 4 lanes, is read and written as a
/// pair and a lane (llvm-mca, Zen 3: leg3's trig 99 -> 92 cycles; lane by
/// lane, with the same bits, where the compiler has no __builtin_shufflevector).
template <int N, int I0, int W>
[[gnu::always_inline]] TRIPODYN_SINCOS_EXACT inline std::uint64_t tripodyn_sincos_block(const double* __restrict x,
                                                                                      double* __restrict s,
                                                                                      double* __restrict c) {
  using V = typename tripodyn_sincos_vector<W>::V;
  using U = typename tripodyn_sincos_vector<W>::U;
  constexpr int lanes = N - I0 < W ? N - I0 : W;
  V xv{}, sv, cv;
  U use_library;
  if constexpr (lanes == W) {
    __builtin_memcpy(&xv, x + I0, sizeof xv);
#if TRIPODYN_SINCOS_SHUFFLE
  } else if constexpr (W == 4 && lanes == 3) {
    // a pair and a lane, loaded side by side (lane by lane, g++ chained
    // the second load on the first)
    tripodyn_sincos_d2 pair, last = {x[I0 + 2], 0.0};
    __builtin_memcpy(&pair, x + I0, sizeof pair);
    xv = __builtin_shufflevector(pair, last, 0, 1, 2, 3);
#endif
  } else {
    for (int j = 0; j < lanes; ++j) xv[j] = x[I0 + j];
  }
  tripodyn_sincos_lanes(xv, sv, cv, use_library);
  if constexpr (lanes == W) {
    __builtin_memcpy(s + I0, &sv, sizeof sv);
    __builtin_memcpy(c + I0, &cv, sizeof cv);
#if TRIPODYN_SINCOS_SHUFFLE
  } else if constexpr (W == 4 && lanes == 3) {
    // a pair and a lane, stored from the registers (lane by lane, g++
    // went through the stack and the integer registers)
    const tripodyn_sincos_d2 s_pair = __builtin_shufflevector(sv, sv, 0, 1), c_pair = __builtin_shufflevector(cv, cv, 0, 1);
    __builtin_memcpy(s + I0, &s_pair, sizeof s_pair);
    __builtin_memcpy(c + I0, &c_pair, sizeof c_pair);
    s[I0 + 2] = sv[2];
    c[I0 + 2] = cv[2];
#endif
  } else {
    for (int j = 0; j < lanes; ++j) {
      s[I0 + j] = sv[j];
      c[I0 + j] = cv[j];
    }
  }
  // The padding lanes (x = 0) never need the library, so all lanes are or-ed.
  std::uint64_t flags[W];
  __builtin_memcpy(flags, &use_library, sizeof flags);
  std::uint64_t any = 0;
  for (int j = 0; j < W; ++j) any |= flags[j];
  return any;
}

/// The rare case of a lane outside the fast path: the baseline recomputes
/// every lane, with the same bits, and calls the library for that one (out
/// of line, so that the vector paths stay small).
template <int N>
[[gnu::cold, gnu::noinline]] void tripodyn_sincos_with_library(const double* __restrict x, double* __restrict s,
                                                              double* __restrict c) {
  tripodyn_sincos<N>(x, s, c);
}

/// The N angles in vectors of W lanes (W: a power of two), from lane I0 on.
/// N >= W: full vectors, the last one ending at lane N (it repeats some
/// lanes of the one before, with the same results); fewer: the widest
/// power of two they fill, the same way; 3: one vector of 4, padded; 1: a
/// scalar. Measured on tripod15's 12 angles with AVX-512, 8 + 8 overlapping
/// lanes take 20.1 ns, 8 lanes and then 4 26.8; 5 angles, 4 + 4 lanes
/// 21.9 ns, one padded vector of 8 29.7 (its lanes are put together in
/// memory, and its load waits for those stores).
template <int N, int W, int I0 = 0>
[[gnu::always_inline]] TRIPODYN_SINCOS_EXACT inline std::uint64_t tripodyn_sincos_blocks(const double* __restrict x,
                                                                                      double* __restrict s,
                                                                                      double* __restrict c) {
  if constexpr (N == 1) {
    std::uint64_t use_library;
    tripodyn_sincos_lanes(x[0], s[0], c[0], use_library);
    return use_library;
  } else if constexpr (N == 3) {
    return tripodyn_sincos_block<N, 0, 4>(x, s, c);
  } else if constexpr (N < W) {
    return tripodyn_sincos_blocks<N, W / 2>(x, s, c);
  } else {
    constexpr int start = I0 + W <= N ? I0 : N - W;
    const std::uint64_t any = tripodyn_sincos_block<N, start, W>(x, s, c);
    if constexpr (start + W == N) {
      return any;
    } else {
      return any | tripodyn_sincos_blocks<N, W, I0 + W>(x, s, c);
    }
  }
}

template <int N>
TRIPODYN_SINCOS_EXACT __attribute__((target("avx2"))) void tripodyn_sincos_avx2(const double* __restrict x,
                                                                                double* __restrict s,
                                                                                double* __restrict c) {
  if (tripodyn_sincos_blocks<N, 4>(x, s, c)) tripodyn_sincos_with_library<N>(x, s, c);
}

#if !defined(TRIPODYN_SINCOS_NO_AVX512)
template <int N>
TRIPODYN_SINCOS_EXACT __attribute__((target("avx512f"))) void tripodyn_sincos_avx512(const double* __restrict x,
                                                                                    double* __restrict s,
                                                                                    double* __restrict c) {
  if (tripodyn_sincos_blocks<N, 8>(x, s, c)) tripodyn_sincos_with_library<N>(x, s, c);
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
