#include "soarsim/sim/engine.hpp"
#include "support/paths.hpp"
#include "support/same_records.hpp"
#include "support/scenario_text.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include <set>

namespace soarsim::sim {
namespace {

using test::same_events;
using test::same_records;
using test::same_tracks;
using test::scenario;

const std::string kThreeUavs = R"(
simulation: {seed: 5, duration_limit_s: 3000}
uavs: {count: 3, z_m: 900}
pois: {count: 15}
)";

TEST(Engine, SameScenarioAndSeedGiveIdenticalLogs) {
  const RunResult a = Engine(scenario(kThreeUavs)).run();
  const RunResult b = Engine(scenario(kThreeUavs)).run();
  EXPECT_TRUE(same_tracks(a.log, b.log));
  EXPECT_TRUE(same_events(a.log, b.log));
  EXPECT_EQ(a.summary.elapsed_s, b.summary.elapsed_s);
  EXPECT_EQ(a.summary.min_altitude_m, b.summary.min_altitude_m);
}

TEST(Engine, AnotherSeedWithRandomPoisDiffers) {
  const RunResult a = Engine(scenario(kThreeUavs)).run();
  const RunResult b = Engine(scenario(kThreeUavs, {.seed = 6})).run();
  EXPECT_FALSE(same_tracks(a.log, b.log));
  EXPECT_NE(a.summary.elapsed_s, b.summary.elapsed_s);
}

TEST(Engine, MissionEndsAtTheLastVisitWithEveryPoiVisitedOnce) {
  const RunResult r = Engine(scenario(kThreeUavs)).run();
  ASSERT_TRUE(r.summary.mission_complete);
  EXPECT_EQ(r.summary.end_reason, EndReason::all_pois_visited);
  EXPECT_EQ(r.summary.pois_visited, 15);
  const EventTable& visits = r.log.table("poi_visited");
  ASSERT_EQ(visits.rows(), 15u);
  std::set<double> points;
  double last = 0.0;
  for (std::size_t i = 0; i < visits.rows(); ++i) {
    points.insert(visits.at(i, visits.column("point")));
    last = std::max(last, visits.at(i, visits.column("t_s")));
  }
  EXPECT_EQ(points.size(), 15u);
  EXPECT_DOUBLE_EQ(r.summary.elapsed_s, last);
  EXPECT_DOUBLE_EQ(r.summary.sim_time_s, last);
  std::int64_t per_uav = 0;
  for (const UavSummary& u : r.summary.per_uav) per_uav += u.pois_visited;
  EXPECT_EQ(per_uav, 15);
}

TEST(Engine, UavBelowMinimumAltitudeFailsAndTheRunEnds) {
  const RunResult r = Engine(scenario(R"(
thermals: {still_air: true}
uavs: {list: [{x_m: 100, y_m: 100, z_m: 100}]}
pois: {list: [{x_m: 1900, y_m: 1900}]}
)")).run();
  EXPECT_FALSE(r.summary.mission_complete);
  EXPECT_EQ(r.summary.uavs_failed, 1);
  EXPECT_EQ(r.summary.end_reason, EndReason::all_uavs_failed);
  const EventTable& failed = r.log.table("uav_failed");
  ASSERT_EQ(failed.rows(), 1u);
  EXPECT_LT(failed.at(0, failed.column("z_m")), 80.0);
  EXPECT_GT(failed.at(0, failed.column("z_m")), 79.0);
  // 20 m of height at sin(0.08) per metre flown is about 250 m, 18 s.
  EXPECT_NEAR(failed.at(0, failed.column("t_s")), 20.0 / 1.1102, 0.2);
  EXPECT_EQ(r.log.tracks[0].back().mode, FlightMode::failed);
  EXPECT_LT(r.summary.min_altitude_m, 80.0);
}

TEST(Engine, OneFailureMarksTheMissionFailedWhileOthersGoOn) {
  const RunResult r = Engine(scenario(R"(
uavs: {list: [{x_m: 100, y_m: 100, z_m: 90}, {x_m: 1000, y_m: 1000, z_m: 900}]}
pois: {list: [{x_m: 1500, y_m: 1000}, {x_m: 500, y_m: 1500}]}
)")).run();
  EXPECT_EQ(r.summary.uavs_failed, 1);
  EXPECT_EQ(r.summary.pois_visited, 2);
  EXPECT_FALSE(r.summary.mission_complete);
  EXPECT_EQ(r.summary.end_reason, EndReason::all_pois_visited);
}

TEST(Engine, AnExcursionFromAStartNoTurnCouldKeepInIsCountedUnavoidable) {
  // UAV 0 starts 10 m from the east edge heading east: a turn back in swings 34 m
  // out. UAV 1 starts 60 m from the west edge heading west: it can turn in.
  const RunResult r = Engine(scenario(R"(
environment: {width_m: 2000, height_m: 2000}
thermals: {still_air: true}
uavs: {list: [{x_m: 1990, y_m: 1000, z_m: 600, heading_rad: 0},
              {x_m: 60, y_m: 1000, z_m: 600, heading_rad: 3.14159}]}
pois: {list: [{x_m: 1000, y_m: 1000}]}
)")).run();
  EXPECT_GE(r.summary.area_excursions, 1);
  EXPECT_EQ(r.summary.excursions_unavoidable, 1);
  const EventTable& exits = r.log.table("area_exit");
  ASSERT_GE(exits.rows(), 1u);
  EXPECT_EQ(exits.at(0, exits.column("uav")), 0.0);
}

TEST(Engine, StopsAtTheDurationLimit) {
  const RunResult r = Engine(scenario(R"(
simulation: {duration_limit_s: 30}
uavs: {list: [{x_m: 100, y_m: 100, z_m: 900}]}
pois: {list: [{x_m: 1900, y_m: 1900}]}
)")).run();
  EXPECT_EQ(r.summary.end_reason, EndReason::duration_limit);
  EXPECT_EQ(r.summary.steps, 300);
  EXPECT_NEAR(r.summary.sim_time_s, 30.0, 1e-9);
}

TEST(Engine, TracksAreLoggedAtTheLogPeriodAndAtTheEnd) {
  const RunResult r = Engine(scenario(R"(
simulation: {duration_limit_s: 10.3}
uavs: {list: [{x_m: 100, y_m: 100, z_m: 900}]}
pois: {list: [{x_m: 1900, y_m: 1900}]}
output: {log_period_s: 0.5}
)")).run();
  const std::vector<TrackSample>& t = r.log.tracks[0];
  ASSERT_EQ(t.size(), 22u);  // 0, 0.5, ..., 10.0, then the end at 10.3
  EXPECT_DOUBLE_EQ(t[1].t_s, 0.5);
  EXPECT_NEAR(t.back().t_s, 10.3, 1e-9);
}

TEST(Engine, ProfileTimesEveryStageOfEveryTick) {
  Engine engine(scenario(kThreeUavs));
  for (int i = 0; i < 50; ++i) engine.step();
  EXPECT_EQ(engine.profile().ticks, 50);
  EXPECT_GT(engine.profile().seconds[static_cast<std::size_t>(Stage::integrate)], 0.0);
  EXPECT_EQ(engine.tick(), 50);
  EXPECT_NEAR(engine.time_s(), 5.0, 1e-12);
}

TEST(Engine, LogsTheTrueFieldOverTime) {
  const RunResult r = Engine(scenario(R"(
simulation: {duration_limit_s: 400}
uavs: {list: [{x_m: 100, y_m: 100, z_m: 900}]}
pois: {list: [{x_m: 1900, y_m: 1900}]}
output: {log_period_s: 10}
thermals:
  count: 3
  birth_probability: 0.05
  list:
    - {x_m: 1000, y_m: 1000, peak_mps: 3, radius_m: 80, max_altitude_m: 1200, lifetime_s: 100}
)")).run();
  const EventTable& born = r.log.table("thermal_born");
  const EventTable& died = r.log.table("thermal_died");
  EXPECT_GT(born.rows(), 5u);
  ASSERT_GE(died.rows(), 1u);
  EXPECT_DOUBLE_EQ(died.at(0, died.column("t_s")), 100.0);  // the explicit thermal's lifetime
  EXPECT_EQ(died.at(0, died.column("thermal")), 0.0);
  // Every thermal that lived: the explicit one, three generated, and the births.
  EXPECT_EQ(r.thermals.size(), 4u + born.rows());
  // Centre tracks at the log period: the explicit thermal until it died.
  int rows_of_0 = 0;
  for (const ThermalTrackSample& k : r.log.thermal_track) rows_of_0 += k.thermal == ThermalId{0};
  EXPECT_EQ(rows_of_0, 10);  // t = 0, 10, ..., 90
}

TEST(Engine, SameSeedSameFieldWhateverTheUavsDo) {
  // The true field does not depend on the UAVs: other UAVs, same births.
  const RunResult one = Engine(scenario(R"(
simulation: {duration_limit_s: 300}
uavs: {count: 1, z_m: 900}
pois: {list: [{x_m: 1900, y_m: 1900}]}
thermals: {birth_probability: 0.05}
)")).run();
  const RunResult three = Engine(scenario(R"(
simulation: {duration_limit_s: 300}
uavs: {count: 3, z_m: 900}
pois: {list: [{x_m: 1900, y_m: 1900}]}
thermals: {birth_probability: 0.05}
)")).run();
  const EventTable& a = one.log.table("thermal_born");
  const EventTable& b = three.log.table("thermal_born");
  ASSERT_GT(a.rows(), 0u);
  ASSERT_EQ(a.rows(), b.rows());
  for (std::size_t i = 0; i < a.rows(); ++i) {
    for (std::size_t c = 0; c < a.columns().size(); ++c) EXPECT_EQ(a.at(i, c), b.at(i, c));
  }
}

TEST(Schedule, PeriodAndOffsetInTicks) {
  const Schedule s = Schedule::from_seconds(1.0, 0.3, 0.1);
  EXPECT_EQ(s.period_ticks, 10);
  EXPECT_EQ(s.offset_ticks, 3);
  EXPECT_FALSE(s.due(0));
  EXPECT_TRUE(s.due(3));
  EXPECT_FALSE(s.due(4));
  EXPECT_TRUE(s.due(13));
  EXPECT_THROW(Schedule::from_seconds(0.15, 0.0, 0.1), std::invalid_argument);
}

TEST(Engine, StaggeredPlannersSpreadOverThePeriod) {
  const RunResult r = Engine(scenario(R"(
simulation: {duration_limit_s: 3}
uavs: {count: 2}
planner: {stagger: true}
)")).run();
  const EventTable& plans = r.log.table("flight_plan");
  ASSERT_GE(plans.rows(), 2u);
  // UAV 0 plans at t = 0, UAV 1 half a period later.
  EXPECT_DOUBLE_EQ(plans.at(0, plans.column("t_s")), 0.0);
  EXPECT_DOUBLE_EQ(plans.at(1, plans.column("t_s")), 0.5);
}

TEST(Engine, EveryManeuverFlownIsLoggedWithItsDuration) {
  const RunResult r = Engine(load_scenario(test::source_path("tests/golden/short_mission.yaml"))).run();
  const auto& maneuvers = r.log.events.of<ManeuverEvent>();
  const auto& resolutions = r.log.events.of<RrtResolutionEvent>();
  ASSERT_GT(maneuvers.size(), 0u);
  for (const ManeuverEvent& m : maneuvers) {
    EXPECT_GT(m.duration_s, 0.0);
    EXPECT_GT(m.segments, 0);
    // Given by a resolution at that time.
    EXPECT_TRUE(std::any_of(resolutions.begin(), resolutions.end(), [&](const RrtResolutionEvent& e) {
      return e.t_s == m.t_s && e.status != planner::DeconflictionStatus::failed;
    }));
  }
}

}  // namespace
}  // namespace soarsim::sim
