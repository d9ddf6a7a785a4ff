// Circling climbs found on a made flight whose climbs, drift and radius are known.

#include "soarsim/flightlog/climbs.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "soarsim/common/angles.hpp"

namespace soarsim::flightlog {
namespace {

/// A glide east, then circles of radius r (period T) climbing at w and drifting
/// with the wind, then a glide again; samples every dt.
Flight made_flight(double dt_s, double circling_s, double climb_mps, const Vec2& wind_mps, double radius_m = 70.0,
                   double period_s = 25.0) {
  Flight f;
  Vec3 p(0.0, 0.0, 1000.0);
  const double v = 2.0 * kPi * radius_m / period_s;
  double t = 0.0;
  const auto add = [&](double heading) {
    FlightSample s;
    s.t_s = t;
    s.position_m = p;
    s.track_rad = heading;
    f.samples.push_back(s);
  };
  for (; t < 300.0; t += dt_s) {
    p += Vec3(25.0 * dt_s, 0.0, -1.0 * dt_s);
    add(0.0);
  }
  const Vec2 centre = horizontal(p) + Vec2(0.0, radius_m);
  const double t0 = t;
  for (; t < t0 + circling_s; t += dt_s) {
    const double a = -kPi / 2.0 + 2.0 * kPi * (t - t0) / period_s;
    const Vec2 xy = centre + wind_mps * (t - t0) + radius_m * Vec2(std::cos(a), std::sin(a));
    p = Vec3(xy.x(), xy.y(), p.z() + climb_mps * dt_s);
    add(0.0);
  }
  for (const double t1 = t; t < t1 + 300.0; t += dt_s) {
    p += Vec3(25.0 * dt_s, 0.0, -1.0 * dt_s);
    add(0.0);
  }
  for (std::size_t i = 1; i < f.samples.size(); ++i) {
    const Vec2 d = horizontal(f.samples[i].position_m - f.samples[i - 1].position_m);
    f.samples[i].track_rad = std::atan2(d.y(), d.x());
  }
  (void)v;
  return f;
}

TEST(Climbs, FindsACirclingClimbItsRateRadiusAndDrift) {
  const Flight f = made_flight(1.0, 300.0, 1.5, Vec2(3.0, -1.0));
  const std::vector<Climb> climbs = find_climbs(f);
  ASSERT_EQ(climbs.size(), 1u);
  const Climb& c = climbs.front();
  EXPECT_NEAR(c.start_s, 300.0, 12.0);  // within half the turn-rate window
  EXPECT_NEAR(c.end_s, 600.0, 12.0);
  EXPECT_NEAR(c.climb_mps, 1.5, 0.2);
  EXPECT_GE(c.circles, 10);
  EXPECT_NEAR(c.circling_radius_m, 70.0, 6.0);  // the drift smears each circle a little
  EXPECT_NEAR(c.drift_mps.x(), 3.0, 0.1);
  EXPECT_NEAR(c.drift_mps.y(), -1.0, 0.1);
  const std::optional<Vec2> wind = wind_from_climbs(climbs);
  ASSERT_TRUE(wind);
  EXPECT_NEAR(wind->x(), 3.0, 0.1);
}

TEST(Climbs, WorksAtALoggersSparseCadence) {
  const Flight f = made_flight(4.0, 240.0, 2.0, Vec2(0.0, 2.0));
  const std::vector<Climb> climbs = find_climbs(f);
  ASSERT_EQ(climbs.size(), 1u);
  EXPECT_NEAR(climbs.front().climb_mps, 2.0, 0.3);
  EXPECT_NEAR(climbs.front().drift_mps.y(), 2.0, 0.2);
}

TEST(Climbs, CirclingThatLosesHeightOrIsBriefIsNoClimb) {
  EXPECT_TRUE(find_climbs(made_flight(1.0, 200.0, -0.5, Vec2::Zero())).empty());
  EXPECT_TRUE(find_climbs(made_flight(1.0, 20.0, 2.0, Vec2::Zero())).empty());
  EXPECT_FALSE(wind_from_climbs({}).has_value());
}

}  // namespace
}  // namespace soarsim::flightlog
