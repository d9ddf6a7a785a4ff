#include "soarsim/sim/scenario_schema.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "soarsim/sim/conflict_case.hpp"
#include "soarsim/sim/scenario.hpp"
#include "support/temp_dir.hpp"

namespace soarsim::sim {
namespace {

TEST(ScenarioSchema, ReadmeKeyTablesMatchTheCommand) {
  const char* source = std::getenv("SOARSIM_SOURCE_DIR");
  ASSERT_NE(source, nullptr);
  const std::string readme = test::read_text(std::string(source) + "/scenarios/README.md");
  const std::string begin = "<!-- soarsim schema --scenario --markdown: begin -->\n";
  const std::string end = "<!-- soarsim schema --scenario --markdown: end -->";
  const auto b = readme.find(begin);
  const auto e = readme.find(end);
  ASSERT_NE(b, std::string::npos) << "scenarios/README.md has no begin marker";
  ASSERT_NE(e, std::string::npos) << "scenarios/README.md has no end marker";
  const std::string in_readme = readme.substr(b + begin.size(), e - b - begin.size());
  EXPECT_EQ(in_readme, scenario_schema_markdown(scenario_schema()))
      << "scenarios/README.md's key tables differ from the parameter tables; regenerate them:\n"
         "  scripts/update-readme-schema.sh";
}

/// The keys a section's reader accepts, from its unknown-key message.
std::set<std::string> keys_the_reader_accepts(const std::string& section) {
  try {
    parse_scenario_text("s.yaml", section + ": {no_such_key: 1}\n");
  } catch (const ScenarioError& e) {
    const std::string& m = e.message();
    const std::string lead = "expected one of: ";
    const auto from = m.find(lead);
    if (from == std::string::npos) return {"(" + m + ")"};
    std::set<std::string> keys;
    std::istringstream list(m.substr(from + lead.size(), m.rfind(')') - from - lead.size()));
    for (std::string k; std::getline(list, k, ',');) keys.insert(k.substr(k.find_first_not_of(' ')));
    return keys;
  }
  return {};
}

TEST(ScenarioSchema, ListsExactlyTheKeysEachSectionReads) {
  for (const SectionDoc& section : scenario_schema()) {
    std::set<std::string> documented;
    for (const KeyDoc& k : section.keys) {
      const std::string rest = k.key.substr(section.name.size() + 1);
      documented.insert(rest.substr(0, rest.find('.')));  // detection.ekf.x: the key ekf
    }
    EXPECT_EQ(documented, keys_the_reader_accepts(section.name)) << section.name;
  }
}

TEST(ScenarioSchema, DefaultsAreTableI) {
  std::map<std::string, std::string> defaults;
  for (const SectionDoc& section : scenario_schema()) {
    for (const KeyDoc& k : section.keys) defaults[k.key] = k.default_value;
  }
  EXPECT_EQ(defaults["uavs.airspeed_mps"], "13.89");
  EXPECT_EQ(defaults["uavs.descent_angle_rad"], "0.08");
  EXPECT_EQ(defaults["uavs.climb_rate_mps"], "1.9");
  EXPECT_EQ(defaults["uavs.min_altitude_m"], "80");
  EXPECT_EQ(defaults["separation.horizontal_m"], "50");
  EXPECT_EQ(defaults["separation.vertical_m"], "25");
  EXPECT_EQ(defaults["separation.d_safety_m"], "25");
  EXPECT_EQ(defaults["separation.t_visit_s"], "5");
  EXPECT_EQ(defaults["environment.cell_size_m"], "10");
  EXPECT_EQ(defaults["thermals.drift_speed_mps"], "0.5");
  EXPECT_EQ(defaults["thermals.lifetime_s"], "1500");
  EXPECT_EQ(defaults["thermals.noise_std_mps"], "0.3");
  EXPECT_EQ(defaults["thermals.peak_mps"], "3");
}

const char* const kCase =
    "uavs:\n"
    "  - {id: 0, x_m: 0, y_m: 0, z_m: 400, heading_rad: 0, goal_x_m: 800, goal_y_m: 0}\n"
    "  - {id: 1, x_m: 800, y_m: 0, z_m: 400, heading_rad: 3.14, goal_x_m: 0, goal_y_m: 0}\n";

TEST(ScenarioSchema, ACaseSetsEveryDeconflictionParameterAScenarioDoes) {
  const ConflictCase c = parse_conflict_case(
      "c.yaml",
      std::string(kCase) + "planner: {fallback_hold_s: 30, sample_margin_m: 250, strategy: joint}\n");
  EXPECT_EQ(c.params.fallback_hold_s, 30.0);
  EXPECT_EQ(c.params.sample_margin_m, 250.0);
  EXPECT_EQ(c.params.strategy, planner::DeconflictionStrategy::joint);
}

TEST(ScenarioSchema, AScenarioSetsEveryDeconflictionParameterACaseDoes) {
  const Scenario s = parse_scenario_text(
      "s.yaml", "deconfliction: {goal_bias: 0.2, thermal_bias: 0.1, node_rejection: false}\n");
  EXPECT_EQ(s.deconfliction.planner.goal_bias, 0.2);
  EXPECT_EQ(s.deconfliction.planner.thermal_bias, 0.1);
  EXPECT_FALSE(s.deconfliction.planner.node_rejection);
}

TEST(ScenarioSchema, BothReadersCheckTheBiasesTogether) {
  try {
    parse_scenario_text("s.yaml", "deconfliction: {goal_bias: 0.8, thermal_bias: 0.3}\n");
    ADD_FAILURE() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key(), "deconfliction.thermal_bias");
  }
  try {
    parse_conflict_case("c.yaml", std::string(kCase) + "planner: {goal_bias: 0.8, thermal_bias: 0.3}\n");
    ADD_FAILURE() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key(), "planner.thermal_bias");
  }
}

}  // namespace
}  // namespace soarsim::sim
