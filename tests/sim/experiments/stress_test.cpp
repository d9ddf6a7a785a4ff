// The stress family (sim/experiments/stress.hpp): seeded, within its bounds,
// and every mission a scenario soarsim takes.

#include "soarsim/sim/experiments/stress.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "soarsim/sim/scenario.hpp"

namespace soarsim::sim::experiments {
namespace {

TEST(StressFamily, AMissionDependsOnTheSeedAndItsIndexOnly) {
  EXPECT_EQ(stress_mission(1, 17).yaml, stress_mission(1, 17).yaml);
  EXPECT_NE(stress_mission(1, 17).yaml, stress_mission(1, 18).yaml);
  EXPECT_NE(stress_mission(1, 17).yaml, stress_mission(2, 17).yaml);
}

TEST(StressFamily, EveryMissionIsAScenarioWithinTheFamilysBounds) {
  std::set<int> counts;
  int barometer = 0, windy = 0;
  for (int i = 0; i < 300; ++i) {
    const StressMission m = stress_mission(7, i);
    const Scenario s = resolve_scenario(parse_scenario_text("m.yaml", m.yaml), {});
    ASSERT_EQ(static_cast<int>(s.uavs.list.size()), m.uavs) << m.yaml;
    EXPECT_GE(m.uavs, 2);
    EXPECT_LE(m.uavs, 12);
    counts.insert(m.uavs);
    EXPECT_GE(s.environment.width_m, 800.0);
    EXPECT_LE(s.environment.width_m, 2000.0);
    for (std::size_t a = 0; a < s.uavs.list.size(); ++a) {
      const auto& u = s.uavs.list[a];
      EXPECT_GE(u.z_m, 250.0);
      EXPECT_LE(u.z_m, 600.0);
      for (std::size_t b = 0; b < a; ++b) {  // every start can be saved
        EXPECT_GE(std::hypot(u.x_m - s.uavs.list[b].x_m, u.y_m - s.uavs.list[b].y_m), 150.0);
      }
    }
    EXPECT_GE(static_cast<int>(s.pois.list.size()), m.uavs);
    EXPECT_LE(static_cast<int>(s.pois.list.size()), 3 * m.uavs);
    barometer += m.barometer;
    windy += m.wind_mps > 0.0;
  }
  EXPECT_EQ(counts.size(), 11u);  // every count from 2 to 12 drawn
  EXPECT_GT(barometer, 100);
  EXPECT_LT(barometer, 200);
  EXPECT_GT(windy, 100);
  EXPECT_LT(windy, 200);
}

}  // namespace
}  // namespace soarsim::sim::experiments
