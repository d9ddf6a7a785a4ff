// Cooperative planning as the engine flies it (issue 5): BRHS local planners, the
// Point Assigner, the Thermal Manager, exploitation.

#include <gtest/gtest.h>

#include <set>

#include "soarsim/sim/engine.hpp"

namespace soarsim::sim {
namespace {

Scenario scenario(const std::string& text, ScenarioOverrides o = {}) {
  return resolve_scenario(parse_scenario_text("planning_test.yaml", text), o);
}

// A tour of about 4.5 km (about 360 m of height at the glide slope) from 350 m
// (270 m above the minimum): impossible without climbing. The only thermal lies
// on the way to the nearest PoI, so the UAV detects it, identifies it with its
// thermal points, and can come back to it.
const char* kNeedsThermals = R"(
simulation: {duration_limit_s: 3000}
thermals:
  still_air: true
  list: [{x_m: 550, y_m: 1000, peak_mps: 3, radius_m: 80, max_altitude_m: 1500, lifetime_s: 5000}]
uavs: {list: [{x_m: 200, y_m: 1000, z_m: 350, heading_rad: 0}]}
pois:
  list: [{x_m: 900, y_m: 1000}, {x_m: 1800, y_m: 1000}, {x_m: 1800, y_m: 200},
         {x_m: 200, y_m: 200}]
)";

TEST(Planning, AMissionThatCannotBeFlownWithoutThermalsCompletesByUsingThem) {
  const RunResult r = Engine(scenario(kNeedsThermals)).run();
  EXPECT_TRUE(r.summary.mission_complete) << name_of(r.summary.end_reason);
  EXPECT_EQ(r.summary.pois_visited, 4);
  EXPECT_GE(r.summary.thermal_climbs, 1);
  EXPECT_GT(r.summary.per_uav.at(0).altitude_gained_m, 200.0);
  EXPECT_GT(r.summary.min_altitude_m, 80.0);
  const EventTable& exits = r.log.table("thermal_exited");
  ASSERT_GE(exits.rows(), 1u);
  EXPECT_GT(exits.at(0, exits.column("gained_m")), 200.0);
  // Without the thermal the same mission fails.
  std::string calm = kNeedsThermals;
  calm.replace(calm.find("peak_mps: 3"), 11, "peak_mps: 0");
  const RunResult without = Engine(scenario(calm)).run();
  EXPECT_FALSE(without.summary.mission_complete);
  EXPECT_EQ(without.summary.uavs_failed, 1);
}

TEST(Planning, ThreeUavsVisitEveryPoiExactlyOnce) {
  const RunResult r = Engine(scenario(R"(
simulation: {seed: 3}
uavs: {count: 3, z_m: 800}
pois: {count: 30}
)")).run();
  ASSERT_TRUE(r.summary.mission_complete) << name_of(r.summary.end_reason);
  const EventTable& visits = r.log.table("poi_visited");
  std::set<double> points;
  for (std::size_t i = 0; i < visits.rows(); ++i) points.insert(visits.at(i, visits.column("point")));
  EXPECT_EQ(visits.rows(), 30u);
  EXPECT_EQ(points.size(), 30u);
  // Every UAV took part.
  for (const UavSummary& u : r.summary.per_uav) EXPECT_GT(u.pois_visited, 0);
  EXPECT_GT(r.summary.planner_calls, 0);
  EXPECT_GT(r.summary.planner_p99_us, 0.0);
  EXPECT_GE(r.summary.planner_p99_us, r.summary.planner_median_us);
}

TEST(Planning, DefaultScenarioWithThreeUavsFinishesWellUnderOne) {
  const std::string path = std::string(SOARSIM_SOURCE_DIR) + "/scenarios/default.yaml";
  const RunResult one = Engine(load_scenario(path, {.uav_count = 1})).run();
  const RunResult three = Engine(load_scenario(path, {.uav_count = 3})).run();
  ASSERT_TRUE(one.summary.mission_complete) << name_of(one.summary.end_reason);
  ASSERT_TRUE(three.summary.mission_complete) << name_of(three.summary.end_reason);
  EXPECT_LT(three.summary.elapsed_s, 0.5 * one.summary.elapsed_s);
}

TEST(Planning, AUavThatCanReachNothingIsALoggedFailureNotAHang) {
  const RunResult r = Engine(scenario(R"(
simulation: {duration_limit_s: 100000}
thermals: {still_air: true}
uavs: {list: [{x_m: 100, y_m: 100, z_m: 120}]}
pois: {list: [{x_m: 1900, y_m: 1900}]}
)")).run();
  EXPECT_EQ(r.summary.end_reason, EndReason::all_uavs_failed);
  EXPECT_GE(r.log.table("no_feasible_plan").rows(), 1u);
  EXPECT_EQ(r.log.table("uav_failed").rows(), 1u);
  EXPECT_LT(r.summary.sim_time_s, 100.0);
}

TEST(Planning, ThermalPointsOfOneUavsDetectionMayBeTakenByAnother) {
  // UAV 0 detects the thermal; UAV 1, nearer its thermal points, may fly them.
  const RunResult r = Engine(scenario(R"(
simulation: {duration_limit_s: 400}
thermals:
  still_air: true
  list: [{x_m: 1000, y_m: 1000, peak_mps: 3, radius_m: 80, max_altitude_m: 1500, lifetime_s: 5000}]
uavs: {list: [{x_m: 500, y_m: 1000, z_m: 900, heading_rad: 0},
              {x_m: 1000, y_m: 1500, z_m: 700, heading_rad: -1.5708}]}
pois: {list: [{x_m: 1900, y_m: 1000}, {x_m: 1000, y_m: 1900}]}
)")).run();
  const EventTable& tp = r.log.table("thermal_point_visited");
  ASSERT_GE(tp.rows(), 1u);
  EXPECT_EQ(r.summary.thermals_identified, 1);
}

}  // namespace
}  // namespace soarsim::sim
