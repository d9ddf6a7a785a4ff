// soarsim schema [--markdown | --json] [--scenario]

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "soarsim/sim/scenario_schema.hpp"
#include "soarsim/sim/schema.hpp"

namespace soarsim::app {
namespace {

struct SchemaOptions {
  bool markdown = false;
  bool json = false;
  bool scenario = false;
};

int scenario_schema(const SchemaOptions& o) {
  const std::vector<sim::SectionDoc>& s = sim::scenario_schema();
  if (o.json) {
    std::cout << sim::scenario_schema_json(s).dump(2) << "\n";
  } else if (o.markdown) {
    std::cout << sim::scenario_schema_markdown(s);
  } else {
    std::cout << sim::scenario_schema_text(s);
  }
  return kExitOk;
}

int schema(const SchemaOptions& o) {
  if (o.scenario) return scenario_schema(o);
  const std::vector<sim::ObjectSchema>& s = sim::run_file_schema();
  if (o.json) {
    std::cout << sim::to_json(s).dump(2) << "\n";
  } else if (o.markdown) {
    std::cout << sim::to_markdown(s);
  } else {
    std::cout << sim::to_text(s);
  }
  return kExitOk;
}

}  // namespace

Command add_schema_command(CLI::App& app) {
  auto options = std::make_shared<SchemaOptions>();
  CLI::App* cmd = app.add_subcommand(
      "schema",
      "Print the run file's layout (every dataset and attribute) or, with --scenario, every "
      "scenario key: with units, ranges, defaults and meanings.");
  CLI::Option* md = cmd->add_flag("--markdown", options->markdown,
                                  "As README's (or scenarios/README.md's) markdown tables");
  cmd->add_flag("--scenario", options->scenario, "The scenario file's keys instead of the run file's");
  cmd->add_flag("--json", options->json, "As JSON (for scripts)")->excludes(md);
  return [options] { return schema(*options); };
}

}  // namespace soarsim::app
