#pragma once
/// @file
/// A conflict case file for soarsim resolve and bench-rrt (schema in
/// scenarios/README.md, "Conflict cases"): the UAVs in conflict with their starts
/// and goals, and optionally believed thermals, separation, glider and planner
/// settings (defaults from Table I), the case's class, the mission area and
/// traffic already committed to its paths. Loaded strictly, like scenarios.

#include <cstdint>
#include <string>

#include "soarsim/planner/deconfliction.hpp"
#include "soarsim/sim/scenario_error.hpp"

namespace soarsim::sim {

/// How long the direct paths are predicted, for the traffic of a case and for
/// the check that a case's direct flights lose separation (beyond both 1000 m
/// legs of a generated case at Table I airspeed).
inline constexpr double kDirectHorizon_s = 200.0;

struct ConflictCase {
  std::string file;
  std::string case_class = "unclassified";  ///< the file's `class`, for results by class
  planner::DeconflictionProblem problem;    ///< traffic, predicted, in problem.others
  planner::DeconflictionParams params;
  std::uint64_t seed = 1;
};

/// A UAV flying straight for its goal (planner::predict_path with the default
/// guidance, every params.check_step_s for kDirectHorizon_s): how the traffic
/// of a case is predicted, and how a case's UAVs would fly without a plan.
planner::PredictedPath predict_direct_path(const planner::DeconflictionUav& uav,
                                           const planner::DeconflictionProblem& problem,
                                           const planner::DeconflictionParams& params);

/// @throws ScenarioError naming file, line, column and key.
ConflictCase load_conflict_case(const std::string& path);
ConflictCase parse_conflict_case(const std::string& file, const std::string& text);

}  // namespace soarsim::sim
