#include "soarsim/planner/nearest_first.hpp"

#include <gtest/gtest.h>

namespace soarsim::planner {
namespace {

MissionPoint poi(int id, double x, double y, bool visited = false) {
  MissionPoint p;
  p.id = PointId{id};
  p.position_m = Vec2(x, y);
  p.visited = visited;
  return p;
}

UavReport uav(int id, double x, double y) {
  return UavReport{UavId{id}, 0.0, Vec3(x, y, 300.0), 0.0, true};
}

TEST(NearestFirst, EachUavTakesTheNearestFreePoi) {
  const std::vector<MissionPoint> points = {poi(0, 100, 0), poi(1, 1000, 0), poi(2, 50, 0)};
  const std::vector<UavReport> uavs = {uav(1, 0, 0), uav(0, 0, 0)};
  const auto plans = plan_nearest_first(0.0, uavs, points);
  ASSERT_EQ(plans.size(), 2u);
  // Ascending id: UAV 0 first takes PoI 2 (50 m), UAV 1 then PoI 0 (100 m).
  EXPECT_EQ(plans[0].uav, UavId{0});
  EXPECT_EQ(plans[0].waypoints.at(1).point, PointId{2});
  EXPECT_EQ(plans[1].uav, UavId{1});
  EXPECT_EQ(plans[1].waypoints.at(1).point, PointId{0});
  EXPECT_EQ(plans[0].kind, PlanKind::to_point);
  EXPECT_EQ(plans[0].waypoints.size(), 2u);
  EXPECT_EQ(plans[0].waypoints[0].kind, WaypointKind::start);
}

TEST(NearestFirst, SkipsVisitedAndReservedPoints) {
  const std::vector<MissionPoint> points = {poi(0, 10, 0, true), poi(1, 20, 0), poi(2, 30, 0)};
  const std::vector<UavReport> uavs = {uav(0, 0, 0)};
  const std::vector<PointId> reserved = {PointId{1}};
  const auto plans = plan_nearest_first(0.0, uavs, points, reserved);
  ASSERT_EQ(plans.size(), 1u);
  EXPECT_EQ(plans[0].waypoints.at(1).point, PointId{2});
}

TEST(NearestFirst, HoldsWhenNothingIsLeft) {
  const std::vector<MissionPoint> points = {poi(0, 10, 0, true)};
  const std::vector<UavReport> uavs = {uav(0, 5, 6)};
  const auto plans = plan_nearest_first(3.0, uavs, points);
  ASSERT_EQ(plans.size(), 1u);
  EXPECT_EQ(plans[0].kind, PlanKind::hold);
  EXPECT_EQ(plans[0].waypoints.back().kind, WaypointKind::hold);
  EXPECT_DOUBLE_EQ(plans[0].waypoints.back().position_m.x(), 5.0);
}

TEST(NearestFirst, InactiveUavsGetNoPlan) {
  const std::vector<MissionPoint> points = {poi(0, 10, 0)};
  std::vector<UavReport> uavs = {uav(0, 0, 0)};
  uavs[0].active = false;
  EXPECT_TRUE(plan_nearest_first(0.0, uavs, points).empty());
}

TEST(NearestFirst, TiesKeepTheLowerPointIndex) {
  const std::vector<MissionPoint> points = {poi(0, 0, 100), poi(1, 100, 0)};
  const auto plans = plan_nearest_first(0.0, std::vector<UavReport>{uav(0, 0, 0)}, points);
  EXPECT_EQ(plans[0].waypoints.at(1).point, PointId{0});
}

}  // namespace
}  // namespace soarsim::planner
