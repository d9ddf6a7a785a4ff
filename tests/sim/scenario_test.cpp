#include "soarsim/sim/scenario.hpp"

#include <gtest/gtest.h>

#include <string>

#include "support/temp_dir.hpp"

namespace soarsim::sim {
namespace {

/// The error that parsing text (and resolving it) raises; fails the test if none.
ScenarioError error_of(const std::string& text, const ScenarioOverrides& overrides = {}) {
  try {
    resolve_scenario(parse_scenario_text("case.yaml", text), overrides);
  } catch (const ScenarioError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return ScenarioError("", {}, "", "");
}

void expect_error(const std::string& text, const std::string& key, int line, int column,
                  const std::string& message_part) {
  const ScenarioError e = error_of(text);
  EXPECT_EQ(e.file(), "case.yaml");
  EXPECT_EQ(e.key(), key) << e.what();
  EXPECT_EQ(e.mark().line, line) << e.what();
  EXPECT_EQ(e.mark().column, column) << e.what();
  EXPECT_NE(e.message().find(message_part), std::string::npos) << e.what();
  // The one line the CLI prints after "soarsim: error: ".
  EXPECT_EQ(std::string(e.what()), "case.yaml:" + std::to_string(line) + ":" +
                                       std::to_string(column) + ": " + key + ": " + e.message());
}

TEST(Scenario, DefaultsAreThePapersTableI) {
  const Scenario s = resolve_scenario(parse_scenario_text("d.yaml", "uavs: {count: 2}\n"), {});
  EXPECT_DOUBLE_EQ(s.simulation.dt_s, 0.1);
  EXPECT_DOUBLE_EQ(s.environment.cell_size_m, 10.0);
  EXPECT_DOUBLE_EQ(s.glider.airspeed_mps, 13.89);
  EXPECT_DOUBLE_EQ(s.glider.descent_angle_rad, 0.08);
  EXPECT_DOUBLE_EQ(s.glider.climb_rate_mps, 1.9);
  EXPECT_DOUBLE_EQ(s.glider.min_altitude_m, 80.0);
  EXPECT_NEAR(s.glider.max_bank_rad, deg_to_rad(30.0), 1e-15);
  EXPECT_DOUBLE_EQ(s.separation.minima.horizontal_m, 50.0);
  EXPECT_DOUBLE_EQ(s.separation.minima.vertical_m, 25.0);
  EXPECT_DOUBLE_EQ(s.separation.d_safety_m, 25.0);
  EXPECT_DOUBLE_EQ(s.separation.t_visit_s, 5.0);
  EXPECT_DOUBLE_EQ(s.planner.period_s, 1.0);
  EXPECT_EQ(s.uav_starts.size(), 2u);
  EXPECT_EQ(s.poi_positions.size(), 10u);
}

TEST(Scenario, ReadsEverySection) {
  const std::string text = R"(simulation: {dt_s: 0.05, duration_limit_s: 100, seed: 99}
environment: {width_m: 3000, height_m: 1000, cell_size_m: 20,
              origin: {latitude_deg: 37.41, longitude_deg: -6.0, altitude_m: 10}}
uavs:
  airspeed_mps: 15
  descent_angle_rad: 0.11
  climb_rate_mps: 2
  min_altitude_m: 50
  max_bank_rad: 0.6
  climb_model: physical
  list:
    - {x_m: 10, y_m: 20, z_m: 300, heading_rad: 7}
    - {x_m: 30, y_m: 40}
autopilot: {waypoint_radius_m: 20, orbit_radius_m: 45}
pois: {list: [{x_m: 1, y_m: 2}, {x_m: 3, y_m: 4}], visit_radius_m: 25}
separation: {horizontal_m: 60, vertical_m: 30, d_safety_m: 20, t_visit_s: 4}
planner: {kind: nearest_first, period_s: 0.5, stagger: true}
output: {log_period_s: 0.25}
)";
  const Scenario s = resolve_scenario(parse_scenario_text("all.yaml", text), {});
  EXPECT_DOUBLE_EQ(s.simulation.dt_s, 0.05);
  EXPECT_EQ(s.simulation.seed, 99u);
  EXPECT_DOUBLE_EQ(s.environment.width_m, 3000.0);
  ASSERT_TRUE(s.environment.origin.has_value());
  EXPECT_DOUBLE_EQ(s.environment.origin->latitude_deg, 37.41);
  EXPECT_EQ(s.glider.climb_model, ClimbModel::physical);
  ASSERT_EQ(s.uav_starts.size(), 2u);
  EXPECT_NEAR(s.uav_starts[0].heading_rad, 7.0 - kTwoPi, 1e-12);  // wrapped
  EXPECT_DOUBLE_EQ(s.uav_starts[1].z_m, 500.0);                    // the section default
  EXPECT_EQ(s.poi_positions.size(), 2u);
  EXPECT_DOUBLE_EQ(s.autopilot.orbit_radius_m, 45.0);
  EXPECT_TRUE(s.planner.stagger);
  EXPECT_DOUBLE_EQ(s.output.log_period_s, 0.25);
  EXPECT_EQ(s.source_text, text);
}

TEST(Scenario, SensorsAreOffByDefaultAndReadFromTheirSection) {
  const Scenario defaults = resolve_scenario(parse_scenario_text("d.yaml", "simulation: {seed: 1}\n"), {});
  EXPECT_FALSE(defaults.sensors.barometer.enabled) << "the paper's: Algorithm 1 on the true altitude";
  const Scenario s = resolve_scenario(parse_scenario_text("s.yaml", R"(
simulation: {dt_s: 0.5}
sensors:
  barometer: {enabled: true, noise_sigma_m: 0.3, quantum_m: 0.5, lag_s: 2, sample_period_s: 4}
)"), {});
  const BarometerParams& b = s.sensors.barometer;
  EXPECT_TRUE(b.enabled);
  EXPECT_DOUBLE_EQ(b.noise_sigma_m, 0.3);
  EXPECT_DOUBLE_EQ(b.quantum_m, 0.5);
  EXPECT_DOUBLE_EQ(b.lag_s, 2.0);
  EXPECT_DOUBLE_EQ(b.sample_period_s, 4.0);
}

TEST(ScenarioErrors, SensorsBadInput) {
  expect_error("sensors:\n  barometer: {enabled: true, sample_period_s: 0.25}\n",
               "sensors.barometer.sample_period_s", 2, 30, "whole number of simulation.dt_s steps");
  // The default period (1 s) does not fit dt_s = 0.3 either, once enabled ...
  expect_error("simulation: {dt_s: 0.3, duration_limit_s: 30}\nplanner: {period_s: 0.9}\n"
               "output: {log_period_s: 0.9}\nsensors: {barometer: {enabled: true}}\n",
               "sensors.barometer.enabled", 4, 23, "the default sample_period_s (1) must be a whole number");
  // ... and is not checked while the altimeter is off.
  EXPECT_NO_THROW(parse_scenario_text("case.yaml", "simulation: {dt_s: 0.3}\nplanner: {period_s: 0.9}\n"
                                                   "output: {log_period_s: 0.9}\n"
                                                   "sensors: {barometer: {sample_period_s: 1}}\n"));
  expect_error("sensors: {barometer: {noise_sigma_m: -1}}\n", "sensors.barometer.noise_sigma_m", 1, 23,
               "must be >= 0");
  expect_error("sensors: {barometer: {sample_period_s: 0}}\n", "sensors.barometer.sample_period_s", 1, 23,
               "must be > 0");
  expect_error("sensors: {barometer: {lag_s: fast}}\n", "sensors.barometer.lag_s", 1, 23, "expected a number");
  expect_error("sensors: {barometer: {enabled: yes please}}\n", "sensors.barometer.enabled", 1, 23,
               "true or false");
  expect_error("sensors: {barometer: {bias_m: 3}}\n", "sensors.barometer.bias_m", 1, 23, "unknown key");
  expect_error("sensors: {gps: {}}\n", "sensors.gps", 1, 11, "unknown key");
}

TEST(Scenario, TheDetectorDetectsAtAClimbsEndUnlessASustainedTimeIsGiven) {
  const Scenario paper = resolve_scenario(parse_scenario_text("d.yaml", "uavs: {count: 1}\n"), {});
  EXPECT_FALSE(paper.detection.detector.sustained_climb_s.has_value());
  const Scenario s =
      resolve_scenario(parse_scenario_text("s.yaml", "detection: {sustained_climb_s: 25}\n"), {});
  ASSERT_TRUE(s.detection.detector.sustained_climb_s.has_value());
  EXPECT_DOUBLE_EQ(*s.detection.detector.sustained_climb_s, 25.0);
  expect_error("detection: {sustained_climb_s: 0}\n", "detection.sustained_climb_s", 1, 13, "must be > 0");
}

TEST(Scenario, EkfNoisesAreStandardDeviations) {
  const Scenario s = resolve_scenario(parse_scenario_text("ekf.yaml", R"(
detection:
  estimator: ekf
  ekf: {strength_process_sigma_mps: 0.002, radius_process_sigma_m: 0.05, position_process_sigma_m: 0.04,
        measurement_sigma_mps: 0.5, min_radius_m: 30}
)"), {});
  const thermals::EkfParams& e = s.detection.manager.ekf;
  EXPECT_DOUBLE_EQ(e.strength_process_sigma_mps, 0.002);
  EXPECT_DOUBLE_EQ(e.radius_process_sigma_m, 0.05);
  EXPECT_DOUBLE_EQ(e.position_process_sigma_m, 0.04);
  EXPECT_DOUBLE_EQ(e.measurement_sigma_mps, 0.5);
  EXPECT_DOUBLE_EQ(e.min_radius_m, 30.0);
  // The names before they were sigmas (and squared) are no longer read.
  expect_error("detection:\n  ekf: {process_strength: 0.001}\n", "detection.ekf.process_strength", 2, 9,
               "unknown key");
}

TEST(Scenario, RandomPlacementFollowsTheSeed) {
  const Scenario parsed = parse_scenario_text("r.yaml", "uavs: {count: 4}\npois: {count: 30}\n");
  const Scenario a = resolve_scenario(parsed, {});
  const Scenario b = resolve_scenario(parsed, {});
  const Scenario c = resolve_scenario(parsed, {.seed = 2});
  ASSERT_EQ(a.poi_positions.size(), 30u);
  EXPECT_EQ(a.poi_positions, b.poi_positions);
  EXPECT_NE(a.poi_positions, c.poi_positions);
  for (const Vec2& p : a.poi_positions) {
    EXPECT_GE(p.x(), 100.0);
    EXPECT_LE(p.x(), 1900.0);
  }
  for (std::size_t i = 0; i < a.uav_starts.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GE(std::hypot(a.uav_starts[i].x_m - a.uav_starts[j].x_m,
                           a.uav_starts[i].y_m - a.uav_starts[j].y_m),
                200.0);
    }
  }
}

TEST(Scenario, UavOverrideChangesTheCountOrTruncatesTheList) {
  const Scenario counted =
      resolve_scenario(parse_scenario_text("o.yaml", "uavs: {count: 2}\n"), {.uav_count = 5});
  EXPECT_EQ(counted.uav_starts.size(), 5u);
  const Scenario listed = resolve_scenario(
      parse_scenario_text("o.yaml", "uavs: {list: [{x_m: 1, y_m: 1}, {x_m: 2, y_m: 2}]}\n"),
      {.uav_count = 1});
  EXPECT_EQ(listed.uav_starts.size(), 1u);
}

TEST(Scenario, ThermalsSection) {
  const std::string text = R"(thermals:
  model: allen
  decay: half_sine
  count: 4
  lifetime_s: 1200
  initial_age_s: [0, 300]
  radius_m: [60, 100]
  peak_mps: 2.5
  max_altitude_m: [900, 1300]
  drift_speed_mps: 0.8
  drift_heading_rad: 1.0
  noise_std_mps: 0.2
  noise_period_s: 5
  birth_probability: 0.01
  birth_period_s: 2
  min_separation_m: 250
  margin_m: 50
  environmental_sink: constant
  environmental_sink_mps: -0.1
  list:
    - {x_m: 500, y_m: 600, peak_mps: 3, radius_m: 80, max_altitude_m: 1200, lifetime_s: 900,
       drift_x_mps: 0.1, drift_y_mps: -0.2, birth_s: 50}
)";
  const Scenario s = resolve_scenario(parse_scenario_text("t.yaml", text), {});
  const auto& f = s.thermals.field;
  EXPECT_EQ(f.model, thermals::truth::UpdraftModel::allen);
  EXPECT_EQ(f.decay, thermals::DecayProfile::half_sine);
  EXPECT_DOUBLE_EQ(f.draw.radius_m.min, 60.0);
  EXPECT_DOUBLE_EQ(f.draw.peak_mps.max, 2.5);
  ASSERT_TRUE(f.draw.drift_heading_rad.has_value());
  EXPECT_DOUBLE_EQ(f.birth_period_s, 2.0);
  EXPECT_EQ(f.sink, thermals::truth::EnvironmentalSink::constant);
  EXPECT_DOUBLE_EQ(f.area.width_m, 2000.0);
  ASSERT_EQ(s.initial_thermals.size(), 5u);
  EXPECT_EQ(s.initial_thermals[0].id, ThermalId{0});
  EXPECT_DOUBLE_EQ(s.initial_thermals[0].birth_s, 50.0);
  EXPECT_EQ(s.initial_thermals[4].id, ThermalId{4});
}

TEST(Scenario, EveryThermalModelByName) {
  using thermals::truth::UpdraftModel;
  for (const auto& [name, model] :
       {std::pair{"paper", UpdraftModel::paper}, std::pair{"allen", UpdraftModel::allen},
        std::pair{"gaussian", UpdraftModel::gaussian}, std::pair{"lenschow", UpdraftModel::lenschow},
        std::pair{"bubble", UpdraftModel::bubble}}) {
    const Scenario s = resolve_scenario(
        parse_scenario_text("m.yaml", std::string("thermals: {model: ") + name + "}\n"), {});
    EXPECT_EQ(s.thermals.field.model, model) << name;
  }
  const Scenario b = resolve_scenario(
      parse_scenario_text("b.yaml", "thermals:\n  model: bubble\n  bubble_elongation: 2\n"
                                    "  bubble_rise_fraction: 0.8\n"), {});
  EXPECT_DOUBLE_EQ(b.thermals.field.bubble_elongation, 2.0);
  EXPECT_DOUBLE_EQ(b.thermals.field.bubble_rise_fraction, 0.8);
  expect_error("thermals: {model: bubble, bubble_elongation: 0}\n", "thermals.bubble_elongation", 1,
               27, ">= 0.1");
  expect_error("thermals: {model: plume}\n", "thermals.model", 1, 12, "gaussian");
  // Allen's mass balance is defined for the paper and allen models only.
  expect_error("thermals:\n  model: lenschow\n  environmental_sink: mass_balance\n",
               "thermals.environmental_sink", 3, 3, "paper and allen");
}

TEST(Scenario, AtmosphereSection) {
  const Scenario calm = resolve_scenario(parse_scenario_text("c.yaml", "uavs: {count: 1}\n"), {});
  EXPECT_TRUE(calm.atmosphere.wind.calm());
  const Scenario s = resolve_scenario(
      parse_scenario_text("w.yaml",
                          "atmosphere:\n  wind:\n    speed_mps: 6\n    direction_rad: 1.2\n"
                          "    profile: logarithmic\n    reference_height_m: 50\n"
                          "    roughness_length_m: 0.5\n    thermals_drift: false\n"
                          "    turbulence: {std_mps: 1.5, length_scale_m: 150, time_scale_s: 12}\n"),
      {});
  const thermals::truth::WindParams& w = s.atmosphere.wind;
  EXPECT_DOUBLE_EQ(w.speed_mps, 6.0);
  EXPECT_DOUBLE_EQ(w.direction_rad, 1.2);
  EXPECT_EQ(w.profile, thermals::truth::WindProfile::logarithmic);
  EXPECT_DOUBLE_EQ(w.reference_height_m, 50.0);
  EXPECT_DOUBLE_EQ(w.roughness_length_m, 0.5);
  EXPECT_FALSE(w.thermals_drift);
  EXPECT_DOUBLE_EQ(w.turbulence.std_mps, 1.5);
  EXPECT_DOUBLE_EQ(w.turbulence.length_scale_m, 150.0);
  EXPECT_DOUBLE_EQ(w.turbulence.time_scale_s, 12.0);
  EXPECT_DOUBLE_EQ(s.thermals.field.wind.speed_mps, 6.0);  // the field drifts its thermals by it
  expect_error("atmosphere: {wind: {speed_mps: -2}}\n", "atmosphere.wind.speed_mps", 1, 21, ">= 0");
  expect_error("atmosphere: {wind: {gust_mps: 2}}\n", "atmosphere.wind.gust_mps", 1, 21, "unknown");
  expect_error("atmosphere:\n  wind: {profile: logarithmic, reference_height_m: 0.05}\n",
               "atmosphere.wind.reference_height_m", 2, 32, "roughness_length_m (0.1)");
}

TEST(Scenario, DefaultThermalsAreThePapersWindMap) {
  const Scenario s = resolve_scenario(parse_scenario_text("d.yaml", "uavs: {count: 1}\n"), {});
  EXPECT_EQ(s.initial_thermals.size(), 12u);
  EXPECT_DOUBLE_EQ(s.thermals.field.noise_std_mps, 0.3);
  EXPECT_DOUBLE_EQ(s.thermals.field.draw.lifetime_s, 1500.0);
  EXPECT_DOUBLE_EQ(s.thermals.field.draw.drift_speed_mps, 0.5);
  EXPECT_DOUBLE_EQ(s.thermals.field.draw.peak_mps.min, 3.0);
  EXPECT_DOUBLE_EQ(s.thermals.field.area.cell_size_m, 10.0);
  const Scenario calm =
      resolve_scenario(parse_scenario_text("c.yaml", "thermals: {still_air: true}\n"), {});
  EXPECT_TRUE(calm.initial_thermals.empty());
  EXPECT_EQ(calm.thermals.field.noise_std_mps, 0.0);
  EXPECT_EQ(calm.thermals.field.birth_probability, 0.0);
}

TEST(ScenarioErrors, ThermalsBadInput) {
  expect_error("environment: {width_m: -2000}\n", "environment.width_m", 1, 15, "must be > 0");
  expect_error("environment: {cell_size_m: 0}\n", "environment.cell_size_m", 1, 15, "must be > 0");
  expect_error("thermals: {radius_m: 0}\n", "thermals.radius_m", 1, 12, "must be > 0");
  expect_error("thermals: {radius_m: [90, 60]}\n", "thermals.radius_m", 1, 12, "min is above max");
  expect_error("thermals: {lifetime_s: 0}\n", "thermals.lifetime_s", 1, 12, "must be > 0");
  expect_error("thermals: {birth_probability: 1.2}\n", "thermals.birth_probability", 1, 12, "must be <= 1");
  expect_error("thermals: {birth_probability: -0.1}\n", "thermals.birth_probability", 1, 12, "must be >= 0");
  expect_error("thermals: {model: fancy}\n", "thermals.model", 1, 12, "unknown value");
  expect_error("thermals:\n  list:\n    - {x_m: 1, y_m: 2, peak_mps: 3, radius_m: 80, max_altitude_m: 900}\n",
               "thermals.list[0]", 3, 7, "missing required value thermals.list[0].lifetime_s");
  expect_error("thermals:\n  list:\n    - {x_m: 1, y_m: 2, peak_mps: 3, radius_m: -8, max_altitude_m: 900, lifetime_s: 9}\n",
               "thermals.list[0].radius_m", 3, 37, "must be > 0");
}

TEST(ScenarioErrors, MoreThermalsThanFitAtTheSeparation) {
  expect_error("thermals:\n  count: 50\n  min_separation_m: 600\n", "thermals.min_separation_m", 3, 3,
               "cannot be 600");
  // Possible in principle but not by random placement: still an error, in bounded time.
  expect_error("thermals:\n  count: 30\n  min_separation_m: 330\n", "thermals.min_separation_m", 3, 3,
               "could not place");
  expect_error("thermals: {count: 1000}\n", "thermals.count", 1, 12, "cannot be");
}

TEST(ScenarioErrors, UnknownKey) {
  expect_error("simulation:\n  dt_s: 0.1\n  dtt: 3\n", "simulation.dtt", 3, 3, "unknown key");
  expect_error("simulations: {}\n", "simulations", 1, 1, "unknown key");
}

TEST(ScenarioErrors, WrongType) {
  expect_error("simulation: {dt_s: fast}\n", "simulation.dt_s", 1, 14, "expected a number");
  expect_error("simulation: {dt_s: [1, 2]}\n", "simulation.dt_s", 1, 14, "expected a number");
  expect_error("simulation: {dt_s: \"0.1\"}\n", "simulation.dt_s", 1, 14, "expected a number");
  expect_error("uavs: {count: 2.5}\n", "uavs.count", 1, 8, "expected an integer");
  expect_error("simulation: {seed: -1}\n", "simulation.seed", 1, 14, "non-negative integer");
  expect_error("planner: {stagger: maybe}\n", "planner.stagger", 1, 11, "true or false");
  expect_error("uavs: {climb_model: magic}\n", "uavs.climb_model", 1, 8, "unknown value");
  expect_error("simulation: 3\n", "simulation", 1, 13, "expected a mapping");
}

TEST(ScenarioErrors, MissingRequiredValue) {
  expect_error("uavs:\n  list:\n    - {x_m: 10}\n", "uavs.list[0]", 3, 7, "missing required value uavs.list[0].y_m");
}

TEST(ScenarioErrors, OutOfRange) {
  expect_error("simulation: {dt_s: -0.1}\n", "simulation.dt_s", 1, 14, "must be > 0");
  expect_error("uavs: {count: 0}\n", "uavs.count", 1, 8, "must be >= 1");
  expect_error("uavs: {z_m: 50}\n", "uavs.z_m", 1, 8, "must be > 80");
  expect_error("uavs:\n  list: [{x_m: 2500, y_m: 10}]\n", "uavs.list[0].x_m", 2, 11, "outside the environment");
  expect_error("autopilot: {orbit_radius_m: 20}\n", "autopilot.orbit_radius_m", 1, 13, "must be >=");
}

TEST(ScenarioErrors, NotFinite) {
  expect_error("simulation: {duration_limit_s: .inf}\n", "simulation.duration_limit_s", 1, 14, "finite");
  expect_error("uavs: {airspeed_mps: .nan}\n", "uavs.airspeed_mps", 1, 8, "finite");
  expect_error("uavs: {airspeed_mps: 1e999}\n", "uavs.airspeed_mps", 1, 8, "finite");
}

TEST(ScenarioErrors, YamlSyntax) {
  const ScenarioError e = error_of("simulation: {dt_s: 0.1\nuavs: [\n");
  EXPECT_EQ(e.key(), "(yaml)");
  EXPECT_GE(e.mark().line, 1);
  EXPECT_NE(e.message().find("syntax error"), std::string::npos);
}

TEST(ScenarioErrors, DuplicateKey) {
  expect_error("simulation:\n  dt_s: 0.1\n  dt_s: 0.2\n", "simulation.dt_s", 3, 3, "duplicate key");
}

TEST(ScenarioErrors, InconsistentValues) {
  expect_error("uavs: {count: 2, list: [{x_m: 1, y_m: 1}]}\n", "uavs.list", 1, 18, "either");
  expect_error("output: {log_period_s: 0.15}\n", "output.log_period_s", 1, 10, "whole number");
  expect_error("simulation: {dt_s: 0.3}\n", "planner", 1, 1, "whole number");
  expect_error("", "(document)", 1, 1, "empty");
}

TEST(ScenarioErrors, ImpossiblePlacementIsReportedNotLooped) {
  expect_error("uavs:\n  count: 200\n  min_spacing_m: 400\n", "uavs.min_spacing_m", 3, 3,
               "cannot place 200 UAVs");
}

TEST(ScenarioErrors, UavOverrideBeyondTheList) {
  const ScenarioError e =
      error_of("uavs:\n  list: [{x_m: 1, y_m: 1}]\n", ScenarioOverrides{.uav_count = 3});
  EXPECT_EQ(e.key(), "--uavs");
  EXPECT_EQ(e.mark().line, 2);
}

TEST(ScenarioErrors, MissingFile) {
  try {
    load_scenario("/nonexistent/soarsim.yaml");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key(), "(file)");
    EXPECT_NE(e.message().find("No such file"), std::string::npos);
  }
}

TEST(Scenario, SettingsTextReadsBackAsTheSettingsItWasMadeOf) {
  const std::vector<ScenarioSetting> settings = {
      {"thermals.radius_m", "150"}, {"environment", "{width_m: 2600, height_m: 2600}"}, {"a.b", "[1; 2]"}};
  EXPECT_EQ(parse_settings_text(settings_text(settings)), settings);
  EXPECT_TRUE(parse_settings_text("").empty());
  EXPECT_EQ(parse_settings_text("k=a=b"), (std::vector<ScenarioSetting>{{"k", "a=b"}}));
  EXPECT_THROW((void)parse_settings_text("novalue"), std::invalid_argument);
  EXPECT_THROW((void)parse_settings_text("=1"), std::invalid_argument);
}

}  // namespace
}  // namespace soarsim::sim
