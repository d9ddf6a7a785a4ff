// soarsim table SWEEP_DIR [--by KEY,...] [--metrics LIST] [--against KEY=V] [--format md|csv|json]

#include <iostream>
#include <memory>

#include "commands.hpp"
#include "soarsim/sim/sweep_table.hpp"

namespace soarsim::app {
namespace {

struct TableOptions {
  std::string folder;
  std::vector<std::string> by;
  std::vector<std::string> metrics;
  std::string against;
  std::string format = "md";
};

int table(const TableOptions& o) {
  sim::TableRequest request{o.by, o.metrics, std::nullopt};
  if (!o.against.empty()) {
    const std::size_t eq = o.against.find('=');
    if (eq == std::string::npos || eq == 0) {
      print_error("--against " + o.against + ": expected KEY=VALUE, such as thermals.radius_m=80");
      return kExitBadInput;
    }
    request.against = {o.against.substr(0, eq), o.against.substr(eq + 1)};
  }
  try {
    const sim::TableResult result = sim::tabulate(sim::read_sweep_table(o.folder), request);
    if (o.format == "json") {
      std::cout << sim::table_json(result).dump() << "\n";
    } else if (o.format == "csv") {
      std::cout << sim::table_csv(result);
    } else {
      std::cout << sim::table_markdown(result);
    }
  } catch (const sim::SweepTableError& e) {
    print_error(e.what());
    return kExitBadInput;
  }
  return kExitOk;
}

}  // namespace

Command add_table_command(CLI::App& app) {
  auto o = std::make_shared<TableOptions>();
  CLI::App* cmd = app.add_subcommand(
      "table", "Statistics of a sweep by group: count, mean, sd, 95 % CI (Student t), median; paired differences.");
  cmd->add_option("sweep", o->folder, "A sweep's output folder (its summary.csv)")->required();
  cmd->add_option("--by", o->by, "Group by these columns (default: the swept keys and uavs)")->delimiter(',');
  cmd->add_option("--metrics", o->metrics,
                  "Summary columns (default: elapsed_s, thermals_detected, mission_complete, separation_losses)")
      ->delimiter(',');
  cmd->add_option("--against", o->against,
                  "Also the paired difference of every group from the group with KEY=V (KEY one of --by)");
  cmd->add_option("--format", o->format, "md (default), csv or json")->check(CLI::IsMember({"md", "csv", "json"}));
  return [o] { return table(*o); };
}

}  // namespace soarsim::app
