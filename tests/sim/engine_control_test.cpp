// The engine driven from outside (Engine::override_command, set_external_plan):
// what the Python module's Simulation steps with.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "soarsim/common/angles.hpp"
#include "soarsim/sim/engine.hpp"
#include "support/same_records.hpp"
#include "support/scenario_text.hpp"

namespace soarsim::sim {
namespace {

using test::scenario;

const std::string kOneUav = R"(
simulation: {seed: 3, duration_limit_s: 400}
thermals: {still_air: true}
uavs: {list: [{x_m: 1000, y_m: 1000, z_m: 900, heading_rad: 0}]}
pois: {list: [{x_m: 1800, y_m: 1000}]}
)";

planner::Waypoint waypoint(planner::WaypointKind kind, double x_m, double y_m, double z_m = 0.0) {
  planner::Waypoint w;
  w.kind = kind;
  w.position_m = Vec3(x_m, y_m, z_m);
  return w;
}

TEST(EngineControl, ACommandFromOutsideIsFlownForOneStepWithItsBankLimited) {
  Engine engine(scenario(kOneUav));
  const GliderParams& glider = engine.scenario().glider;
  const double before = engine.gliders()[0].heading_rad;
  engine.override_command(0, GliderCommand{2.0, VerticalMode::glide});  // beyond the 30 degree limit
  engine.step();
  const double turned = wrap_pi(engine.gliders()[0].heading_rad - before);
  const double full_bank = glider.max_turn_rate_radps() * engine.scenario().simulation.dt_s;
  EXPECT_NEAR(turned, full_bank, 1e-9 + 1e-6 * full_bank);
  // The next step is the autopilot's again: it flies east to the PoI, straight on.
  const double now = engine.gliders()[0].heading_rad;
  engine.step();
  EXPECT_LT(std::abs(wrap_pi(engine.gliders()[0].heading_rad - now)), full_bank);
}

TEST(EngineControl, ACommandThatIsNotFlyableIsRefused) {
  Engine engine(scenario(kOneUav));
  EXPECT_THROW(engine.override_command(1, GliderCommand{}), std::out_of_range);
  EXPECT_THROW(engine.override_command(0, GliderCommand{std::nan(""), VerticalMode::glide}),
               std::invalid_argument);
  EXPECT_THROW(engine.override_command(0, GliderCommand{0.0, VerticalMode::frozen}), std::invalid_argument);
}

TEST(EngineControl, AnExternalPlanIsFlownAndTheUavsOwnPlannerLeavesIt) {
  Engine engine(scenario(kOneUav));
  // West, away from the PoI the UAV's own planner sends it to.
  engine.set_external_plan(0, {waypoint(planner::WaypointKind::poi, 300.0, 1000.0)});
  EXPECT_TRUE(engine.externally_planned(0));
  for (int k = 0; k < 600; ++k) engine.step();  // 60 s, 60 planning periods
  const planner::FlightPlan& plan = engine.autopilot(0).plan();
  ASSERT_EQ(plan.waypoints.size(), 2u);
  EXPECT_EQ(plan.created_s, 0.0);
  EXPECT_DOUBLE_EQ(plan.waypoints[1].position_m.x(), 300.0);
  // It turned round and flew west: 60 s at 13.9 m/s, less the turn.
  EXPECT_LT(engine.gliders()[0].x_m, 1000.0 - 600.0);
}

TEST(EngineControl, ExternalWaypointsMustBeFlyable) {
  Engine engine(scenario(kOneUav));
  using planner::WaypointKind;
  EXPECT_THROW(engine.set_external_plan(0, {}), std::invalid_argument);
  EXPECT_THROW(engine.set_external_plan(0, {waypoint(WaypointKind::poi, std::nan(""), 0.0)}), std::invalid_argument);
  EXPECT_THROW(engine.set_external_plan(0, {waypoint(WaypointKind::thermal_exit, 0.0, 0.0, 1200.0)}),
               std::invalid_argument);
  EXPECT_THROW(engine.set_external_plan(0, {waypoint(WaypointKind::thermal_entry, 0.0, 0.0)}),
               std::invalid_argument);
  EXPECT_THROW(engine.set_external_plan(0, {waypoint(WaypointKind::start, 0.0, 0.0)}), std::invalid_argument);
  EXPECT_THROW(engine.set_external_plan(3, {waypoint(WaypointKind::poi, 0.0, 0.0)}), std::out_of_range);
  EXPECT_FALSE(engine.externally_planned(0));
  engine.set_external_plan(0, {waypoint(WaypointKind::thermal_entry, 500.0, 500.0),
                               waypoint(WaypointKind::thermal_exit, 500.0, 500.0, 1200.0)});
  EXPECT_TRUE(engine.externally_planned(0));
}

TEST(EngineControl, TheSameInputsAtTheSameTicksGiveTheSameRun) {
  const auto fly = [] {
    Engine engine(scenario(R"(
simulation: {seed: 9, duration_limit_s: 200}
uavs: {count: 2, z_m: 700}
pois: {count: 4}
)"));
    for (int k = 0; !engine.finished(); ++k) {
      if (k % 50 < 20) engine.override_command(1, GliderCommand{0.3, VerticalMode::glide});
      if (k == 100) engine.set_external_plan(0, {waypoint(planner::WaypointKind::hold, 900.0, 900.0)});
      engine.step();
    }
    return engine.result();
  };
  const RunResult a = fly(), b = fly();
  EXPECT_TRUE(test::same_tracks(a.log, b.log));
  EXPECT_TRUE(test::same_events(a.log, b.log));
  EXPECT_EQ(a.summary.min_altitude_m, b.summary.min_altitude_m);
}

TEST(EngineControl, TheSensedAltitudeIsTheDetectorsLastReadingAndItsRate) {
  Engine engine(scenario(kOneUav));
  engine.step();
  EXPECT_EQ(engine.sensed(0).climb_rate_mps, 0.0);  // one reading: no rate yet
  const double z0 = engine.gliders()[0].z_m;
  engine.step();
  const double z1 = engine.gliders()[0].z_m;
  engine.step();  // reads z1 (the state at the tick's start)
  const SensedAltitude s = engine.sensed(0);
  EXPECT_DOUBLE_EQ(s.altitude_m, z1);
  EXPECT_NEAR(s.climb_rate_mps, (z1 - z0) / engine.scenario().simulation.dt_s, 1e-9);
  EXPECT_LT(s.climb_rate_mps, 0.0);  // gliding in still air
  EXPECT_EQ(s.readings, 3);
}

TEST(EngineControl, TheResultAtTheEndIsWhatRunGives) {
  Engine stepped(scenario(kOneUav));
  while (!stepped.finished()) stepped.step();
  const RunResult a = stepped.result();
  const RunResult b = Engine(scenario(kOneUav)).run();
  EXPECT_TRUE(test::same_tracks(a.log, b.log));
  EXPECT_TRUE(test::same_events(a.log, b.log));
  EXPECT_EQ(a.summary.elapsed_s, b.summary.elapsed_s);
  EXPECT_EQ(a.points.size(), b.points.size());
}

}  // namespace
}  // namespace soarsim::sim
