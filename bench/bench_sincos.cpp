// The sines and cosines of tripod15's twelve revolute angles, every way the
// project could compute them, in one run: the library (12 std::sin + 12
// std::cos, and 12 glibc sincos), and the vectorised kernel that M::trig
// uses (generated/tripodyn_sincos.hpp, the very file the models include)
// on each of its paths: SSE2 (the baseline of a build without -march), AVX2,
// AVX-512, and `widest` (the run-time choice M::trig makes, dispatch
// included). Rows of a path the CPU lacks are skipped.

#include <benchmark/benchmark.h>

#include <cmath>

#include "tripodyn_sincos.hpp"

namespace kernel = tripodyn::models;

namespace {

constexpr int kAngles = 12;
struct alignas(64) Angles {
  double x[kAngles], s[kAngles], c[kAngles];
};
Angles& angles() {  // static, away from the benchmark loop's stack
  static Angles a = [] {
    Angles v{};
    for (int i = 0; i < kAngles; ++i) v.x[i] = 0.37 * i - 2.1;  // inside [-pi, pi], like joint angles
    return v;
  }();
  return a;
}

template <class Compute>
void run(benchmark::State& st, Compute compute) {
  Angles& a = angles();
  for (auto _ : st) {
    compute(a);
    benchmark::DoNotOptimize(a.s);
    benchmark::ClobberMemory();
  }
}

void library_sin_cos(benchmark::State& st) {
  run(st, [](Angles& a) {
    for (int i = 0; i < kAngles; ++i) {
      a.s[i] = std::sin(a.x[i]);
      a.c[i] = std::cos(a.x[i]);
    }
  });
}
void library_sincos(benchmark::State& st) {
  run(st, [](Angles& a) {
    for (int i = 0; i < kAngles; ++i) ::sincos(a.x[i], &a.s[i], &a.c[i]);
  });
}
void kernel_sse2(benchmark::State& st) {
  run(st, [](Angles& a) { kernel::tripodyn_sincos<kAngles>(a.x, a.s, a.c); });
}
void kernel_avx2(benchmark::State& st) {
  if (!__builtin_cpu_supports("avx2")) return st.SkipWithError("no AVX2 on this CPU");
  run(st, [](Angles& a) { kernel::tripodyn_sincos_avx2<kAngles>(a.x, a.s, a.c); });
}
void kernel_avx512(benchmark::State& st) {
  if (!__builtin_cpu_supports("avx512f")) return st.SkipWithError("no AVX-512 on this CPU");
  run(st, [](Angles& a) { kernel::tripodyn_sincos_avx512<kAngles>(a.x, a.s, a.c); });
}
void kernel_widest(benchmark::State& st) {
  run(st, [](Angles& a) { kernel::tripodyn_sincos_widest<kAngles>(a.x, a.s, a.c); });
}

BENCHMARK(library_sin_cos)->Name("sincos/12 angles/std::sin + std::cos");
BENCHMARK(library_sincos)->Name("sincos/12 angles/glibc sincos");
BENCHMARK(kernel_sse2)->Name("sincos/12 angles/kernel SSE2");
BENCHMARK(kernel_avx2)->Name("sincos/12 angles/kernel AVX2");
BENCHMARK(kernel_avx512)->Name("sincos/12 angles/kernel AVX-512");
BENCHMARK(kernel_widest)->Name("sincos/12 angles/kernel widest (as M::trig)");

}  // namespace
