#include "soarsim/sim/field_air.hpp"

#include <gtest/gtest.h>

#include "soarsim/sim/autopilot.hpp"
#include "soarsim/sim/glider_integrator.hpp"

namespace soarsim::sim {
namespace {

using thermals::truth::FieldParams;
using thermals::truth::Thermal;
using thermals::truth::ThermalField;
using thermals::truth::WindField;
using thermals::truth::WindParams;

TEST(FieldAir, GliderCirclingInASteadyThermalClimbsAtTheLocalWMinusItsSink) {
  FieldParams p;
  p.noise_std_mps = 0.0;
  p.birth_probability = 0.0;
  p.decay = thermals::DecayProfile::constant;
  Thermal t;
  t.id = ThermalId{0};
  t.centre_at_birth_m = Vec2(1000.0, 1000.0);
  t.peak_mps = 3.0;
  t.radius_m = 80.0;
  t.max_altitude_m = 5000.0;
  const ThermalField field(p, {t}, 1);
  const WindField calm(WindParams{}, 1);
  const FieldAir air(field, calm);

  GliderParams glider;
  glider.climb_model = ClimbModel::physical;
  const AutopilotParams ap_params;  // orbit radius 40 m
  Autopilot autopilot(ap_params, glider);
  planner::Waypoint entry;
  entry.kind = planner::WaypointKind::thermal_entry;
  entry.thermal = ThermalId{0};
  entry.position_m = Vec3(1000.0, 1000.0, 0.0);
  planner::Waypoint exit = entry;
  exit.kind = planner::WaypointKind::thermal_exit;
  exit.position_m.z() = 4000.0;
  GliderState s{1000.0, 960.0, 300.0, 0.0};  // on the orbit, heading counter-clockwise
  autopilot.set_plan(planner::FlightPlan{UavId{0}, 0.0, planner::PlanKind::thermal,
                                         {planner::Waypoint{}, entry, exit}},
                     s);
  GliderIntegrator integrator(glider, 1, 0.1);
  double t_s = 0.0;
  const auto fly = [&](double seconds) {
    for (int k = 0; k < static_cast<int>(seconds * 10.0 + 0.5); ++k, t_s += 0.1) {
      const GliderCommand c = autopilot.update(t_s, s).command;
      integrator.step(t_s, std::span<GliderState>(&s, 1), std::span<const GliderCommand>(&c, 1), air);
    }
  };
  fly(60.0);  // settle on the orbit
  ASSERT_EQ(autopilot.mode(), FlightMode::climb);
  const double z0 = s.z_m;
  fly(180.0);
  const double climb = (s.z_m - z0) / 180.0;
  const double local_w = thermals::paper_updraft(3.0, 80.0, ap_params.orbit_radius_m);
  EXPECT_NEAR(climb, local_w - glider.sink_rate_mps(), 0.02);
  EXPECT_NEAR(local_w - glider.sink_rate_mps(), 0.95, 0.01);
}

TEST(FieldAir, FixedRateClimbNeedsARealThermal) {
  FieldParams p;
  p.noise_std_mps = 0.0;
  p.birth_probability = 0.0;
  const ThermalField empty(p, {}, 1);
  const WindField calm(WindParams{}, 1);
  const FieldAir air(empty, calm);
  const GliderParams glider;  // fixed_rate
  const GliderCommand climb{glider.max_bank_rad, VerticalMode::thermal_climb};
  const GliderRates r = glider_rates(glider, GliderState{500, 500, 300, 0}, climb,
                                     air.at(500, 500, 300, 0));
  EXPECT_NEAR(r.z_mps, -glider.sink_rate_mps(), 1e-12);
}

TEST(FieldAir, CarriesTheTrueWind) {
  FieldParams p;
  p.noise_std_mps = 0.0;
  p.birth_probability = 0.0;
  const ThermalField empty(p, {}, 1);
  WindParams w;
  w.speed_mps = 5.0;
  w.direction_rad = kPi;  // toward -x
  w.turbulence.std_mps = 1.0;
  const WindField wind(w, 3);
  const FieldAir air(empty, wind);
  const LocalAir a = air.at(400.0, 700.0, 900.0, 50.0);
  const Vec2 truth = wind.at(400.0, 700.0, 900.0, 50.0);
  EXPECT_EQ(a.wind_x_mps, truth.x());
  EXPECT_EQ(a.wind_y_mps, truth.y());
  EXPECT_NE(truth, wind.mean_at(900.0));  // gusts included
}

}  // namespace
}  // namespace soarsim::sim
