#pragma once
/// @file
/// An axis-aligned rectangle in the horizontal plane: the mission area, which
/// plans (climbs and deconfliction maneuvers) keep inside.

#include "soarsim/common/geometry.hpp"

namespace soarsim::planner {

/// An axis-aligned rectangle the planned trajectories must stay in (the mission
/// area): a plan leaving it is invalid; a UAV that starts outside it may not go
/// much farther out (planner/src/space_time_check.hpp).
struct PlanarBounds {
  Vec2 min_m = Vec2::Zero();
  Vec2 max_m = Vec2::Zero();
  bool contains(const Vec2& p) const {
    return p.x() >= min_m.x() && p.y() >= min_m.y() && p.x() <= max_m.x() && p.y() <= max_m.y();
  }
  /// How far p lies outside (0 inside or on the edge).
  double distance_outside_m(const Vec2& p) const {
    return (min_m - p).cwiseMax(p - max_m).cwiseMax(0.0).norm();
  }
  /// The points at least margin_m inside: where a circle of that radius round
  /// them stays in. Along an axis narrower than twice the margin, its middle.
  PlanarBounds inset(double margin_m) const {
    PlanarBounds out;
    for (int k = 0; k < 2; ++k) {
      const double lo = min_m[k] + margin_m, hi = max_m[k] - margin_m;
      const double mid = 0.5 * (min_m[k] + max_m[k]);
      out.min_m[k] = lo <= hi ? lo : mid;
      out.max_m[k] = lo <= hi ? hi : mid;
    }
    return out;
  }
};

}  // namespace soarsim::planner
