#pragma once
/// @file
/// The deconfliction benchmark (soarsim make-rrt-cases, soarsim bench-rrt; paper
/// §V and its RRT* timing): conflict cases generated from a seed and kept under
/// scenarios/rrt_cases/, solved by our planner with both strategies and by the
/// paper's formulation as the baseline (vanilla OMPL RRTstar on the joint space),
/// every output checked the same way: flyable (speed, turn rate, sink) and
/// separation kept (re-simulated every check step).
///
/// Solved, flyable, separated and path overhead are deterministic; the times are
/// wall-clock and vary from run to run and machine to machine.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "soarsim/common/geometry.hpp"
#include "soarsim/sim/conflict_case.hpp"

namespace soarsim::sim::experiments {

/// The kinds of conflict generated, in the order cases cycle through them.
enum class ConflictKind : std::uint8_t {
  head_on,          ///< opposite headings, a lateral offset of up to 15 m
  crossing,         ///< crossing tracks at 15 to 165 degrees
  near_miss,        ///< crossing, the second UAV 20 to 45 m behind the first at the crossing
  altitude_offset,  ///< crossing, 8 to 22 m apart vertically
  converging,       ///< 3 to 5 UAVs from a circle towards its centre
  near_thermal,     ///< crossing beside a believed thermal
};
inline constexpr int kConflictKinds = 6;

/// "head-on", "crossing", ...: as the case files' first line names them.
std::string_view to_string(ConflictKind kind);

/// make-rrt-cases' design: where and how the UAVs meet.
struct ConflictCaseDesign {
  int count = 120;
  std::uint64_t seed = 1;  ///< one stream (seed, "rrt.cases") for all the cases
  Vec2 conflict_point_m = Vec2(1500.0, 1500.0);  ///< every conflict is around it
  double leg_m = 1000.0;        ///< a UAV starts this far before the point and its goal is as far past
  double min_altitude_m = 250.0;  ///< the case's altitude is drawn in [min, max)
  double max_altitude_m = 600.0;
  /// Direct paths are predicted this long (beyond both legs at Table I airspeed)
  /// to keep only cases whose direct flights lose separation.
  double direct_horizon_s = 200.0;
};

/// One generated case: a conflict case file's text (scenarios/README.md,
/// "Conflict cases"), whose direct paths lose separation.
struct GeneratedCase {
  int index = 0;
  ConflictKind kind = ConflictKind::head_on;
  std::string file_name;  ///< case_<index, 3 digits>.yaml
  std::string text;
};

/// count cases, kind index % 6; a draw without a conflict is drawn again.
std::vector<GeneratedCase> generate_conflict_cases(const ConflictCaseDesign& design);

/// Writes each case into folder (created if needed), each file atomically.
void write_conflict_cases(std::span<const GeneratedCase> cases, const std::string& folder);

/// Whether the UAVs of a case, each flying straight to its goal, lose separation.
bool direct_paths_conflict(const ConflictCase& conflict, double horizon_s);

/// bench-rrt's design.
struct DeconflictionBenchmarkParams {
  std::string dir = "scenarios/rrt_cases";
  int cases = 0;                  ///< the first this many files, in name order; 0: all
  int baseline_iterations = 3000;  ///< RRTstar iterations per case
  double baseline_time_bound_factor = 2.0;  ///< see planner::baseline_rrtstar
};

/// One planner on one case, checked the same way for every planner.
struct PlannerOutcome {
  bool solved = false;
  bool flyable = false;    ///< solved, and every trajectory flyable
  bool separated = false;  ///< solved, and the minima kept among them and the others
  double wall_s = 0.0;     ///< wall-clock time of the planner call
  /// Solved: the mean over the UAVs of (path length - direct length) / direct length.
  std::optional<double> path_overhead;
};

/// One case: our planner with both strategies, and the baseline.
struct CaseRecord {
  std::string file;
  PlannerOutcome sequential;
  PlannerOutcome joint;
  PlannerOutcome baseline;
};

/// The case files (*.yaml) of dir in name order, the first `limit` of them
/// (0: all). @throws std::filesystem::filesystem_error if dir cannot be read.
std::vector<std::string> conflict_case_files(const std::string& dir, int limit);

/// Solves one case with the three planners.
/// @pre ompl::RNG::setSeed was called once, before any OMPL object existed, if
///      the baseline's results must be reproducible.
CaseRecord benchmark_case(const ConflictCase& conflict, const DeconflictionBenchmarkParams& params);

/// Every case of params.dir. @throws ScenarioError naming a malformed case file.
/// @pre as benchmark_case.
std::vector<CaseRecord> run_deconfliction_benchmark(const DeconflictionBenchmarkParams& params);

/// One planner's statistics over the cases. Rates are over all cases (0 for no
/// case); times over all cases; the overhead over the solved ones.
struct PlannerStatistics {
  int cases = 0;
  int solved = 0;
  int flyable = 0;
  int separated = 0;
  double success_rate = 0.0;
  double flyable_rate = 0.0;
  double separation_rate = 0.0;
  double mean_wall_s = 0.0;    ///< 0 for no case
  double std_wall_s = 0.0;     ///< sample standard deviation; 0 for fewer than two cases
  double median_wall_s = 0.0;  ///< common/statistics.hpp's quantile; 0 for no case
  double p95_wall_s = 0.0;
  double mean_overhead = 0.0;  ///< a fraction; 0 when no case was solved
};

/// Our planner with both strategies, and the baseline.
struct DeconflictionStatistics {
  PlannerStatistics sequential;
  PlannerStatistics joint;
  PlannerStatistics baseline;
};

/// The statistics of one planner, picked by member (e.g. &CaseRecord::joint).
PlannerStatistics planner_statistics(std::span<const CaseRecord> records,
                                     PlannerOutcome CaseRecord::*planner);
DeconflictionStatistics deconfliction_statistics(std::span<const CaseRecord> records);

/// {"ours_sequential", "ours_joint", "baseline_rrtstar"}, each with keys cases,
/// success_rate, flyable_rate, separation_rate, mean_s, std_s, median_s, p95_s
/// (wall-clock seconds) and mean_overhead.
nlohmann::json to_json(const DeconflictionStatistics& statistics);

/// The markdown table: one row per planner, columns planner, success, flyable,
/// separated, mean_s, std_s, median_s, p95_s (wall-clock) and overhead (%).
std::string deconfliction_markdown_table(const DeconflictionStatistics& statistics);

}  // namespace soarsim::sim::experiments
