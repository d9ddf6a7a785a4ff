// soarsim run SCENARIO.yaml [--seed N] [--uavs N] [--out FILE.h5] [--json]

#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "soarsim/planner/ompl_seed.hpp"
#include "soarsim/sim/engine.hpp"
#include "soarsim/sim/run_output.hpp"
#include "soarsim/sim/scenario.hpp"
#include "soarsim/sim/scenario_error.hpp"

namespace soarsim::app {

// One line whatever a file name, key or value holds.
void print_error(const std::string& message) {
  std::cerr << "soarsim: error: " << sim::printable_line(message) << "\n";
}

namespace {

struct RunOptions {
  std::string scenario;
  std::optional<std::uint64_t> seed;
  std::optional<int> uavs;
  std::string out;
  bool json = false;
};

std::string default_output_path(const std::string& scenario) {
  return (std::filesystem::path("results") / "runs" /
          (std::filesystem::path(scenario).stem().string() + ".h5"))
      .string();
}

int run(const RunOptions& o) {
  const sim::Scenario scenario = sim::load_scenario(o.scenario, {o.seed, o.uavs});
  if (!output_file_usable(o.out)) return kExitBadInput;
  planner::seed_ompl(scenario.simulation.seed);  // before the engine makes any OMPL object
  sim::Engine engine(scenario);
  const sim::RunResult result = engine.run();
  const std::string out = o.out.empty() ? default_output_path(o.scenario) : o.out;
  sim::write_run_file(out, scenario, result);
  if (o.json) {
    std::cout << sim::to_json(result.summary).dump() << "\n";
  } else {
    std::cout << "soarsim run " << o.scenario << "\n"
              << sim::to_text(result.summary) << "output      " << out << "\n";
  }
  return kExitOk;
}

}  // namespace

Command add_run_command(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run", "Run one scenario: write its HDF5 file and print a summary.");
  cmd->add_option("scenario", options->scenario, "Scenario file (YAML)")->required();
  add_seed_option(*cmd, options->seed, "Override simulation.seed");
  cmd->add_option("--uavs", options->uavs, "Override the number of UAVs");
  cmd->add_option("--out", options->out,
                  "Output HDF5 file (default: results/runs/<scenario name>.h5)");
  cmd->add_flag("--json", options->json, "Print the summary as one JSON object");
  return [options] { return run(*options); };
}

}  // namespace soarsim::app
