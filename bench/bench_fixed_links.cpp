// Links on fixed joints cost nothing: the quadruped of
// bench/fixed_links/quadruped_fixed_links.urdf (four 3-joint legs on a
// floating base, 45 links on fixed joints below the moving ones) against the
// same tree without them (quadruped_plain.urdf), both imported with
// tripodyn-gen --from-urdf, which merges the fixed links into the bodies of
// the links carrying them. Times inverse dynamics (trig included) and the
// mass matrix of each; the two should be within noise of each other.

#include <benchmark/benchmark.h>

#include <array>
#include <random>

#include "quadruped_fixed_links.hpp"
#include "quadruped_plain.hpp"

namespace {

template <class M>
struct State {
  std::array<double, M::nq> q{}, qd{}, qdd{}, out{};
  std::array<double, M::nq * M::nq> D{};
  typename M::Constants k = M::constants(typename M::Params{});
  State() {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < M::nq; ++i) q[i] = u(rng), qd[i] = u(rng), qdd[i] = u(rng);
  }
};

template <class M>
void inverse_dynamics(benchmark::State& st) {
  State<M> s;
  for (auto _ : st) {
    typename M::Trig t;
    M::trig(s.q.data(), t);
    M::inverse_dynamics(t, s.q.data(), s.qd.data(), s.qdd.data(), s.k, s.out.data());
    benchmark::DoNotOptimize(s.out);
    benchmark::ClobberMemory();
  }
}

template <class M>
void mass_matrix(benchmark::State& st) {
  State<M> s;
  for (auto _ : st) {
    typename M::Trig t;
    M::trig(s.q.data(), t);
    M::mass_matrix(t, s.q.data(), s.k, s.D.data());
    benchmark::DoNotOptimize(s.D);
    benchmark::ClobberMemory();
  }
}

using tripodyn::models::quadruped_fixed_links;
using tripodyn::models::quadruped_plain;
BENCHMARK(inverse_dynamics<quadruped_plain>);
BENCHMARK(inverse_dynamics<quadruped_fixed_links>);
BENCHMARK(mass_matrix<quadruped_plain>);
BENCHMARK(mass_matrix<quadruped_fixed_links>);

}  // namespace
