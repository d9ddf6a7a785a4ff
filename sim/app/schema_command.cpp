// soarsim schema [--markdown | --json] [--scenario]

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "soarsim/sim/schema.hpp"

namespace soarsim::app {
namespace {

struct SchemaOptions {
  bool markdown = false;
  bool json = false;
};

int schema(const SchemaOptions& o) {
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
      "schema", "Print the run file's layout: every dataset and attribute, with units and meanings.");
  CLI::Option* md = cmd->add_flag("--markdown", options->markdown, "As README's markdown table");
  cmd->add_flag("--json", options->json, "As JSON (for scripts)")->excludes(md);
  return [options] { return schema(*options); };
}

}  // namespace soarsim::app
