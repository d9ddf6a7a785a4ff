#include "soarsim/common/angles.hpp"

#include <gtest/gtest.h>

namespace soarsim {
namespace {

TEST(WrapPi, MapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_pi(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap_pi(kPi), -kPi);
  EXPECT_DOUBLE_EQ(wrap_pi(-kPi), -kPi);
  EXPECT_NEAR(wrap_pi(3.0 * kPi / 2.0), -kPi / 2.0, 1e-12);
  EXPECT_NEAR(wrap_pi(-3.14159), -3.14159, 1e-12);
  EXPECT_NEAR(wrap_pi(1000.0), 1000.0 - 159.0 * kTwoPi, 1e-9);
  for (double a = -50.0; a < 50.0; a += 0.37) {
    const double w = wrap_pi(a);
    ASSERT_GE(w, -kPi);
    ASSERT_LT(w, kPi);
    ASSERT_NEAR(std::remainder(w - a, kTwoPi), 0.0, 1e-9);
  }
}

TEST(Angles, DegreesRoundTrip) {
  EXPECT_NEAR(deg_to_rad(30.0), 0.5235987755982988, 1e-15);
  EXPECT_NEAR(rad_to_deg(deg_to_rad(123.4)), 123.4, 1e-12);
}

}  // namespace
}  // namespace soarsim
