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
  const SpaceTimeCheck check(p, 0.0, {}, 0.0);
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
  const SpaceTimeCheck check(p, 0.0, {}, 0.0);
  ASSERT_GT(check.allowed_out_m(0), 5.0);
  // Heading out, 10 m inside: no turn keeps it in, but it may go out by its allowance.
  EXPECT_EQ(check.verdict(at(990.0, 500.0, 0.0), 0), SpaceTimeCheck::Verdict::valid);
}

TEST(SpaceTimeCheck, APairThatStartsWithinTheMinimaMayOnlyOpenItsHorizontalDistanceBackUp) {
  // Two UAVs 40 m apart across and 26 m apart in height: inside the checked
  // minima (50 + 4 m, 25 + 4 m) from the start, as lift nobody knew of can put them.
  DeconflictionProblem p;
  p.uavs = {{UavId{0}, TimedState{0.0, Vec3(0.0, 0.0, 400.0), 0.0, ThermalId::none()}, Vec2(500.0, 0.0)},
            {UavId{1}, TimedState{0.0, Vec3(0.0, 40.0, 426.0), 0.0, ThermalId::none()}, Vec2(500.0, 40.0)}};
  const std::vector<std::size_t> both = {0, 1};
  const std::vector<bool> going = {false, false};
  const auto pair_at = [](double t_s, double gap_m, double dz_m) {
    return std::vector<TimedState>{TimedState{t_s, Vec3(10.0 * t_s, 0.0, 400.0), 0.0, ThermalId::none()},
                                   TimedState{t_s, Vec3(10.0 * t_s, gap_m, 400.0 + dz_m), 0.0, ThermalId::none()}};
  };
  // Without a recovery time such a start has no plan.
  const SpaceTimeCheck strict(p, 4.0, {}, 0.0);
  EXPECT_FALSE(strict.valid(pair_at(0.0, 40.0, 26.0), going, both));
  // With one: no closer than at the start, and the full 54 m again after 10 s,
  // linearly (47 m at 5 s). Apart in height by the checked minimum, anything goes.
  const SpaceTimeCheck check(p, 4.0, {}, 10.0);
  EXPECT_TRUE(check.valid(pair_at(0.0, 40.0, 26.0), going, both));
  EXPECT_FALSE(check.valid(pair_at(0.0, 39.5, 26.0), going, both));
  EXPECT_TRUE(check.valid(pair_at(5.0, 47.5, 26.0), going, both));
  EXPECT_FALSE(check.valid(pair_at(5.0, 46.5, 26.0), going, both));
  EXPECT_TRUE(check.valid(pair_at(20.0, 54.5, 20.0), going, both));
  EXPECT_FALSE(check.valid(pair_at(20.0, 53.5, 20.0), going, both));
  EXPECT_TRUE(check.valid(pair_at(2.0, 10.0, 29.5), going, both));
  // The same holds against traffic: a predicted path the UAV starts 40 m from.
  DeconflictionProblem alone = p;
  alone.uavs.pop_back();
  PredictedPath traffic;
  traffic.uav = UavId{1};
  for (int k = 0; k <= 30; ++k) {
    traffic.samples.push_back(TimedState{double(k), Vec3(10.0 * k, 40.0, 426.0), 0.0, ThermalId::none()});
  }
  const SpaceTimeCheck against(alone, 4.0, {traffic}, 10.0);
  const auto me_at = [](double t_s, double y_m) {
    return TimedState{t_s, Vec3(10.0 * t_s, y_m, 400.0), 0.0, ThermalId::none()};
  };
  EXPECT_EQ(against.verdict(me_at(0.0, 0.0), 0), SpaceTimeCheck::Verdict::valid);
  EXPECT_EQ(against.verdict(me_at(5.0, 0.0), 0), SpaceTimeCheck::Verdict::separation);
  EXPECT_EQ(against.verdict(me_at(5.0, -8.0), 0), SpaceTimeCheck::Verdict::valid);
  EXPECT_EQ(SpaceTimeCheck(alone, 4.0, {traffic}, 0.0).verdict(me_at(0.0, 0.0), 0), SpaceTimeCheck::Verdict::separation);
}

TEST(SpaceTimeCheck, AltitudesInDoubtGrowTheVerticalMinimumByBothSpreads) {
  // A UAV flying east at 400 m under traffic flying the same line 32 m higher:
  // clear by height (25 + 4 m). Its variometer disagrees with its prediction by
  // 1 m/s (held for 10 s): after t its altitude may be off by 10 (1 - exp(-t/10)) m.
  DeconflictionProblem p;
  p.uavs = {{UavId{0}, TimedState{0.0, Vec3(0.0, 0.0, 400.0), 0.0, ThermalId::none()}, Vec2(500.0, 0.0)}};
  PredictedPath traffic;
  traffic.uav = UavId{1};
  for (int k = 0; k <= 30; ++k) {
    traffic.samples.push_back(TimedState{double(k), Vec3(10.0 * k, 0.0, 432.0), 0.0, ThermalId::none()});
  }
  const auto me_at = [](double t_s) { return TimedState{t_s, Vec3(10.0 * t_s, 0.0, 400.0), 0.0, ThermalId::none()}; };
  EXPECT_EQ(SpaceTimeCheck(p, 4.0, {traffic}, 0.0).verdict(me_at(20.0), 0), SpaceTimeCheck::Verdict::valid);
  p.uavs[0].vertical_doubt_mps = -1.0;
  p.uavs[0].vertical_doubt_s = 10.0;
  const SpaceTimeCheck doubted(p, 4.0, {traffic}, 0.0);
  // 3 m of room: spent once 10 (1 - exp(-t/10)) passes 3, at t = 3.57 s.
  EXPECT_EQ(doubted.verdict(me_at(3.4), 0), SpaceTimeCheck::Verdict::valid);
  EXPECT_EQ(doubted.verdict(me_at(3.8), 0), SpaceTimeCheck::Verdict::separation);
  // The traffic's own spread counts the same: 1.6 m of it leaves room, and 1.7 m
  // more of mine (0.2 m/s of doubt, at 20 s) fills it.
  p.uavs[0].vertical_doubt_mps = 0.0;
  for (TimedState& s : traffic.samples) s.vertical_spread_m = 1.6;
  EXPECT_EQ(SpaceTimeCheck(p, 4.0, {traffic}, 0.0).verdict(me_at(20.0), 0), SpaceTimeCheck::Verdict::valid);
  p.uavs[0].vertical_doubt_mps = 0.2;
  EXPECT_EQ(SpaceTimeCheck(p, 4.0, {traffic}, 0.0).verdict(me_at(20.0), 0), SpaceTimeCheck::Verdict::separation);
}

}  // namespace
}  // namespace soarsim::planner
