// Runs a tiny scenario through the installed soarsim libraries.
#include <soarsim/sim/engine.hpp>
#include <soarsim/sim/scenario.hpp>

#include <iostream>

int main() {
  using namespace soarsim::sim;
  const Scenario s = resolve_scenario(
      parse_scenario_text("consumer.yaml", "uavs: {count: 1, z_m: 900}\npois: {count: 3}\n"), {});
  const RunResult r = Engine(s).run();
  std::cout << "pois_visited " << r.summary.pois_visited << "\n";
  return r.summary.pois_visited == 3 ? 0 : 1;
}
