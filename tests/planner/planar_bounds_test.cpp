#include "soarsim/planner/planar_bounds.hpp"

#include <gtest/gtest.h>

namespace soarsim::planner {
namespace {

TEST(PlanarBounds, InsetKeepsACircleOfTheMarginInside) {
  const PlanarBounds area{Vec2(0, 0), Vec2(1000, 400)};
  const PlanarBounds in = area.inset(74.0);
  EXPECT_EQ(in.min_m, Vec2(74.0, 74.0));
  EXPECT_EQ(in.max_m, Vec2(926.0, 326.0));
  EXPECT_TRUE(in.contains(Vec2(74.0, 200.0)));
  EXPECT_FALSE(in.contains(Vec2(73.9, 200.0)));
  EXPECT_TRUE(area.inset(0.0).contains(Vec2(0.0, 0.0)));
}

TEST(PlanarBounds, AnAxisNarrowerThanTwoMarginsShrinksToItsMiddle) {
  const PlanarBounds in = PlanarBounds{Vec2(0, 0), Vec2(1000, 100)}.inset(74.0);
  EXPECT_EQ(in.min_m, Vec2(74.0, 50.0));
  EXPECT_EQ(in.max_m, Vec2(926.0, 50.0));
  EXPECT_TRUE(in.contains(Vec2(500.0, 50.0)));
  EXPECT_FALSE(in.contains(Vec2(500.0, 50.1)));
}

}  // namespace
}  // namespace soarsim::planner
