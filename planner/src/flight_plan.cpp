#include "soarsim/planner/flight_plan.hpp"

namespace soarsim::planner {

bool same_targets(const FlightPlan& a, const FlightPlan& b) {
  if (a.kind != b.kind || a.waypoints.size() != b.waypoints.size()) return false;
  for (std::size_t i = 1; i < a.waypoints.size(); ++i) {
    const Waypoint& x = a.waypoints[i];
    const Waypoint& y = b.waypoints[i];
    if (x.kind != y.kind || x.point != y.point || x.thermal != y.thermal) return false;
  }
  return true;
}

}  // namespace soarsim::planner
