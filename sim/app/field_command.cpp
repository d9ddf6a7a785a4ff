// soarsim field SCENARIO.yaml --time T [--altitude Z] [--seed N] [--out FILE.h5]

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "soarsim/sim/run_output.hpp"
#include "soarsim/sim/scenario.hpp"
#include "soarsim/thermals/truth/field.hpp"

namespace soarsim::app {
namespace {

struct FieldOptions {
  std::string scenario;
  double time_s = 0.0;
  std::optional<double> altitude_m;
  std::optional<std::uint64_t> seed;
  std::string out;
};

int field(const FieldOptions& o) {
  const sim::Scenario scenario = sim::load_scenario(o.scenario, {o.seed, std::nullopt});
  if (!output_file_usable(o.out)) return kExitBadInput;
  const sim::EnvironmentParams& env = scenario.environment;
  const double cells = sim::wind_map_cells(env);
  if (cells > sim::kMaxWindMapCells) {
    std::ostringstream m;
    m << o.scenario << ": environment.cell_size_m: the wind map would have " << cells << " cells, at most "
      << sim::kMaxWindMapCells << " (a larger cell, or a smaller area)";
    print_error(m.str());
    return kExitBadInput;
  }
  thermals::truth::ThermalField field(scenario.thermals.field, scenario.initial_thermals,
                                      scenario.field_seed());
  field.advance_to(o.time_s);
  const double z = o.altitude_m ? *o.altitude_m : scenario.uavs.z_m;
  std::string out = o.out;
  if (out.empty()) {
    std::ostringstream name;
    name << std::filesystem::path(o.scenario).stem().string() << "_field_t" << o.time_s << ".h5";
    out = (std::filesystem::path("results") / "runs" / name.str()).string();
  }
  sim::write_field_file(out, scenario, field, o.time_s, z);
  std::size_t alive = 0;
  for (const auto& th : field.living()) alive += th.alive_at(o.time_s);
  std::cout << "wind map at t = " << o.time_s << " s, z = " << z << " m: " << alive
            << " thermals alive, " << field.ever_lived().size() << " born so far\n"
            << "output      " << out << "\n";
  return kExitOk;
}

}  // namespace

Command add_field_command(CLI::App& app) {
  auto options = std::make_shared<FieldOptions>();
  CLI::App* cmd = app.add_subcommand(
      "field", "Write the true wind map of a scenario's thermal field at one time.");
  cmd->add_option("scenario", options->scenario, "Scenario file (YAML)")->required();
  cmd->add_option("--time", options->time_s, "Simulated time T (s)")
      ->required()
      ->check(finite_number())
      ->check(CLI::Range(0.0, 1e7));
  cmd->add_option("--altitude", options->altitude_m,
                  "Altitude of the map (m; default: the scenario's uavs.z_m)")
      ->check(finite_number())
      ->check(CLI::Range(0.0, 2e4));
  add_seed_option(*cmd, options->seed, "Override simulation.seed");
  cmd->add_option("--out", options->out,
                  "Output HDF5 file (default: results/runs/<scenario name>_field_t<T>.h5)");
  return [options] { return field(*options); };
}

}  // namespace soarsim::app
