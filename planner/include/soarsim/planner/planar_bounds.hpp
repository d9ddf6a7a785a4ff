#pragma once
/// @file
/// An axis-aligned rectangle in the horizontal plane: the mission area, which
/// plans (climbs and deconfliction maneuvers) keep inside.

#include "soarsim/common/geometry.hpp"

namespace soarsim::planner {

/// An axis-aligned rectangle the planned trajectories must stay in (the mission
/// area): a plan leaving it is invalid, except for a UAV that starts outside it,
/// for which the area is not a constraint.
struct PlanarBounds {
  Vec2 min_m = Vec2::Zero();
  Vec2 max_m = Vec2::Zero();
  bool contains(const Vec2& p) const {
    return p.x() >= min_m.x() && p.y() >= min_m.y() && p.x() <= max_m.x() && p.y() <= max_m.y();
  }
};

}  // namespace soarsim::planner
