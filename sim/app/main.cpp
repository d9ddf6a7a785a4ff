// soarsim: cooperative soaring simulator. See README.md.

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <map>

#include "commands.hpp"
#include "soarsim/planner/ompl_seed.hpp"
#include "soarsim/sim/run_output.hpp"
#include "soarsim/sim/scenario_error.hpp"

int main(int argc, char** argv) {
  using namespace soarsim;
  planner::silence_ompl_log();  // OMPL would print on stdout
  CLI::App app{
      "soarsim: a deterministic simulator of cooperative soaring gliders (thermal detection,\n"
      "cooperative mission planning and RRT* deconfliction). Exit status: 0 success,\n"
      "2 usage or bad input, 1 runtime failure.",
      "soarsim"};
  app.set_version_flag("--version", std::string("soarsim ") + sim::version());
  app.require_subcommand(1);
  app.fallthrough(false);

  std::map<const CLI::App*, app::Command> commands;
  const auto add = [&](app::Command (*make)(CLI::App&)) {
    app::Command run = make(app);
    commands[app.get_subcommands({}).back()] = std::move(run);
  };
  add(&app::add_run_command);
  add(&app::add_sweep_command);
  add(&app::add_field_command);
  add(&app::add_resolve_command);
  add(&app::add_bench_detect_command);
  add(&app::add_bench_rrt_command);
  add(&app::add_make_rrt_cases_command);
  add(&app::add_digest_command);
  add(&app::add_schema_command);
  add(&app::add_igc_command);
  add(&app::add_real_flights_command);
  add(&app::add_table_command);
  add(&app::add_stress_command);
  add(&app::add_view_command);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app::print_error(std::string(e.what()) + " (see soarsim --help)");
    return app::kExitBadInput;
  }

  try {
    for (const auto& [sub, run] : commands) {
      if (sub->parsed()) return run();
    }
  } catch (const sim::ScenarioError& e) {
    app::print_error(e.what());
    return app::kExitBadInput;
  } catch (const std::exception& e) {
    app::print_error(e.what());
    return app::kExitRuntimeFailure;
  }
  return app::kExitBadInput;
}
