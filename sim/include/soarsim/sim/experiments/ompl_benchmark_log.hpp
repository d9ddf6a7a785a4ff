#pragma once
/// @file
/// bench-rrt's results as OMPL benchmark logs: the text format of
/// ompl::tools::Benchmark::saveResultsToStream (OMPL 1.5.2), which OMPL's
/// scripts/ompl_benchmark_statistics.py turns into the SQLite database Planner
/// Arena plots. That script reads one experiment per file, so there is one log
/// per case class: an experiment named after the class, every planner of the
/// list a planner entry (its settings as common properties), one run per case,
/// with the properties time REAL (wall-clock s), solved BOOLEAN, status ENUM
/// (OMPL's PlannerStatus: Exact solution or Timeout), solution length REAL
/// (m, all UAVs; empty when unsolved), iterations INTEGER, and ours: flyable
/// BOOLEAN, separated BOOLEAN, path overhead REAL (a fraction; empty when unsolved).

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "soarsim/sim/experiments/deconfliction_benchmark.hpp"

namespace soarsim::sim::experiments {

/// What the log says about where and how the data were collected.
struct OmplLogContext {
  std::string library_version = "1.5.2";  ///< the OMPL the planners were built with
  std::string host = "UNKNOWN";           ///< one word
  std::string date;                       ///< when the benchmark started
  std::string setup;                      ///< the command line and the cases' folder
  std::string cpu_info;
  std::uint64_t seed = 1;                 ///< OMPL's seed
};

/// The log of the cases of one class (records already filtered to it).
/// @pre every record has one outcome per planner, in order.
std::string ompl_benchmark_log(std::string_view case_class, std::span<const BenchmarkPlanner> planners,
                               std::span<const CaseRecord> records, const OmplLogContext& context);

/// FILE's stem, "_", the class, FILE's extension: results/bench_rrt.log and
/// "head-on" give results/bench_rrt_head-on.log.
std::string ompl_log_path(const std::string& file, std::string_view case_class);

/// Writes one log per class present in records, each atomically; returns their
/// paths in class-name order. @throws std::runtime_error if one cannot be written.
std::vector<std::string> write_ompl_benchmark_logs(const std::string& file, std::span<const BenchmarkPlanner> planners,
                                                   std::span<const CaseRecord> records,
                                                   const OmplLogContext& context);

}  // namespace soarsim::sim::experiments
