#pragma once
// The roundabout (private to planner/; deconfliction.hpp describes it): every
// UAV of a conflict passes the point where their direct paths bunch most
// keeping it on its left, at a common radius (Tomlin, Pappas and Sastry's
// roundabout maneuver for converging aircraft; for two UAVs head on, the rules
// of the air's "both turn right"). Planned one after another, each UAV gives
// way by a little; a roundabout shares the detour among all of them.

#include <optional>
#include <vector>

#include "soarsim/planner/deconfliction.hpp"

namespace soarsim::planner {

/// Where the UAVs' direct paths (straight from start to goal at the airspeed)
/// are closest together: their mean position at the time the sum of squared
/// distances to it is least, within the flight to the first goal reached. None
/// if the paths never draw together (all parallel, or only diverging).
std::optional<Vec2> roundabout_centre(const DeconflictionProblem& p);

/// The roundabout at the smallest radius (multiples, tuning::kRoundaboutRadii, of
/// the one at which the waypoints are a horizontal minimum apart) at which every UAV's path, each polished against
/// the others' in turn, is valid against the altitude, the area, the traffic
/// and each other; false if none is. out's trajectories, maneuvers and lengths
/// are set for every UAV.
bool plan_roundabout(const DeconflictionProblem& p, const DeconflictionParams& params, DeconflictionResult& out);

}  // namespace soarsim::planner
