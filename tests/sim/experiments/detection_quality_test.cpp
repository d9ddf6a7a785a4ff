// The detection quality experiment (soarsim bench-detect) as library code: its
// passes, their scenarios, the records the engine gives, and the statistics and
// markdown made of them.

#include "soarsim/sim/experiments/detection_quality.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace soarsim::sim::experiments {
namespace {

using thermals::EstimatorKind;

DetectionQualityParams few_passes(int passes) {
  DetectionQualityParams p;
  p.passes = passes;
  p.seed = 3;
  return p;
}

void expect_same(const DetectionRecord& a, const DetectionRecord& b) {
  EXPECT_EQ(a.pass, b.pass);
  EXPECT_EQ(a.offset_m, b.offset_m);
  EXPECT_EQ(a.detected, b.detected);
  EXPECT_EQ(a.centre_error_m, b.centre_error_m);
  EXPECT_EQ(a.strength_error_mps, b.strength_error_mps);
  EXPECT_EQ(a.radius_error_m, b.radius_error_m);
  EXPECT_EQ(a.identified, b.identified);
  EXPECT_EQ(a.identified_centre_error_m, b.identified_centre_error_m);
  EXPECT_EQ(a.drift_error_mps, b.drift_error_mps);
}

TEST(DetectionQuality, TheSameSeedGivesTheSameRecords) {
  const DetectionQualityRecords a = run_detection_quality(few_passes(4));
  const DetectionQualityRecords b = run_detection_quality(few_passes(4));
  ASSERT_EQ(a.centroid.size(), 4u);
  ASSERT_EQ(a.ekf.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    expect_same(a.centroid[i], b.centroid[i]);
    expect_same(a.ekf[i], b.ekf[i]);
    EXPECT_EQ(a.centroid[i].offset_m, a.ekf[i].offset_m) << "both estimators fly the same pass";
  }
}

TEST(DetectionQuality, PassesAreDrawnWithinTheDesign) {
  const DetectionQualityParams p = few_passes(50);
  const double max_offset_m = p.max_offset_radii * thermals::truth::Thermal{}.radius_m;
  for (int i = 0; i < p.passes; ++i) {
    const DetectionPass pass = draw_detection_pass(p, i);
    EXPECT_EQ(pass.index, i);
    EXPECT_LE(std::abs(pass.offset_m), max_offset_m);
    EXPECT_GE(pass.heading_rad, -kPi);
    EXPECT_LT(pass.heading_rad, kPi);
  }
  EXPECT_NE(draw_detection_pass(p, 0).offset_m, draw_detection_pass(p, 1).offset_m);
}

TEST(DetectionQuality, ThePassScenarioPutsATableIThermalAtTheOffsetAtTheCrossing) {
  const DetectionQualityParams p = few_passes(1);
  DetectionPass pass;
  pass.heading_rad = 0.7;
  pass.drift_heading_rad = -2.0;
  pass.offset_m = 30.0;
  pass.run_seed = 11;
  const Scenario s = detection_pass_scenario(detection_design_scenario(p, EstimatorKind::ekf), p, pass);
  ASSERT_EQ(s.initial_thermals.size(), 1u) << "no generated thermals";
  const thermals::truth::Thermal& t = s.initial_thermals[0];
  const thermals::truth::Thermal table_i;
  EXPECT_EQ(t.peak_mps, table_i.peak_mps);
  EXPECT_EQ(t.radius_m, table_i.radius_m);
  EXPECT_NEAR(t.drift_mps.norm(), p.drift_speed_mps, 1e-9);
  EXPECT_EQ(s.thermals.field.birth_probability, 0.0);
  EXPECT_EQ(s.detection.manager.estimator, EstimatorKind::ekf);
  EXPECT_EQ(s.simulation.seed, 11u);
  // At the crossing time the centre is offset_m to the left of the track.
  const Vec2 crossing(p.area_side_m / 2.0, p.area_side_m / 2.0);
  const Vec2 left(-std::sin(pass.heading_rad), std::cos(pass.heading_rad));
  const Vec2 centre = t.centre_at(p.approach_m / s.glider.airspeed_mps);
  EXPECT_NEAR((centre - crossing).dot(left), pass.offset_m, 1e-4);
  ASSERT_EQ(s.uav_starts.size(), 1u);
  EXPECT_NEAR((Vec2(s.uav_starts[0].x_m, s.uav_starts[0].y_m) - crossing).norm(), p.approach_m, 1e-4);
}

TEST(DetectionQuality, APassThroughTheCentreIsDetectedByBothEstimators) {
  const DetectionQualityParams p = few_passes(1);
  DetectionPass pass;
  pass.index = 0;
  pass.heading_rad = 0.4;
  pass.drift_heading_rad = 1.9;
  pass.offset_m = 0.0;
  pass.run_seed = 5;
  for (const EstimatorKind estimator : {EstimatorKind::centroid, EstimatorKind::ekf}) {
    const Scenario s = detection_pass_scenario(detection_design_scenario(p, estimator), p, pass);
    const DetectionRecord r = fly_detection_pass(s, pass);
    EXPECT_TRUE(r.detected) << thermals::to_string(estimator);
    EXPECT_LT(r.centre_error_m, thermals::truth::Thermal{}.radius_m) << thermals::to_string(estimator);
    EXPECT_EQ(r.offset_m, 0.0);
  }
}

DetectionRecord made_up(double offset_m, bool detected, double centre_error_m, bool identified,
                        double drift_error_mps) {
  DetectionRecord r;
  r.offset_m = offset_m;
  r.detected = detected;
  r.centre_error_m = centre_error_m;
  r.strength_error_mps = centre_error_m / 100.0;
  r.radius_error_m = centre_error_m / 10.0;
  r.identified = identified;
  r.identified_centre_error_m = centre_error_m / 2.0;
  r.drift_error_mps = drift_error_mps;
  return r;
}

TEST(DetectionQuality, StatisticsMatchHandComputedValues) {
  const DetectionQualityParams p;  // 6 bins of 16 m up to 1.2 R = 96 m
  const std::vector<DetectionRecord> records = {
      made_up(5.0, true, 10.0, true, 0.2), made_up(20.0, true, 40.0, false, 0.0),
      made_up(40.0, true, 20.0, true, 0.6), made_up(45.0, false, 0.0, false, 0.0),
      made_up(90.0, false, 0.0, false, 0.0)};
  const DetectionStatistics s = detection_statistics(records, p);
  EXPECT_EQ(s.passes, 5);
  EXPECT_EQ(s.detected, 3);
  EXPECT_EQ(s.identified, 2);
  ASSERT_EQ(s.detection_rate_by_offset.size(), 6u);
  const std::vector<int> passes = {1, 1, 2, 0, 0, 1};
  const std::vector<double> rates = {1.0, 1.0, 0.5, 0.0, 0.0, 0.0};
  for (std::size_t b = 0; b < 6; ++b) {
    EXPECT_DOUBLE_EQ(s.detection_rate_by_offset[b].offset_min_m, 16.0 * static_cast<double>(b));
    EXPECT_DOUBLE_EQ(s.detection_rate_by_offset[b].offset_max_m, 16.0 * static_cast<double>(b + 1));
    EXPECT_EQ(s.detection_rate_by_offset[b].passes, passes[b]) << b;
    EXPECT_DOUBLE_EQ(s.detection_rate_by_offset[b].detection_rate, rates[b]) << b;
  }
  // Centre errors {10, 20, 40}: median 20; p90 at h = 1.8, 20 + 0.8 (40 - 20) = 36.
  EXPECT_DOUBLE_EQ(*s.first_pass_centre_error_m.median, 20.0);
  EXPECT_DOUBLE_EQ(*s.first_pass_centre_error_m.p90, 36.0);
  EXPECT_DOUBLE_EQ(*s.first_pass_strength_error_mps.median, 0.2);
  EXPECT_DOUBLE_EQ(*s.first_pass_radius_error_m.p90, 3.6);
  // Identified: centre errors {5, 10}, drift errors {0.2, 0.6}: p90 at h = 0.9.
  EXPECT_DOUBLE_EQ(*s.identified_centre_error_m.median, 7.5);
  EXPECT_DOUBLE_EQ(*s.identified_drift_error_mps.median, 0.4);
  EXPECT_DOUBLE_EQ(*s.identified_drift_error_mps.p90, 0.56);
  // Swath: 96 m times 3 of 5 detected; the widest detection at 40 m.
  EXPECT_DOUBLE_EQ(s.swath_half_width_m, 96.0 * 3.0 / 5.0);
  EXPECT_DOUBLE_EQ(*s.widest_detection_m, 40.0);
}

TEST(DetectionQuality, FalseDetectionsAndFlightTimeAddUp) {
  std::vector<DetectionRecord> records = {made_up(5.0, true, 10.0, true, 0.2), made_up(90.0, false, 0.0, false, 0.0)};
  records[0].false_detections = 2;
  records[0].flight_s = 200.0;
  records[1].flight_s = 260.0;
  const DetectionStatistics s = detection_statistics(records, DetectionQualityParams{});
  EXPECT_EQ(s.false_detections, 2);
  EXPECT_DOUBLE_EQ(s.flight_s, 460.0);
  const DetectionStatistics none = detection_statistics(std::vector<DetectionRecord>{records[1]}, {});
  EXPECT_FALSE(none.widest_detection_m.has_value());
  EXPECT_EQ(none.swath_half_width_m, 0.0);
}

BarometerParams recorder(double period_s = 1.0) {
  BarometerParams b;
  b.enabled = true;
  b.sample_period_s = period_s;
  return b;
}

TEST(DetectionQuality, TheDesignCarriesTheAltimeterOffByDefault) {
  const DetectionQualityParams p = few_passes(1);
  EXPECT_FALSE(detection_design_scenario(p, EstimatorKind::centroid).sensors.barometer.enabled);
  const Scenario s = detection_design_scenario(p, EstimatorKind::ekf, recorder(4.0));
  EXPECT_TRUE(s.sensors.barometer.enabled);
  EXPECT_EQ(s.sensors.barometer.sample_period_s, 4.0);
  EXPECT_EQ(s.sensors.barometer.noise_sigma_m, BarometerParams{}.noise_sigma_m);
  // The default cases: the true altitude first, then recorders at 1 s and 4 s.
  const std::vector<BarometerParams> cases = default_sensor_cases();
  ASSERT_GE(cases.size(), 3u);
  EXPECT_FALSE(cases[0].enabled);
  EXPECT_EQ(cases[1].sample_period_s, 1.0);
  EXPECT_EQ(cases[2].sample_period_s, 4.0);
  EXPECT_EQ(sensor_label(cases[0]), "true altitude");
  EXPECT_EQ(sensor_label(cases[2]), "σ 0.5 m, 1 m steps, lag 1 s, every 4 s");
}

TEST(DetectionQuality, NoiseFlightsHaveNothingToDetect) {
  DetectionQualityParams p = few_passes(1);
  p.noise_flight_s = 600.0;
  const Scenario a = noise_flight_scenario(p, recorder(), 0), b = noise_flight_scenario(p, recorder(), 1);
  EXPECT_TRUE(a.initial_thermals.empty());
  EXPECT_EQ(a.thermals.field.birth_probability, 0.0);
  EXPECT_GT(a.thermals.field.noise_std_mps, 0.0) << "the field's Table I noise";
  EXPECT_TRUE(a.sensors.barometer.enabled);
  EXPECT_EQ(a.simulation.duration_limit_s, 600.0);
  EXPECT_NE(a.simulation.seed, b.simulation.seed);
  p.noise_flights = 2;
  const NoiseFlightRecord r = fly_noise_flights(p, recorder());
  EXPECT_NEAR(r.flight_s, 1200.0, 1.0);
  EXPECT_EQ(r.detections, 0);
}

TEST(DetectionQuality, TheAltimeterPassesAreDeterministicAndTheFirstCaseIsTheTruth) {
  const DetectionQualityRecords a = run_detection_quality(few_passes(3), recorder(4.0));
  const DetectionQualityRecords b = run_detection_quality(few_passes(3), recorder(4.0));
  for (std::size_t i = 0; i < 3; ++i) expect_same(a.centroid[i], b.centroid[i]);
  DetectionQualityParams p = few_passes(1);
  p.sensor_cases = {recorder()};
  EXPECT_THROW(run_sensor_comparison(p), std::invalid_argument);
  p.sensor_cases.clear();
  EXPECT_THROW(run_sensor_comparison(p), std::invalid_argument);
}

TEST(DetectionQuality, TheSensorSectionHasEveryCase) {
  const DetectionQualityParams p = few_passes(2);
  const std::vector<DetectionRecord> records = {made_up(5.0, true, 10.0, true, 0.2),
                                                made_up(50.0, false, 0.0, false, 0.0)};
  const DetectionStatistics s = detection_statistics(records, p);
  const std::vector<SensorComparison> cases = {{BarometerParams{}, s, s, {0, 36000.0}},
                                               {recorder(4.0), s, s, {3, 36000.0}}};
  const std::string md = sensor_comparison_markdown(p, cases);
  EXPECT_NE(md.find("## With a barometric altimeter"), std::string::npos) << md;
  EXPECT_NE(md.find("| true altitude | 1 / 1 | 48.0 | 5 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| σ 0.5 m, 1 m steps, lag 1 s, every 4 s | 1 / 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 0.30 (3 in 10 h) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 0-16 | 1.00 | 1.00 |"), std::string::npos) << md;
  const nlohmann::json j = to_json(cases[1]);
  EXPECT_EQ(j["sensor"]["sample_period_s"], 4.0);
  EXPECT_EQ(j["noise"]["detections"], 3);
}

TEST(DetectionQuality, NoDetectionGivesNoErrorsNotANumber) {
  const std::vector<DetectionRecord> records = {made_up(70.0, false, 0.0, false, 0.0)};
  const DetectionStatistics s = detection_statistics(records, DetectionQualityParams{});
  EXPECT_FALSE(s.first_pass_centre_error_m.median.has_value());
  EXPECT_FALSE(s.identified_drift_error_mps.p90.has_value());
  const nlohmann::json j = to_json(s);
  EXPECT_TRUE(j["first_pass_centre_error_m"]["median"].is_null());
  EXPECT_EQ(j["detected"], 0);
  EXPECT_EQ(j["detection_rate_by_offset"].size(), 6u);
}

TEST(DetectionQuality, MarkdownHasTheTablesAndSaysHowItWasMade) {
  DetectionQualityParams p = few_passes(2);
  p.drift_sigma_mps = 0.25;
  const std::vector<DetectionRecord> records = {made_up(5.0, true, 10.0, true, 0.2),
                                                made_up(50.0, false, 0.0, false, 0.0)};
  const DetectionStatistics s = detection_statistics(records, p);
  const std::string md = detection_quality_markdown(p, s, s);
  EXPECT_NE(md.find("`build/soarsim bench-detect --passes 2 --seed 3 --drift-sigma 0.25`"),
            std::string::npos);
  EXPECT_NE(md.find("(R = 80 m, 3 m/s, drifting 0.5 m/s"), std::string::npos) << md;
  EXPECT_NE(md.find("| offset (m) | passes | centroid | ekf |\n|---|---|---|---|\n| 0-16 | 1 | 1.00 | 1.00 |"),
            std::string::npos) << md;
  EXPECT_NE(md.find("| 80-96 | 0 | 0.00 | 0.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| quantity | centroid | ekf |"), std::string::npos);
  EXPECT_NE(md.find("| first-pass centre error (m) | 10.00 / 10.00 | 10.00 / 10.00 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("Detected 1 and 1 of 2 passes; identified 1 and 1"), std::string::npos);
}

}  // namespace
}  // namespace soarsim::sim::experiments
