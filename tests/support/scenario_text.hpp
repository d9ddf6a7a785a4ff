#pragma once
// A scenario written inline in a test, parsed and resolved as a file would be.

#include <string>

#include "soarsim/sim/scenario.hpp"

namespace soarsim::test {

inline sim::Scenario scenario(const std::string& text, sim::ScenarioOverrides overrides = {}) {
  return sim::resolve_scenario(sim::parse_scenario_text("test.yaml", text), overrides);
}

}  // namespace soarsim::test
