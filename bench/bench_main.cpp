// The benchmark executable's main, in place of Google Benchmark's: OMPL seeded
// with a fixed constant and silenced before any benchmark (and so before any OMPL
// object exists), then the benchmarks.

#include <benchmark/benchmark.h>

#include <cstdint>

#include "soarsim/planner/ompl_seed.hpp"

namespace {

/// OMPL's seed for every benchmark run: the work measured is the same each time.
constexpr std::uint64_t kBenchOmplSeed = 1;

}  // namespace

int main(int argc, char** argv) {
  soarsim::planner::silence_ompl_log();
  soarsim::planner::seed_ompl(kBenchOmplSeed);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
