// Engine speed: steps per second for 1, 5 and 50 UAVs, and a whole 24-minute
// single-UAV mission at dt 0.1 s (the target: under 20 ms, logging included).

#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>

#include "soarsim/sim/engine.hpp"
#include "soarsim/sim/run_output.hpp"
#include "soarsim/sim/scenario.hpp"

namespace {

using namespace soarsim::sim;

/// A mission that cannot end before its duration limit: 50 PoIs on a large area.
Scenario mission(int uavs, double duration_s, const std::string& more = "") {
  const std::string text = "simulation: {duration_limit_s: " + std::to_string(duration_s) +
                           "}\n"
                           "environment: {width_m: 20000, height_m: 20000}\n"
                           "uavs: {count: " + std::to_string(uavs) + ", z_m: 5000, min_spacing_m: 100}\n"
                           "pois: {count: 50}\n" + more;
  return resolve_scenario(parse_scenario_text("bench.yaml", text), {});
}

void BM_EngineSteps(benchmark::State& state) {
  const Scenario s = mission(static_cast<int>(state.range(0)), 1e6);
  auto engine = std::make_unique<Engine>(s);
  for (auto _ : state) {
    if (engine->finished()) {
      state.PauseTiming();
      engine = std::make_unique<Engine>(s);
      state.ResumeTiming();
    }
    engine->step();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["uav_steps_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * state.range(0)), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EngineSteps)->Arg(1)->Arg(5)->Arg(50);

/// The whole mission of s, once per iteration; it must last its 24 minutes.
void run_24_minutes(benchmark::State& state, const Scenario& s) {
  for (auto _ : state) {
    Engine engine(s);
    RunResult r = engine.run();
    benchmark::DoNotOptimize(r.summary.elapsed_s);
    if (r.summary.steps != 14400) state.SkipWithError("mission did not last 24 minutes");
  }
}

void BM_Mission24Min(benchmark::State& state) { run_24_minutes(state, mission(1, 24 * 60)); }
BENCHMARK(BM_Mission24Min)->Unit(benchmark::kMillisecond);

// The same mission in a 6 m/s wind with 1 m/s gusts (issue 14's target: at most 15 %
// above BM_Mission24Min in the same run).
void BM_Mission24MinWindy(benchmark::State& state) {
  run_24_minutes(state, mission(1, 24 * 60,
                                "atmosphere: {wind: {speed_mps: 6, direction_rad: 0.7, "
                                "profile: power_law, turbulence: {std_mps: 1}}}\n"));
}
BENCHMARK(BM_Mission24MinWindy)->Unit(benchmark::kMillisecond);

void BM_Mission24MinWithFile(benchmark::State& state) {
  const Scenario s = mission(1, 24 * 60);
  const std::string path =
      (std::filesystem::temp_directory_path() / "soarsim-bench-mission.h5").string();
  for (auto _ : state) {
    Engine engine(s);
    RunResult r = engine.run();
    write_run_file(path, s, r);
  }
  std::filesystem::remove(path);
}
BENCHMARK(BM_Mission24MinWithFile)->Unit(benchmark::kMillisecond);

}  // namespace
