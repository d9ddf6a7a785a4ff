#pragma once
/// @file
/// A run's summary: written as /summary attributes in the run file and printed
/// by `soarsim run --json` with the same keys.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace soarsim::sim {

struct UavSummary {
  std::int64_t id = 0;
  double distance_m = 0.0;       ///< horizontal distance flown
  double time_climbing_s = 0.0;  ///< time in thermal-climb mode
  double altitude_gained_m = 0.0;
  std::int64_t pois_visited = 0;
  bool failed = false;
  double final_z_m = 0.0;
};

struct RunSummary {
  bool mission_complete = false;  ///< every PoI visited and no UAV failed
  double elapsed_s = 0.0;         ///< time of the last PoI visit (or the end time if incomplete)
  std::int64_t pois_total = 0;
  std::int64_t pois_visited = 0;
  double min_altitude_m = 0.0;    ///< lowest altitude any UAV reached
  double wall_s = 0.0;            ///< wall-clock time of the run (the only non-deterministic key)
  std::uint64_t seed = 0;
  std::int64_t uavs = 0;
  std::int64_t uavs_failed = 0;
  double sim_time_s = 0.0;  ///< simulated time at the end
  std::int64_t steps = 0;
  std::string end_reason;   ///< all_pois_visited, all_uavs_failed or duration_limit
  std::int64_t detections = 0;           ///< passes detected (Algorithm 1 events)
  std::int64_t thermals_detected = 0;    ///< distinct true thermals detected at least once
  std::int64_t thermals_identified = 0;  ///< distinct true thermals identified
  std::int64_t false_detections = 0;     ///< detections with no true thermal near
  std::int64_t thermal_beliefs = 0;      ///< believed thermals created
  std::int64_t planner_calls = 0;        ///< Local Path Planner calls (one per UAV and round)
  double planner_median_us = 0.0;        ///< wall time per call, assignment and access included
  double planner_p99_us = 0.0;
  std::int64_t reassignments = 0;        ///< points taken from another UAV
  std::int64_t thermal_climbs = 0;       ///< climbs started in thermals
  std::int64_t conflicts_detected = 0;   ///< predicted conflicts that called for a resolution
  std::int64_t rrt_calls = 0;            ///< deconfliction calls
  std::int64_t rrt_failures = 0;         ///< calls that found no plan (fallbacks included)
  std::int64_t separation_losses = 0;    ///< losses in the simulated flight (pairs, each episode once)
  std::vector<UavSummary> per_uav;
};

/// The summary as one JSON object; per-UAV values under "per_uav".
nlohmann::json to_json(const RunSummary& summary);

/// A readable multi-line summary for a terminal.
std::string to_text(const RunSummary& summary);

}  // namespace soarsim::sim
