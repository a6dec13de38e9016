// Ratio table printed after the Google Benchmark console output.

#include "bench_report.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace tripodyn::bench {

void RatioReporter::ReportRuns(const std::vector<Run>& runs) {
  ConsoleReporter::ReportRuns(runs);
  for (const auto& r : runs) {
    if (r.run_type != Run::RT_Iteration || r.error_occurred) continue;
    const std::string name = r.benchmark_name();
    const auto slash = name.rfind('/');
    if (slash == std::string::npos) continue;
    // the fastest repetition: on a shared machine other load only ever adds time
    const double ns = r.GetAdjustedRealTime();  // default unit
    auto [it, fresh] = times_[name.substr(0, slash)].try_emplace(name.substr(slash + 1), ns);
    if (!fresh) it->second = std::min(it->second, ns);
  }
}

void RatioReporter::print_ratios() const {
  fmt::print("\n{:<34} {:>12} {:>12} {:>10} {:>14} {:>10}\n", "quantity", "emitted ns", "KDL ns", "KDL/emit", "GiNaC ns",
             "GiNaC/emit");
  for (const auto& [quantity, implementations] : times_) {
    const auto& impl = implementations;  // (clang 14 cannot capture a structured binding)
    auto get = [&](const char* k) {
      auto it = impl.find(k);
      return it == impl.end() ? -1.0 : it->second;
    };
    const double e = get("emitted"), k = get("kdl"), g = get("ginac");
    if (e < 0 && k < 0 && g < 0) continue;  // rows of no implementation compared here (the sincos paths)
    auto cell = [](double v) { return v < 0 ? std::string("-") : fmt::format("{:.1f}", v); };
    auto ratio = [&](double v) { return (v < 0 || e <= 0) ? std::string("-") : fmt::format("{:.1f}x", v / e); };
    fmt::print("{:<34} {:>12} {:>12} {:>10} {:>14} {:>10}\n", quantity, cell(e), cell(k), ratio(k), cell(g), ratio(g));
  }
}

}  // namespace tripodyn::bench
