// A real flight analysed: read the IGC file, split it, find the circling climbs,
// run Algorithm 1 on both signals with both estimators, score (soarsim igc's
// work without output). Target: a 5-hour flight in under 50 ms. olsztyn.igc is
// 4.9 h at 8 s (2,469 fixes); new_zealand.igc 4.3 h at 3 s; flight_with_middle_landing
// 3 h at 1 s (10,389 fixes in its first flight).

#include <benchmark/benchmark.h>

#include <string>

#include "soarsim/flightlog/analysis.hpp"
#include "soarsim/flightlog/igc.hpp"

namespace {

using namespace soarsim::flightlog;

void analyse(benchmark::State& state, const char* name) {
  const std::string path = std::string(SOARSIM_SOURCE_DIR) + "/tests/data/igc/" + name;
  double hours = 0.0;
  for (auto _ : state) {
    const FlightAnalysis a = analyse_flight(read_flight(read_igc(path), 0));
    benchmark::DoNotOptimize(a.total_energy_scores.recall);
    hours = a.flight.duration_s() / 3600.0;
  }
  state.counters["flight_h"] = hours;
}

void BM_AnalyseFlight_Olsztyn(benchmark::State& s) { analyse(s, "olsztyn.igc"); }
void BM_AnalyseFlight_NewZealand(benchmark::State& s) { analyse(s, "new_zealand.igc"); }
void BM_AnalyseFlight_MiddleLanding(benchmark::State& s) { analyse(s, "flight_with_middle_landing.igc"); }
BENCHMARK(BM_AnalyseFlight_Olsztyn)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AnalyseFlight_NewZealand)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AnalyseFlight_MiddleLanding)->Unit(benchmark::kMillisecond);

}  // namespace
