// Deconfliction planner time on the conflict cases (scenarios/rrt_cases, the
// cases soarsim bench-rrt runs): one iteration solves every case once with one
// of our planners, as bench-rrt calls it, so that scripts/bench-compare.sh can
// set the planners' speed of this commit against another's in one run.
// Solved counts are reported as counters; bench-rrt checks the outcomes.

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "soarsim/sim/conflict_case.hpp"
#include "soarsim/sim/experiments/deconfliction_benchmark.hpp"

namespace {

using namespace soarsim::sim;
using namespace soarsim::sim::experiments;

/// Every case file of the checked-in benchmark, loaded once.
const std::vector<ConflictCase>& conflict_cases() {
  static const std::vector<ConflictCase> cases = [] {
    std::vector<ConflictCase> loaded;
    for (const std::string& f : conflict_case_files(SOARSIM_SOURCE_DIR "/scenarios/rrt_cases", 0)) {
      loaded.push_back(load_conflict_case(f));
    }
    return loaded;
  }();
  return cases;
}

void BM_Deconfliction(benchmark::State& state, const std::string& planner_name) {
  const std::vector<ConflictCase>& cases = conflict_cases();
  const std::vector<BenchmarkPlanner> planners = benchmark_planners(DeconflictionBenchmarkParams{});
  const BenchmarkPlanner* planner = nullptr;
  for (const BenchmarkPlanner& p : planners) {
    if (p.name == planner_name) planner = &p;
  }
  if (planner == nullptr) {
    state.SkipWithError(("no planner named " + planner_name).c_str());
    return;
  }
  int solved = 0;
  for (auto _ : state) {
    solved = 0;
    for (const ConflictCase& c : cases) {
      const PlannerRun run = planner->solve(c);
      solved += run.solved ? 1 : 0;
      benchmark::DoNotOptimize(run.trajectories.data());
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(cases.size()));
  state.counters["cases"] = static_cast<double>(cases.size());
  state.counters["solved"] = solved;
}
BENCHMARK_CAPTURE(BM_Deconfliction, rrt_shortcut, std::string("ours_rrt_shortcut"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Deconfliction, rrt_star, std::string("ours_rrt_star"))->Unit(benchmark::kMillisecond);

}  // namespace
