#include "soarsim/sim/uav.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "soarsim/planner/deconfliction.hpp"
#include "soarsim/planner/local_path_planner.hpp"

namespace soarsim::sim {
namespace {

TEST(Uav, AManeuveringUavIsPredictedOnItsTurnsFromWhereItReallyIs) {
  // A maneuver planned from (0, 0, 500): a left turn for 10 s, then straight. The
  // UAV met lift the plan did not believe in and is 40 m higher and 12 m aside at
  // t = 4 s: the rest of it is the same turns from there, then its plan.
  GliderParams glider;
  Uav u(UavId{0}, Autopilot(AutopilotParams{}, glider), thermals::ThermalDetector(thermals::DetectorParams{}),
        Schedule{});
  u.autopilot.set_maneuver(0.0, {{10.0, 0.1}, {10.0, 0.0}});
  for (int k = 0; k <= 20; ++k) {
    const double t = k;
    const double h = 0.1 * std::min(t, 10.0);
    u.maneuver_path.push_back(planner::TimedState{t, Vec3(10.0 * t, 5.0 * t, 500.0 - t), h, ThermalId::none()});
  }
  const Vec3 offset(0.0, 12.0, 40.0);
  const planner::TimedState planned = planner::state_at(u.maneuver_path, 4.0);
  u.report = planner::UavReport{UavId{0}, 4.0, planned.position_m + offset, planned.heading_rad, true};
  planner::GlidePerformance g;
  const planner::PredictedPath p = predicted_path(u, g, 30.0);
  ASSERT_EQ(p.samples.size(), 31u);
  EXPECT_EQ(p.samples.front().position_m, u.report.position_m);
  for (const planner::TimedState& s : p.samples) {
    if (s.t_s > 20.0) break;
    EXPECT_LT((s.position_m - planner::state_at(u.maneuver_path, s.t_s).position_m - offset).norm(), 1e-9)
        << s.t_s;
  }
  // After it (t = 20 s, sample 16), the plan (a hold where it is) goes on from the
  // shifted end, gliding down from there.
  EXPECT_NEAR(p.samples[16].position_m.z(), u.maneuver_path.back().position_m.z() + 40.0, 1e-9);
  EXPECT_NEAR(p.samples.back().position_m.z() - p.samples[16].position_m.z(), -14.0 * g.sink_rate_mps, 1e-6);
}

/// A UAV whose maneuver, planned from (0, 0, 500), turns left for 10 s and then
/// flies straight; it is on it at t = 4 s, shifted by offset from where it was planned.
Uav maneuvering_at_4_s(const Vec3& offset) {
  Uav u(UavId{0}, Autopilot(AutopilotParams{}, GliderParams{}),
        thermals::ThermalDetector(thermals::DetectorParams{}), Schedule{});
  u.autopilot.set_maneuver(0.0, {{10.0, 0.1}, {10.0, 0.0}});
  for (int k = 0; k <= 20; ++k) {
    const double t = k;
    u.maneuver_path.push_back(
        planner::TimedState{t, Vec3(10.0 * t, 5.0 * t, 500.0 - t), 0.1 * std::min(t, 10.0), ThermalId::none()});
  }
  const planner::TimedState planned = planner::state_at(u.maneuver_path, 4.0);
  u.report = planner::UavReport{UavId{0}, 4.0, planned.position_m + offset, planned.heading_rad, true};
  return u;
}

// Mission 6799 of stress seed 1: a UAV's maneuver, planned before anybody
// believed in the thermal it then flew through, was predicted sinking at the
// glide slope while it rose at 2 m/s; another UAV's maneuver was planned 27 m
// above it on that prediction, and they met 24.6 m apart in height.
TEST(Uav, AManeuverIsPredictedThroughTheLiftBelievedNowNotThatBelievedWhenItWasPlanned) {
  const Vec3 offset(0.0, 0.0, 40.0);
  Uav u = maneuvering_at_4_s(offset);
  const planner::GlidePerformance g;
  // 1 m/s believed everywhere now, nothing then: 1 m/s more than planned.
  const planner::PredictedPath lifted = predicted_path(u, g, 30.0, [](const Vec2&, double) { return 1.0; });
  for (const planner::TimedState& s : lifted.samples) {
    if (s.t_s > 20.0) break;
    const planner::TimedState planned = planner::state_at(u.maneuver_path, s.t_s);
    EXPECT_LT(horizontal(s.position_m - planned.position_m).norm(), 1e-9) << s.t_s;
    EXPECT_NEAR(s.position_m.z(), planned.position_m.z() + 40.0 + (s.t_s - 4.0), 1e-9) << s.t_s;
  }
  // The plan after it starts from the maneuver's lifted end (16 m higher).
  EXPECT_NEAR(lifted.samples[16].position_m.z(), u.maneuver_path.back().position_m.z() + 40.0 + 16.0, 1e-9);
  // A thermal believed then and now alike changes nothing: the plan's altitudes hold its lift.
  planner::BelievedThermal wide;
  wide.strength_mps = 3.0;
  wide.radius_m = 300.0;
  wide.expires_s = 1e9;
  u.maneuver_thermals = {wide};
  const std::vector<planner::BelievedThermal> now = {wide};
  const planner::PredictedPath same = predicted_path(u, g, 30.0, [&](const Vec2& p, double t) {
    return planner::believed_vertical_wind(now, p, t);
  });
  for (const planner::TimedState& s : same.samples) {
    if (s.t_s > 20.0) break;
    EXPECT_NEAR(s.position_m.z(), planner::state_at(u.maneuver_path, s.t_s).position_m.z() + 40.0, 1e-9) << s.t_s;
  }
}

// Mission 4870 of stress seed 1: a glider climbing at 2 m/s in lift nobody
// believed in was predicted gliding down, and passed another head-on 24 m below
// it. Its variometer knew.
TEST(Uav, ItsVariometerLessItsPredictedRateIsTheDoubtInItsAltitude) {
  Uav u(UavId{0}, Autopilot(AutopilotParams{}, GliderParams{}),
        thermals::ThermalDetector(thermals::DetectorParams{}), Schedule{});
  planner::FlightPlan plan;
  planner::Waypoint start, poi;
  start.kind = planner::WaypointKind::start;
  poi.kind = planner::WaypointKind::poi;
  poi.position_m = Vec3(5000.0, 0.0, 0.0);
  plan.waypoints = {start, poi};
  GliderState s{0.0, 0.0, 500.0, 0.0};
  u.autopilot.set_plan(plan, s);
  for (int k = 0; k <= 100; ++k) {  // rising at 2 m/s for 10 s
    const double t = 0.1 * k;
    s.x_m = 13.89 * t;
    s.z_m = 500.0 + 2.0 * t;
    u.autopilot.update(t, s);
  }
  EXPECT_NEAR(u.autopilot.vertical_rate_mps(), 2.0, 1e-9);
  u.report = planner::UavReport{UavId{0}, 10.0, Vec3(s.x_m, s.y_m, s.z_m), 0.0, true};
  const planner::GlidePerformance g;
  const planner::PredictedPath gliding = predicted_path(u, g, 30.0);
  EXPECT_NEAR(vertical_doubt_mps(u, gliding, 0.0), 2.0 + g.sink_rate_mps, 1e-6);
  // What predictions miss by anyway (the floor) does not count.
  EXPECT_NEAR(vertical_doubt_mps(u, gliding, 0.5), 1.5 + g.sink_rate_mps, 1e-6);
  // Believed, the same lift leaves no doubt; nearly the same, none beyond the floor.
  const double w = 2.0 + g.sink_rate_mps;
  const planner::PredictedPath believed = predicted_path(u, g, 30.0, [w](const Vec2&, double) { return w; });
  EXPECT_NEAR(vertical_doubt_mps(u, believed, 0.0), 0.0, 1e-6);
  const planner::PredictedPath nearly = predicted_path(u, g, 30.0, [w](const Vec2&, double) { return w - 0.4; });
  EXPECT_EQ(vertical_doubt_mps(u, nearly, 0.5), 0.0);
  // Sink nobody believes in is doubt too, of the other sign.
  const planner::PredictedPath over = predicted_path(u, g, 30.0, [w](const Vec2&, double) { return w + 1.5; });
  EXPECT_NEAR(vertical_doubt_mps(u, over, 0.5), -1.0, 1e-6);
}

}  // namespace
}  // namespace soarsim::sim
