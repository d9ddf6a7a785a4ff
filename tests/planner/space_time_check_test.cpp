// planner/src/space_time_check.hpp: what a planned state may be.

#include "space_time_check.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace soarsim::planner {
namespace {

DeconflictionProblem one_uav_in(const PlanarBounds& area, const Vec2& start_m) {
  DeconflictionProblem p;
  p.uavs = {{UavId{0}, TimedState{0.0, Vec3(start_m.x(), start_m.y(), 400.0), 0.0, ThermalId::none()},
             Vec2(500.0, 500.0)}};
  p.area = area;
  return p;
}

TimedState at(double x, double y, double heading_rad) {
  return TimedState{1.0, Vec3(x, y, 400.0), heading_rad, ThermalId::none()};
}

TEST(SpaceTimeCheck, AStateInsideFromWhichEveryTurnLeavesTheAreaIsOutside) {
  const PlanarBounds area{Vec2::Zero(), Vec2(1000.0, 1000.0)};
  const DeconflictionProblem p = one_uav_in(area, Vec2(500.0, 500.0));
  const SpaceTimeCheck check(p, 0.0, {});
  ASSERT_EQ(check.allowed_out_m(0), 0.0);
  const double r = p.glider.airspeed_mps / p.max_turn_rate_radps;  // 34 m
  // Straight at the east edge: a turn back advances one radius, and the guard
  // keeps 2 m (FenceGuard::kMargin_m) inside.
  const double room_m = r + FenceGuard::kMargin_m;
  EXPECT_EQ(check.verdict(at(1000.0 - room_m - 0.5, 500.0, 0.0), 0), SpaceTimeCheck::Verdict::valid);
  EXPECT_EQ(check.verdict(at(1000.0 - room_m + 0.5, 500.0, 0.0), 0), SpaceTimeCheck::Verdict::outside_area);
  // The same place flying along the edge, or away from it, is fine.
  EXPECT_EQ(check.verdict(at(1000.0 - room_m + 0.5, 500.0, 0.5 * kPi), 0), SpaceTimeCheck::Verdict::valid);
  EXPECT_EQ(check.verdict(at(1000.0 - room_m + 0.5, 500.0, kPi), 0), SpaceTimeCheck::Verdict::valid);
  // Into a corner, 40 m from both edges: each alone leaves room, not both.
  EXPECT_EQ(check.verdict(at(960.0, 960.0, 0.25 * kPi), 0), SpaceTimeCheck::Verdict::outside_area);
  EXPECT_EQ(check.verdict(at(960.0, 500.0, 0.25 * kPi), 0), SpaceTimeCheck::Verdict::valid);
}

TEST(SpaceTimeCheck, AUavThatStartsOutsideIsHeldOnlyToItsAllowance) {
  const PlanarBounds area{Vec2::Zero(), Vec2(1000.0, 1000.0)};
  const DeconflictionProblem p = one_uav_in(area, Vec2(1005.0, 500.0));
  const SpaceTimeCheck check(p, 0.0, {});
  ASSERT_GT(check.allowed_out_m(0), 5.0);
  // Heading out, 10 m inside: no turn keeps it in, but it may go out by its allowance.
  EXPECT_EQ(check.verdict(at(990.0, 500.0, 0.0), 0), SpaceTimeCheck::Verdict::valid);
}

}  // namespace
}  // namespace soarsim::planner
