#include "soarsim/planner/nearest_first.hpp"

#include <algorithm>
#include <limits>
#include <optional>

namespace soarsim::planner {
namespace {

Waypoint start_waypoint(const UavReport& uav) {
  Waypoint w;
  w.kind = WaypointKind::start;
  w.position_m = uav.position_m;
  w.reference_time_s = uav.t_s;
  w.eta_s = uav.t_s;
  return w;
}

FlightPlan hold_plan(double now_s, const UavReport& uav) {
  Waypoint hold = start_waypoint(uav);
  hold.kind = WaypointKind::hold;
  hold.hold_until_s = std::numeric_limits<double>::infinity();
  return FlightPlan{uav.id, now_s, PlanKind::hold, {start_waypoint(uav), hold}};
}

/// The thermal points assigned to this UAV, in their sequence, as its plan; none
/// if it has none.
std::optional<FlightPlan> own_thermal_points_plan(double now_s, const UavReport& uav,
                                                  std::span<const MissionPoint> points) {
  std::vector<const MissionPoint*> own;
  for (const MissionPoint& p : points) {
    if (p.kind == PointKind::thermal_point && p.open() && p.assigned_to == uav.id) own.push_back(&p);
  }
  if (own.empty()) return std::nullopt;
  std::stable_sort(own.begin(), own.end(), [](const MissionPoint* a, const MissionPoint* b) {
    return a->thermal != b->thermal ? a->thermal < b->thermal : a->sequence < b->sequence;
  });
  FlightPlan plan{uav.id, now_s, own.size() == 1 ? PlanKind::to_point : PlanKind::multi,
                  {start_waypoint(uav)}};
  for (const MissionPoint* p : own) {
    Waypoint w;
    w.kind = WaypointKind::thermal_point;
    w.point = p->id;
    w.thermal = p->thermal;
    const Vec2 at = p->position_at(now_s);  // moving with its thermal
    w.position_m = Vec3(at.x(), at.y(), uav.position_m.z());
    w.drift_mps = p->drift_mps;
    w.reference_time_s = now_s;
    plan.waypoints.push_back(w);
  }
  return plan;
}

/// The nearest open PoI not taken; points.size() if none.
std::size_t nearest_free_poi(const Vec2& here, std::span<const MissionPoint> points,
                             const std::vector<bool>& taken) {
  std::size_t best = points.size();
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].open() || taken[i] || points[i].kind != PointKind::poi) continue;
    const double d = (points[i].position_m - here).norm();
    // Strictly nearer wins; equal distances keep the lower index.
    if (d < best_distance) {
      best_distance = d;
      best = i;
    }
  }
  return best;
}

FlightPlan poi_plan(double now_s, const UavReport& uav, const MissionPoint& poi) {
  Waypoint target;
  target.kind = WaypointKind::poi;
  target.point = poi.id;
  target.position_m = Vec3(poi.position_m.x(), poi.position_m.y(), uav.position_m.z());
  target.reference_time_s = now_s;
  return FlightPlan{uav.id, now_s, PlanKind::to_point, {start_waypoint(uav), target}};
}

}  // namespace

std::vector<FlightPlan> plan_nearest_first(double now_s, std::span<const UavReport> uavs,
                                           std::span<const MissionPoint> points,
                                           std::span<const PointId> reserved) {
  std::vector<const UavReport*> order;
  for (const UavReport& uav : uavs) {
    if (uav.active) order.push_back(&uav);
  }
  std::sort(order.begin(), order.end(),
            [](const UavReport* a, const UavReport* b) { return a->id < b->id; });

  std::vector<bool> taken(points.size(), false);
  for (std::size_t i = 0; i < points.size(); ++i) {
    taken[i] = std::find(reserved.begin(), reserved.end(), points[i].id) != reserved.end();
  }
  std::vector<FlightPlan> plans;
  plans.reserve(order.size());
  for (const UavReport* uav : order) {
    // Thermal points assigned to this UAV come first; else the nearest free PoI;
    // else hold.
    if (std::optional<FlightPlan> own = own_thermal_points_plan(now_s, *uav, points)) {
      plans.push_back(std::move(*own));
      continue;
    }
    const std::size_t best = nearest_free_poi(uav->position_m.head<2>(), points, taken);
    if (best == points.size()) {
      plans.push_back(hold_plan(now_s, *uav));
      continue;
    }
    taken[best] = true;
    plans.push_back(poi_plan(now_s, *uav, points[best]));
  }
  return plans;
}

}  // namespace soarsim::planner
