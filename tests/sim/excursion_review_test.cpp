#include "soarsim/sim/excursion_review.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace soarsim::sim {
namespace {

const planner::PlanarBounds kSquare{Vec2::Zero(), Vec2(1000.0, 1000.0)};

GliderState start_at(double x_m, double y_m, double heading_rad) {
  GliderState g;
  g.x_m = x_m;
  g.y_m = y_m;
  g.z_m = 400.0;
  g.heading_rad = heading_rad;
  return g;
}

TEST(ExcursionForced, HeadingStraightAtAnEdgeATurnBackAdvancesOneTurnRadius) {
  // Still air: a U-turn at the bank limit goes one radius (34 m) further toward the edge.
  const GliderParams glider;
  const double r = glider.min_turn_radius_m();
  EXPECT_NEAR(r, 34.0, 0.1);
  EXPECT_TRUE(excursion_forced(start_at(1000.0 - (r - 0.5), 500.0, 0.0), kSquare, Vec2::Zero(), glider));
  EXPECT_FALSE(excursion_forced(start_at(1000.0 - (r + 0.5), 500.0, 0.0), kSquare, Vec2::Zero(), glider));
}

TEST(ExcursionForced, AWindOutwardCarriesTheTurnOutAndAWindInwardHoldsItBack) {
  const GliderParams glider;
  const double v = glider.airspeed_mps, rate = glider.max_turn_rate_radps();
  // Into a 5 m/s headwind the UAV stops closing on the edge once V cos(psi) = 5.
  const double psi = std::acos(5.0 / v);
  const double advance_m = v / rate * std::sin(psi) - 5.0 * psi / rate;  // about 17 m
  EXPECT_FALSE(excursion_forced(start_at(1000.0 - (advance_m + 0.5), 500.0, 0.0), kSquare, Vec2(-5.0, 0.0), glider));
  EXPECT_TRUE(excursion_forced(start_at(1000.0 - (advance_m - 0.5), 500.0, 0.0), kSquare, Vec2(-5.0, 0.0), glider));
  // The same start 40 m in, enough in still air, is not with 5 m/s blowing outward.
  EXPECT_FALSE(excursion_forced(start_at(960.0, 500.0, 0.0), kSquare, Vec2::Zero(), glider));
  EXPECT_TRUE(excursion_forced(start_at(960.0, 500.0, 0.0), kSquare, Vec2(5.0, 0.0), glider));
}

TEST(ExcursionForced, AlongAnEdgeTheTurnAwayStaysInButIntoACornerBothTurnsLeave) {
  const GliderParams glider;
  // 20 m from the east edge, flying north along it: turning left (west) stays in.
  EXPECT_FALSE(excursion_forced(start_at(980.0, 500.0, kPi / 2.0), kSquare, Vec2::Zero(), glider));
  // 40 m from both the east and the north edge, heading into the corner: 40 m is
  // enough for either edge alone, but turning away from one edge turns into the other.
  EXPECT_FALSE(excursion_forced(start_at(960.0, 500.0, kPi / 4.0), kSquare, Vec2::Zero(), glider));
  EXPECT_TRUE(excursion_forced(start_at(960.0, 960.0, kPi / 4.0), kSquare, Vec2::Zero(), glider));
  // Deep inside, nothing is forced whatever the heading and a 6 m/s wind.
  for (int k = 0; k < 8; ++k) {
    EXPECT_FALSE(excursion_forced(start_at(500.0, 500.0, k * kPi / 4.0), kSquare, Vec2(0.0, 6.0), glider));
  }
}

TEST(ExcursionForced, AUavThatStartsOutsideIsOutAlready) {
  EXPECT_TRUE(excursion_forced(start_at(-1.0, 500.0, 0.0), kSquare, Vec2::Zero(), GliderParams{}));
}

}  // namespace
}  // namespace soarsim::sim
