#include "soarsim/planner/ground_glide.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace soarsim::planner {
namespace {

TEST(GroundGlide, StillAirIsTheGroundDistanceExactly) {
  const GroundGlide g(13.89, Vec2::Zero());
  EXPECT_TRUE(g.still());
  const Vec2 a(12.3, -4.5), b(1001.7, 333.3);
  EXPECT_EQ(g.air_m(a, b), (b - a).norm());
  EXPECT_EQ(g.least_air_m(777.0), 777.0);
  EXPECT_EQ(g.ground_speed_mps(Vec2(0, 1)), 13.89);
}

TEST(GroundGlide, HeadTailAndCrosswindAreTheVectorTriangle) {
  // V = 5, W = 3 toward +x: tailwind 8, headwind 2, crosswind sqrt(25 - 9) = 4.
  const GroundGlide g(5.0, Vec2(3.0, 0.0));
  EXPECT_DOUBLE_EQ(g.ground_speed_mps(Vec2(10, 0)), 8.0);
  EXPECT_DOUBLE_EQ(g.ground_speed_mps(Vec2(-10, 0)), 2.0);
  EXPECT_DOUBLE_EQ(g.ground_speed_mps(Vec2(0, 7)), 4.0);
  // 100 m into the wind is flown as 250 m through the air; downwind as 62.5 m.
  EXPECT_DOUBLE_EQ(g.air_m(Vec2(100, 0), Vec2(0, 0)), 250.0);
  EXPECT_DOUBLE_EQ(g.air_m(Vec2(0, 0), Vec2(100, 0)), 62.5);
  EXPECT_DOUBLE_EQ(g.least_air_m(100.0), 62.5);
}

TEST(GroundGlide, AWindAtLeastTheAirspeedStopsTheLegsItBlocks) {
  const GroundGlide g(5.0, Vec2(6.0, 0.0));
  EXPECT_EQ(g.ground_speed_mps(Vec2(-1, 0)), 0.0);       // straight upwind
  EXPECT_EQ(g.ground_speed_mps(Vec2(0, 1)), 0.0);        // across: the crosswind beats V
  EXPECT_TRUE(std::isinf(g.air_m(Vec2(0, 0), Vec2(-50, 0))));
  EXPECT_DOUBLE_EQ(g.ground_speed_mps(Vec2(1, 0)), 11.0);  // downwind is fine
}

TEST(GroundGlide, TheLeastAirDistanceBoundsEveryDirection) {
  const GroundGlide g(13.89, Vec2(4.0, -2.5));
  for (int k = 0; k < 360; ++k) {
    const double a = k * 3.14159265358979 / 180.0;
    const Vec2 d(std::cos(a), std::sin(a));
    EXPECT_LE(g.least_air_m(500.0), g.air_m(Vec2::Zero(), Vec2(500.0 * d)) + 1e-9) << k;
  }
}

}  // namespace
}  // namespace soarsim::planner
