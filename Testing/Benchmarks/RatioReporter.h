// RatioReporter: Google Benchmark's console output, followed by a table of each peer's time over
// ours for the same input, so every figure comes with its comparison from the same run.
// Benchmarks are named "<Group>/<implementation>/<input...>"; the implementation named `ours`
// (tfd's) is the reference within each group and input.
#ifndef tfd_RatioReporter_h
#define tfd_RatioReporter_h

#include <benchmark/benchmark.h>

#include <map>
#include <string>

class RatioReporter : public benchmark::ConsoleReporter
{
public:
  explicit RatioReporter(std::string ours)
    : Ours(std::move(ours))
  {
  }
  void ReportRuns(const std::vector<Run>& runs) override;
  void Finalize() override;

private:
  std::string Ours;
  // input key -> implementation -> seconds per iteration
  std::map<std::string, std::map<std::string, double>> Times;
};

/// The main of every benchmark program: Google Benchmark with a RatioReporter for "ours".
int RunBenchmarksWithRatios(int argc, char** argv);

#endif
