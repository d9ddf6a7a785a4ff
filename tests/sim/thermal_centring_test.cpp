#include "soarsim/sim/thermal_centring.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "soarsim/common/angles.hpp"

namespace soarsim::sim {
namespace {

constexpr double kAirspeed_mps = 13.89;
constexpr double kStep_s = 0.1;

/// Flies one orbit and a little (19 s) of radius 40 m round the origin from t0_s,
/// feeding centring the climb rate lift(position); true if any step said the
/// circle moved toward the core.
bool fly_orbit(ThermalCentring& centring, double t0_s,
               const std::function<double(const Vec2&)>& lift) {
  const double radius_m = planner::GuidanceParams{}.orbit_radius_m;
  bool moved = false;
  for (int k = 1; k <= 190; ++k) {
    const double t = t0_s + k * kStep_s;
    const double angle = kAirspeed_mps * (t - t0_s) / radius_m;
    const Vec2 here = radius_m * Vec2(std::cos(angle), std::sin(angle));
    moved = centring.circle(t, kStep_s, here, lift(here)) || moved;
  }
  return moved;
}

/// A climb whose first orbit (0 to 18.1 s) felt no lift: searching since 18.1 s.
ThermalCentring searching_after_an_orbit_without_lift(const planner::GuidanceParams& params) {
  ThermalCentring centring(params, kAirspeed_mps);
  centring.start(0.0);
  fly_orbit(centring, 0.0, [](const Vec2&) { return -0.5; });
  return centring;
}

TEST(ThermalCentring, EvenLiftAllRoundLeavesTheCircleWhereItIs) {
  ThermalCentring centring(planner::GuidanceParams{}, kAirspeed_mps);
  centring.start(0.0);
  EXPECT_FALSE(fly_orbit(centring, 0.0, [](const Vec2&) { return 1.0; }));
  EXPECT_EQ(centring.offset_m(), Vec2::Zero());
  EXPECT_FALSE(centring.centred());
  EXPECT_FALSE(centring.searching());
  EXPECT_FALSE(centring.centred_at(Vec2(5, 5)).has_value());
  EXPECT_DOUBLE_EQ(centring.last_lift_offset(), 1.0);
}

TEST(ThermalCentring, AnOrbitMovesTheCircleTowardTheLiftWeightedCentroid) {
  // Lift on the east half only: its centroid is the half circle's, 2R/pi east.
  const planner::GuidanceParams params;
  ThermalCentring centring(params, kAirspeed_mps);
  centring.start(0.0);
  EXPECT_TRUE(fly_orbit(centring, 0.0, [](const Vec2& p) { return p.x() > 0.0 ? 2.0 : 0.5; }));
  const double centroid_m = 2.0 * params.orbit_radius_m / kPi;
  EXPECT_NEAR(centring.offset_m().x(), params.centring_gain * centroid_m, 1.5);
  EXPECT_NEAR(centring.offset_m().y(), 0.0, 1.5);
  EXPECT_TRUE(centring.centred());
  ASSERT_TRUE(centring.centred_at(Vec2(100, 0)).has_value());
  EXPECT_EQ(*centring.centred_at(Vec2(100, 0)), Vec2(100, 0) + centring.offset_m());
  EXPECT_NEAR(centring.last_lift_offset(), centroid_m / params.orbit_radius_m, 0.05);
  // ... and the shift per orbit's duration adds to the drift the circle follows.
  EXPECT_GT(centring.drift_mps().x(), 0.2);
  const Vec2 before = centring.offset_m();
  centring.hold(2.0);
  EXPECT_NEAR((centring.offset_m() - before - 2.0 * centring.drift_mps()).norm(), 0.0, 1e-12);
}

TEST(ThermalCentring, WithoutGainItNeverCentres) {
  planner::GuidanceParams params;
  params.centring_gain = 0.0;
  ThermalCentring centring(params, kAirspeed_mps);
  centring.start(0.0);
  EXPECT_FALSE(fly_orbit(centring, 0.0, [](const Vec2& p) { return p.x() > 0.0 ? 2.0 : 0.5; }));
  EXPECT_EQ(centring.offset_m(), Vec2::Zero());
  EXPECT_FALSE(centring.centred());
}

TEST(ThermalCentring, NoLiftAllRoundStartsASearchOnAGrowingCircle) {
  const planner::GuidanceParams params;
  ThermalCentring centring = searching_after_an_orbit_without_lift(params);
  ASSERT_TRUE(centring.searching());
  const double orbit_s = kTwoPi * params.orbit_radius_m / kAirspeed_mps;
  // The search began where the orbit ended: the first step at or past orbit_s.
  const double began_s = std::ceil(orbit_s / kStep_s) * kStep_s;
  EXPECT_NEAR(centring.radius_m(began_s), params.orbit_radius_m, 1e-6);
  EXPECT_NEAR(centring.radius_m(began_s + 10.0),
              params.orbit_radius_m + 10.0 * params.search_growth_mps, 1e-6);
  EXPECT_DOUBLE_EQ(centring.radius_m(began_s + 1000.0), params.search_radius_m);
  // Held, the search's clock stops.
  centring.hold(10.0);
  EXPECT_NEAR(centring.radius_m(began_s + 20.0),
              params.orbit_radius_m + 10.0 * params.search_growth_mps, 1e-6);
}

TEST(ThermalCentring, ASearchFindsLiftFeltLongEnoughAndCentresThere) {
  const planner::GuidanceParams params;  // search_lift_s = 1
  ThermalCentring centring = searching_after_an_orbit_without_lift(params);
  ASSERT_TRUE(centring.searching());
  const Vec2 believed(0, 0), here(100, 50);
  EXPECT_EQ(centring.search(30.0, here, believed, 0.8), SearchStep::searching);
  EXPECT_EQ(centring.search(30.5, here, believed, 0.8), SearchStep::searching);
  EXPECT_EQ(centring.search(30.6, here, believed, -0.1), SearchStep::searching);  // lost it
  EXPECT_EQ(centring.search(31.0, here, believed, 0.8), SearchStep::searching);
  EXPECT_EQ(centring.search(32.0, here, believed, 0.8), SearchStep::found);
  EXPECT_FALSE(centring.searching());
  EXPECT_EQ(centring.offset_m(), here - believed);
  EXPECT_DOUBLE_EQ(centring.radius_m(40.0), params.orbit_radius_m);
}

TEST(ThermalCentring, ASearchThatFindsNothingTimesOut) {
  const planner::GuidanceParams params;  // search_timeout_s = 150
  ThermalCentring centring = searching_after_an_orbit_without_lift(params);
  ASSERT_TRUE(centring.searching());
  const double began_s = 18.1;
  EXPECT_EQ(centring.search(began_s + 149.0, Vec2(0, 0), Vec2(0, 0), -0.5), SearchStep::searching);
  EXPECT_EQ(centring.search(began_s + 150.5, Vec2(0, 0), Vec2(0, 0), -0.5), SearchStep::timed_out);
}

}  // namespace
}  // namespace soarsim::sim
