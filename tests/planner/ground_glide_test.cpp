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

TEST(GroundGlide, ALegsAirDistanceIsItsLengthTimesAirspeedOverGroundSpeed) {
  // air_m(from, to) is computed with one square root; it is the triangle's
  // d V / Vg in every direction, for winds below and above the airspeed.
  for (const double w : {0.5, 6.0, 13.0, 16.0}) {
    for (int k = 0; k < 36; ++k) {
      const double wind_dir = 0.3 * k, track_dir = 0.7 * k + 0.1;
      const GroundGlide g(13.89, w * Vec2(std::cos(wind_dir), std::sin(wind_dir)));
      const Vec2 from(40.0, -7.0), to = from + 321.0 * Vec2(std::cos(track_dir), std::sin(track_dir));
      const double vg = g.ground_speed_mps(to - from);
      if (vg > 1e-9) {
        EXPECT_NEAR(g.air_m(from, to), 321.0 * 13.89 / vg, 1e-9 * 321.0 * 13.89 / vg) << w << " " << k;
      } else {
        EXPECT_TRUE(std::isinf(g.air_m(from, to))) << w << " " << k;
      }
    }
    EXPECT_EQ(GroundGlide(13.89, Vec2(w, 0.0)).air_m(Vec2(1, 2), Vec2(1, 2)), 0.0);
  }
}

TEST(GroundGlide, AWindAtLeastTheAirspeedStopsTheLegsItBlocks) {
  const GroundGlide g(5.0, Vec2(6.0, 0.0));
  EXPECT_EQ(g.ground_speed_mps(Vec2(-1, 0)), 0.0);       // straight upwind
  EXPECT_EQ(g.ground_speed_mps(Vec2(0, 1)), 0.0);        // across: the crosswind beats V
  EXPECT_TRUE(std::isinf(g.air_m(Vec2(0, 0), Vec2(-50, 0))));
  EXPECT_DOUBLE_EQ(g.ground_speed_mps(Vec2(1, 0)), 11.0);  // downwind is fine
}

TEST(GroundGlide, APointCarriedByTheAirMassIsMetAtItsDistanceNow) {
  // In the air mass it stands still: the UAV flies straight at it, |offset| of air.
  const GroundGlide g(13.89, Vec2(4.0, -3.0));
  EXPECT_EQ(g.intercept_air_m(Vec2(300, 400), Vec2(4.0, -3.0)), 500.0);
  EXPECT_EQ(g.intercept_air_m(Vec2::Zero(), Vec2(1.0, 1.0)), 0.0);
  // A fixed ground point is the leg over the ground: the same as air_m.
  EXPECT_NEAR(g.intercept_air_m(Vec2(-300, 200), Vec2::Zero()), g.air_m(Vec2::Zero(), Vec2(-300, 200)),
              1e-9);
}

TEST(GroundGlide, AMovingPointIsMetWhereBothArrive) {
  // Still air, V = 5. Running away along the offset at 3: met after 100 / (5 - 3)
  // = 50 s, 250 m of air; coming head-on at 3: 100 / 8 s, 62.5 m.
  const GroundGlide still(5.0, Vec2::Zero());
  EXPECT_DOUBLE_EQ(still.intercept_air_m(Vec2(100, 0), Vec2(3, 0)), 250.0);
  EXPECT_DOUBLE_EQ(still.intercept_air_m(Vec2(100, 0), Vec2(-3, 0)), 62.5);
  // Across at 3: the 3-4-5 triangle, 100 m ahead at 4 m/s of closing: 125 m.
  EXPECT_DOUBLE_EQ(still.intercept_air_m(Vec2(100, 0), Vec2(0, 3)), 125.0);
  // Faster than the UAV and running away: never met; coming head-on: met.
  EXPECT_TRUE(std::isinf(still.intercept_air_m(Vec2(100, 0), Vec2(6, 0))));
  EXPECT_DOUBLE_EQ(still.intercept_air_m(Vec2(100, 0), Vec2(-6, 0)), 5.0 * 100.0 / 11.0);
  // In a wind, the point's motion through the air mass is what counts: a point
  // 3 m/s faster than a 2 m/s wind is the first case again.
  const GroundGlide windy(5.0, Vec2(2.0, 0.0));
  EXPECT_DOUBLE_EQ(windy.intercept_air_m(Vec2(100, 0), Vec2(5, 0)), 250.0);
  // Where it is met, it is: the meeting point lies V T of air away, for any case.
  for (const Vec2& target : {Vec2(1.0, 2.0), Vec2(-1.0, 0.5), Vec2(0.0, -4.0)}) {
    const Vec2 offset(-120.0, 70.0);
    const double air = windy.intercept_air_m(offset, target);
    const double t = air / 5.0;
    const Vec2 met = offset + (target - Vec2(2.0, 0.0)) * t;  // in the air mass
    EXPECT_NEAR(met.norm(), air, 1e-9);
  }
}

TEST(GroundGlide, TheMeanAirFactorIsTheAverageOverDirections) {
  EXPECT_EQ(GroundGlide(13.89, Vec2::Zero()).mean_air_factor(), 1.0);
  for (const Vec2& wind : {Vec2(3.0, 0.0), Vec2(-3.6, 4.8), Vec2(0.0, 11.0)}) {
    const GroundGlide g(13.89, wind);
    double sum = 0.0;
    const int n = 20000;
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * 3.14159265358979 * (k + 0.5) / n;
      sum += g.air_m(Vec2::Zero(), Vec2(std::cos(a), std::sin(a)));
    }
    EXPECT_NEAR(g.mean_air_factor(), sum / n, 1e-6) << wind.transpose();
  }
  EXPECT_TRUE(std::isinf(GroundGlide(5.0, Vec2(0.0, 5.0)).mean_air_factor()));
}

TEST(GroundGlide, TheLeastAirDistanceBoundsEveryDirection) {
  const GroundGlide g(13.89, Vec2(4.0, -2.5));
  for (int k = 0; k < 360; ++k) {
    const double a = k * 3.14159265358979 / 180.0;
    const Vec2 d(std::cos(a), std::sin(a));
    EXPECT_LE(g.least_air_m(500.0), g.air_m(Vec2::Zero(), Vec2(500.0 * d)) + 1e-9) << k;
  }
}

TEST(GroundGlide, TheWindCorrectionAngleFliesTheCourse) {
  // Whatever the course and wind, air velocity plus wind points along the course,
  // at the ground speed GroundGlide gives; still air is the course exactly.
  const double v = 13.89;
  EXPECT_EQ(heading_for_course(0.7, Vec2::Zero(), v), 0.7);
  EXPECT_NEAR(heading_for_course(0.0, Vec2(0.0, 6.0), v), -std::asin(6.0 / v), 1e-12);
  for (const Vec2& wind : {Vec2(4.0, -3.0), Vec2(-6.0, 1.0), Vec2(0.5, 5.5)}) {
    for (double course = -3.0; course < 3.2; course += 0.37) {
      const double h = heading_for_course(course, wind, v);
      const Vec2 ground = v * Vec2(std::cos(h), std::sin(h)) + wind;
      const Vec2 along(std::cos(course), std::sin(course));
      EXPECT_NEAR(ground.dot(Vec2(-along.y(), along.x())), 0.0, 1e-9);
      EXPECT_NEAR(ground.dot(along), GroundGlide(v, wind).ground_speed_mps(along), 1e-9);
    }
  }
}

}  // namespace
}  // namespace soarsim::planner
