#include "soarsim/sim/experiments/ompl_benchmark_log.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "soarsim/sim/run_output.hpp"

namespace soarsim::sim::experiments {
namespace {

namespace fs = std::filesystem;

/// OMPL 1.5.2's PlannerStatus names, in enum order (ABORT prints as unknown).
constexpr const char* kStatusEnum =
    "status|Unknown status|Invalid start|Invalid goal|Unrecognized goal type|Timeout|"
    "Approximate solution|Exact solution|Crash|Unknown status";
constexpr int kTimeout = 4;
constexpr int kExactSolution = 6;

/// The run properties, in OMPL's order (sorted by the whole "name TYPE" line).
constexpr const char* kRunProperties[] = {
    "flyable BOOLEAN", "iterations INTEGER", "path overhead REAL", "separated BOOLEAN",
    "solution length REAL", "solved BOOLEAN", "status ENUM", "time REAL"};

std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

/// One run's values, in kRunProperties' order; an empty value is OMPL's "not measured".
std::string run_line(const PlannerOutcome& o) {
  const std::string overhead = o.path_overhead ? number(*o.path_overhead) : "";
  const std::string length = o.length_m ? number(*o.length_m) : "";
  std::ostringstream s;
  s << o.flyable << "; " << o.iterations << "; " << overhead << "; " << o.separated << "; " << length << "; "
    << o.solved << "; " << (o.solved ? kExactSolution : kTimeout) << "; " << number(o.wall_s) << "; \n";
  return s.str();
}

void write_planner(std::ostream& out, const BenchmarkPlanner& planner, std::size_t index,
                   std::span<const CaseRecord> records) {
  std::map<std::string, std::string> settings(planner.settings.begin(), planner.settings.end());  // sorted, as OMPL
  out << planner.name << "\n" << settings.size() << " common properties\n";
  for (const auto& [key, value] : settings) out << key << " = " << value << "\n";
  out << std::size(kRunProperties) << " properties for each run\n";
  for (const char* p : kRunProperties) out << p << "\n";
  out << records.size() << " runs\n";
  for (const CaseRecord& r : records) out << run_line(r.outcomes.at(index));
  out << ".\n";
}

}  // namespace

std::string ompl_benchmark_log(std::string_view case_class, std::span<const BenchmarkPlanner> planners,
                               std::span<const CaseRecord> records, const OmplLogContext& context) {
  double total_s = 0.0;
  for (const CaseRecord& r : records) {
    for (const PlannerOutcome& o : r.outcomes) total_s += o.wall_s;
  }
  std::ostringstream out;
  out << "OMPL version " << context.library_version << "\n"
      << "Experiment " << case_class << "\n"
      << "0 experiment properties\n"
      << "Running on " << context.host << "\n"
      << "Starting at " << context.date << "\n"
      << "<<<|\n" << context.setup << "\n|>>>\n"
      << "<<<|\n" << context.cpu_info << "\n|>>>\n"
      << context.seed << " is the random seed\n"
      << "0 seconds per run\n"
      << "0 MB per run\n"
      << records.size() << " runs per planner\n"
      << number(total_s) << " seconds spent to collect the data\n"
      << "1 enum type\n" << kStatusEnum << "\n"
      << planners.size() << " planners\n";
  for (std::size_t k = 0; k < planners.size(); ++k) write_planner(out, planners[k], k, records);
  return out.str();
}

std::string ompl_log_path(const std::string& file, std::string_view case_class) {
  const fs::path p(file);
  fs::path name = p.stem();
  name += "_";
  name += std::string(case_class);
  name += p.extension();
  return (p.parent_path() / name).string();
}

std::vector<std::string> write_ompl_benchmark_logs(const std::string& file, std::span<const BenchmarkPlanner> planners,
                                                   std::span<const CaseRecord> records,
                                                   const OmplLogContext& context) {
  std::map<std::string, std::vector<CaseRecord>> by_class;
  for (const CaseRecord& r : records) by_class[r.case_class].push_back(r);
  std::vector<std::string> written;
  for (const auto& [case_class, of] : by_class) {
    const std::string path = ompl_log_path(file, case_class);
    const std::string text = ompl_benchmark_log(case_class, planners, of, context);
    write_text_atomically(path, text);
    written.push_back(path);
  }
  return written;
}

}  // namespace soarsim::sim::experiments
