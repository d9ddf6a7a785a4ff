#include "soarsim/planner/wind_cost_to_go.hpp"

#include <gtest/gtest.h>

namespace soarsim::planner {
namespace {

// 6 m/s toward +x at 14 m/s: 8 m/s upwind, 20 m/s downwind. Points at x = 0 and
// x = 1000 m: a span of 1000 m along the wind.
WindCostToGo span_of_1000_m(const Vec2& wind_mps = Vec2(6.0, 0.0)) {
  WindCostToGo to_go(wind_mps, 14.0);
  to_go.include(Vec2(0.0, 0.0));
  to_go.include(Vec2(1000.0, 250.0));
  return to_go;
}

TEST(WindCostToGo, IsZeroInStillAir) {
  const WindCostToGo to_go = span_of_1000_m(Vec2::Zero());
  EXPECT_FALSE(to_go.active());
  EXPECT_EQ(to_go.at_s(Vec2(1000.0, 0.0)), 0.0);
  EXPECT_EQ(to_go.least_s(), 0.0);
}

TEST(WindCostToGo, AtTheDownwindEndItIsTheWayBackIntoTheWind) {
  // From x = 1000: upwind to 0 at 8 m/s, 125 s, against 1000 / 14 in still air.
  const WindCostToGo to_go = span_of_1000_m();
  ASSERT_TRUE(to_go.active());
  EXPECT_NEAR(to_go.at_s(Vec2(1000.0, 0.0)), 1000.0 / 8.0 - 1000.0 / 14.0, 1e-9);
}

TEST(WindCostToGo, AtTheUpwindEndTheWindHelps) {
  // From x = 0: downwind to 1000 at 20 m/s, 50 s, against 1000 / 14.
  const WindCostToGo to_go = span_of_1000_m();
  EXPECT_NEAR(to_go.at_s(Vec2(0.0, -400.0)), 1000.0 / 20.0 - 1000.0 / 14.0, 1e-9);
}

TEST(WindCostToGo, InBetweenTheQuickerOrderCounts) {
  // From x = 250: upwind first 250 / 8 + 1000 / 20 = 81.25 s, downwind first
  // 750 / 20 + 1000 / 8 = 162.5 s; in still air 250 / 14 + 1000 / 14.
  const WindCostToGo to_go = span_of_1000_m();
  EXPECT_NEAR(to_go.at_s(Vec2(250.0, 0.0)), 81.25 - 1250.0 / 14.0, 1e-9);
  // Only the place along the wind counts: the same anywhere across it.
  EXPECT_DOUBLE_EQ(to_go.at_s(Vec2(250.0, 900.0)), to_go.at_s(Vec2(250.0, -900.0)));
}

TEST(WindCostToGo, TheWindsDirectionIsItsAxis) {
  // The same span along a wind toward +y.
  WindCostToGo to_go(Vec2(0.0, 6.0), 14.0);
  to_go.include(Vec2(300.0, 0.0));
  to_go.include(Vec2(-200.0, 1000.0));
  EXPECT_NEAR(to_go.at_s(Vec2(0.0, 1000.0)), 1000.0 / 8.0 - 1000.0 / 14.0, 1e-9);
}

TEST(WindCostToGo, TheLeastIsNoMoreThanAnywhereOnTheSpanAndIsReached) {
  for (const double w : {1.0, 3.0, 6.0, 10.0, 12.0}) {
    const WindCostToGo to_go = span_of_1000_m(Vec2(w, 0.0));
    ASSERT_TRUE(to_go.active()) << w;
    double lowest = to_go.at_s(Vec2(0.0, 0.0));
    for (int i = 0; i <= 1000; ++i) {
      const double at = to_go.at_s(Vec2(i, 0.0));
      EXPECT_LE(to_go.least_s(), at + 1e-9) << w << " at " << i;
      lowest = std::min(lowest, at);
    }
    EXPECT_NEAR(to_go.least_s(), lowest, 1e-6) << w;
  }
}

TEST(WindCostToGo, IsOffInAWindNearTheAirspeedAndBeforeAnyPoint) {
  EXPECT_FALSE(span_of_1000_m(Vec2(12.7, 0.0)).active());  // 0.9 x 14 = 12.6
  const WindCostToGo none(Vec2(6.0, 0.0), 14.0);
  EXPECT_FALSE(none.active());
  EXPECT_EQ(none.at_s(Vec2(5.0, 5.0)), 0.0);
  EXPECT_EQ(none.least_s(), 0.0);
}

}  // namespace
}  // namespace soarsim::planner
