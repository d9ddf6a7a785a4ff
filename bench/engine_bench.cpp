// Engine speed: steps per second for 1, 5 and 50 UAVs, and a whole 24-minute
// single-UAV mission at dt 0.1 s (the target: under 20 ms, logging included).

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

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

namespace {

/// scenarios/crowd_100.yaml (100 UAVs, 500 PoIs, 300 thermals on 10 km x 10 km) at
/// the same density for n UAVs: a square of side 1000 sqrt(n) m, 5 n PoIs, 3 n
/// thermals at the start and births in proportion to the area.
Scenario crowd(int n) {
  const double side_m = 1000.0 * std::sqrt(static_cast<double>(n));
  const double area_km2 = side_m * side_m / 1e6;
  const std::vector<ScenarioSetting> settings = {
      {"environment.width_m", std::to_string(side_m)},
      {"environment.height_m", std::to_string(side_m)},
      {"uavs.count", std::to_string(n)},
      {"pois.count", std::to_string(5 * n)},
      {"thermals.count", std::to_string(3 * n)},
      {"thermals.birth_probability", std::to_string(0.000875 * area_km2)},
  };
  return resolve_scenario(parse_scenario_file(SOARSIM_SOURCE_DIR "/scenarios/crowd_100.yaml", settings), {});
}

/// Whole missions of a crowd (issue 15's scale target: at 100 UAVs at least 100
/// times faster than real time, with no loss of separation). Counters: the
/// realtime factor (simulated over wall seconds), wall microseconds per UAV per
/// simulated second (flat if the cost grows linearly with the team), and the
/// mission's losses of separation, excursions and deconfliction fallbacks.
void run_crowd(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Scenario s = crowd(n);
  double simulated_s = 0.0;
  RunSummary last;
  for (auto _ : state) {
    Engine engine(s);
    RunResult r = engine.run();
    simulated_s += r.summary.elapsed_s;
    last = r.summary;
    if (!r.summary.mission_complete) state.SkipWithError("the crowd's mission did not complete");
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["realtime_factor"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
  state.counters["us_per_uav_s"] =
      benchmark::Counter(simulated_s * n / 1e6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["simulated_s"] = simulated_s / iterations;
  state.counters["separation_losses"] = static_cast<double>(last.separation_losses);
  state.counters["area_excursions"] = static_cast<double>(last.area_excursions);
  state.counters["rrt_fallbacks"] = static_cast<double>(last.rrt_fallbacks);
}

void BM_Crowd(benchmark::State& state) { run_crowd(state); }
BENCHMARK(BM_Crowd)->Arg(100)->Unit(benchmark::kMillisecond)->Iterations(1);

// The same density from 25 to 200 UAVs, for the growth of the cost with the team
// (left out of the CI gate for its time: build/bench/soarsim_bench --benchmark_filter=Crowd).
void BM_CrowdScaling(benchmark::State& state) { run_crowd(state); }
BENCHMARK(BM_CrowdScaling)->Arg(25)->Arg(50)->Arg(200)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
