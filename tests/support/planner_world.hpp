#pragma once
/// @file
/// What a Local Path Planner sees, for the planner's tests: the mission's points,
/// believed thermals, the Point Assigner and the Thermal Manager's slots.

#include <vector>

#include "soarsim/planner/local_path_planner.hpp"

namespace soarsim::test {

struct PlannerWorld {
  planner::MissionPoints points;
  std::vector<planner::BelievedThermal> thermals;
  planner::PointAssigner assigner{5.0};
  planner::ThermalAccess access;

  /// UAV uav's view at now from position.
  planner::PlannerView view(Vec3 position, double now = 0.0, int uav = 0) const {
    planner::PlannerView v;
    v.now_s = now;
    v.self = planner::UavReport{UavId{uav}, now, position, 0.0, true};
    v.points = points.all();
    v.thermals = thermals;
    v.assigner = &assigner;
    v.access = &access;
    return v;
  }
};

/// An identified thermal of the given strength, 80 m in radius, that never expires.
inline planner::BelievedThermal believed_thermal(int id, Vec2 centre, double strength_mps = 3.0) {
  planner::BelievedThermal t;
  t.id = ThermalId{id};
  t.identified = true;
  t.passes = 2;
  t.expires_s = 1e9;
  t.strength_mps = strength_mps;
  t.radius_m = 80.0;
  t.reference_centre_m = centre;
  return t;
}

}  // namespace soarsim::test
