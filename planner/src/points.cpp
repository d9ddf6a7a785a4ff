#include "soarsim/planner/points.hpp"

#include <algorithm>
#include <limits>

namespace soarsim::planner {

PointId MissionPoints::add_poi(const Vec2& position_m) {
  MissionPoint p;
  p.id = ids_.next();
  p.kind = PointKind::poi;
  p.position_m = position_m;
  points_.push_back(p);
  ++unvisited_pois_;
  return p.id;
}

std::array<PointId, 3> MissionPoints::add_thermal_points(ThermalId thermal,
                                                        const std::array<Vec2, 3>& points,
                                                        const Vec2& drift_mps, UavId uav,
                                                        double t_s) {
  std::array<PointId, 3> ids;
  for (int k = 0; k < 3; ++k) {
    MissionPoint p;
    p.id = ids_.next();
    p.kind = PointKind::thermal_point;
    p.position_m = points[static_cast<std::size_t>(k)];
    p.thermal = thermal;
    p.sequence = k;
    p.assigned_to = uav;
    p.created_s = t_s;
    p.drift_mps = drift_mps;
    points_.push_back(p);
    ids[static_cast<std::size_t>(k)] = p.id;
  }
  return ids;
}

std::vector<PointId> MissionPoints::drop_thermal_points(ThermalId thermal) {
  std::vector<PointId> dropped;
  for (MissionPoint& p : points_) {
    if (p.kind == PointKind::thermal_point && p.thermal == thermal && p.open()) {
      p.dropped = true;
      dropped.push_back(p.id);
    }
  }
  return dropped;
}

MissionPoints::Expired MissionPoints::expire_thermal_points(double t_s, double max_age_s) {
  Expired out;
  for (MissionPoint& p : points_) {
    if (p.kind != PointKind::thermal_point || !p.open() || t_s < p.created_s + max_age_s) continue;
    p.dropped = true;
    out.points.push_back(p.id);
    if (std::find(out.thermals.begin(), out.thermals.end(), p.thermal) == out.thermals.end()) {
      out.thermals.push_back(p.thermal);
    }
  }
  return out;
}

double MissionPoints::next_thermal_point_expiry_s(double max_age_s) const {
  double next = std::numeric_limits<double>::infinity();
  for (const MissionPoint& p : points_) {
    if (p.kind == PointKind::thermal_point && p.open()) next = std::min(next, p.created_s + max_age_s);
  }
  return next;
}

void MissionPoints::visit(std::size_t index, double t_s, UavId uav) {
  MissionPoint& p = points_.at(index);
  p.visited = true;
  p.visited_s = t_s;
  p.visitor = uav;
  if (p.kind == PointKind::poi) --unvisited_pois_;
}

}  // namespace soarsim::planner
