#pragma once
/// @file
/// The simplest complete planner: every UAV flies to the nearest unvisited PoI
/// that no lower-numbered UAV has taken in the same round. It keeps the engine
/// running end to end and is the baseline the BRHS planner is compared with.

#include <span>
#include <vector>

#include "soarsim/planner/flight_plan.hpp"
#include "soarsim/planner/points.hpp"

namespace soarsim::planner {

/// Plans the given UAVs from one snapshot. A UAV with thermal points assigned flies
/// them first, in sequence (the paper's TP1, TPc, TP2). Otherwise UAVs choose in
/// ascending id among the
/// unvisited PoIs not in `reserved` (the targets of UAVs not planning now) and
/// not taken by a lower id; a UAV left with nothing holds where it is.
/// @return one plan per active UAV, in ascending id.
std::vector<FlightPlan> plan_nearest_first(double now_s, std::span<const UavReport> uavs,
                                           std::span<const MissionPoint> points,
                                           std::span<const PointId> reserved = {});

}  // namespace soarsim::planner
