#pragma once
/// @file
/// Points to visit (paper §III, Mission Planner and Point Assigner): PoIs set by
/// the operator and TPs generated from detections. Their positions and whether
/// they have been visited are shared knowledge of the whole team.

#include <cstdint>
#include <string_view>
#include <vector>

#include "soarsim/common/geometry.hpp"
#include "soarsim/common/ids.hpp"

namespace soarsim::planner {

enum class PointKind : std::uint8_t {
  poi,            ///< point of interest, set by the operator
  thermal_point,  ///< TP1, TPc or TP2 of a detected thermal
};

std::string_view to_string(PointKind kind);

struct MissionPoint {
  PointId id;
  PointKind kind = PointKind::poi;
  Vec2 position_m = Vec2::Zero();
  bool visited = false;
  double visited_s = 0.0;
  UavId visitor;
};

/// What the Autopilot reports of its UAV (paper Fig. 2), the planners' view of it.
struct UavReport {
  UavId id;
  double t_s = 0.0;
  Vec3 position_m = Vec3::Zero();
  double heading_rad = 0.0;
  bool active = true;  ///< false once failed or out of the mission
};

}  // namespace soarsim::planner
