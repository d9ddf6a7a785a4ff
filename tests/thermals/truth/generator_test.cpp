#include "soarsim/thermals/truth/generator.hpp"

#include <gtest/gtest.h>

namespace soarsim::thermals::truth {
namespace {

TEST(Generator, DrawsTheRequestedThermalsWithinRangesAndApart) {
  FieldParams p;
  p.min_separation_m = 300.0;
  p.draw.radius_m = {50.0, 120.0};
  p.draw.peak_mps = {2.0, 4.0};
  p.draw.max_altitude_m = {900.0, 1400.0};
  GeneratorParams g;
  g.count = 12;
  g.initial_age_s = {0.0, 600.0};
  RandomStream rng(1, "thermals.generator");
  IdSource<ThermalId> ids;
  const std::vector<Thermal> ts = generate_thermals(p, g, {}, rng, ids);
  ASSERT_EQ(ts.size(), 12u);
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const Thermal& t = ts[i];
    EXPECT_EQ(t.id, ThermalId{static_cast<std::int64_t>(i)});
    EXPECT_GE(t.radius_m, 50.0);
    EXPECT_LE(t.radius_m, 120.0);
    EXPECT_GE(t.peak_mps, 2.0);
    EXPECT_LE(t.peak_mps, 4.0);
    EXPECT_LE(t.birth_s, 0.0);
    EXPECT_GE(t.birth_s, -600.0);
    EXPECT_TRUE(t.alive_at(0.0));
    EXPECT_NEAR(t.drift_mps.norm(), 0.5, 1e-12);
    const Vec2 c = t.centre_at(0.0);
    EXPECT_GE(c.x(), 100.0);
    EXPECT_LE(c.y(), 1900.0);
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GE((c - ts[j].centre_at(0.0)).norm(), 300.0);
    }
  }
}

TEST(Generator, SameSeedSameThermals) {
  const FieldParams p;
  GeneratorParams g;
  IdSource<ThermalId> a_ids, b_ids;
  RandomStream a(9, "thermals.generator"), b(9, "thermals.generator");
  const auto x = generate_thermals(p, g, {}, a, a_ids);
  const auto y = generate_thermals(p, g, {}, b, b_ids);
  ASSERT_EQ(x.size(), y.size());
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_EQ(x[i].centre_at_birth_m, y[i].centre_at_birth_m);
}

TEST(Generator, KeepsClearOfExplicitThermals) {
  FieldParams p;
  p.min_separation_m = 500.0;
  Thermal fixed;
  fixed.id = ThermalId{0};
  fixed.centre_at_birth_m = Vec2(1000, 1000);
  GeneratorParams g;
  g.count = 5;
  IdSource<ThermalId> ids;
  ids.next();
  RandomStream rng(2, "g");
  const std::vector<Thermal> fixed_list = {fixed};
  for (const Thermal& t : generate_thermals(p, g, fixed_list, rng, ids)) {
    EXPECT_GE((t.centre_at(0.0) - Vec2(1000, 1000)).norm(), 500.0);
    EXPECT_GE(t.id.value(), 1);
  }
}

TEST(Generator, TooManyForThePackingBoundFailsAtOnce) {
  FieldParams p;
  p.min_separation_m = 600.0;
  GeneratorParams g;
  g.count = 40;  // 1800 m x 1800 m holds at most about 14 at 600 m
  IdSource<ThermalId> ids;
  RandomStream rng(1, "g");
  EXPECT_THROW(generate_thermals(p, g, {}, rng, ids), GenerationError);
  EXPECT_LT(max_thermals_at_separation(1800, 1800, 600), 20.0);
}

TEST(Generator, HardButPossibleRequestsEndAfterBoundedAttempts) {
  // Below the packing bound but beyond what random placement can jam in.
  FieldParams p;
  p.min_separation_m = 300.0;
  GeneratorParams g;
  g.count = static_cast<int>(0.9 * max_thermals_at_separation(1800, 1800, 300));
  IdSource<ThermalId> ids;
  RandomStream rng(1, "g");
  EXPECT_THROW(generate_thermals(p, g, {}, rng, ids), GenerationError);
}

}  // namespace
}  // namespace soarsim::thermals::truth
