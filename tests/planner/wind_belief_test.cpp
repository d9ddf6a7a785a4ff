#include "soarsim/planner/wind_belief.hpp"

#include <gtest/gtest.h>

namespace soarsim::planner {
namespace {

TEST(WindBelief, NoEstimateIsStillAir) {
  const WindBelief b;
  EXPECT_FALSE(b.team_mps().has_value());
  EXPECT_EQ(b.for_uav(UavId{0}), Vec2::Zero());
}

TEST(WindBelief, AUavFliesWithItsOwnEstimateElseTheTeamsMean) {
  WindBelief b;
  b.report(UavId{2}, 10.0, Vec2(4.0, 0.0));
  b.report(UavId{0}, 20.0, Vec2(2.0, 2.0));
  EXPECT_EQ(b.reporters(), 2u);
  EXPECT_EQ(b.for_uav(UavId{0}), Vec2(2.0, 2.0));
  EXPECT_EQ(b.for_uav(UavId{2}), Vec2(4.0, 0.0));
  EXPECT_EQ(b.for_uav(UavId{1}), Vec2(3.0, 1.0));  // has none: the team's
  // A newer estimate replaces the UAV's last one.
  b.report(UavId{2}, 30.0, Vec2(0.0, 4.0));
  EXPECT_EQ(b.reporters(), 2u);
  EXPECT_EQ(*b.team_mps(), Vec2(1.0, 3.0));
}

TEST(WindBelief, LessThanItsResolutionIsStillAir) {
  WindBelief b;
  b.report(UavId{0}, 1.0, Vec2(0.2, 0.1));
  EXPECT_EQ(b.for_uav(UavId{0}), Vec2::Zero());
  EXPECT_EQ(*b.team_mps(), Vec2::Zero());
  b.report(UavId{1}, 2.0, Vec2(-0.2, -0.1));
  EXPECT_EQ(*b.team_mps(), Vec2::Zero());
}

}  // namespace
}  // namespace soarsim::planner
