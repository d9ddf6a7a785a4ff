#pragma once
/// @file
/// FlightPlan: the message from a Local Path Planner to its Autopilot (paper §III,
/// Fig. 2). A plan is the UAV's current location followed by the waypoints to fly,
/// in order: 2 waypoints (current, PoI), 3 (current, thermal entry, exit) or
/// 4 (current, entry, exit, PoI), or longer.

#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "soarsim/common/enum_names.hpp"

#include "soarsim/common/geometry.hpp"
#include "soarsim/common/ids.hpp"

namespace soarsim::planner {

/// What the autopilot does at a waypoint.
enum class WaypointKind : std::uint8_t {
  start,          ///< the UAV's location when the plan was made (waypoint 0)
  poi,            ///< fly over a point of interest
  thermal_point,  ///< fly over a thermal point (TP1, TPc or TP2)
  thermal_entry,  ///< fly to a believed thermal's centre, then circle in it and climb
  thermal_exit,   ///< leave the thermal once at this waypoint's altitude (follows an entry)
  hold,           ///< circle at this point, without climbing, until hold_until_s
};

inline constexpr std::array<std::string_view, 6> kWaypointKindNames = {
    "start", "poi", "thermal_point", "thermal_entry", "thermal_exit", "hold"};
constexpr std::span<const std::string_view> enum_names(WaypointKind) { return kWaypointKindNames; }
constexpr std::string_view to_string(WaypointKind kind) { return name_of(kind); }

/// One waypoint. Points that move (a drifting thermal's centre) are at
/// position_m at reference_time_s and move at drift_mps.
struct Waypoint {
  WaypointKind kind = WaypointKind::poi;
  Vec3 position_m = Vec3::Zero();  ///< z: expected altitude on arrival; exit altitude for thermal_exit
  Vec2 drift_mps = Vec2::Zero();
  double reference_time_s = 0.0;
  double eta_s = 0.0;          ///< the planner's estimated time of arrival
  PointId point;               ///< poi, thermal_point
  ThermalId thermal;           ///< thermal_entry, thermal_exit
  double hold_until_s = 0.0;   ///< hold

  /// Horizontal position at time t_s.
  Vec2 horizontal_at(double t_s) const {
    return position_m.head<2>() + drift_mps * (t_s - reference_time_s);
  }
};

/// The paper's plan shapes (§III), plus the ones our planners add.
enum class PlanKind : std::uint8_t {
  to_point,           ///< current location, PoI or TP (2 waypoints)
  thermal,            ///< current location, entry, exit (3 waypoints)
  thermal_to_point,   ///< current location, entry, exit, PoI or TP (4 waypoints)
  multi,              ///< deeper plans
  hold,               ///< nothing to do or nothing reachable: circle where it is
};

inline constexpr std::array<std::string_view, 5> kPlanKindNames = {
    "to_point", "thermal", "thermal_to_point", "multi", "hold"};
constexpr std::span<const std::string_view> enum_names(PlanKind) { return kPlanKindNames; }
constexpr std::string_view to_string(PlanKind kind) { return name_of(kind); }

struct FlightPlan {
  UavId uav;
  double created_s = 0.0;
  PlanKind kind = PlanKind::hold;
  std::vector<Waypoint> waypoints;  ///< waypoints[0] is the start
};

/// Two plans fly to the same targets (kind, point, thermal) in the same order;
/// their starts and times may differ.
bool same_targets(const FlightPlan& a, const FlightPlan& b);

}  // namespace soarsim::planner
