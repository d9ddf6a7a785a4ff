#pragma once
// Our RRT* for one UAV in space-time (private to planner/; deconfliction.hpp
// describes it): Dubins-with-glide steering, choose-parent and rewiring among
// the k nearest (k = e (1 + 1/3) ln n, RRT*'s bound for the three-dimensional
// plane-and-heading space), and rewiring that re-flies and re-checks every
// descendant whose times change, refusing the rewire if any of them would
// become invalid. Improving stops at its budget or when it stalls; without
// believed lift, the glide from the start bounds the samples and the nodes.
// The solution is then shortcut and its waypoints relaxed, each change re-flown
// at its new times and kept only if valid and shorter.

#include <cstdint>
#include <vector>

#include "soarsim/planner/deconfliction.hpp"
#include "space_time_check.hpp"

namespace soarsim::planner {

struct RrtStarPlan {
  Trajectory trajectory;                  ///< every check step (a step ends where a segment does)
  std::vector<ManeuverSegment> maneuver;  ///< merged segments
  double length_m = 0.0;
  std::int64_t iterations = 0;
  /// (improvement iterations after the first solution, length): each improvement.
  std::vector<AnytimePoint> progress;
  std::int64_t rewires = 0;          ///< nodes moved under a shorter parent
  std::int64_t rewires_refused = 0;  ///< shorter, but a retimed descendant would have been invalid
};

/// Plans problem UAV `uav` against check's obstacles; false if nothing was found
/// within the budget (params.max_iterations, restarts, rrt_star_improve_iterations,
/// rrt_star_stall_iterations).
bool plan_rrt_star(const DeconflictionProblem& problem, const DeconflictionParams& params,
                   std::size_t uav, const SpaceTimeCheck& check, std::uint64_t seed, RrtStarPlan& out);

/// Flies problem UAV `uav` from its start through the poses `waypoints` (each
/// edge steered from where the one before ended) to its goal against check's
/// obstacles, then, if polish, shortcuts and relaxes that path as a solution of
/// plan_rrt_star is; false if the path flown is not valid or misses the goal.
bool plan_through(const DeconflictionProblem& problem, const DeconflictionParams& params, std::size_t uav,
                  const SpaceTimeCheck& check, const std::vector<Pose2>& waypoints, bool polish, RrtStarPlan& out);

}  // namespace soarsim::planner
