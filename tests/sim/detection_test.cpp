// Thermal detection as the engine flies it: the glider model through the true
// field, Algorithm 1 on the UAV's altitude, the Thermal Manager, the Mission
// Planner's thermal points flown by the detecting UAV.

#include <gtest/gtest.h>

#include <cmath>

#include "soarsim/sim/engine.hpp"
#include "support/scenario_text.hpp"
#include "support/paths.hpp"

namespace soarsim::sim {
namespace {

using test::scenario;

EventTable table(const RunResult& r, const char* name) { return r.log.table(name); }
double at(const EventTable& t, std::size_t row, const char* column) {
  return t.at(row, t.column(column));
}

TEST(Detection, StraightPassThroughANoiseFreeThermalIsDetectedNearItsCentre) {
  // Offsets of 0 and 0.2 R from the centre, on a heading of 0.4 rad.
  for (const double offset : {0.0, 16.0}) {
    const double h = 0.4;
    const double cx = 1000.0 - offset * std::sin(h), cy = 1000.0 + offset * std::cos(h);
    const std::string text =
        "simulation: {duration_limit_s: 90}\n"
        "thermals: {still_air: true, list: [{x_m: " + std::to_string(cx) + ", y_m: " +
        std::to_string(cy) + ", peak_mps: 3, radius_m: 80, max_altitude_m: 1500, lifetime_s: 3000}]}\n"
        "uavs: {list: [{x_m: " + std::to_string(1000.0 - 500.0 * std::cos(h)) + ", y_m: " +
        std::to_string(1000.0 - 500.0 * std::sin(h)) + ", z_m: 600, heading_rad: 0.4}]}\n"
        "pois: {list: [{x_m: " + std::to_string(1000.0 + 900.0 * std::cos(h)) + ", y_m: " +
        std::to_string(1000.0 + 900.0 * std::sin(h)) + "}]}\n";
    const RunResult r = Engine(scenario(text)).run();
    const EventTable& d = table(r, "thermal_detected");
    ASSERT_GE(d.rows(), 1u) << "offset " << offset;
    EXPECT_EQ(at(d, 0, "truth_id"), 0.0);
    EXPECT_LT(at(d, 0, "centre_error_m"), 0.3 * 80.0) << "offset " << offset;
    EXPECT_NEAR(at(d, 0, "w_mps"), 3.0, 0.35);
    EXPECT_NEAR(at(d, 0, "pass_heading_rad"), h, 0.05);
    EXPECT_EQ(r.summary.false_detections, 0);
    EXPECT_EQ(r.summary.thermals_detected, 1);
  }
}

/// A central eastbound pass through a noise-free Table I thermal, with a sensors section.
std::string central_pass(const std::string& sensors) {
  return "simulation: {duration_limit_s: 90}\n"
         "thermals: {still_air: true, list: [{x_m: 1000, y_m: 1000, peak_mps: 3, radius_m: 80, "
         "max_altitude_m: 1500, lifetime_s: 3000}]}\n"
         "uavs: {list: [{x_m: 500, y_m: 1000, z_m: 600, heading_rad: 0}]}\n"
         "pois: {list: [{x_m: 1900, y_m: 1000}]}\n" + sensors;
}

TEST(Detection, WithAnAltimeterAlgorithm1SeesOnlyItsSamples) {
  const RunResult truth = Engine(scenario(central_pass(""))).run();
  ASSERT_GE(table(truth, "thermal_detected").rows(), 1u);
  // Detections happen at samples only: every 4 s.
  const RunResult sampled = Engine(scenario(central_pass(
      "sensors: {barometer: {enabled: true, noise_sigma_m: 0, quantum_m: 0, lag_s: 0, sample_period_s: 4}}\n")))
                                .run();
  const EventTable& d = table(sampled, "thermal_detected");
  ASSERT_GE(d.rows(), 1u);
  for (std::size_t i = 0; i < d.rows(); ++i) {
    const double t = at(d, i, "t_s");
    EXPECT_NEAR(t / 4.0, std::round(t / 4.0), 1e-9) << "detection at " << t << " s";
  }
  EXPECT_NE(at(d, 0, "t_s"), at(table(truth, "thermal_detected"), 0, "t_s"));
  // An altimeter rounding to 100 m reads 600 m, then 500 m: no climb to detect.
  const RunResult flat =
      Engine(scenario(central_pass("sensors: {barometer: {enabled: true, quantum_m: 100}}\n"))).run();
  EXPECT_EQ(flat.summary.detections, 0);
  // The autopilot and the log still fly and record the true altitude.
  EXPECT_EQ(flat.log.tracks.front().front().z_m, 600.0);
}

TEST(Detection, TheAltimeterIsPartOfTheDeterministicRun) {
  const std::string text = central_pass("sensors: {barometer: {enabled: true}}\n");
  const RunResult a = Engine(scenario(text)).run(), b = Engine(scenario(text)).run();
  const EventTable &da = table(a, "thermal_detected"), &db = table(b, "thermal_detected");
  ASSERT_EQ(da.rows(), db.rows());
  for (std::size_t i = 0; i < da.rows(); ++i) {
    EXPECT_EQ(at(da, i, "t_s"), at(db, i, "t_s"));
    EXPECT_EQ(at(da, i, "x_m"), at(db, i, "x_m"));
  }
}

TEST(Detection, NothingInStillAir) {
  const RunResult r = Engine(scenario(R"(
simulation: {duration_limit_s: 3600}
environment: {width_m: 20000, height_m: 20000}
thermals: {still_air: true}
uavs: {count: 1, z_m: 5000}
pois: {count: 50}
)")).run();
  EXPECT_EQ(r.summary.detections, 0);
}

TEST(Detection, AnHourOfNoiseWithoutThermalsGivesNoFalseDetection) {
  // Table I noise (0.3 m/s per 10 m cell, redrawn every 10 s), no thermals, the
  // default H_threshold; one UAV on an hour of PoI-to-PoI flight.
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    Scenario s = scenario(R"(
simulation: {duration_limit_s: 3600}
environment: {width_m: 20000, height_m: 20000}
thermals: {count: 0, birth_probability: 0, noise_std_mps: 0.3}
uavs: {count: 1, z_m: 5000}
pois: {count: 50}
)");
    s = resolve_scenario(s, {.seed = seed});
    const RunResult r = Engine(s).run();
    EXPECT_NEAR(r.summary.sim_time_s, 3600.0, 1.0);
    EXPECT_EQ(r.summary.detections, 0) << "seed " << seed;
  }
}

TEST(Detection, FirstDetectionGetsThermalPointsTheDetectingUavFlies) {
  const RunResult r = Engine(scenario(R"(
simulation: {duration_limit_s: 200}
thermals: {still_air: true, list: [{x_m: 1000, y_m: 1000, peak_mps: 3, radius_m: 80, max_altitude_m: 1500, lifetime_s: 3000}]}
uavs: {list: [{x_m: 500, y_m: 1000, z_m: 600, heading_rad: 0}]}
pois: {list: [{x_m: 1900, y_m: 1000}]}
)")).run();
  const EventTable& tp = table(r, "thermal_point_visited");
  ASSERT_GE(tp.rows(), 2u);
  EXPECT_EQ(at(tp, 0, "sequence"), 0.0);
  EXPECT_EQ(at(tp, 1, "sequence"), 1.0);
  EXPECT_EQ(at(tp, 0, "uav"), 0.0);
  // The second pass, along the thermal points' line, identifies the thermal.
  const EventTable& id = table(r, "thermal_identified");
  ASSERT_EQ(id.rows(), 1u);
  EXPECT_EQ(at(id, 0, "truth_id"), 0.0);
  EXPECT_LT(at(id, 0, "centre_error_m"), 5.0);
  EXPECT_EQ(r.summary.thermals_identified, 1);
}

TEST(Detection, DriftWithinATenthAfterTwoPasses) {
  // A thermal drifting north at 0.5 m/s, placed so that the UAV's eastbound
  // first pass is central; the thermal points' line (north-south) then fixes the
  // drift along it. With each centroid taken as the centre (a small cross-track
  // sigma: the paper's (C2 - C1) / (t2 - t1)), two passes give the drift.
  // centre_track.hpp says why the drift along the first pass needs a later pass,
  // and why the default weighs a pass line less (results/detection_quality.md).
  const RunResult r = Engine(scenario(R"(
simulation: {duration_limit_s: 200}
detection: {cross_track_sigma_m: 1, drift_sigma_mps: 10}
thermals: {still_air: true, list: [{x_m: 1000, y_m: 982, peak_mps: 3, radius_m: 80, max_altitude_m: 1500, lifetime_s: 3000, drift_y_mps: 0.5}]}
uavs: {list: [{x_m: 500, y_m: 1000, z_m: 600, heading_rad: 0}]}
pois: {list: [{x_m: 1900, y_m: 1000}]}
)")).run();
  const EventTable& id = table(r, "thermal_identified");
  ASSERT_EQ(id.rows(), 1u);
  EXPECT_LT(at(id, 0, "drift_error_mps"), 0.1);
  EXPECT_NEAR(at(id, 0, "drift_y_mps"), 0.5, 0.1);
}

TEST(Detection, EstimatorsCompareOnTheSameThermal) {
  // One noise-free thermal at (1000, 1000), crossed eastbound 10 m north of its
  // centre, then along each estimator's thermal points (north to south): the
  // same first pass for both estimators, a second pass each.
  RunResult runs[2];
  const char* estimators[2] = {"centroid", "ekf"};
  for (int k = 0; k < 2; ++k) {
    runs[k] = Engine(scenario(std::string(R"(
simulation: {duration_limit_s: 200}
detection: {estimator: )") + estimators[k] + R"(}
thermals: {still_air: true, list: [{x_m: 1000, y_m: 1000, peak_mps: 3, radius_m: 80, max_altitude_m: 1500, lifetime_s: 3000}]}
uavs: {list: [{x_m: 500, y_m: 1010, z_m: 600, heading_rad: 0}]}
pois: {list: [{x_m: 1900, y_m: 1000}]}
)")).run();
  }
  const EventTable& dc = table(runs[0], "thermal_detected");
  const EventTable& de = table(runs[1], "thermal_detected");
  ASSERT_GE(dc.rows(), 1u);
  ASSERT_GE(de.rows(), 1u);
  // The first pass is one flight: detected at the same time, on the same heading.
  EXPECT_EQ(at(dc, 0, "t_s"), at(de, 0, "t_s"));
  EXPECT_EQ(at(dc, 0, "pass_heading_rad"), at(de, 0, "pass_heading_rad"));
  for (int k = 0; k < 2; ++k) {
    const EventTable& d = table(runs[k], "thermal_detected");
    const char* name = estimators[k];
    // A straight pass fixes the centre along its track; across it, both estimates
    // keep most of the 10 m offset (centre_track.hpp).
    EXPECT_LT(std::abs(at(d, 0, "x_m") - 1000.0), 1.5) << name;
    EXPECT_GT(std::abs(at(d, 0, "y_m") - 1000.0), 5.0) << name;
    EXPECT_LT(at(d, 0, "centre_error_m"), 8.0) << name;
    EXPECT_LT(std::abs(at(d, 0, "strength_error_mps")), 0.05) << name;
    EXPECT_LT(std::abs(at(d, 0, "radius_error_m")), 3.0) << name;
    // The second, perpendicular pass identifies it to about a metre, a fifth of
    // the first pass's error, and finds it still (it does not drift).
    const EventTable& id = table(runs[k], "thermal_identified");
    ASSERT_EQ(id.rows(), 1u) << name;
    EXPECT_EQ(at(id, 0, "passes"), 2.0) << name;
    EXPECT_LT(at(id, 0, "centre_error_m"), 1.5) << name;
    EXPECT_LT(at(id, 0, "centre_error_m"), 0.2 * at(d, 0, "centre_error_m")) << name;
    EXPECT_LT(std::abs(at(id, 0, "strength_error_mps")), 0.05) << name;
    EXPECT_LT(std::abs(at(id, 0, "radius_error_m")), 2.5) << name;
    EXPECT_LT(at(id, 0, "drift_error_mps"), 0.1) << name;
  }
  // Along the first track the EKF, fitting every sample to the Gaussian, places the
  // centre closer than the centroid of the climb does (0.1 m against 0.7 m).
  EXPECT_LT(std::abs(at(de, 0, "x_m") - 1000.0), std::abs(at(dc, 0, "x_m") - 1000.0));
}

TEST(Detection, DefaultMissionDetectsAndIdentifiesThermals) {
  const RunResult r =
      Engine(load_scenario(test::source_path("scenarios/default.yaml"))).run();
  EXPECT_GT(r.summary.thermals_detected, 0);
  EXPECT_GT(r.summary.thermals_identified, 0);
  EXPECT_EQ(r.summary.false_detections, 0);
}

}  // namespace
}  // namespace soarsim::sim
