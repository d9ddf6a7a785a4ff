// Cooperative planning as the engine flies it (issue 5): BRHS local planners, the
// Point Assigner, the Thermal Manager, exploitation.

#include <gtest/gtest.h>

#include <set>

#include "soarsim/sim/engine.hpp"
#include "support/scenario_text.hpp"
#include "support/paths.hpp"

namespace soarsim::sim {
namespace {

using test::scenario;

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
  const std::string path = test::source_path("scenarios/default.yaml");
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
  // UAV 0 crosses the thermal eastbound and detects it (t = 40 s); its thermal
  // points lie on the north-south line through the estimate, TP1 150 m north.
  // UAV 1 flies east 150 m north of UAV 0's track, 200 m lower, and is 40 m short
  // of TP1 then: its ETA beats that of UAV 0 (which would have to turn back), so
  // the assigner gives it the points, it flies them, and its pass identifies the
  // thermal UAV 0 found.
  const RunResult r = Engine(scenario(R"(
simulation: {duration_limit_s: 400}
thermals:
  still_air: true
  list: [{x_m: 1000, y_m: 1000, peak_mps: 3, radius_m: 80, max_altitude_m: 1500, lifetime_s: 5000}]
uavs: {list: [{x_m: 500, y_m: 1000, z_m: 900, heading_rad: 0},
              {x_m: 404, y_m: 1150, z_m: 700, heading_rad: 0}]}
pois: {list: [{x_m: 1900, y_m: 1000}, {x_m: 1900, y_m: 1320}]}
)")).run();
  const EventTable& detected = r.log.table("thermal_detected");
  const EventTable& visited = r.log.table("thermal_point_visited");
  const EventTable& assigned = r.log.table("assignment");
  const auto at = [](const EventTable& t, std::size_t row, const char* column) {
    return t.at(row, t.column(column));
  };
  // The first detection, by UAV 0.
  ASSERT_GE(detected.rows(), 1u);
  ASSERT_EQ(at(detected, 0, "kind"), 0.0);  // first_detection
  const double finder = at(detected, 0, "uav"), thermal = at(detected, 0, "thermal");
  EXPECT_EQ(finder, 0.0);
  // Its thermal points, visited: every one by UAV 1, TP1 then TPc.
  std::size_t by_other = 0;
  for (std::size_t k = 0; k < visited.rows(); ++k) {
    if (at(visited, k, "thermal") != thermal) continue;
    EXPECT_EQ(at(visited, k, "uav"), 1.0) << "point " << at(visited, k, "point");
    EXPECT_GT(at(visited, k, "t_s"), at(detected, 0, "t_s"));
    // The last assignment of that point before its visit was to the visitor,
    // taken over from the finder.
    const double point = at(visited, k, "point");
    std::size_t last = assigned.rows();
    for (std::size_t a = 0; a < assigned.rows(); ++a) {
      if (at(assigned, a, "point") == point && at(assigned, a, "t_s") <= at(visited, k, "t_s") &&
          at(assigned, a, "decision") != 3.0) {  // not a rejected proposal
        last = a;
      }
    }
    ASSERT_LT(last, assigned.rows()) << "point " << point << " was never assigned";
    EXPECT_EQ(at(assigned, last, "uav"), 1.0);
    EXPECT_EQ(at(assigned, last, "decision"), 2.0);  // reassigned
    EXPECT_EQ(at(assigned, last, "previous_uav"), finder);
    ++by_other;
  }
  EXPECT_GE(by_other, 2u);
  // UAV 1's pass along them identifies the thermal.
  const EventTable& identified = r.log.table("thermal_identified");
  ASSERT_EQ(identified.rows(), 1u);
  EXPECT_EQ(at(identified, 0, "uav"), 1.0);
  EXPECT_EQ(at(identified, 0, "thermal"), thermal);
  EXPECT_EQ(r.summary.thermals_identified, 1);
}

}  // namespace
}  // namespace soarsim::sim
