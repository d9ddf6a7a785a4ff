// soarsim make-rrt-cases --out DIR [--count N] [--seed S]
// soarsim bench-rrt [--cases N] [--dir DIR] [--json] [--baseline-iterations N]
//                   [--baseline-time S] [--ompl-log FILE] [--jobs J] [--planners A,B]
//
// The deconfliction benchmark (sim/experiments/deconfliction_benchmark.hpp):
// parse the options, make the cases or run the benchmark, print, and write the
// OMPL benchmark logs (sim/experiments/ompl_benchmark_log.hpp).

#include <unistd.h>

#include <chrono>
#include <ctime>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <ompl/config.h>
#include <sstream>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "soarsim/planner/ompl_seed.hpp"
#include "soarsim/sim/experiments/deconfliction_benchmark.hpp"
#include "soarsim/sim/experiments/ompl_benchmark_log.hpp"

namespace soarsim::app {
namespace {

namespace ex = sim::experiments;

struct MakeCasesOptions {
  ex::ConflictCaseDesign design;
  std::string out = "scenarios/rrt_cases";
};

int make_cases(const MakeCasesOptions& o) {
  planner::seed_ompl(o.design.seed);  // seeded like every command that plans
  if (!output_folder_usable(o.out)) return kExitBadInput;
  const std::vector<ex::GeneratedCase> cases = ex::generate_conflict_cases(o.design);
  ex::write_conflict_cases(cases, o.out);
  std::cout << "wrote " << cases.size() << " cases to " << o.out << "\n";
  return kExitOk;
}

struct BenchRrtOptions {
  ex::DeconflictionBenchmarkParams design;
  std::vector<std::string> planners;  ///< empty: every planner of the list
  bool json = false;
  std::string ompl_log;  ///< empty: none
};

/// OMPL's global seed for bench-rrt, as every command that plans sets one (no
/// planner draws from it: each draws its case's own random numbers).
constexpr std::uint64_t kBenchRrtOmplSeed = 1;

/// The command line that gives these options, for the log's setup.
std::string command_line(const BenchRrtOptions& options) {
  const ex::DeconflictionBenchmarkParams& o = options.design;
  std::ostringstream s;
  s << "soarsim bench-rrt --dir " << o.dir << " --baseline-iterations " << o.baseline_iterations
    << " --baseline-time " << o.baseline_time_s;
  if (o.cases > 0) s << " --cases " << o.cases;
  if (o.jobs > 1) s << " --jobs " << o.jobs;
  if (!options.planners.empty()) {
    s << " --planners ";
    for (std::size_t k = 0; k < options.planners.size(); ++k) s << (k > 0 ? "," : "") << options.planners[k];
  }
  s << " --ompl-log " << options.ompl_log;
  return s.str();
}

/// /proc/cpuinfo's model name and the number of cores it lists.
std::string cpu_info() {
  std::ifstream f("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  int cores = 0;
  while (std::getline(f, line)) {
    if (line.rfind("processor", 0) == 0) ++cores;
    if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos) model = line.substr(line.find(':') + 2);
  }
  return model + ", " + std::to_string(cores) + " cores";
}

ex::OmplLogContext log_context(const BenchRrtOptions& options, std::time_t started) {
  ex::OmplLogContext c;
  c.library_version = std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
                      std::to_string(OMPL_PATCH_VERSION);
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) == 0 && host[0] != '\0') c.host = host;
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&started));
  c.date = date;
  c.setup = command_line(options);
  c.cpu_info = cpu_info();
  c.seed = kBenchRrtOmplSeed;
  return c;
}

void print_markdown(std::size_t files, const std::string& dir, const ex::DeconflictionStatistics& s,
                    const std::vector<ex::AnytimeRow>& anytime) {
  std::cout << "soarsim bench-rrt: " << files << " cases from " << dir << "\n\n"
            << "All cases:\n\n"
            << ex::kOverallTableBegin << ex::deconfliction_markdown_table(s.overall) << ex::kOverallTableEnd
            << "\n\nBy class:\n\n"
            << ex::deconfliction_class_table(s);
  if (anytime.empty()) return;  // its planner was not run
  std::cout << "\nAnytime curve of " << ex::kAnytimePlanner
            << " (mean path overhead over the solved cases, all UAVs' lengths summed):\n\n"
            << ex::anytime_markdown_table(anytime);
}

void print_failures(const std::vector<ex::CaseRecord>& records, const std::vector<std::string>& names) {
  std::cout << "\nCases not solved flyably and separated, and why (from the data):\n\n"
            << ex::failures_markdown_table(records, names);
}

/// The planners named in `wanted` (all when it is empty), in the list's order;
/// false, with the error printed, if a name is not in the list.
bool select_planners(std::vector<ex::BenchmarkPlanner> all, const std::vector<std::string>& wanted,
                     std::vector<ex::BenchmarkPlanner>& out) {
  for (const std::string& name : wanted) {
    if (std::none_of(all.begin(), all.end(), [&](const ex::BenchmarkPlanner& p) { return p.name == name; })) {
      std::string known;
      for (const ex::BenchmarkPlanner& p : all) {
        if (!known.empty()) known += ", ";
        known += p.name;
      }
      print_error("--planners: no planner named '" + name + "' (the planners: " + known + ")");
      return false;
    }
  }
  for (ex::BenchmarkPlanner& p : all) {
    if (wanted.empty() || std::find(wanted.begin(), wanted.end(), p.name) != wanted.end()) out.push_back(std::move(p));
  }
  return true;
}

int bench_rrt(const BenchRrtOptions& options) {
  const ex::DeconflictionBenchmarkParams& o = options.design;
  std::error_code ec;  // a symlink loop is bad input, not an exception
  if (!std::filesystem::is_directory(o.dir, ec)) {
    print_error("--dir: " + o.dir + (ec ? ": " + ec.message() : std::string(" is not a folder")));
    return kExitBadInput;
  }
  const std::size_t files = ex::conflict_case_files(o.dir, o.cases).size();
  if (files == 0) {
    print_error("--dir: " + o.dir + " has no conflict cases (*.yaml)");
    return kExitBadInput;
  }
  // The logs are FILE's stem, _CLASS, FILE's extension, in FILE's folder (made if missing).
  if (!options.ompl_log.empty() && std::filesystem::is_directory(options.ompl_log, ec)) {
    print_error("--ompl-log: " + options.ompl_log + " is a folder");
    return kExitBadInput;
  }
  std::vector<ex::BenchmarkPlanner> planners;
  if (!select_planners(ex::benchmark_planners(o), options.planners, planners)) return kExitBadInput;
  planner::seed_ompl(kBenchRrtOmplSeed);
  const std::time_t started = std::time(nullptr);
  std::vector<std::string> names;
  for (const ex::BenchmarkPlanner& p : planners) names.push_back(p.name);
  const std::vector<ex::CaseRecord> records = ex::run_deconfliction_benchmark(o, planners);
  const ex::DeconflictionStatistics statistics = ex::deconfliction_statistics(records, names);
  const auto named = std::find(names.begin(), names.end(), ex::kAnytimePlanner);
  std::vector<ex::AnytimeRow> anytime;  // none without the anytime planner
  if (named != names.end()) anytime = ex::anytime_curve(records, static_cast<std::size_t>(named - names.begin()));
  if (!options.ompl_log.empty()) ex::write_ompl_benchmark_logs(options.ompl_log, planners, records, log_context(options, started));
  if (options.json) {
    std::cout << ex::to_json(statistics, anytime).dump() << "\n";
  } else {
    print_markdown(files, o.dir, statistics, anytime);
    print_failures(records, names);
  }
  return kExitOk;
}

}  // namespace

Command add_make_rrt_cases_command(CLI::App& app) {
  auto options = std::make_shared<MakeCasesOptions>();
  CLI::App* cmd = app.add_subcommand("make-rrt-cases", "Generate the deconfliction benchmark's conflict cases.");
  cmd->add_option("--out", options->out, "Folder (default scenarios/rrt_cases)");
  cmd->add_option("--count", options->design.count, "Number of cases (default 180: 120 classic, 12 per harder class)")
      ->check(CLI::Range(1, 100000));
  add_seed_option(*cmd, options->design.seed, "Seed (default 1)");
  return [options] { return make_cases(*options); };
}

Command add_bench_rrt_command(CLI::App& app) {
  auto options = std::make_shared<BenchRrtOptions>();
  ex::DeconflictionBenchmarkParams& d = options->design;
  CLI::App* cmd = app.add_subcommand("bench-rrt", "Benchmark the deconfliction planners on the conflict cases.");
  cmd->add_option("--cases", d.cases, "Use the first N cases (default all)")->check(CLI::Range(1, 100000));
  cmd->add_option("--dir", d.dir, "Folder of cases (default scenarios/rrt_cases)");
  cmd->add_flag("--json", options->json, "Print the results as one JSON object");
  cmd->add_option("--baseline-iterations", d.baseline_iterations,
                  "paper_rrtstar (the paper's planner, for comparison): OMPL iterations per UAV (default 2000)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{100000000}));
  cmd->add_option("--baseline-time", d.baseline_time_s,
                  "paper_rrtstar: also stop at this wall time per UAV, as the paper did (not reproducible; "
                  "default 0: no budget)")
      ->check(finite_number())
      ->check(CLI::Range(0.0, 3600.0));
  cmd->add_option("--jobs", d.jobs,
                  "Cases solved at once, on this many threads (default 1); only the times depend on it")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--planners", options->planners,
                  "Run only these planners (comma-separated names, as in the tables; default all)")
      ->delimiter(',');
  cmd->add_option("--ompl-log", options->ompl_log,
                  "Also write OMPL benchmark logs, one per case class: FILE's stem, _CLASS, FILE's extension");
  return [options] { return bench_rrt(*options); };
}

}  // namespace soarsim::app
