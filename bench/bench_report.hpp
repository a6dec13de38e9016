#pragma once
// A console reporter that also keeps every benchmark's time per call, so
// that the run can end with a table of ratios against the emitted code:
// benchmarks are named "<model>/<quantity>/<implementation>".

#include <benchmark/benchmark.h>

#include <map>
#include <string>

namespace tripodyn::bench {

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override;
  /// "<model>/<quantity>" -> implementation -> ns per call
  const std::map<std::string, std::map<std::string, double>>& times() const { return times_; }
  void print_ratios() const;

 private:
  std::map<std::string, std::map<std::string, double>> times_;
};

}  // namespace tripodyn::bench
