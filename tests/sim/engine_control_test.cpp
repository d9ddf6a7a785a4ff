// The engine driven from outside (Engine::override_command, set_external_plan):
// what the Python module's Simulation steps with.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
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

// Stress mission 4205 (seed 1, with a slot margin): a UAV's wait on a circle
// over the thermal ended, and in the same step it went on to its entry and
// climbed, 24.7 m above a climber: the gate had been read for the hold.
TEST(EngineControl, AHoldThatEndsAtAClosedEntryGateWaitsOutside) {
  const std::string two = R"(
simulation: {seed: 3, duration_limit_s: 120}
thermals: {still_air: true}
deconfliction: {enabled: false}
uavs: {list: [{x_m: 1000, y_m: 1000, z_m: 600, heading_rad: 0}, {x_m: 1000, y_m: 1100, z_m: 610, heading_rad: 0}]}
pois: {list: [{x_m: 1800, y_m: 1800}]}
)";
  Engine engine(scenario(two));
  planner::Waypoint entry = waypoint(planner::WaypointKind::thermal_entry, 1000.0, 1000.0, 600.0);
  entry.thermal = ThermalId{0};
  planner::Waypoint exit = waypoint(planner::WaypointKind::thermal_exit, 1000.0, 1000.0, 2000.0);
  exit.thermal = ThermalId{0};
  engine.set_external_plan(0, {entry, exit});
  // UAV 1 waits on a circle round the thermal's centre until t = 20 s, then is
  // to enter it: UAV 0 circles there then, 10 m below (in still air both sink).
  planner::Waypoint hold = waypoint(planner::WaypointKind::hold, 1000.0, 1000.0, 610.0);
  hold.hold_until_s = 20.0;
  // Its entry lies by where the hold's circle passes at 20 s (973, 1029): reached
  // in the step the hold ends.
  planner::Waypoint its_entry = entry;
  its_entry.position_m = Vec3(980.0, 1020.0, 600.0);
  planner::Waypoint its_exit = exit;
  its_exit.position_m = Vec3(980.0, 1020.0, 2000.0);
  engine.set_external_plan(1, {hold, its_entry, its_exit});
  double entered_gap_m = std::numeric_limits<double>::infinity();
  bool refused = false;
  while (engine.time_s() < 40.0) {
    const bool climbing = engine.autopilot(1).mode() == FlightMode::climb;
    engine.step();
    if (!climbing && engine.autopilot(1).mode() == FlightMode::climb) {
      entered_gap_m = std::abs(engine.gliders()[1].z_m - engine.gliders()[0].z_m);
    }
  }
  const RunResult r = engine.result();
  const EventTable& reached = r.log.table("waypoint_reached");
  for (std::size_t k = 0; k < reached.rows(); ++k) {
    refused = refused || (reached.at(k, reached.column("uav")) == 1.0 &&
                          reached.at(k, reached.column("event")) == static_cast<double>(AutopilotEventKind::entry_refused));
  }
  EXPECT_TRUE(refused);
  // It enters only once the gap is d_safety or more (or not within these 40 s).
  EXPECT_GE(entered_gap_m, engine.scenario().separation.d_safety_m);
}

}  // namespace
}  // namespace soarsim::sim
