// The thesis' way of evaluating symbolic results: the fully expanded
// expressions of leg3 (every intermediate substituted back), numbers put in
// with GiNaC's subs() and evalf() at each call. Also the generator's wall
// time per model (derive + CSE + emission).

#include <benchmark/benchmark.h>

#include <cmath>

#include "tripodyn/gen/derive.hpp"
#include "tripodyn/gen/emit_cpp.hpp"
#include "tripodyn/gen/model_parser.hpp"

namespace {

using namespace tripodyn::gen;

struct ExpandedLeg3 {
  DerivedModel model;
  std::vector<GiNaC::ex> tau, D;
  GiNaC::exmap values;
  ExpandedLeg3() {
    model = derive(*parse_model_file(TRIPODYN_SOURCE_DIR "/models/leg3.yaml").model);
    for (const auto& [t, e] : model.function("inverse_dynamics").outputs) tau.push_back(model.program.inline_all(e));
    for (const auto& [t, e] : model.function("mass_matrix").outputs) D.push_back(model.program.inline_all(e));
    const double q[3] = {-0.2, 0.5, 0.3}, qd[3] = {0.1, -0.4, 0.7}, qdd[3] = {0.3, 0.2, -0.6};
    const auto& in = model.tree.in;
    for (std::size_t k = 0; k < 3; ++k) {
      values[in.q[k]] = q[k];
      values[in.qd[k]] = qd[k];
      values[in.qdd[k]] = qdd[k];
      values[in.s[k]] = std::sin(q[k]);
      values[in.c[k]] = std::cos(q[k]);
    }
    for (const auto& p : model.spec.parameters) values[p.symbol] = GiNaC::evalf(p.value);
  }
};

const ExpandedLeg3& leg3() {
  static const ExpandedLeg3 e;
  return e;
}

void evaluate(benchmark::State& st, const std::vector<GiNaC::ex>& exprs) {
  const auto& v = leg3().values;
  for (auto _ : st) {
    for (const auto& e : exprs) {
      GiNaC::ex r = GiNaC::evalf(e.subs(v));
      benchmark::DoNotOptimize(r);
    }
  }
}
void ginac_inverse_dynamics(benchmark::State& st) { evaluate(st, leg3().tau); }
void ginac_mass_matrix(benchmark::State& st) { evaluate(st, leg3().D); }
BENCHMARK(ginac_inverse_dynamics)->Name("leg3/inverse_dynamics/ginac")->Unit(benchmark::kNanosecond);
BENCHMARK(ginac_mass_matrix)->Name("leg3/mass_matrix/ginac")->Unit(benchmark::kNanosecond);

void generate(benchmark::State& st, const char* file) {
  const ModelSpec spec = *parse_model_file(file).model;
  for (auto _ : st) {
    const DerivedModel m = derive(spec);
    const EmittedModel out = emit_cpp(m, "bench.yaml");
    benchmark::DoNotOptimize(out.source.data());
  }
}
BENCHMARK_CAPTURE(generate, leg3, TRIPODYN_SOURCE_DIR "/models/leg3.yaml")
    ->Name("generator/leg3/wall")->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_CAPTURE(generate, tripod15, TRIPODYN_SOURCE_DIR "/models/tripod15.yaml")
    ->Name("generator/tripod15/wall")->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(generate, tripod12, TRIPODYN_SOURCE_DIR "/models/tripod12.yaml")
    ->Name("generator/tripod12/wall")->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
