// soarsim make-rrt-cases --out DIR [--count N] [--seed S]
// soarsim bench-rrt [--cases N] [--dir DIR] [--json] [--baseline-iterations N]
//
// The deconfliction benchmark (sim/experiments/deconfliction_benchmark.hpp):
// parse the options, make the cases or run the benchmark, print.


#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "soarsim/planner/ompl_seed.hpp"
#include "soarsim/sim/experiments/deconfliction_benchmark.hpp"

namespace soarsim::app {
namespace {

namespace ex = sim::experiments;

struct MakeCasesOptions {
  ex::ConflictCaseDesign design;
  std::string out = "scenarios/rrt_cases";
};

int make_cases(const MakeCasesOptions& o) {
  planner::seed_ompl(o.design.seed);  // seeded like every command that plans
  if (std::filesystem::exists(o.out) && !std::filesystem::is_directory(o.out)) {
    print_error("--out: " + o.out + " exists and is not a folder");
    return kExitBadInput;
  }
  const std::vector<ex::GeneratedCase> cases = ex::generate_conflict_cases(o.design);
  ex::write_conflict_cases(cases, o.out);
  std::cout << "wrote " << cases.size() << " cases to " << o.out << "\n";
  return kExitOk;
}

struct BenchRrtOptions {
  ex::DeconflictionBenchmarkParams design;
  bool json = false;
};

/// OMPL's seed for bench-rrt: the baseline's samples.
constexpr std::uint64_t kBenchRrtOmplSeed = 1;

int bench_rrt(const BenchRrtOptions& options) {
  const ex::DeconflictionBenchmarkParams& o = options.design;
  if (!std::filesystem::is_directory(o.dir)) {
    print_error("--dir: " + o.dir + " is not a folder");
    return kExitBadInput;
  }
  const std::size_t files = ex::conflict_case_files(o.dir, o.cases).size();
  if (files == 0) {
    print_error("--dir: " + o.dir + " has no conflict cases (*.yaml)");
    return kExitBadInput;
  }
  // Every case has its own planner seed; OMPL's, which the baseline draws from, is
  // the benchmark's.
  planner::seed_ompl(kBenchRrtOmplSeed);
  const std::vector<ex::CaseRecord> records = ex::run_deconfliction_benchmark(o);
  const ex::DeconflictionStatistics statistics = ex::deconfliction_statistics(records);
  if (options.json) {
    std::cout << ex::to_json(statistics).dump() << "\n";
  } else {
    std::cout << "soarsim bench-rrt: " << files << " cases from " << o.dir << "\n\n"
              << ex::deconfliction_markdown_table(statistics);
  }
  return kExitOk;
}

}  // namespace

Command add_make_rrt_cases_command(CLI::App& app) {
  auto options = std::make_shared<MakeCasesOptions>();
  CLI::App* cmd = app.add_subcommand("make-rrt-cases", "Generate the deconfliction benchmark's conflict cases.");
  cmd->add_option("--out", options->out, "Folder (default scenarios/rrt_cases)");
  cmd->add_option("--count", options->design.count, "Number of cases (default 120)")->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", options->design.seed, "Seed (default 1)");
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
                  "RRTstar iterations per case for the baseline (default 3000)")
      ->check(CLI::Range(1, 10000000));
  return [options] { return bench_rrt(*options); };
}

}  // namespace soarsim::app
