#include "soarsim/planner/mission_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace soarsim::planner {
namespace {

TEST(MissionPlanner, ThermalPointsArePerpendicularToThePassThroughTheCentre) {
  const Vec2 centre(300.0, 400.0);
  const double heading = 0.7;
  const auto tps = thermal_points(centre, heading, 150.0, Vec2(0.0, 0.0));
  const Vec2 pass(std::cos(heading), std::sin(heading));
  EXPECT_EQ(tps[1], centre);  // TPc
  for (const Vec2& tp : {tps[0], tps[2]}) {
    EXPECT_NEAR((tp - centre).norm(), 150.0, 1e-9);  // on the circle of the set distance
    EXPECT_NEAR((tp - centre).dot(pass), 0.0, 1e-9);  // on the perpendicular
  }
  EXPECT_NEAR((tps[0] - tps[2]).norm(), 300.0, 1e-9);  // either side of the centre
}

TEST(MissionPlanner, Tp1IsTheOneNearerTheDetectingUav) {
  const auto tps = thermal_points(Vec2(0, 0), 0.0, 100.0, Vec2(0.0, -500.0));
  EXPECT_NEAR(tps[0].y(), -100.0, 1e-9);
  EXPECT_NEAR(tps[2].y(), 100.0, 1e-9);
}

}  // namespace
}  // namespace soarsim::planner
