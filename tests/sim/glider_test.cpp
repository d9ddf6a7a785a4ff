#include "soarsim/sim/glider.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "soarsim/sim/glider_integrator.hpp"
#include "support/air.hpp"

namespace soarsim::sim {
namespace {

/// Uniform air: a constant vertical velocity, marked as thermal lift or not.
class UniformAir final : public AirSource {
 public:
  UniformAir(double w_mps, bool thermal) : w_(w_mps), thermal_(thermal) {}
  LocalAir at(double, double, double, double) const override {
    return {w_, thermal_ ? w_ : 0.0};
  }

 private:
  double w_;
  bool thermal_;
};

GliderState fly(const GliderParams& p, GliderState s, GliderCommand c, const AirSource& air,
                double dt_s, int steps, std::vector<GliderState>* track = nullptr) {
  GliderIntegrator integrator(p, 1, dt_s);
  for (int k = 0; k < steps; ++k) {
    integrator.step(k * dt_s, std::span<GliderState>(&s, 1), std::span<const GliderCommand>(&c, 1),
                    air);
    if (track != nullptr) track->push_back(s);
  }
  return s;
}

TEST(GliderParams, DefaultsAreTableI) {
  const GliderParams p;
  EXPECT_DOUBLE_EQ(p.airspeed_mps, 13.89);
  EXPECT_DOUBLE_EQ(p.descent_angle_rad, 0.08);
  EXPECT_DOUBLE_EQ(p.climb_rate_mps, 1.9);
  EXPECT_DOUBLE_EQ(p.min_altitude_m, 80.0);
  EXPECT_NEAR(p.max_bank_rad, 30.0 * kPi / 180.0, 1e-15);
  EXPECT_NEAR(p.sink_rate_mps(), 1.110, 1e-3);
  EXPECT_NEAR(p.min_turn_radius_m(), 34.08, 0.01);  // models.md §2: 34 m at 30 degrees
}

TEST(GliderModel, StillAirGlideLosesHeightAtTheDescentAngle) {
  const GliderParams p;
  const GliderState start{0.0, 0.0, 1000.0, 0.3};
  const GliderState end = fly(p, start, GliderCommand{}, StillAir{}, 0.1, 6000);  // 600 s
  const double distance = std::hypot(end.x_m - start.x_m, end.y_m - start.y_m);
  const double lost = start.z_m - end.z_m;
  EXPECT_NEAR(distance, 600.0 * p.airspeed_mps, 1e-6);
  // The model's glide slope is sin(gamma) per metre flown (glider.hpp); within 0.1 %.
  EXPECT_NEAR(lost / distance, std::sin(p.descent_angle_rad), 1e-3 * std::sin(p.descent_angle_rad));
  EXPECT_NEAR(end.heading_rad, 0.3, 1e-12);
}

TEST(GliderModel, TheWindCarriesTheGliderOverTheGround) {
  const GliderParams p;
  const test::SteadyWindAir wind(Vec2(3.0, -4.0));
  // Straight: ground velocity = air velocity + wind; the glide slope is per metre
  // flown through the air, whatever the ground speed.
  const GliderState straight = fly(p, GliderState{0.0, 0.0, 1000.0, 0.3}, GliderCommand{}, wind, 0.1, 3000);
  EXPECT_NEAR(straight.x_m, 300.0 * (p.airspeed_mps * std::cos(0.3) + 3.0), 1e-6);
  EXPECT_NEAR(straight.y_m, 300.0 * (p.airspeed_mps * std::sin(0.3) - 4.0), 1e-6);
  EXPECT_NEAR(1000.0 - straight.z_m, 300.0 * p.sink_rate_mps(), 1e-6);
  // Circling: after whole turns the glider is back where it started in the air
  // mass, which has moved by the wind: the circles drift downwind.
  const double turn_s = 2.0 * kPi / p.max_turn_rate_radps();
  const int steps = static_cast<int>(std::round(3.0 * turn_s / 0.001));
  GliderCommand circle;
  circle.bank_rad = p.max_bank_rad;
  const GliderState circled = fly(p, GliderState{0.0, 0.0, 1000.0, 0.0}, circle, wind, 3.0 * turn_s / steps, steps);
  EXPECT_NEAR(circled.x_m, 3.0 * turn_s * 3.0, 1e-6);
  EXPECT_NEAR(circled.y_m, -4.0 * 3.0 * turn_s, 1e-6);
}

TEST(GliderModel, TurnRadiusAtMaxBankIsVSquaredOverGTanBank) {
  const GliderParams p;
  std::vector<GliderState> track;
  GliderCommand c;
  c.bank_rad = p.max_bank_rad * 3.0;  // clamped to the limit
  fly(p, GliderState{0.0, 0.0, 500.0, 0.0}, c, StillAir{}, 0.1, 600, &track);
  // A left turn from heading 0 at (0, 0) circles (0, R).
  const double r = p.min_turn_radius_m();
  double worst = 0.0;
  for (const GliderState& s : track) {
    worst = std::max(worst, std::abs(std::hypot(s.x_m, s.y_m - r) - r));
  }
  EXPECT_LT(worst, 1e-3 * r);
  EXPECT_NEAR(r, 13.89 * 13.89 / (kGravity_mps2 * std::tan(deg_to_rad(30.0))), 1e-9);
}

TEST(GliderModel, BankIsClampedBothWays) {
  const GliderParams p;
  EXPECT_DOUBLE_EQ(clamp_bank(p, 2.0), p.max_bank_rad);
  EXPECT_DOUBLE_EQ(clamp_bank(p, -2.0), -p.max_bank_rad);
  EXPECT_DOUBLE_EQ(clamp_bank(p, 0.1), 0.1);
}

TEST(GliderModel, FixedRateClimbOnlyInThermalLift) {
  GliderParams p;
  p.climb_model = ClimbModel::fixed_rate;
  GliderCommand climb;
  climb.vertical = VerticalMode::thermal_climb;
  climb.bank_rad = p.max_bank_rad;
  const GliderState s{0.0, 0.0, 300.0, 0.0};
  EXPECT_DOUBLE_EQ(glider_rates(p, s, climb, {2.5, 2.5}).z_mps, 1.9);
  // No lift under the circle: the fixed climb does not happen.
  EXPECT_NEAR(glider_rates(p, s, climb, {0.0, 0.0}).z_mps, -p.sink_rate_mps(), 1e-12);
  // Gliding through lift: sink plus the air.
  EXPECT_NEAR(glider_rates(p, s, GliderCommand{}, {2.5, 2.5}).z_mps, 2.5 - p.sink_rate_mps(),
              1e-12);
}

TEST(GliderModel, AHeldClimbGoesNoHigherAndStillSinksWithoutLift) {
  for (const ClimbModel model : {ClimbModel::fixed_rate, ClimbModel::physical}) {
    GliderParams p;
    p.climb_model = model;
    GliderCommand held;
    held.vertical = VerticalMode::held_climb;
    held.bank_rad = p.max_bank_rad;
    const GliderState s{0.0, 0.0, 300.0, 0.0};
    EXPECT_EQ(glider_rates(p, s, held, {2.5, 2.5}).z_mps, 0.0);  // lift: level
    EXPECT_NEAR(glider_rates(p, s, held, {0.5, 0.5}).z_mps,       // weak lift: as in a climb
                model == ClimbModel::fixed_rate ? 0.0 : 0.5 - p.sink_rate_mps(), 1e-12);
    EXPECT_NEAR(glider_rates(p, s, held, {0.0, 0.0}).z_mps, -p.sink_rate_mps(), 1e-12);
    const GliderState end = fly(p, s, held, UniformAir(3.0, true), 0.1, 600);
    EXPECT_EQ(end.z_m, 300.0);
    EXPECT_GT(std::hypot(end.x_m, end.y_m), 0.0);  // still circling
  }
}

TEST(GliderModel, PhysicalClimbIsAirMinusSink) {
  GliderParams p;
  p.climb_model = ClimbModel::physical;
  GliderCommand climb;
  climb.vertical = VerticalMode::thermal_climb;
  const GliderState end = fly(p, GliderState{0.0, 0.0, 300.0, 0.0}, climb,
                              UniformAir(3.0, true), 0.1, 1000);  // 100 s
  EXPECT_NEAR(end.z_m - 300.0, 100.0 * (3.0 - p.sink_rate_mps()), 1e-6);
}

TEST(GliderModel, FrozenGliderDoesNotMove) {
  const GliderParams p;
  GliderCommand c;
  c.vertical = VerticalMode::frozen;
  const GliderState end = fly(p, GliderState{1.0, 2.0, 3.0, 0.5}, c, UniformAir(3.0, true), 0.1, 10);
  EXPECT_EQ(end.x_m, 1.0);
  EXPECT_EQ(end.y_m, 2.0);
  EXPECT_EQ(end.z_m, 3.0);
}

}  // namespace
}  // namespace soarsim::sim
