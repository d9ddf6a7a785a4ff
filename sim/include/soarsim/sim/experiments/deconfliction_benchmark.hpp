#pragma once
/// @file
/// The deconfliction benchmark (soarsim bench-rrt; paper §V and its RRT*
/// timing): a list of named planners (benchmark_planners) run on the conflict
/// cases of scenarios/rrt_cases/ (conflict_cases.hpp), every output checked the
/// same way: flyable (speed, turn rate, sink; above the minimum altitude; inside
/// the case's area) and separation kept (re-simulated every check step, against
/// the other UAVs and the committed traffic). Statistics by case class and
/// overall, and our RRT*'s anytime curve.
///
/// Solved, flyable, separated, iterations and path overhead are deterministic;
/// the times are wall-clock and vary from run to run and machine to machine.

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "soarsim/sim/conflict_case.hpp"
#include "soarsim/sim/experiments/conflict_cases.hpp"

namespace soarsim::sim::experiments {

/// bench-rrt's design.
struct DeconflictionBenchmarkParams {
  std::string dir = "scenarios/rrt_cases";
  int cases = 0;  ///< the first this many files, in name order; 0: all
  /// paper_rrtstar's OMPL iterations per UAV (the paper's comparison).
  std::int64_t baseline_iterations = 2000;
  /// paper_rrtstar's wall-time budget per UAV, as the paper's (not reproducible); 0: none.
  double baseline_time_s = 0.0;
  /// Cases solved at once, on this many threads. Every outcome but the times is
  /// the same for any count: each planner draws its case's own random numbers.
  int jobs = 1;
};

/// What a planner gives for one case, before it is checked.
struct PlannerRun {
  bool solved = false;
  std::vector<planner::Trajectory> trajectories;  ///< per problem UAV
  std::int64_t iterations = 0;
  std::vector<planner::AnytimePoint> progress;  ///< its anytime curve, if it gives one
  std::string why_unsolved;  ///< not solved: what the planner says (empty: nothing)
  std::string remark;        ///< solved: what else it reports (the paper's planner: stale times)
};

/// One entry of the planner list: a name (as in the tables and the OMPL log),
/// its settings (the log's common properties) and how it solves a case.
struct BenchmarkPlanner {
  std::string name;
  std::vector<std::pair<std::string, std::string>> settings;
  std::function<PlannerRun(const ConflictCase&)> solve;
};

/// ours_rrt_star (with the roundabout), ours_rrt_star_in_turn (without: RRT* for
/// one UAV after another only), ours_rrt_shortcut (the default), ours_joint,
/// ours_rrt_star_long and paper_rrtstar (planner/paper_rrtstar.hpp, iterations
/// and time budget from params): adding a planner is one entry here.
std::vector<BenchmarkPlanner> benchmark_planners(const DeconflictionBenchmarkParams& params);

/// The planner whose anytime curve bench-rrt tabulates.
inline constexpr std::string_view kAnytimePlanner = "ours_rrt_star_long";
/// ... which is ours_rrt_star_in_turn given this many improvement iterations (16x
/// the default rrt_star_improve_iterations) and no stall rule, so that its curve
/// shows what further iterations buy the tree.
inline constexpr int kAnytimeImproveIterations = 3200;

/// One planner on one case, checked the same way for every planner.
struct PlannerOutcome {
  bool solved = false;
  bool flyable = false;    ///< solved, every trajectory flyable, above the minimum altitude, in the area
  bool separated = false;  ///< solved, and the minima kept among them and the others
  double wall_s = 0.0;     ///< wall-clock time of the planner call
  /// Solved: the mean over the UAVs of (path length - direct length) / direct length.
  std::optional<double> path_overhead;
  std::optional<double> length_m;  ///< solved: the trajectories' horizontal length, all UAVs
  std::int64_t iterations = 0;
  std::vector<planner::AnytimePoint> progress;  ///< as the planner gave it
  /// Empty if solved, flyable and separated; otherwise why not, from the data
  /// (the planner's word, the first check that fails, the closest approach).
  std::string failure;
};

/// One case: its class, the sum of its UAVs' direct path lengths, and each
/// planner's outcome, in the order of the planner list.
struct CaseRecord {
  std::string file;
  std::string case_class;
  double direct_length_m = 0.0;
  std::vector<PlannerOutcome> outcomes;
};

/// The horizontal length of each UAV's direct path (predict_direct_path) until
/// it first comes within the goal radius: the one yardstick of path overhead.
std::vector<double> direct_lengths_m(const ConflictCase& conflict);

/// The checks every planner's run gets (direct_m: direct_lengths_m).
PlannerOutcome score(const planner::DeconflictionProblem& problem, const PlannerRun& run, double wall_s,
                     const std::vector<double>& direct_m);

/// The case files (*.yaml) of dir in name order, the first `limit` of them
/// (0: all). @throws std::filesystem::filesystem_error if dir cannot be read.
std::vector<std::string> conflict_case_files(const std::string& dir, int limit);

/// Solves one case with every planner, in order.
/// @pre ompl::RNG::setSeed was called once, before any OMPL object existed, if
///      paper_rrtstar's results must be reproducible.
CaseRecord benchmark_case(const ConflictCase& conflict, std::span<const BenchmarkPlanner> planners);

/// Every case of params.dir, all loaded before the first is solved, then solved
/// on params.jobs threads; the records in the files' order.
/// @throws ScenarioError naming a malformed case file. @pre as benchmark_case.
std::vector<CaseRecord> run_deconfliction_benchmark(const DeconflictionBenchmarkParams& params,
                                                    std::span<const BenchmarkPlanner> planners);

/// One planner's statistics over some cases. Rates are over all cases (0 for no
/// case); times and iterations over all cases; the overhead over the solved ones.
struct PlannerStatistics {
  std::string planner;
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
  double mean_iterations = 0.0;
};

/// The statistics of planner (an index into the outcomes) over records.
PlannerStatistics planner_statistics(std::span<const CaseRecord> records, std::size_t planner,
                                     const std::string& name);

/// Every planner's statistics over the cases of one class ("overall": all cases).
struct ClassStatistics {
  std::string case_class;
  int cases = 0;
  std::vector<PlannerStatistics> planners;  ///< in the order of the planner list
};

/// The classes in name order, each with every planner; then "overall".
struct DeconflictionStatistics {
  std::vector<ClassStatistics> classes;
  ClassStatistics overall;
};

DeconflictionStatistics deconfliction_statistics(std::span<const CaseRecord> records,
                                                 std::span<const std::string> planner_names);

/// One point of the anytime table: after a given number of iterations past the
/// first solution (0: the first solution itself), the mean over the solved cases
/// with a curve of the plan's overhead, its length (the last progress point by
/// then, all UAVs) over the case's direct length, minus 1.
struct AnytimeRow {
  std::int64_t iterations_after_first = 0;
  int cases = 0;
  double mean_overhead = 0.0;  ///< a fraction; 0 for no case
};

/// The iterations of the anytime table: 0, 50, 100, 200, ..., 3200.
std::span<const std::int64_t> anytime_iterations();
std::vector<AnytimeRow> anytime_curve(std::span<const CaseRecord> records, std::size_t planner);

/// {"classes": {class: {planner: stats}}, "overall": {planner: stats},
/// "anytime": {"planner": name, "points": [...]}}; stats have keys cases,
/// success_rate, flyable_rate, separation_rate, mean_s, std_s, median_s, p95_s
/// (wall-clock seconds), mean_overhead and mean_iterations.
nlohmann::json to_json(const DeconflictionStatistics& statistics, std::span<const AnytimeRow> anytime);

/// One row per planner: planner, cases, success, flyable, separated, mean_s,
/// std_s, median_s, p95_s (wall-clock), overhead (%; - when none solved), iterations.
std::string deconfliction_markdown_table(const ClassStatistics& statistics);
/// The same with a class column first, every class then overall.
std::string deconfliction_class_table(const DeconflictionStatistics& statistics);
/// iterations after the first solution, cases, mean overhead (%; - for no case).
std::string anytime_markdown_table(std::span<const AnytimeRow> anytime);

/// Every case a planner did not solve flyably and separated: case, class,
/// planner, why (PlannerOutcome::failure); "none" if there is none.
std::string failures_markdown_table(std::span<const CaseRecord> records,
                                    std::span<const std::string> planner_names);

/// The markers around the overall table in bench-rrt's markdown (README copies it).
inline constexpr std::string_view kOverallTableBegin = "<!-- soarsim bench-rrt overall: begin -->\n";
inline constexpr std::string_view kOverallTableEnd = "<!-- soarsim bench-rrt overall: end -->";

}  // namespace soarsim::sim::experiments
