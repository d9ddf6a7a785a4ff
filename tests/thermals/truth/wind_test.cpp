#include "soarsim/thermals/truth/wind.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "soarsim/common/angles.hpp"
#include "soarsim/common/random.hpp"
#include "soarsim/thermals/truth/field.hpp"

namespace soarsim::thermals::truth {
namespace {

WindParams blowing(double speed_mps, WindProfile profile = WindProfile::constant) {
  WindParams p;
  p.speed_mps = speed_mps;
  p.direction_rad = kPi / 2.0;  // toward +y
  p.profile = profile;
  return p;
}

TEST(Wind, ProfilesAtTheirReferencePoints) {
  EXPECT_DOUBLE_EQ(mean_wind_speed_mps(blowing(6.0), 1234.0), 6.0);
  const WindParams power = blowing(6.0, WindProfile::power_law);  // z_ref 10 m, 1/7
  EXPECT_DOUBLE_EQ(mean_wind_speed_mps(power, 10.0), 6.0);
  EXPECT_NEAR(mean_wind_speed_mps(power, 1280.0), 6.0 * 2.0, 1e-12);  // 128 = 2^7
  EXPECT_EQ(mean_wind_speed_mps(power, 0.0), 0.0);
  const WindParams log = blowing(6.0, WindProfile::logarithmic);  // z_ref 10 m, z0 0.1 m
  EXPECT_NEAR(mean_wind_speed_mps(log, 10.0), 6.0, 1e-12);
  EXPECT_NEAR(mean_wind_speed_mps(log, 100.0), 6.0 * 1.5, 1e-12);  // ln 1000 / ln 100
  EXPECT_EQ(mean_wind_speed_mps(log, 0.1), 0.0);
  const Vec2 w = mean_wind_mps(blowing(6.0), 500.0);
  EXPECT_NEAR(w.x(), 0.0, 1e-12);
  EXPECT_NEAR(w.y(), 6.0, 1e-12);
}

TEST(Wind, ColumnMeanIsTheProfilesAverageOverTheColumn) {
  for (const WindProfile profile :
       {WindProfile::constant, WindProfile::power_law, WindProfile::logarithmic}) {
    const WindParams p = blowing(5.0, profile);
    const double top_m = 1400.0;
    const int n = 200000;
    double sum = 0.0;  // midpoint rule
    for (int k = 0; k < n; ++k) sum += mean_wind_speed_mps(p, (k + 0.5) * top_m / n);
    EXPECT_NEAR(column_mean_wind_mps(p, top_m).y(), sum / n, 1e-4) << static_cast<int>(profile);
  }
}

TEST(Wind, TheFieldsTabulatedProfileIsTheFormula) {
  for (const WindProfile profile : {WindProfile::power_law, WindProfile::logarithmic}) {
    const WindField f(blowing(6.0, profile), 1);
    for (double z = 10.0; z < 12000.0; z += 13.7) {
      EXPECT_NEAR(f.mean_at(z).y(), mean_wind_speed_mps(blowing(6.0, profile), z), 2e-3) << z;
    }
  }
}

TEST(Wind, TheProfilesNodesAreTheFormulaWhateverOrderTheyAreFirstNeededIn) {
  // The table fills as heights are asked for: nodes exact, and the same values
  // from a field asked in any order as from a fresh one asked once.
  for (const WindProfile profile : {WindProfile::power_law, WindProfile::logarithmic}) {
    const WindParams p = blowing(6.0, profile);
    const WindField shared(p, 1);
    RandomStream rng(3, "heights");
    for (int k = 0; k < 2000; ++k) {
      const double z = k % 2 == 0 ? std::floor(rng.uniform(0.0, 9999.0)) : rng.uniform(0.0, 9999.0);
      const WindField fresh(p, 1);
      ASSERT_EQ(shared.mean_at(z), fresh.mean_at(z)) << z;
      if (z == std::floor(z)) ASSERT_EQ(shared.mean_at(z).y(), mean_wind_speed_mps(p, z) * std::sin(kPi / 2.0)) << z;
    }
  }
}

TEST(Wind, BadParametersAreRefused) {
  WindParams p = blowing(5.0, WindProfile::logarithmic);
  p.reference_height_m = 0.05;  // below z0
  EXPECT_THROW(WindField(p, 1), std::invalid_argument);
  p = blowing(-1.0);
  EXPECT_THROW(WindField(p, 1), std::invalid_argument);
  p = blowing(1.0);
  p.turbulence.std_mps = 1.0;
  p.turbulence.length_scale_m = 0.0;
  EXPECT_THROW(WindField(p, 1), std::invalid_argument);
}

WindParams gusty(double std_mps) {
  WindParams p = blowing(4.0);
  p.turbulence.std_mps = std_mps;
  p.turbulence.length_scale_m = 200.0;
  p.turbulence.time_scale_s = 20.0;
  return p;
}

TEST(Gusts, NoneWithoutTurbulenceAndTheMeanWindOtherwise) {
  const WindField calm(blowing(4.0), 3);
  EXPECT_EQ(calm.gust_at(123.0, 456.0, 78.0), Vec2::Zero());
  EXPECT_EQ(calm.at(123.0, 456.0, 900.0, 78.0), Vec2(std::cos(kPi / 2.0) * 4.0, 4.0));
}

TEST(Gusts, EveryPointIsNormalWithTheGivenStd) {
  // One point off the lattice, over many seeds: the normalised blend keeps the variance.
  std::vector<double> xs, ys;
  for (std::uint64_t seed = 0; seed < 20000; ++seed) {
    const Vec2 g = WindField(gusty(1.5), seed).gust_at(1234.5, 678.9, 43.21);
    xs.push_back(g.x());
    ys.push_back(g.y());
  }
  for (const auto* v : {&xs, &ys}) {
    double mean = 0.0, var = 0.0;
    const auto n = static_cast<double>(v->size());
    for (const double x : *v) mean += x / n;
    for (const double x : *v) var += (x - mean) * (x - mean) / (n - 1.0);
    EXPECT_NEAR(mean, 0.0, 4.0 * 1.5 / std::sqrt(20000.0));
    EXPECT_NEAR(std::sqrt(var), 1.5, 0.03 * 1.5);
  }
}

double correlation(const WindField& f, double dx_m, double dt_s) {
  double sab = 0.0, saa = 0.0, sbb = 0.0;
  for (int k = 0; k < 4000; ++k) {
    const double x = 997.0 * k, y = 313.0 * (k % 37), t = 7.7 * (k % 11);
    const double a = f.gust_at(x, y, t).x(), b = f.gust_at(x + dx_m, y, t + dt_s).x();
    sab += a * b;
    saa += a * a;
    sbb += b * b;
  }
  return sab / std::sqrt(saa * sbb);
}

TEST(Gusts, CorrelatedNearbyInSpaceAndTimeAndNotFarAway) {
  const WindField f(gusty(1.0), 5);
  EXPECT_GT(correlation(f, 10.0, 0.0), 0.95);   // 5 % of the length scale
  EXPECT_GT(correlation(f, 0.0, 1.0), 0.95);    // 5 % of the time scale
  EXPECT_LT(std::abs(correlation(f, 1000.0, 0.0)), 0.1);
  EXPECT_LT(std::abs(correlation(f, 0.0, 100.0)), 0.1);
}

TEST(Gusts, TheCellCacheChangesNoValue) {
  // One field asked everywhere in turn (its cache evicting and refilling) gives what
  // a fresh field gives for each question alone.
  const WindField shared(gusty(1.0), 21);
  RandomStream rng(2, "points");
  for (int k = 0; k < 3000; ++k) {
    const double x = rng.uniform(-5000, 5000), y = rng.uniform(-5000, 5000), t = rng.uniform(0, 3000);
    const WindField fresh(gusty(1.0), 21);
    ASSERT_EQ(shared.gust_at(x, y, t), fresh.gust_at(x, y, t)) << k;
  }
}

TEST(Gusts, AreSeededAndCarriedWithTheMeanWind) {
  const WindField a(gusty(1.0), 7), b(gusty(1.0), 7), c(gusty(1.0), 8);
  EXPECT_EQ(a.gust_at(10, 20, 30), b.gust_at(10, 20, 30));
  EXPECT_NE(a.gust_at(10, 20, 30), c.gust_at(10, 20, 30));
  // Frozen turbulence: with a long time scale, the gust at a point is the one that
  // was upwind by the mean wind's travel (4 m/s toward +y).
  WindParams slow = gusty(1.0);
  slow.turbulence.time_scale_s = 1e5;
  const WindField f(slow, 9);
  for (double x = 0.0; x < 2000.0; x += 137.0) {
    const Vec2 then = f.gust_at(x, 500.0, 0.0), now = f.gust_at(x, 500.0 + 4.0 * 30.0, 30.0);
    EXPECT_NEAR((then - now).norm(), 0.0, 1e-3);
  }
}

/// A field with no noise, no births and thermals of constant strength, in a
/// 6 m/s power-law wind.
FieldParams sheared_field() {
  FieldParams p;
  p.noise_std_mps = 0.0;
  p.birth_probability = 0.0;
  p.decay = DecayProfile::constant;
  p.wind = blowing(6.0, WindProfile::power_law);
  return p;
}

/// One thermal at (1000, 1000), 1200 m tall, with its own drift.
Thermal one_thermal(Vec2 drift_mps) {
  Thermal t;
  t.id = ThermalId{0};
  t.centre_at_birth_m = Vec2(1000, 1000);
  t.drift_mps = drift_mps;
  t.max_altitude_m = 1200.0;
  return t;
}

TEST(Wind, ThermalsDriftWithTheirColumnsMeanWind) {
  FieldParams p = sheared_field();
  const Thermal t = one_thermal(Vec2(0.5, 0.0));
  const ThermalField drifting(p, {t}, 1);
  const Vec2 expected = Vec2(0.5, 0.0) + column_mean_wind_mps(p.wind, 1200.0);
  EXPECT_NEAR((drifting.ever_lived()[0].drift_mps - expected).norm(), 0.0, 1e-12);
  EXPECT_GT(drifting.sample(1000 + 100.0 * expected.x(), 1000 + 100.0 * expected.y(), 500, 100).updraft_mps, 2.99);
  p.wind.thermals_drift = false;
  const ThermalField anchored(p, {t}, 1);
  EXPECT_EQ(anchored.ever_lived()[0].drift_mps, Vec2(0.5, 0.0));
}

TEST(Wind, AThermalAliveAtTheStartKeepsItsPlaceThenAndDriftsFromThere) {
  // The generator places a thermal of initial age a where it is at t = 0; the wind
  // must not move it there (it would leave the area or its neighbours' separation).
  FieldParams p;
  p.noise_std_mps = 0.0;
  p.birth_probability = 0.0;
  Thermal t;
  t.id = ThermalId{0};
  t.birth_s = -800.0;
  t.drift_mps = Vec2(0.3, 0.1);
  t.centre_at_birth_m = Vec2(1000, 1000) - t.drift_mps * 800.0;  // at (1000, 1000) at t = 0
  p.wind = blowing(5.0);
  const ThermalField f(p, {t}, 1);
  const Thermal& windy = f.ever_lived()[0];
  EXPECT_NEAR((windy.centre_at(0.0) - Vec2(1000, 1000)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((windy.centre_at(100.0) - Vec2(1030, 1510)).norm(), 0.0, 1e-9);  // (0.3, 0.1 + 5) x 100 s
}

TEST(Wind, InAShearThermalsLeanByTheWindTheirRisingAirMeetsAgainstTheColumns) {
  FieldParams p = sheared_field();
  p.wind.thermals_lean = true;
  p.boundary = FieldBoundary::open;  // followed out of the area
  Thermal t = one_thermal(Vec2::Zero());
  t.peak_mps = 3.0;
  const Vec2 column = column_mean_wind_mps(p.wind, 1200.0);
  for (const double z : {50.0, 300.0, 700.0, 1150.0}) {
    // The lean from its definition, by the midpoint rule.
    const int n = 20000;
    double integral = 0.0;
    for (int k = 0; k < n; ++k) integral += mean_wind_speed_mps(p.wind, (k + 0.5) * z / n) * z / n;
    const Vec2 lean = Vec2(0.0, integral - z * column.y()) / 3.0;
    EXPECT_NEAR((thermal_lean_m(p.wind, 1200.0, 3.0, z) - lean).norm(), 0.0, 1e-3 * (1.0 + lean.norm())) << z;
    // The field's updraft is centred there, at every time, and the index agrees.
    ThermalField f(p, {t}, 1);
    const Thermal& windy = f.ever_lived()[0];
    for (const double time : {0.0, 300.0}) {
      f.advance_to(time);
      const Vec2 c = f.centre_m(windy, time, z);
      EXPECT_NEAR((c - windy.centre_at(time) - lean).norm(), 0.0, 1e-3 * (1.0 + lean.norm()));
      EXPECT_NEAR(f.sample(c.x(), c.y(), z, time).updraft_mps, 3.0, 1e-3) << z << " " << time;
      for (double dx = -400.0; dx <= 400.0; dx += 37.0) {
        EXPECT_EQ(f.sample(c.x() + dx, c.y() + dx, z, time).w_mps,
                  f.sample_brute_force(c.x() + dx, c.y() + dx, z, time).w_mps);
      }
    }
  }
  // Its rising air meets winds slower than the column's mean low down and faster
  // high up: the middle lags by tens of metres, and at the top the lean is undone.
  EXPECT_LT(thermal_lean_m(p.wind, 1200.0, 3.0, 500.0).y(), -20.0);
  EXPECT_NEAR(thermal_lean_m(p.wind, 1200.0, 3.0, 1200.0).y(), 0.0, 1e-9);
  // A constant wind moves the whole column alike; off, or held still, no lean.
  EXPECT_EQ(thermal_lean_m(blowing(6.0), 1200.0, 3.0, 600.0), Vec2::Zero());
  WindParams still = p.wind;
  still.thermals_drift = false;
  EXPECT_EQ(thermal_lean_m(still, 1200.0, 3.0, 600.0), Vec2::Zero());
  WindParams upright = p.wind;
  upright.thermals_lean = false;
  EXPECT_EQ(thermal_lean_m(upright, 1200.0, 3.0, 600.0), Vec2::Zero());
}

}  // namespace
}  // namespace soarsim::thermals::truth
