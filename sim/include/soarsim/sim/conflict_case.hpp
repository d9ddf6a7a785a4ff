#pragma once
/// @file
/// A conflict case file for soarsim resolve and bench-rrt (schema in
/// scenarios/README.md, "Conflict cases"): the UAVs in conflict with their starts
/// and goals, and optionally believed thermals, separation, glider and planner
/// settings (defaults from Table I). Loaded strictly, like scenarios.

#include <cstdint>
#include <string>

#include "soarsim/planner/deconfliction.hpp"
#include "soarsim/sim/scenario_error.hpp"

namespace soarsim::sim {

struct ConflictCase {
  std::string file;
  planner::DeconflictionProblem problem;
  planner::DeconflictionParams params;
  std::uint64_t seed = 1;
};

/// @throws ScenarioError naming file, line, column and key.
ConflictCase load_conflict_case(const std::string& path);
ConflictCase parse_conflict_case(const std::string& file, const std::string& text);

}  // namespace soarsim::sim
