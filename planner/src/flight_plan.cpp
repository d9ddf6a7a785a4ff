#include "soarsim/planner/flight_plan.hpp"

#include "soarsim/planner/points.hpp"

namespace soarsim::planner {

std::string_view to_string(WaypointKind kind) {
  switch (kind) {
    case WaypointKind::start: return "start";
    case WaypointKind::poi: return "poi";
    case WaypointKind::thermal_point: return "thermal_point";
    case WaypointKind::thermal_entry: return "thermal_entry";
    case WaypointKind::thermal_exit: return "thermal_exit";
    case WaypointKind::hold: return "hold";
  }
  return "?";
}

std::string_view to_string(PlanKind kind) {
  switch (kind) {
    case PlanKind::to_point: return "to_point";
    case PlanKind::thermal: return "thermal";
    case PlanKind::thermal_to_point: return "thermal_to_point";
    case PlanKind::multi: return "multi";
    case PlanKind::hold: return "hold";
  }
  return "?";
}

std::string_view to_string(PointKind kind) {
  switch (kind) {
    case PointKind::poi: return "poi";
    case PointKind::thermal_point: return "thermal_point";
  }
  return "?";
}

}  // namespace soarsim::planner
