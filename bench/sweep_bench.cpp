// The paper's Table III sweep (scenarios/paper_table3.yaml: 1 to 5 UAVs, ten
// runs each, 50 missions with their HDF5 files and summary) as soarsim sweep
// runs it, on two threads, in wall time: the whole pipeline a researcher's
// Monte Carlo study goes through.

#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "soarsim/sim/scenario.hpp"
#include "soarsim/sim/sweep.hpp"

namespace {

using namespace soarsim::sim;

void BM_Table3Sweep(benchmark::State& state) {
  const Scenario parsed = parse_scenario_file(SOARSIM_SOURCE_DIR "/scenarios/paper_table3.yaml");
  const std::string folder =
      (std::filesystem::temp_directory_path() / ("soarsim-bench-sweep-" + std::to_string(::getpid()))).string();
  const int jobs = static_cast<int>(state.range(0));
  std::size_t runs = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::filesystem::remove_all(folder);  // a run with a complete file would be skipped
    std::filesystem::create_directories(folder);
    const std::vector<SweepRun> plan = plan_sweep(parsed, parsed.sweep.uav_counts, parsed.sweep.runs, folder);
    state.ResumeTiming();
    const std::vector<SweepRecord> records = execute_sweep({parsed}, plan, jobs, 0, 1, nullptr);
    write_sweep_summary(plan, folder);
    runs = records.size();
  }
  std::filesystem::remove_all(folder);
  state.counters["missions"] = static_cast<double>(runs);
}
BENCHMARK(BM_Table3Sweep)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
