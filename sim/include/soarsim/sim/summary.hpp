#pragma once
/// @file
/// A run's summary: written as /summary attributes in the run file, printed by
/// `soarsim run --json` with the same keys, and a row of a sweep's summary.csv.
/// Its field list (record.hpp) is the one description all of those read.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "soarsim/sim/record.hpp"

namespace soarsim::sim {

/// Why a run ended.
enum class EndReason : std::uint8_t {
  running,           ///< not ended (a summary taken mid-run)
  all_pois_visited,  ///< the mission is done
  all_uavs_failed,   ///< every UAV went below its minimum altitude
  duration_limit,    ///< simulation.duration_limit_s reached
};
inline constexpr std::array<std::string_view, 4> kEndReasonNames = {
    "running", "all_pois_visited", "all_uavs_failed", "duration_limit"};
constexpr std::span<const std::string_view> enum_names(EndReason) { return kEndReasonNames; }

/// One UAV's part of the run (/summary/per_uav).
struct UavSummary {
  std::int64_t id = 0;
  double distance_m = 0.0;
  double time_climbing_s = 0.0;
  double altitude_gained_m = 0.0;
  std::int64_t pois_visited = 0;
  bool failed = false;
  double final_z_m = 0.0;
  static constexpr RecordInfo info{"per_uav", "one row per UAV"};
  static constexpr auto fields() {
    using R = UavSummary;
    return std::tuple{field("id", &R::id, "", "UAV id"),
                      field("distance_m", &R::distance_m, "m", "horizontal distance flown"),
                      field("time_climbing_s", &R::time_climbing_s, "s", "time in thermal climbs"),
                      field("altitude_gained_m", &R::altitude_gained_m, "m", "in thermal climbs"),
                      field("pois_visited", &R::pois_visited, "", ""),
                      field("failed", &R::failed, "", "1: below its minimum altitude"),
                      field("final_z_m", &R::final_z_m, "m", "altitude at the end")};
  }
};

struct RunSummary {
  bool mission_complete = false;
  double elapsed_s = 0.0;
  std::int64_t pois_total = 0;
  std::int64_t pois_visited = 0;
  double min_altitude_m = 0.0;
  double wall_s = 0.0;
  std::uint64_t seed = 0;
  std::int64_t uavs = 0;
  std::int64_t uavs_failed = 0;
  std::int64_t landouts_unavoidable = 0;
  double sim_time_s = 0.0;
  std::int64_t steps = 0;
  EndReason end_reason = EndReason::running;
  std::int64_t detections = 0;
  std::int64_t thermals_detected = 0;
  std::int64_t thermals_identified = 0;
  std::int64_t false_detections = 0;
  std::int64_t thermal_beliefs = 0;
  std::int64_t planner_calls = 0;
  double planner_median_us = 0.0;
  double planner_p99_us = 0.0;
  std::int64_t reassignments = 0;
  std::int64_t thermal_climbs = 0;
  std::int64_t conflicts_detected = 0;
  std::int64_t rrt_calls = 0;
  std::int64_t rrt_failures = 0;
  std::int64_t rrt_fallbacks = 0;
  std::int64_t separation_losses = 0;
  double closest_approach_m = 0.0;
  std::int64_t area_excursions = 0;
  std::int64_t excursions_unavoidable = 0;
  double max_excursion_m = 0.0;
  std::int64_t wind_estimates = 0;
  double wind_estimate_error_mps = 0.0;
  std::vector<UavSummary> per_uav;

  static constexpr RecordInfo info{"summary", "what the run did, in one place"};
  /// Every scalar key (per_uav is a table of its own).
  static constexpr auto fields() {
    using R = RunSummary;
    return std::tuple{
        field("mission_complete", &R::mission_complete, "", "every PoI visited and no UAV failed"),
        field("elapsed_s", &R::elapsed_s, "s", "time of the last PoI visit (the end time if incomplete)"),
        field("pois_total", &R::pois_total, "", ""), field("pois_visited", &R::pois_visited, "", ""),
        field("min_altitude_m", &R::min_altitude_m, "m", "lowest altitude any UAV reached"),
        field("wall_s", &R::wall_s, "s", "wall time of the run", wall_clock),
        field("seed", &R::seed, "", "the run's seed"), field("uavs", &R::uavs, "", ""),
        field("uavs_failed", &R::uavs_failed, "", ""),
        field("landouts_unavoidable", &R::landouts_unavoidable, "",
              "failed UAVs no true thermal's lift was within glide of from their start "
              "(sim/landout_review.hpp): no plan could have saved them"),
        field("sim_time_s", &R::sim_time_s, "s", "simulated time at the end"),
        field("steps", &R::steps, "", "engine ticks"),
        field("end_reason", &R::end_reason, "", "why the run ended"),
        field("detections", &R::detections, "", "passes detected (Algorithm 1 events)"),
        field("thermals_detected", &R::thermals_detected, "", "distinct true thermals detected"),
        field("thermals_identified", &R::thermals_identified, "", "distinct true thermals identified"),
        field("false_detections", &R::false_detections, "", "detections with no true thermal near"),
        field("thermal_beliefs", &R::thermal_beliefs, "", "believed thermals created"),
        field("planner_calls", &R::planner_calls, "", "Local Path Planner calls"),
        field("planner_median_us", &R::planner_median_us, "us",
              "wall time per planner call, assignment and access checks included", wall_clock),
        field("planner_p99_us", &R::planner_p99_us, "us", "its 99th percentile", wall_clock),
        field("reassignments", &R::reassignments, "", "points taken from another UAV"),
        field("thermal_climbs", &R::thermal_climbs, "", "climbs started in thermals"),
        field("conflicts_detected", &R::conflicts_detected, "", "predicted conflicts resolved"),
        field("rrt_calls", &R::rrt_calls, "", "deconfliction planner calls"),
        field("rrt_failures", &R::rrt_failures, "", "resolutions that found no plan (fallbacks included)"),
        field("rrt_fallbacks", &R::rrt_fallbacks, "", "... of which flew the safe fallback"),
        field("separation_losses", &R::separation_losses, "",
              "losses in the simulated flight (pairs, each episode once)"),
        field("closest_approach_m", &R::closest_approach_m, "m",
              "smallest horizontal distance between two UAVs closer than the vertical minimum "
              "(NaN: never that close)"),
        field("area_excursions", &R::area_excursions, "", "flights out of the mission area (per UAV, each once)"),
        field("excursions_unavoidable", &R::excursions_unavoidable, "",
              "UAVs that left the area from a start no full-bank turn could keep inside "
              "(sim/excursion_review.hpp): a first excursion no guidance could have prevented"),
        field("max_excursion_m", &R::max_excursion_m, "m", "the farthest any UAV went out of it"),
        field("wind_estimates", &R::wind_estimates, "", "wind estimates the UAVs made from their circles"),
        field("wind_estimate_error_mps", &R::wind_estimate_error_mps, "m/s",
              "their mean error against the true mean wind at the UAV's altitude (NaN: none made)")};
  }
};

/// The summary as one JSON object (enums by name); per-UAV values under "per_uav".
nlohmann::json to_json(const RunSummary& summary);

/// A readable multi-line summary for a terminal.
std::string to_text(const RunSummary& summary);

}  // namespace soarsim::sim
