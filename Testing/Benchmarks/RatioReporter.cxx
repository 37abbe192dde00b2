#include "RatioReporter.h"

#include <cstdio>

void RatioReporter::ReportRuns(const std::vector<Run>& runs)
{
  benchmark::ConsoleReporter::ReportRuns(runs);
  for (const Run& run : runs)
  {
    if (run.error_occurred || run.run_type != Run::RT_Iteration)
    {
      continue;
    }
    const std::string name = run.benchmark_name();
    const auto first = name.find('/');
    const auto second = name.find('/', first + 1);
    if (first == std::string::npos || second == std::string::npos)
    {
      continue;
    }
    const std::string impl = name.substr(first + 1, second - first - 1);
    // The input is the group and the arguments; run options are not part of it.
    std::string input = name.substr(0, first);
    std::size_t at = second;
    while (at != std::string::npos)
    {
      const std::size_t next = name.find('/', at + 1);
      const std::string part = name.substr(at + 1, next == std::string::npos ? next : next - at - 1);
      if (part.rfind("min_time:", 0) != 0 && part.rfind("iterations:", 0) != 0 &&
        part != "real_time" && part != "manual_time")
      {
        input += "/" + part;
      }
      at = next;
    }
    this->Times[input][impl] = run.GetAdjustedRealTime() /
      benchmark::GetTimeUnitMultiplier(run.time_unit);
  }
}

void RatioReporter::Finalize()
{
  std::printf("\n%-36s %-14s %12s %12s %10s\n", "input", "peer", "ours [ms]", "peer [ms]",
    "peer/ours");
  for (const auto& [input, impls] : this->Times)
  {
    const auto ours = impls.find(this->Ours);
    if (ours == impls.end())
    {
      continue;
    }
    for (const auto& [impl, seconds] : impls)
    {
      if (impl == this->Ours)
      {
        continue;
      }
      std::printf("%-36s %-14s %12.3f %12.3f %10.2f\n", input.c_str(), impl.c_str(),
        1e3 * ours->second, 1e3 * seconds, seconds / ours->second);
    }
  }
  benchmark::ConsoleReporter::Finalize();
}

int RunBenchmarksWithRatios(int argc, char** argv)
{
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
  {
    return 1;
  }
  RatioReporter reporter("ours");
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
