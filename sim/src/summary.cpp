#include "soarsim/sim/summary.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <type_traits>

#include "soarsim/common/enum_names.hpp"

namespace soarsim::sim {

namespace {

/// A record's fields as JSON members (enums by name, ids by value).
template <class R>
nlohmann::json record_json(const R& record) {
  nlohmann::json out = nlohmann::json::object();
  for_each_value(record, [&](const FieldInfo& f, const auto& value) {
    using M = std::decay_t<decltype(value)>;
    if constexpr (std::is_enum_v<M>) {
      out[std::string(f.name)] = std::string(name_of(value));
    } else if constexpr (StrongId<M>) {
      out[std::string(f.name)] = value.value();
    } else {
      out[std::string(f.name)] = value;
    }
  });
  return out;
}

}  // namespace

nlohmann::json to_json(const RunSummary& s) {
  nlohmann::json out = record_json(s);
  nlohmann::json per_uav = nlohmann::json::array();
  for (const UavSummary& u : s.per_uav) per_uav.push_back(record_json(u));
  out["per_uav"] = per_uav;
  return out;
}

std::string to_text(const RunSummary& s) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "mission     %s (%s)\n",
                s.mission_complete ? "complete" : "NOT complete",
                std::string(name_of(s.end_reason)).c_str());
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
                "separation %lld conflicts, %lld resolutions (%lld failed, %lld fallbacks); %lld losses in flight\n",
                static_cast<long long>(s.conflicts_detected), static_cast<long long>(s.rrt_calls),
                static_cast<long long>(s.rrt_failures), static_cast<long long>(s.rrt_fallbacks),
                static_cast<long long>(s.separation_losses));
  out << line;
  if (std::isnan(s.closest_approach_m)) {
    std::snprintf(line, sizeof line, "            closest approach: never within the vertical minimum");
  } else {
    std::snprintf(line, sizeof line, "            closest approach %.1f m", s.closest_approach_m);
  }
  out << line;
  std::snprintf(line, sizeof line, "; %lld excursions out of the area (farthest %.1f m)\n",
                static_cast<long long>(s.area_excursions), s.max_excursion_m);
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
