#pragma once
/// @file
/// The detection quality experiment (soarsim bench-detect; results/detection_quality.md):
/// how often one pass through a thermal detects it, and how far off the estimates
/// are, by the detectors and the Thermal Manager of paper §IV-B, C, for both
/// estimators (thermals/centroid and thermals/ekf).
///
/// Each pass is a whole engine run: one UAV crosses a Table I thermal (drifting in
/// a random direction, with the field's noise) on a random heading, the thermal's
/// centre at a random offset from its track at the crossing; on a detection the
/// Mission Planner's thermal points give the second, perpendicular pass. Both
/// estimators fly the same passes (the first pass is the same flight; the second
/// follows each estimator's thermal points).
///
/// The same passes are flown again with the barometric altimeter (sim/altimeter.hpp)
/// at flight-recorder settings, and each altimeter setting also flies hours of
/// noise with no thermal: the false-detection rate and the detection swath with
/// the sensor model off (the paper's) and on.
///
/// The steps are separate so that each can be tested: draw a pass, make its
/// scenario, fly it into a record; reduce the records to statistics; render them.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "soarsim/sim/altimeter.hpp"
#include "soarsim/sim/scenario.hpp"
#include "soarsim/thermals/pass_estimate.hpp"

namespace soarsim::sim::experiments {

/// The altimeters compared: off (the true altitude, the paper's), then a flight
/// recorder (0.5 m noise, 1 m steps, 1 s lag) sampling every 1 s and every 4 s,
/// then its 1 m rounding alone (no noise, no lag) every 1 s.
std::vector<BarometerParams> default_sensor_cases();

/// The experiment's design. The thermal, the glider and every model parameter not
/// named here are the scenario defaults (Table I).
struct DetectionQualityParams {
  int passes = 200;
  std::uint64_t seed = 1;  ///< pass i draws from stream (seed, "bench.detect", i)
  std::optional<double> cross_track_sigma_m;  ///< overrides detection.cross_track_sigma_m
  std::optional<double> drift_sigma_mps;      ///< overrides detection.drift_sigma_mps

  double drift_speed_mps = 0.5;    ///< the thermal drifts this fast, in a random direction
  double max_offset_radii = 1.2;   ///< offsets drawn uniformly up to this many thermal radii
  int offset_bins = 6;             ///< the detection rate is reported in this many offset bins
  /// A square area with the crossing at its centre, large enough for both passes.
  double area_side_m = 3000.0;
  double approach_m = 700.0;       ///< the UAV starts this far before the crossing ...
  double beyond_m = 1300.0;        ///< ... and its PoI is this far past it (clamped to the area)
  double start_altitude_m = 800.0;
  /// Above the default: the UAV climbs in the thermal between passes and must not
  /// reach its top, where the lift ends.
  double thermal_max_altitude_m = 2000.0;
  double duration_s = 260.0;       ///< long enough for the second pass and identification

  /// Each altimeter flies every pass; the first must be off (the tables of the true altitude).
  std::vector<BarometerParams> sensor_cases = default_sensor_cases();
  /// False detections where there is nothing to find: per altimeter, this many
  /// flights of noise_flight_s each in the field's noise with no thermal (flight
  /// i seeded from stream (seed, "bench.detect.noise", i)).
  int noise_flights = 10;
  double noise_flight_s = 3600.0;
};

/// One pass's draws: where the UAV flies and where the thermal is.
struct DetectionPass {
  int index = 0;
  double heading_rad = 0.0;        ///< the UAV's track (x east, counter-clockwise)
  double drift_heading_rad = 0.0;  ///< the direction the thermal drifts in
  /// The thermal centre's signed distance from the track when the UAV crosses
  /// (positive: left of the track).
  double offset_m = 0.0;
  std::uint64_t run_seed = 0;      ///< simulation.seed of the pass's run (the field's noise)
};

/// What one pass gave, for one estimator. Errors are those the engine logs
/// against the truth (thermal_detected and thermal_identified events, run_log.hpp).
struct DetectionRecord {
  int pass = 0;
  double offset_m = 0.0;  ///< |DetectionPass::offset_m|: the distance from the centre
  bool detected = false;  ///< the thermal was detected (a new belief, not a re-detection)
  double centre_error_m = 0.0;       ///< at the first detection (if detected)
  double strength_error_mps = 0.0;   ///< |error|, at the first detection
  double radius_error_m = 0.0;       ///< |error|, at the first detection
  bool identified = false;           ///< two passes, and the drift estimated
  double identified_centre_error_m = 0.0;  ///< at identification (if identified)
  double drift_error_mps = 0.0;            ///< at identification
  /// Detections whose estimate lies within 1.5 R + 20 m of no true thermal
  /// (belief_scoring.hpp), and the pass's flight time: the false-detection rate.
  int false_detections = 0;
  double flight_s = 0.0;
};

/// Every pass's record, for each estimator, in pass order.
struct DetectionQualityRecords {
  std::vector<DetectionRecord> centroid;
  std::vector<DetectionRecord> ekf;
};

/// The scenario every pass starts from: defaults, with the experiment's area,
/// duration, no generated thermals or births, and the given estimator, sigmas
/// and altimeter (sensors.barometer).
/// @throws ScenarioError if an override is out of range.
Scenario detection_design_scenario(const DetectionQualityParams& params,
                                   thermals::EstimatorKind estimator,
                                   const BarometerParams& barometer = {});

/// Pass index's draws from its own stream: heading, drift heading, offset, seed.
DetectionPass draw_detection_pass(const DetectionQualityParams& params, int index);

/// The resolved scenario of one pass: design plus one default thermal placed so
/// that its centre is pass.offset_m from the track at the crossing, one UAV and
/// one PoI on the track.
Scenario detection_pass_scenario(const Scenario& design, const DetectionQualityParams& params,
                                 const DetectionPass& pass);

/// Runs the pass's scenario through the engine and reads its events.
DetectionRecord fly_detection_pass(const Scenario& scenario, const DetectionPass& pass);

/// Every pass, with both estimators and the given altimeter. @throws ScenarioError
/// for bad overrides.
DetectionQualityRecords run_detection_quality(const DetectionQualityParams& params,
                                              const BarometerParams& barometer = {});

/// Flights with nothing to detect: every detection is false.
struct NoiseFlightRecord {
  int detections = 0;
  double flight_s = 0.0;
};

/// The scenario of noise flight index: one UAV flying PoI to PoI for
/// noise_flight_s over a 20 km square with the field's Table I noise and no
/// thermal, high enough never to land, with the given altimeter.
Scenario noise_flight_scenario(const DetectionQualityParams& params, const BarometerParams& barometer,
                               int index);

/// params.noise_flights such flights, summed.
NoiseFlightRecord fly_noise_flights(const DetectionQualityParams& params, const BarometerParams& barometer);

/// A sample's median and 90th percentile (common/statistics.hpp's quantile);
/// none when no pass gave a value.
struct ErrorSummary {
  std::optional<double> median;
  std::optional<double> p90;
};

/// Passes whose offset is in [offset_min_m, offset_max_m), and how many detected.
struct OffsetBin {
  double offset_min_m = 0.0;
  double offset_max_m = 0.0;
  int passes = 0;
  double detection_rate = 0.0;  ///< 0 when the bin has no pass
};

/// One estimator's statistics over the passes.
struct DetectionStatistics {
  std::vector<OffsetBin> detection_rate_by_offset;
  int passes = 0;
  int detected = 0;
  int identified = 0;
  ErrorSummary first_pass_centre_error_m;
  ErrorSummary first_pass_strength_error_mps;
  ErrorSummary first_pass_radius_error_m;
  ErrorSummary identified_centre_error_m;
  ErrorSummary identified_drift_error_mps;
  /// The swath: half the effective sweep width of search theory, the integral of
  /// the detection probability over the offset, estimated as the largest offset
  /// drawn times the fraction of passes detected (offsets are uniform) ...
  double swath_half_width_m = 0.0;
  /// ... and the largest offset at which a pass detected (none if none did).
  std::optional<double> widest_detection_m;
  int false_detections = 0;  ///< over the passes (DetectionRecord::false_detections)
  double flight_s = 0.0;     ///< the passes' flight time
};

/// The statistics of records; bins of equal width up to the largest offset drawn
/// (params.max_offset_radii thermal radii).
DetectionStatistics detection_statistics(std::span<const DetectionRecord> records,
                                         const DetectionQualityParams& params);

/// Keys as the fields' names; an ErrorSummary is {"median", "p90"}, null when none.
nlohmann::json to_json(const DetectionStatistics& statistics);

/// One altimeter's results: both estimators over the passes, and the noise flights.
struct SensorComparison {
  BarometerParams barometer;
  DetectionStatistics centroid;
  DetectionStatistics ekf;
  NoiseFlightRecord noise;
};

/// Every params.sensor_cases altimeter through the passes and the noise flights.
/// @throws std::invalid_argument if the first case is not off.
std::vector<SensorComparison> run_sensor_comparison(const DetectionQualityParams& params);

/// "true altitude", or the altimeter's settings in a few words.
std::string sensor_label(const BarometerParams& barometer);

/// {"sensor": BarometerParams' keys, "centroid", "ekf", "noise": {detections, flight_s}}.
nlohmann::json to_json(const SensorComparison& comparison);

/// results/detection_quality.md's section on the altimeter: per case, detections,
/// swath, false detections per hour (in the passes and in the noise flights) and
/// first-pass centre error; and the detection rate by offset.
std::string sensor_comparison_markdown(const DetectionQualityParams& params,
                                       std::span<const SensorComparison> comparisons);

/// results/detection_quality.md: how it was made, the detection rate by offset
/// and the errors (median / p90), for both estimators.
std::string detection_quality_markdown(const DetectionQualityParams& params,
                                       const DetectionStatistics& centroid,
                                       const DetectionStatistics& ekf);

}  // namespace soarsim::sim::experiments
