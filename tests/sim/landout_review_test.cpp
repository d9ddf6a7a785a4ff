#include "soarsim/sim/landout_review.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace soarsim::sim {
namespace {

using thermals::truth::Thermal;
using thermals::truth::WindField;
using thermals::truth::WindParams;

Thermal thermal_at(int id, double x, double y, double birth_s = 0.0) {
  Thermal t;
  t.id = ThermalId{id};
  t.centre_at_birth_m = Vec2(x, y);
  t.radius_m = 100.0;
  t.max_altitude_m = 1500.0;
  t.birth_s = birth_s;
  t.lifetime_s = 1200.0;
  return t;
}

GliderState at(double z_m) {
  GliderState g;
  g.z_m = z_m;
  return g;
}

TEST(LiftInReach, ALiftWithinTheGlideIsReachableAndOneBeyondIsNot) {
  const GliderParams glider;  // glide ratio 1 / sin(gamma): 12.5 m per metre
  const WindField still(WindParams{}, 1);
  const double ratio = glider.glide_ratio();
  // 300 m above the minimum: 300 * ratio of air, plus the 70 m of the radius met early.
  const double reach_m = 300.0 * ratio + kLiftReachShare * 100.0;
  const GliderState start = at(glider.min_altitude_m + 300.0);
  const std::vector<Thermal> near = {thermal_at(0, reach_m - 1.0, 0.0)};
  const std::vector<Thermal> far = {thermal_at(0, reach_m + 1.0, 0.0)};
  const std::optional<LiftInReach> r = lift_in_reach(start, 0.0, near, glider, still);
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->arrival_z_m, glider.min_altitude_m + 1.0 / ratio, 1e-6);
  EXPECT_FALSE(lift_in_reach(start, 0.0, far, glider, still).has_value());
}

TEST(LiftInReach, AHeadwindShortensTheReachAndALateOrDeadThermalIsNoLift) {
  const GliderParams glider;
  const GliderState start = at(glider.min_altitude_m + 100.0);
  const double reach_m = 100.0 * glider.glide_ratio() + kLiftReachShare * 100.0;
  const std::vector<Thermal> ahead = {thermal_at(0, reach_m - 50.0, 0.0)};
  WindParams head;
  head.speed_mps = 3.0;
  head.direction_rad = kPi;  // blowing toward -x: against the glide
  EXPECT_TRUE(lift_in_reach(start, 0.0, ahead, glider, WindField(WindParams{}, 1)).has_value());
  EXPECT_FALSE(lift_in_reach(start, 0.0, ahead, glider, WindField(head, 1)).has_value());
  // Born 60 s after the UAV could be there: it waits, sinking 1.11 m/s, and lands first.
  const std::vector<Thermal> late = {thermal_at(0, 200.0, 0.0, 150.0)};
  EXPECT_FALSE(lift_in_reach(start, 0.0, late, glider, WindField(WindParams{}, 1)).has_value());
  std::vector<Thermal> dead = {thermal_at(0, 200.0, 0.0)};
  dead[0].lifetime_s = 5.0;
  EXPECT_FALSE(lift_in_reach(start, 0.0, dead, glider, WindField(WindParams{}, 1)).has_value());
  // Above the top of its lift: none.
  std::vector<Thermal> low = {thermal_at(0, 200.0, 0.0)};
  low[0].max_altitude_m = glider.min_altitude_m + 50.0;
  EXPECT_FALSE(lift_in_reach(start, 0.0, low, glider, WindField(WindParams{}, 1)).has_value());
}

}  // namespace
}  // namespace soarsim::sim
