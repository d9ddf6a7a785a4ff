#include "soarsim/thermals/truth/field.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "soarsim/common/angles.hpp"
#include "soarsim/common/random.hpp"

namespace soarsim::thermals::truth {
namespace {

FieldParams quiet() {
  FieldParams p;
  p.noise_std_mps = 0.0;
  p.birth_probability = 0.0;
  return p;
}

Thermal thermal(int id, double x, double y, double peak = 3.0, double radius = 80.0) {
  Thermal t;
  t.id = ThermalId{id};
  t.centre_at_birth_m = Vec2(x, y);
  t.peak_mps = peak;
  t.radius_m = radius;
  t.max_altitude_m = 1200.0;
  t.lifetime_s = 1500.0;
  return t;
}

TEST(ThermalField, PaperModeMatchesTheProfileAtTheCentreAndAround) {
  FieldParams p = quiet();
  p.decay = DecayProfile::constant;
  const ThermalField f(p, {thermal(0, 1000, 1000)}, 1);
  EXPECT_NEAR(f.sample(1000, 1000, 300, 0).w_mps, 3.0, 1e-3);
  EXPECT_NEAR(f.sample(1040, 1000, 300, 0).w_mps, 2.06, 0.005);
  EXPECT_NEAR(f.sample(1000, 960, 300, 0).updraft_mps, 2.06, 0.005);
  EXPECT_EQ(f.sample(1000, 1000, 300, 0).thermal, ThermalId{0});
  EXPECT_EQ(f.sample(1300, 1000, 300, 0).w_mps, 0.0);
  EXPECT_EQ(f.sample(1300, 1000, 300, 0).thermal, ThermalId::none());
}

TEST(ThermalField, NoLiftAtAndAboveTheMaximumAltitude) {
  const ThermalField f(quiet(), {thermal(0, 1000, 1000)}, 1);
  EXPECT_GT(f.sample(1000, 1000, 1199.9, 0).w_mps, 0.0);
  EXPECT_EQ(f.sample(1000, 1000, 1200.0, 0).w_mps, 0.0);
  EXPECT_EQ(f.sample(1000, 1000, 1500.0, 0).w_mps, 0.0);
}

TEST(ThermalField, DriftMovesTheCentreExactly) {
  FieldParams p = quiet();
  p.decay = DecayProfile::constant;
  Thermal t = thermal(0, 500, 500);
  t.drift_mps = Vec2(0.5, -0.25);
  ThermalField f(p, {t}, 1);
  for (double time : {0.0, 100.0, 733.3, 1400.0}) {
    f.advance_to(time);
    const Vec2 c = Vec2(500, 500) + Vec2(0.5, -0.25) * time;
    EXPECT_EQ(f.living().at(0).centre_at(time), c);
    EXPECT_NEAR(f.sample(c.x(), c.y(), 300, time).w_mps, 3.0, 1e-3) << time;
    EXPECT_NEAR(f.sample(c.x() + 40.0, c.y(), 300, time).w_mps, 2.06, 0.005) << time;
  }
}

TEST(ThermalField, LinearDecayThenDeathAtTheEndOfLife) {
  ThermalField f(quiet(), {thermal(0, 1000, 1000)}, 1);
  f.advance_to(750.0);
  EXPECT_NEAR(f.sample(1000, 1000, 300, 750.0).w_mps, 1.5, 1e-3);
  EXPECT_NEAR(f.peak_at(f.living().at(0), 750.0), 1.5, 1e-12);
  const std::vector<FieldEvent> events = f.advance_to(1600.0);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, FieldEvent::Kind::died);
  EXPECT_DOUBLE_EQ(events[0].t_s, 1500.0);
  EXPECT_EQ(events[0].thermal.id, ThermalId{0});
  EXPECT_TRUE(f.living().empty());
  EXPECT_EQ(f.sample(1000, 1000, 300, 1600.0).w_mps, 0.0);
}

TEST(ThermalField, ExplicitThermalIsBornAtItsTime) {
  Thermal later = thermal(3, 400, 400);
  later.birth_s = 200.0;
  ThermalField f(quiet(), {thermal(0, 1500, 1500), later}, 1);
  EXPECT_EQ(f.living().size(), 1u);
  EXPECT_TRUE(f.advance_to(199.9).empty());
  const auto events = f.advance_to(200.0);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, FieldEvent::Kind::born);
  EXPECT_EQ(events[0].thermal.id, ThermalId{3});
  EXPECT_EQ(f.living().size(), 2u);
}

TEST(ThermalField, NearestThermalInUnitsOfItsRadiusApplies) {
  // A weak wide thermal and a strong narrow one overlapping: at a point 50 m from
  // the narrow one (0.83 R) and 100 m from the wide one (0.5 R), the wide one applies.
  FieldParams p = quiet();
  p.decay = DecayProfile::constant;
  const ThermalField f(p, {thermal(0, 1000, 1000, 4.0, 60.0), thermal(1, 1150, 1000, 1.0, 200.0)},
                       1);
  const AirSample s = f.sample(1050, 1000, 300, 0);
  EXPECT_EQ(s.thermal, ThermalId{1});
  EXPECT_NEAR(s.updraft_mps, paper_updraft(1.0, 200.0, 100.0), 1e-4);
}

TEST(ThermalField, NoiseHasTheConfiguredMeanAndStdAndIsReproducible) {
  FieldParams p;
  p.birth_probability = 0.0;
  p.noise_std_mps = 0.3;
  const ThermalField a(p, {}, 11);
  const ThermalField b(p, {}, 11);
  const ThermalField other(p, {}, 12);
  const WindMap m = a.wind_map(0.0, 300.0);
  double sum = 0.0, sum2 = 0.0;
  for (double w : m.w_mps) {
    sum += w;
    sum2 += w * w;
  }
  const double n = static_cast<double>(m.w_mps.size());
  ASSERT_EQ(n, 200.0 * 200.0);
  EXPECT_NEAR(sum / n, 0.0, 0.006);  // 4 sigma of the mean of 40,000 cells
  EXPECT_NEAR(std::sqrt(sum2 / n - (sum / n) * (sum / n)), 0.3, 0.006);
  EXPECT_EQ(m.w_mps, b.wind_map(0.0, 300.0).w_mps);
  EXPECT_NE(m.w_mps, other.wind_map(0.0, 300.0).w_mps);
}

TEST(ThermalField, NoiseIsConstantPerCellAndRefreshedEachPeriod) {
  FieldParams p = quiet();
  p.noise_std_mps = 0.3;
  p.noise_period_s = 10.0;
  const ThermalField f(p, {}, 5);
  EXPECT_EQ(f.noise_mps(101.0, 205.0, 1.0), f.noise_mps(109.9, 200.1, 9.9));  // one cell, one epoch
  EXPECT_NE(f.noise_mps(101.0, 205.0, 1.0), f.noise_mps(111.0, 205.0, 1.0));  // next cell
  EXPECT_NE(f.noise_mps(101.0, 205.0, 1.0), f.noise_mps(101.0, 205.0, 10.0));  // next epoch
  p.noise_period_s = 0.0;
  const ThermalField frozen(p, {}, 5);
  EXPECT_EQ(frozen.noise_mps(101.0, 205.0, 1.0), frozen.noise_mps(101.0, 205.0, 5000.0));
}

TEST(ThermalField, BirthRateOverManySeedsMatchesTheProbability) {
  FieldParams p = quiet();
  p.birth_probability = 0.01;
  p.birth_period_s = 1.0;
  p.min_separation_m = 0.0;
  p.draw.lifetime_s = 1e6;
  int births = 0;
  constexpr int seeds = 200;
  for (int seed = 0; seed < seeds; ++seed) {
    ThermalField f(p, {}, static_cast<std::uint64_t>(seed));
    for (const FieldEvent& e : f.advance_to(1000.0)) births += e.kind == FieldEvent::Kind::born;
  }
  // Expected 200 x 1000 x 0.01 = 2000 births; binomial std 44.5: within 3.5 std.
  EXPECT_NEAR(births, 2000, 156);
}

TEST(ThermalField, SeparationHoldsAtEveryBirthAndIdsAreNeverReused) {
  FieldParams p = quiet();
  p.birth_probability = 0.2;
  p.min_separation_m = 400.0;
  p.draw.lifetime_s = 300.0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    ThermalField f(p, {thermal(0, 1000, 1000)}, seed);
    std::int64_t last_id = 0;
    for (double t = 1.0; t <= 2000.0; t += 1.0) {
      const std::vector<Thermal> before = f.living();
      for (const FieldEvent& e : f.advance_to(t)) {
        if (e.kind != FieldEvent::Kind::born) continue;
        EXPECT_GT(e.thermal.id.value(), last_id);
        last_id = e.thermal.id.value();
        for (const Thermal& other : before) {
          if (!other.alive_at(e.t_s)) continue;
          EXPECT_GE((other.centre_at(e.t_s) - e.thermal.centre_at(e.t_s)).norm(), 400.0);
        }
      }
    }
    EXPECT_GT(last_id, 5);
  }
}

TEST(ThermalField, EnvironmentalSink) {
  FieldParams p = quiet();
  p.sink = EnvironmentalSink::constant;
  p.sink_mps = -0.2;
  const ThermalField constant(p, {thermal(0, 1000, 1000)}, 1);
  EXPECT_DOUBLE_EQ(constant.sample(200, 200, 300, 0).w_mps, -0.2);
  EXPECT_NEAR(constant.sample(1000, 1000, 300, 0).w_mps, 3.0, 1e-3);  // the core is untouched
  p.sink = EnvironmentalSink::mass_balance;
  const ThermalField balanced(p, {thermal(0, 1000, 1000), thermal(1, 300, 300)}, 1);
  const double we = balanced.sample(1700, 200, 300, 0).w_mps;
  // Two discs of 80 m lifting mean_over_peak x 3 m/s, spread over the rest of 4 km^2.
  const double disc = kPi * 80.0 * 80.0;
  EXPECT_NEAR(we, -2.0 * 3.0 * mean_over_peak(80.0) * disc / (4e6 - 2.0 * disc), 1e-12);
}

TEST(ThermalField, AllenModeIsAllensModelWithTheThermalsZiAndWstar) {
  FieldParams p = quiet();
  p.model = UpdraftModel::allen;
  p.decay = DecayProfile::constant;
  Thermal t = thermal(0, 1000, 1000, 2.56);
  t.max_altitude_m = 1401.0;
  const ThermalField f(p, {t}, 1);
  AllenInputs in;
  in.z_m = 280.0;
  in.mixing_layer_m = 1401.0;
  in.convective_velocity_mps = 2.56;
  const AllenProfile profile = allen_profile(in);
  EXPECT_NEAR(f.sample(1040, 1000, 280.0, 0).w_mps, allen_vertical_velocity(profile, 40.0), 1e-12);
  EXPECT_NEAR(f.sample(1000, 1000, 280.0, 0).w_mps, 2.7390, 1e-3);
}

// Each model's field is its published formula around the thermal's moving centre, with
// the thermal's own numbers (zi = max altitude and w* = peak where the model has them).
class EveryModel : public ::testing::TestWithParam<UpdraftModel> {};

double formula(UpdraftModel model, const Thermal& t, double r_m, double z_m, double age_s,
               const FieldParams& p) {
  if (z_m >= t.max_altitude_m) return 0.0;
  switch (model) {
    case UpdraftModel::paper: return paper_updraft(t.peak_mps, t.radius_m, r_m);
    case UpdraftModel::allen: {
      AllenInputs in;
      in.z_m = z_m;
      in.mixing_layer_m = t.max_altitude_m;
      in.convective_velocity_mps = t.peak_mps;
      return allen_vertical_velocity(allen_profile(in), r_m);
    }
    case UpdraftModel::gaussian:
      return r_m < 3.0 * t.radius_m ? gaussian_updraft(t.peak_mps, t.radius_m, r_m) : 0.0;
    case UpdraftModel::lenschow: {
      const LenschowProfile profile = lenschow_profile(z_m, t.max_altitude_m, t.peak_mps);
      return r_m < 1.5 * profile.diameter_m ? lenschow_updraft(profile, r_m) : 0.0;
    }
    case UpdraftModel::bubble: {
      const BubbleShape b{t.peak_mps, t.radius_m, p.bubble_elongation};
      return bubble_updraft(b, r_m, z_m - bubble_centre_altitude_m(b, p.bubble_rise_fraction * t.peak_mps, age_s));
    }
  }
  return 0.0;
}

TEST_P(EveryModel, TheFieldIsTheModelsFormula) {
  FieldParams p = quiet();
  p.model = GetParam();
  p.decay = DecayProfile::constant;
  Thermal t = thermal(0, 1000, 1000, 2.5, 90.0);
  t.max_altitude_m = 1400.0;
  t.drift_mps = Vec2(0.4, -0.3);
  ThermalField f(p, {t}, 1);
  RandomStream rng(11, "points");
  int lifted = 0;
  for (double when = 0.0; when < 400.0; when += 19.0) {
    f.advance_to(when);
    for (int k = 0; k < 400; ++k) {
      const Vec2 c = t.centre_at(when);
      const double r = rng.uniform(0.0, 400.0), a = rng.uniform(0.0, 2.0 * kPi);
      const double z = rng.uniform(1.0, 1600.0);
      const double expected = formula(GetParam(), t, r, z, when, p);
      const AirSample s = f.sample(c.x() + r * std::cos(a), c.y() + r * std::sin(a), z, when);
      const double tolerance = GetParam() == UpdraftModel::paper ? 2e-4 : 1e-9;  // its shape is tabulated
      ASSERT_NEAR(s.w_mps, expected, tolerance) << "r " << r << " z " << z << " t " << when;
      EXPECT_NEAR(s.updraft_mps, std::max(0.0, expected), tolerance);
      lifted += expected > 0.1;
    }
  }
  EXPECT_GT(lifted, 100);  // the points reach the lift
}

TEST_P(EveryModel, TheIndexAgreesWithBruteForce) {
  FieldParams p;
  p.model = GetParam();
  p.birth_probability = 0.05;
  std::vector<Thermal> ts;
  RandomStream placement(5, "test");
  for (int i = 0; i < 15; ++i) {
    Thermal t = thermal(i, placement.uniform(0, 2000), placement.uniform(0, 2000), 3.0,
                        placement.uniform(40, 150));
    t.max_altitude_m = placement.uniform(900, 1600);
    t.drift_mps = Vec2(placement.uniform(-1, 1), placement.uniform(-1, 1));
    ts.push_back(t);
  }
  ThermalField f(p, ts, 9);
  RandomStream rng(6, "points");
  for (double t = 0.0; t < 300.0; t += 11.3) {
    f.advance_to(t);
    for (int k = 0; k < 300; ++k) {
      const double x = rng.uniform(-300, 2300), y = rng.uniform(-300, 2300);
      const double z = rng.uniform(0, 1500), tq = t + rng.uniform(0, 0.1);
      const AirSample a = f.sample(x, y, z, tq);
      const AirSample b = f.sample_brute_force(x, y, z, tq);
      ASSERT_EQ(a.w_mps, b.w_mps) << x << " " << y << " " << tq;
      ASSERT_EQ(a.thermal, b.thermal);
    }
  }
}

std::string model_name(const ::testing::TestParamInfo<UpdraftModel>& model) {
  return std::string(to_string(model.param));
}

INSTANTIATE_TEST_SUITE_P(Models, EveryModel,
                         ::testing::Values(UpdraftModel::paper, UpdraftModel::allen,
                                           UpdraftModel::gaussian, UpdraftModel::lenschow,
                                           UpdraftModel::bubble),
                         model_name);

TEST(ThermalField, ABubbleRisesThroughTheAirAndIsGoneAboveItsTop) {
  FieldParams p = quiet();
  p.model = UpdraftModel::bubble;
  p.decay = DecayProfile::constant;
  Thermal t = thermal(0, 1000, 1000, 3.0, 80.0);  // k rT = 240 m; it rises at 1.5 m/s
  t.max_altitude_m = 1000.0;
  ThermalField f(p, {t}, 1);
  EXPECT_DOUBLE_EQ(f.sample(1000, 1000, 240, 0).w_mps, 3.0);  // its centre at birth
  EXPECT_EQ(f.sample(1000, 1000, 600, 0).w_mps, 0.0);         // still below
  f.advance_to(200.0);
  EXPECT_DOUBLE_EQ(f.sample(1000, 1000, 540, 200).w_mps, 3.0);
  EXPECT_EQ(f.sample(1000, 1000, 240, 200).w_mps, 0.0);       // it has left the ground
  f.advance_to(700.0);                                         // centre at 1290 m
  for (double z = 0.0; z < 1400.0; z += 10.0) EXPECT_EQ(f.sample(1000, 1000, z, 700).w_mps, 0.0);
}

TEST(ThermalField, TheNearestBubbleIsOneThatSpansTheHeight) {
  FieldParams p = quiet();
  p.model = UpdraftModel::bubble;
  p.decay = DecayProfile::constant;
  const Thermal young = thermal(0, 1000, 1000);  // its bubble spans 0 to 480 m at t = 0
  Thermal old = thermal(1, 1100, 1000);           // 600 to 1080 m: it has risen for 400 s
  old.birth_s = -400.0;
  const ThermalField f(p, {young, old}, 1);
  // 40 m from the young one's axis, 60 m from the old one's, at the old one's centre.
  const AirSample s = f.sample(1040, 1000, 840, 0);
  EXPECT_EQ(s.thermal, ThermalId{1});
  EXPECT_NEAR(s.w_mps, bubble_updraft(BubbleShape{3.0, 80.0, 3.0}, 60.0, 0.0), 1e-12);
}

TEST(ThermalField, TheNearestLenschowThermalIsMeasuredInItsWidthAtThatHeight) {
  FieldParams p = quiet();
  p.model = UpdraftModel::lenschow;
  p.decay = DecayProfile::constant;
  Thermal shallow = thermal(0, 1000, 1000);  // zi 400 m: 47 m wide at 300 m
  shallow.max_altitude_m = 400.0;
  Thermal deep = thermal(1, 1090, 1000);     // zi 1600 m: 140 m wide at 300 m
  deep.max_altitude_m = 1600.0;
  const ThermalField f(p, {shallow, deep}, 1);
  const AirSample s = f.sample(1030, 1000, 300, 0);  // 1.27 of the first's half width, 0.86 of the second's
  EXPECT_EQ(s.thermal, ThermalId{1});
  EXPECT_NEAR(s.w_mps, lenschow_updraft(lenschow_profile(300.0, 1600.0, 3.0), 60.0), 1e-12);
}

TEST(ThermalField, RejectsBadParameters) {
  FieldParams p;
  p.birth_probability = 1.5;
  EXPECT_THROW(ThermalField(p, {}, 1), std::invalid_argument);
  p = FieldParams{};
  p.area.width_m = 0.0;
  EXPECT_THROW(ThermalField(p, {}, 1), std::invalid_argument);
  EXPECT_THROW(ThermalField(FieldParams{}, {thermal(1, 0, 0), thermal(1, 5, 5)}, 1),
               std::invalid_argument);
  EXPECT_THROW(ThermalField(FieldParams{}, {thermal(0, 0, 0, 3.0, -5.0)}, 1),
               std::invalid_argument);
  Thermal no_top = thermal(0, 0, 0);
  no_top.max_altitude_m = 0.0;
  EXPECT_THROW(ThermalField(FieldParams{}, {no_top}, 1), std::invalid_argument);
  p = FieldParams{};
  p.model = UpdraftModel::gaussian;
  p.sink = EnvironmentalSink::mass_balance;  // a balance only the paper and allen models have
  EXPECT_THROW(ThermalField(p, {}, 1), std::invalid_argument);
}

TEST(ThermalField, WindMapCoversTheAreaAtCellCentres) {
  const ThermalField f(quiet(), {thermal(0, 1005, 1005)}, 1);
  const WindMap m = f.wind_map(0.0, 300.0);
  EXPECT_EQ(m.nx, 200u);
  EXPECT_EQ(m.ny, 200u);
  EXPECT_DOUBLE_EQ(m.x_m.front(), 5.0);
  EXPECT_DOUBLE_EQ(m.y_m.back(), 1995.0);
  EXPECT_NEAR(m.w_mps[100 * 200 + 100], 3.0, 1e-3);  // the cell centred on the thermal
}

TEST(ThermalField, APeriodicBoundaryReplacesAThermalThatLeftByItsImageAtTheOppositeEdge) {
  FieldParams p = quiet();  // 2000 m x 2000 m; periodic is the default
  Thermal t = thermal(0, 1800, 1000);
  t.drift_mps = Vec2(6.0, 1.0);
  ThermalField f(p, {t}, 1);
  const std::vector<FieldEvent> events = f.advance_to(200.0);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, FieldEvent::Kind::left);
  EXPECT_EQ(events[1].kind, FieldEvent::Kind::born);
  const Thermal& gone = events[0].thermal;
  const Thermal& image = events[1].thermal;
  EXPECT_EQ(events[0].reentered_as, image.id);
  EXPECT_NE(image.id, gone.id);
  // It left once its reach was out of the area, and re-enters with its reach just
  // touching the opposite edge, at the same y.
  const double t_exit = events[0].t_s;
  const double reach_m = gone.centre_at(t_exit).x() - 2000.0;
  EXPECT_GT(reach_m, 80.0);
  EXPECT_NEAR(image.centre_at(t_exit).x(), -reach_m, 1e-9);
  EXPECT_NEAR(image.centre_at(t_exit).y(), gone.centre_at(t_exit).y(), 1e-9);
  EXPECT_EQ(f.sample(gone.centre_at(t_exit).x() - reach_m, 1000.0 + t_exit, 300, t_exit).w_mps, 0.0);
  // The same thermal otherwise: age, lifetime, strength and drift.
  EXPECT_EQ(image.birth_s, gone.birth_s);
  EXPECT_EQ(image.death_s(), gone.death_s());
  EXPECT_EQ(image.peak_mps, gone.peak_mps);
  EXPECT_EQ(image.drift_mps, gone.drift_mps);
  ASSERT_EQ(f.living().size(), 1u);
  const Vec2 c = f.living()[0].centre_at(200.0);
  EXPECT_NEAR(f.sample(c.x(), c.y(), 300, 200.0).w_mps, f.peak_at(f.living()[0], 200.0), 1e-3);
  EXPECT_EQ(f.living()[0].id, image.id);
  EXPECT_EQ(f.ever_lived().size(), 2u);
}

TEST(ThermalField, APeriodicBoundaryKeepsTheAreasThermalsInAWindAndAnOpenOneLosesThem) {
  const auto inside_after = [](FieldBoundary boundary) {
    FieldParams p = quiet();
    p.boundary = boundary;
    p.decay = DecayProfile::constant;
    std::vector<Thermal> ts;
    for (int k = 0; k < 9; ++k) {
      Thermal t = thermal(k, 300.0 + 700.0 * (k % 3), 300.0 + 700.0 * (k / 3));
      t.drift_mps = Vec2(-4.0, 5.0);  // out through a corner, on both axes
      t.lifetime_s = 1e6;
      ts.push_back(t);
    }
    ThermalField f(p, ts, 1);
    f.advance_to(3000.0);
    int inside = 0;
    for (const Thermal& t : f.living()) {
      const Vec2 c = t.centre_at(3000.0);
      inside += c.x() >= 0.0 && c.x() <= 2000.0 && c.y() >= 0.0 && c.y() <= 2000.0;
    }
    return std::pair{inside, f.living().size()};
  };
  const auto [periodic_inside, periodic_living] = inside_after(FieldBoundary::periodic);
  EXPECT_EQ(periodic_living, 9u);
  EXPECT_GE(periodic_inside, 5);  // the period is the area and two reaches: 2000 / 2200 of 9
  const auto [open_inside, open_living] = inside_after(FieldBoundary::open);
  EXPECT_EQ(open_living, 9u);
  EXPECT_EQ(open_inside, 0);
}

}  // namespace
}  // namespace soarsim::thermals::truth
