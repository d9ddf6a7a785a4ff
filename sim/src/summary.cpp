#include "soarsim/sim/summary.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace soarsim::sim {

nlohmann::json to_json(const RunSummary& s) {
  nlohmann::json per_uav = nlohmann::json::array();
  for (const UavSummary& u : s.per_uav) {
    per_uav.push_back({{"id", u.id},
                       {"distance_m", u.distance_m},
                       {"time_climbing_s", u.time_climbing_s},
                       {"altitude_gained_m", u.altitude_gained_m},
                       {"pois_visited", u.pois_visited},
                       {"failed", u.failed},
                       {"final_z_m", u.final_z_m}});
  }
  return nlohmann::json{{"mission_complete", s.mission_complete},
                        {"elapsed_s", s.elapsed_s},
                        {"pois_total", s.pois_total},
                        {"pois_visited", s.pois_visited},
                        {"min_altitude_m", s.min_altitude_m},
                        {"wall_s", s.wall_s},
                        {"seed", s.seed},
                        {"uavs", s.uavs},
                        {"uavs_failed", s.uavs_failed},
                        {"sim_time_s", s.sim_time_s},
                        {"steps", s.steps},
                        {"end_reason", s.end_reason},
                        {"detections", s.detections},
                        {"thermals_detected", s.thermals_detected},
                        {"thermals_identified", s.thermals_identified},
                        {"false_detections", s.false_detections},
                        {"thermal_beliefs", s.thermal_beliefs},
                        {"planner_calls", s.planner_calls},
                        {"planner_median_us", s.planner_median_us},
                        {"planner_p99_us", s.planner_p99_us},
                        {"reassignments", s.reassignments},
                        {"thermal_climbs", s.thermal_climbs},
                        {"conflicts_detected", s.conflicts_detected},
                        {"rrt_calls", s.rrt_calls},
                        {"rrt_failures", s.rrt_failures},
                        {"separation_losses", s.separation_losses},
                        {"per_uav", per_uav}};
}

std::string to_text(const RunSummary& s) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "mission     %s (%s)\n",
                s.mission_complete ? "complete" : "NOT complete", s.end_reason.c_str());
  out << line;
  std::snprintf(line, sizeof line, "elapsed     %.1f s (%.1f min); simulated %.1f s in %lld steps\n",
                s.elapsed_s, s.elapsed_s / 60.0, s.sim_time_s, static_cast<long long>(s.steps));
  out << line;
  std::snprintf(line, sizeof line, "PoIs        %lld of %lld visited\n",
                static_cast<long long>(s.pois_visited), static_cast<long long>(s.pois_total));
  out << line;
  std::snprintf(line, sizeof line, "UAVs        %lld, %lld failed; lowest altitude %.1f m\n",
                static_cast<long long>(s.uavs), static_cast<long long>(s.uavs_failed),
                s.min_altitude_m);
  out << line;
  std::snprintf(line, sizeof line,
                "thermals    %lld detected, %lld identified (%lld passes, %lld false)\n",
                static_cast<long long>(s.thermals_detected),
                static_cast<long long>(s.thermals_identified),
                static_cast<long long>(s.detections), static_cast<long long>(s.false_detections));
  out << line;
  std::snprintf(line, sizeof line,
                "planner     %lld calls, median %.1f us, p99 %.1f us; %lld climbs, %lld reassignments\n",
                static_cast<long long>(s.planner_calls), s.planner_median_us, s.planner_p99_us,
                static_cast<long long>(s.thermal_climbs), static_cast<long long>(s.reassignments));
  out << line;
  std::snprintf(line, sizeof line,
                "separation %lld conflicts, %lld resolutions (%lld failed); %lld losses in flight\n",
                static_cast<long long>(s.conflicts_detected), static_cast<long long>(s.rrt_calls),
                static_cast<long long>(s.rrt_failures), static_cast<long long>(s.separation_losses));
  out << line;
  out << "  uav  distance_km  climbing_s  gained_m  pois  final_z_m\n";
  for (const UavSummary& u : s.per_uav) {
    std::snprintf(line, sizeof line, "  %3lld  %11.2f  %10.1f  %8.1f  %4lld  %9.1f%s\n",
                  static_cast<long long>(u.id), u.distance_m / 1000.0, u.time_climbing_s,
                  u.altitude_gained_m, static_cast<long long>(u.pois_visited), u.final_z_m,
                  u.failed ? "  FAILED" : "");
    out << line;
  }
  std::snprintf(line, sizeof line, "seed        %llu; wall time %.3f s\n",
                static_cast<unsigned long long>(s.seed), s.wall_s);
  out << line;
  return out.str();
}

}  // namespace soarsim::sim
