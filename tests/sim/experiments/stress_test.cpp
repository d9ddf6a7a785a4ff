// The stress family (sim/experiments/stress.hpp): seeded, within its bounds,
// and every mission a scenario soarsim takes.

#include "soarsim/sim/experiments/stress.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "soarsim/sim/excursion_review.hpp"
#include "soarsim/sim/scenario.hpp"
#include "soarsim/thermals/truth/wind.hpp"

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

TEST(StressFamily, EveryStartIsOneAFullBankTurnKeepsInTheAreaInTheMissionsWind) {
  // Read back from the scenario as the engine reads it: the area, the glider and
  // the true mean wind at each start's height. Seed 1's missions 1240 and 5165
  // drew such starts before they were drawn again (results/stress.md had 20).
  int windy_near_edge = 0;
  for (const int i : {1240, 5165, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9}) {
    const Scenario s = resolve_scenario(parse_scenario_text("m.yaml", stress_mission(1, i).yaml), {});
    const thermals::truth::WindField wind(s.atmosphere.wind, 0);
    for (const GliderState& start : s.uav_starts) {
      EXPECT_FALSE(excursion_forced(start, s.environment.area(), wind.mean_at(start.z_m), s.glider))
          << "mission " << i << " start (" << start.x_m << ", " << start.y_m << ")";
      windy_near_edge += s.atmosphere.wind.speed_mps > 0.0 &&
                         std::min({start.x_m, start.y_m, s.environment.width_m - start.x_m,
                                   s.environment.height_m - start.y_m}) < 100.0;
    }
  }
  EXPECT_GT(windy_near_edge, 0);  // starts near the edges are still drawn, only not those
  for (int i = 0; i < 2000; ++i) {
    const Scenario s = resolve_scenario(parse_scenario_text("m.yaml", stress_mission(2, i).yaml), {});
    const thermals::truth::WindField wind(s.atmosphere.wind, 0);
    for (const GliderState& start : s.uav_starts) {
      ASSERT_FALSE(excursion_forced(start, s.environment.area(), wind.mean_at(start.z_m), s.glider)) << i;
    }
  }
}

}  // namespace
}  // namespace soarsim::sim::experiments
