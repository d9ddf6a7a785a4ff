#include "soarsim/planner/conflict_resolver.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

#include "soarsim/common/angles.hpp"
#include "soarsim/common/paper.hpp"

namespace soarsim::planner {
namespace {

const PlanarBounds kArea{Vec2::Zero(), Vec2(1000.0, 1000.0)};

/// A UAV gliding straight on from (x, y) at heading h, predicted on a 1 s grid.
TrafficUav straight(int id, double x, double y, double z, double h, double horizon_s) {
  const GlidePerformance glider;
  TrafficUav u;
  u.id = UavId{id};
  u.now = TimedState{0.0, Vec3(x, y, z), h, ThermalId::none()};
  u.path.uav = u.id;
  for (double t = 0.0; t <= horizon_s + 1e-9; t += 1.0) {
    const Vec2 p = Vec2(x, y) + glider.airspeed_mps * t * Vec2(std::cos(h), std::sin(h));
    u.path.samples.push_back(TimedState{t, Vec3(p.x(), p.y(), z - glider.sink_rate_mps * t), h, ThermalId::none()});
  }
  return u;
}

ConflictResolver resolver(std::optional<PlanarBounds> area) {
  return ConflictResolver(ConflictResolutionParams{}, SeparationMinima{}, 25.0, GlidePerformance{},
                          paper::kMaxTurnRate_radps, 30.0, area);
}

/// The farthest any resolved trajectory goes out of kArea.
double farthest_out_m(const GroupResolution& r) {
  double out = 0.0;
  for (const Trajectory& t : r.result.trajectories) {
    for (const TimedState& s : t) {
      const Vec2 p = horizontal(s.position_m);
      out = std::max(out, (p - p.cwiseMax(kArea.min_m).cwiseMin(kArea.max_m)).norm());
    }
  }
  return out;
}

TEST(ConflictResolver, ItsManeuversStayInTheAreaWhereThePlansLedOut) {
  // Two UAVs converge 60 m from the east edge, both bound out of the area.
  const std::vector<TrafficUav> traffic = {straight(0, 820.0, 420.0, 400.0, 0.5, 60.0),
                                           straight(1, 820.0, 580.0, 400.0, -0.5, 60.0)};
  for (const bool fenced : {false, true}) {
    const ConflictResolver r = resolver(fenced ? std::optional<PlanarBounds>(kArea) : std::nullopt);
    const std::vector<ConflictGroup> groups = r.groups(0.0, traffic);
    ASSERT_EQ(groups.size(), 1u);
    const GroupResolution g = r.resolve(0.0, groups.front(), traffic, {}, 7);
    ASSERT_NE(g.result.status, DeconflictionStatus::failed) << fenced;
    if (fenced) {
      EXPECT_EQ(farthest_out_m(g), 0.0);
    } else {
      EXPECT_GT(farthest_out_m(g), 50.0);  // toward goals along the paths, out of the area
    }
  }
}

TEST(ConflictResolver, AUavAlreadyOutIsLedBackInAndTheOtherStaysIn) {
  // UAV 0 flies north 100 m out of the area, UAV 1 east out of it: they meet
  // at (1100, 500) in 14 s.
  const std::vector<TrafficUav> traffic = {straight(0, 1100.0, 300.0, 400.0, 0.5 * kPi, 60.0),
                                           straight(1, 900.0, 500.0, 400.0, 0.0, 60.0)};
  const ConflictResolver r = resolver(kArea);
  const std::vector<ConflictGroup> groups = r.groups(0.0, traffic);
  ASSERT_EQ(groups.size(), 1u);
  const GroupResolution g = r.resolve(0.0, groups.front(), traffic, {}, 3);
  ASSERT_EQ(g.result.status, DeconflictionStatus::solved);
  ASSERT_EQ(g.replanned.size(), 2u);
  const Trajectory& out = g.result.trajectories[0];
  EXPECT_LT(out.back().position_m.x(), 1000.0);  // its goal is inside: it came back
  for (const TimedState& s : g.result.trajectories[1]) EXPECT_TRUE(kArea.contains(horizontal(s.position_m)));
}

TEST(ConflictResolver, AGoalKeptInNextToAUavHeadingIntoACornerMovesTowardTheMiddle) {
  const ConflictResolver r = resolver(kArea);
  const double turn_m = GlidePerformance{}.airspeed_mps / paper::kMaxTurnRate_radps;
  // 78 m and 85 m from the west and south edges, heading south-south-west: its
  // path's goal, kept 68 m inside, would be 20 m away.
  const TrafficUav corner = straight(0, 78.0, 85.0, 400.0, -1.85, 60.0);
  const Vec2 start(78.0, 85.0);
  const Vec2 goal = r.goal_along(corner, 0.0);
  const Vec2 to_middle = (Vec2(500.0, 500.0) - start).normalized();
  EXPECT_NEAR((goal - start).norm(), ConflictResolutionParams{}.min_goal_distance_m, 1e-9);
  EXPECT_NEAR((goal - start).normalized().dot(to_middle), 1.0, 1e-12);
  EXPECT_GT((goal - start).norm(), 4.0 * turn_m);
  // In the middle, the goal is on the path ahead.
  const Vec2 ahead = r.goal_along(straight(1, 300.0, 500.0, 400.0, 0.0, 60.0), 0.0);
  EXPECT_DOUBLE_EQ(ahead.y(), 500.0);
  EXPECT_GE(ahead.x() - 300.0, ConflictResolutionParams{}.min_goal_distance_m);
}

}  // namespace
}  // namespace soarsim::planner
