#include "soarsim/sim/uav.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace soarsim::sim
