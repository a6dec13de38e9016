// The phase-portrait engine's vector field (runtime analysis/phase_portrait.hpp):
// a 200 x 200 grid of (phi0, phi0') for semisimple under the linear virtual
// constraint theta2c = pi/6 + k (phi0 - phi0*) (goal < 20 ms, aim 5 ms).
// tabulate() evaluates alpha, beta, gamma once per phi0 (200 model
// evaluations); vector_field() is then a multiply-add per grid point.

#include <benchmark/benchmark.h>

#include "semisimple.hpp"
#include "tripodyn/analysis/phase_portrait.hpp"

namespace {

using M = tripodyn::models::semisimple;
using namespace tripodyn::analysis;

const ReducedDynamics<M>& linear_constraint() {
  static const ReducedDynamics<M> rd(M::Params{},
                                     VirtualConstraint<M>::linear(0, Eigen::Vector3d(0, 0, M_PI / 6), 2, -20.0, -0.533));
  return rd;
}

void BM_semisimple_field_200x200(benchmark::State& state) {
  const auto& rd = linear_constraint();
  VectorField field;
  for (auto _ : state) {
    const CoefficientTable t = tabulate(rd, -0.933, -0.133, 200);
    vector_field(t, -3.0, 3.0, 200, field);
    benchmark::DoNotOptimize(field.sdd.data());
    benchmark::ClobberMemory();
  }
  state.counters["points"] = 200 * 200;
}
BENCHMARK(BM_semisimple_field_200x200)->Unit(benchmark::kMillisecond);

void BM_semisimple_coefficients(benchmark::State& state) {
  const auto& rd = linear_constraint();
  double s = -0.5;
  for (auto _ : state) {
    benchmark::DoNotOptimize(rd.coefficients(s));
    s += 1e-9;
  }
}
BENCHMARK(BM_semisimple_coefficients);

void BM_semisimple_field_from_table_200x200(benchmark::State& state) {
  const CoefficientTable t = tabulate(linear_constraint(), -0.933, -0.133, 200);
  VectorField field;
  for (auto _ : state) {
    vector_field(t, -3.0, 3.0, 200, field);
    benchmark::DoNotOptimize(field.sdd.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_semisimple_field_from_table_200x200)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
