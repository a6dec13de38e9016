// One run, every implementation: the emitted code, Orocos KDL and GiNaC
// substitution. Ends with the ratio table (docs/performance.md): with
// --benchmark_repetitions=N it keeps the fastest repetition of each.

#include "bench_report.hpp"

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  tripodyn::bench::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_ratios();
  benchmark::Shutdown();
  return 0;
}
