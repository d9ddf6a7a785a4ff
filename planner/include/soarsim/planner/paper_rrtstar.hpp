#pragma once
/// @file
/// The paper's deconfliction planner, as §V describes it, for comparison with
/// ours: OMPL's geometric RRTstar (with its rewiring, unchanged) where samples are
/// drawn in the plane and the extend procedure computes heading, altitude and
/// time from the current state and the believed wind, so that every edge is
/// flyable:
///
/// - each edge is the shortest Dubins path (OMPL's DubinsStateSpace) at the
///   minimum turn radius V^2 / (g tan(max bank)) from the current state's heading;
/// - time follows from its length at constant airspeed; altitude from the glide
///   slope plus the believed vertical wind along it (the validator flies the edge
///   every check_step_s and writes the arrival's time and altitude into the new
///   state: OMPL checks every edge it adds before adding it);
/// - the paper's local (thermal) bias, and node rejection (OMPL's
///   setNewStateRejection);
/// - a goal OMPL can sample (a disc of goal_radius_m around each UAV's goal);
/// - OMPL's own RNG (seed it with seed_ompl before any OMPL object exists).
///
/// The UAVs of a conflict are planned one after another, each in (x, y, z,
/// heading, t) against the traffic and those planned before it: with a common
/// time and constant airspeed a joint state of several UAVs can only be joined
/// to another by paths of equal length, which steering between two arbitrary
/// states does not give.
///
/// OMPL warns that RRTstar expects a symmetric distance; a Dubins path is not
/// (A to B is not B to A). OMPL copes as it is written to: neighbourhoods by the
/// distance to the new state, rewiring costs computed in the rewiring direction
/// (PathLengthOptimizationObjective is then not symmetric).
///
/// Vanilla RRT* does not know that rewiring a node changes the arrival time of
/// its whole subtree: the descendants keep the times they were checked at. The
/// result is therefore re-timed from the path's lengths and checked as flown;
/// stale_edges counts the edges whose stored time was wrong.

#include <cstdint>
#include <vector>

#include "soarsim/planner/deconfliction.hpp"

namespace soarsim::planner {

struct PaperRrtStarParams {
  std::int64_t iterations = 2000;  ///< per UAV: OMPL iterations (termination checks)
  /// Also stop at this wall time per UAV, as the paper did (not reproducible); 0: never.
  double time_budget_s = 0.0;
  double range_m = 150.0;          ///< OMPL's maximum extension, Dubins length
  double goal_bias = 0.05;         ///< OMPL's goal bias
  double thermal_bias = 0.05;      ///< samples near believed thermals near the start-goal segment
  bool node_rejection = true;      ///< OMPL's setNewStateRejection
  double check_step_s = 0.25;
  double margin_m = 4.0;           ///< added to the minima, as ours
  double sample_margin_m = 400.0;  ///< samples in the start-goal box grown by this
  /// The seed of every random number OMPL draws for it: UAV a's planner, sampler
  /// and goal each get a stream of (seed, a) and nothing from OMPL's global seed,
  /// so a problem gives the same plan whatever was planned before it, on any thread.
  std::uint64_t seed = 1;
};

/// Edges the extend procedure refused, by the first limit they broke.
struct RejectedEdges {
  std::int64_t below_minimum = 0;
  std::int64_t outside_area = 0;
  std::int64_t separation = 0;
};

struct PaperRrtStarResult {
  bool solved = false;                    ///< every UAV reached its goal disc
  std::size_t unsolved_uav = 0;           ///< not solved: the UAV (index) with no path
  RejectedEdges rejected;                 ///< of the last UAV planned (the unsolved one)
  std::vector<Trajectory> trajectories;   ///< per UAV, re-timed, every check step
  std::vector<double> path_length_m;
  std::int64_t iterations = 0;            ///< all UAVs
  int stale_edges = 0;                    ///< solution edges whose stored time was wrong
  double worst_timing_error_s = 0.0;      ///< stored against re-timed arrival
};

/// @pre ompl::RNG::setSeed was called once, before any OMPL object existed, if
///      the result must be reproducible (and time_budget_s is 0).
PaperRrtStarResult paper_rrtstar(const DeconflictionProblem& problem, const PaperRrtStarParams& params);

}  // namespace soarsim::planner
