#include "soarsim/sim/experiments/detection_quality.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <type_traits>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "soarsim/common/angles.hpp"
#include "soarsim/common/random.hpp"
#include "soarsim/common/statistics.hpp"
#include "soarsim/sim/engine.hpp"
#include "soarsim/sim/run_output.hpp"
#include "written_decimal.hpp"

namespace soarsim::sim::experiments {
namespace {

/// Pass seeds are kept below this prime, as they were when passes were YAML text.
constexpr std::uint64_t kRunSeedModulus = 1000000007;

// Each pass's coordinates are rounded to 10 significant digits (as_written), as
// the first version of this experiment wrote them into a scenario's YAML text.
// Kept so that the same seed still gives the same file: the statistics are
// sensitive to the inputs at that level (with full precision a few passes'
// second passes differ, which moves the ekf medians by up to 1 m).

/// The scenario's single thermal, as its list gives it: id 0, Table I otherwise.
constexpr double kThermalTruthId = 0.0;

double max_offset_m(const DetectionQualityParams& params) {
  return params.max_offset_radii * thermals::truth::Thermal{}.radius_m;
}

Vec2 crossing_point(const DetectionQualityParams& params) {
  return Vec2(params.area_side_m / 2.0, params.area_side_m / 2.0);
}

/// The first record about the experiment's thermal (for detections: the pass
/// that created a belief), or none.
template <class Event>
const Event* first_of_thermal(const std::vector<Event>& events) {
  for (const Event& e : events) {
    if (e.truth_id != ThermalId{static_cast<std::int64_t>(kThermalTruthId)}) continue;
    if constexpr (std::is_same_v<Event, ThermalDetectedEvent>) {
      if (e.kind != planner::ThermalUpdate::Kind::first_detection) continue;
    }
    return &e;
  }
  return nullptr;
}

ErrorSummary summarize_errors(const std::vector<double>& errors) {
  if (errors.empty()) return {};
  return {quantile(errors, 0.5), quantile(errors, 0.9)};
}

std::vector<OffsetBin> bin_by_offset(std::span<const DetectionRecord> records,
                                     const DetectionQualityParams& params) {
  std::vector<OffsetBin> bins;
  const double top = max_offset_m(params);
  for (int b = 0; b < params.offset_bins; ++b) {
    OffsetBin bin{b * top / params.offset_bins, (b + 1) * top / params.offset_bins, 0, 0.0};
    int hits = 0;
    for (const DetectionRecord& r : records) {
      if (r.offset_m < bin.offset_min_m || r.offset_m >= bin.offset_max_m) continue;
      ++bin.passes;
      hits += r.detected;
    }
    bin.detection_rate = bin.passes > 0 ? double(hits) / bin.passes : 0.0;
    bins.push_back(bin);
  }
  return bins;
}

nlohmann::json to_json(const ErrorSummary& e) {
  const auto value = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
  return {{"median", value(e.median)}, {"p90", value(e.p90)}};
}

std::string format_error(const ErrorSummary& e) {
  if (!e.median || !e.p90) return "-";
  char text[64];
  std::snprintf(text, sizeof text, "%.2f / %.2f", *e.median, *e.p90);
  return text;
}

/// The command line that makes the same file.
std::string command_line(const DetectionQualityParams& p) {
  std::ostringstream c;
  c << "build/soarsim bench-detect --passes " << p.passes << " --seed " << p.seed;
  if (p.cross_track_sigma_m) c << " --cross-track-sigma " << *p.cross_track_sigma_m;
  if (p.drift_sigma_mps) c << " --drift-sigma " << *p.drift_sigma_mps;
  return c.str();
}

std::string markdown_introduction(const DetectionQualityParams& p) {
  const Scenario design = detection_design_scenario(p, thermals::EstimatorKind::centroid);
  const thermals::truth::Thermal thermal;
  char text[1024];
  std::snprintf(text, sizeof text,
                "Each trial is the whole engine: one UAV crosses a Table I thermal (R = %g m, %g m/s, "
                "drifting %g m/s in a random direction, noise %g m/s per %g m cell) at a random "
                "heading and offset up to %g R; the Mission Planner's thermal points then give the "
                "perpendicular second pass. Default H_threshold (%g m). Offsets are from the "
                "thermal's centre at the crossing.\n\n",
                thermal.radius_m, thermal.peak_mps, p.drift_speed_mps,
                design.thermals.field.noise_std_mps, design.thermals.field.area.cell_size_m,
                p.max_offset_radii, design.detection.detector.h_threshold_m);
  return "# Thermal detection quality\n\nMade by `" + command_line(p) + "` (soarsim " + version() +
         "). " + text;
}

std::string markdown_rates(const DetectionStatistics& c, const DetectionStatistics& e) {
  std::string m =
      "## Detection rate on the first pass\n\n| offset (m) | passes | centroid | ekf |\n|---|---|---|---|\n";
  char line[256];
  for (std::size_t b = 0; b < c.detection_rate_by_offset.size(); ++b) {
    const OffsetBin& x = c.detection_rate_by_offset[b];
    std::snprintf(line, sizeof line, "| %.0f-%.0f | %d | %.2f | %.2f |\n", x.offset_min_m,
                  x.offset_max_m, x.passes, x.detection_rate,
                  e.detection_rate_by_offset.at(b).detection_rate);
    m += line;
  }
  return m;
}

std::string markdown_errors(const DetectionStatistics& c, const DetectionStatistics& e) {
  std::string m = "\n## Errors (median / p90)\n\n| quantity | centroid | ekf |\n|---|---|---|\n";
  const auto row = [&](const char* label, const char* unit, ErrorSummary DetectionStatistics::*field) {
    m += std::string("| ") + label + " (" + unit + ") | " + format_error(c.*field) + " | " +
         format_error(e.*field) + " |\n";
  };
  row("first-pass centre error", "m", &DetectionStatistics::first_pass_centre_error_m);
  row("first-pass strength error", "m/s", &DetectionStatistics::first_pass_strength_error_mps);
  row("first-pass radius error", "m", &DetectionStatistics::first_pass_radius_error_m);
  row("centre error at identification", "m", &DetectionStatistics::identified_centre_error_m);
  row("drift error at identification (two passes)", "m/s",
      &DetectionStatistics::identified_drift_error_mps);
  return m;
}

/// The sensors section of an altimeter ("" when it is off: the scenario default).
std::string sensors_yaml(const BarometerParams& b) {
  if (!b.enabled) return "";
  std::ostringstream y;
  y.precision(17);
  y << "sensors: {barometer: {enabled: true, noise_sigma_m: " << b.noise_sigma_m << ", quantum_m: "
    << b.quantum_m << ", lag_s: " << b.lag_s << ", sample_period_s: " << b.sample_period_s << "}}\n";
  return y.str();
}

}  // namespace

std::vector<BarometerParams> default_sensor_cases() {
  BarometerParams recorder;  // the defaults: a flight recorder at 1 s
  recorder.enabled = true;
  BarometerParams every_4_s = recorder;
  every_4_s.sample_period_s = 4.0;
  BarometerParams rounding_only = recorder;  // which part of the recorder costs the detections
  rounding_only.noise_sigma_m = 0.0;
  rounding_only.lag_s = 0.0;
  return {BarometerParams{}, recorder, every_4_s, rounding_only};
}

Scenario detection_design_scenario(const DetectionQualityParams& params,
                                   thermals::EstimatorKind estimator,
                                   const BarometerParams& barometer) {
  // Only what this experiment changes; the thermals are set per pass, in code.
  std::ostringstream y;
  y.precision(17);
  y << "simulation: {duration_limit_s: " << params.duration_s << "}\n"
    << "environment: {width_m: " << params.area_side_m << ", height_m: " << params.area_side_m << "}\n"
    << "thermals: {count: 0, birth_probability: 0}\n"
    << "detection: {estimator: " << thermals::to_string(estimator);
  if (params.cross_track_sigma_m) y << ", cross_track_sigma_m: " << *params.cross_track_sigma_m;
  if (params.drift_sigma_mps) y << ", drift_sigma_mps: " << *params.drift_sigma_mps;
  y << "}\n" << sensors_yaml(barometer);
  return parse_scenario_text("bench-detect", y.str());
}

DetectionPass draw_detection_pass(const DetectionQualityParams& params, int index) {
  RandomStream rng(params.seed, "bench.detect", static_cast<std::uint64_t>(index));
  DetectionPass pass;
  pass.index = index;
  pass.heading_rad = rng.uniform(-kPi, kPi);
  pass.drift_heading_rad = rng.uniform(-kPi, kPi);
  pass.offset_m = rng.uniform(-max_offset_m(params), max_offset_m(params));
  pass.run_seed = rng.next_u64() % kRunSeedModulus;
  return pass;
}

Scenario detection_pass_scenario(const Scenario& design, const DetectionQualityParams& params,
                                 const DetectionPass& pass) {
  Scenario s = design;
  s.simulation.seed = pass.run_seed;
  const Vec2 u(std::cos(pass.heading_rad), std::sin(pass.heading_rad)), n(-u.y(), u.x());
  const Vec2 drift = params.drift_speed_mps *
                     Vec2(std::cos(pass.drift_heading_rad), std::sin(pass.drift_heading_rad));
  const Vec2 crossing = crossing_point(params);
  const double t_cross_s = params.approach_m / s.glider.airspeed_mps;
  // Where the thermal must be at t = 0 to sit offset_m from the track at t_cross_s.
  thermals::truth::Thermal thermal;
  thermal.id = ThermalId{0};
  thermal.centre_at_birth_m = as_written(crossing + pass.offset_m * n - drift * t_cross_s);
  thermal.drift_mps = as_written(drift);
  thermal.max_altitude_m = params.thermal_max_altitude_m;
  s.thermals.list = {thermal};
  const Vec2 start = as_written(crossing - params.approach_m * u);
  s.uavs.list = {GliderState{start.x(), start.y(), params.start_altitude_m, as_written(pass.heading_rad)}};
  s.uavs.count = 1;
  const Vec2 poi = crossing + params.beyond_m * u;
  s.pois.list = {as_written(Vec2(std::clamp(poi.x(), 0.0, s.environment.width_m),
                                 std::clamp(poi.y(), 0.0, s.environment.height_m)))};
  s.pois.count = 1;
  return resolve_scenario(std::move(s), {});
}

DetectionRecord fly_detection_pass(const Scenario& scenario, const DetectionPass& pass) {
  const RunResult result = Engine(scenario).run();
  DetectionRecord r;
  r.pass = pass.index;
  r.offset_m = std::abs(pass.offset_m);
  if (const ThermalDetectedEvent* d = first_of_thermal(result.log.events.of<ThermalDetectedEvent>())) {
    r.detected = true;
    r.centre_error_m = d->centre_error_m;
    r.strength_error_mps = std::abs(d->strength_error_mps);
    r.radius_error_m = std::abs(d->radius_error_m);
  }
  if (const ThermalIdentifiedEvent* id = first_of_thermal(result.log.events.of<ThermalIdentifiedEvent>())) {
    r.identified = true;
    r.identified_centre_error_m = id->centre_error_m;
    r.drift_error_mps = id->drift_error_mps;
  }
  for (const ThermalDetectedEvent& d : result.log.events.of<ThermalDetectedEvent>()) {
    r.false_detections += d.truth_id == ThermalId::none();
  }
  r.flight_s = result.summary.sim_time_s;
  return r;
}

DetectionQualityRecords run_detection_quality(const DetectionQualityParams& params,
                                              const BarometerParams& barometer) {
  const Scenario centroid = detection_design_scenario(params, thermals::EstimatorKind::centroid, barometer);
  const Scenario ekf = detection_design_scenario(params, thermals::EstimatorKind::ekf, barometer);
  DetectionQualityRecords records;
  for (int i = 0; i < params.passes; ++i) {
    const DetectionPass pass = draw_detection_pass(params, i);
    records.centroid.push_back(fly_detection_pass(detection_pass_scenario(centroid, params, pass), pass));
    records.ekf.push_back(fly_detection_pass(detection_pass_scenario(ekf, params, pass), pass));
  }
  return records;
}

Scenario noise_flight_scenario(const DetectionQualityParams& params, const BarometerParams& barometer,
                               int index) {
  RandomStream rng(params.seed, "bench.detect.noise", static_cast<std::uint64_t>(index));
  std::ostringstream y;
  y.precision(17);
  y << "simulation: {duration_limit_s: " << params.noise_flight_s << "}\n"
    << "environment: {width_m: 20000, height_m: 20000}\n"
    << "thermals: {count: 0, birth_probability: 0}\n"
    << "uavs: {count: 1, z_m: 5000}\n"
    << "pois: {count: 50}\n" << sensors_yaml(barometer);
  ScenarioOverrides seed;
  seed.seed = rng.next_u64() % kRunSeedModulus;
  return resolve_scenario(parse_scenario_text("bench-detect-noise", y.str()), seed);
}

NoiseFlightRecord fly_noise_flights(const DetectionQualityParams& params, const BarometerParams& barometer) {
  NoiseFlightRecord total;
  for (int i = 0; i < params.noise_flights; ++i) {
    const RunResult r = Engine(noise_flight_scenario(params, barometer, i)).run();
    total.detections += static_cast<int>(r.summary.detections);
    total.flight_s += r.summary.sim_time_s;
  }
  return total;
}

DetectionStatistics detection_statistics(std::span<const DetectionRecord> records,
                                         const DetectionQualityParams& params) {
  DetectionStatistics s;
  s.detection_rate_by_offset = bin_by_offset(records, params);
  s.passes = static_cast<int>(records.size());
  std::vector<double> centre, strength, radius, id_centre, drift;
  for (const DetectionRecord& r : records) {
    s.false_detections += r.false_detections;
    s.flight_s += r.flight_s;
    if (r.detected) {
      s.widest_detection_m = std::max(s.widest_detection_m.value_or(0.0), r.offset_m);
      ++s.detected;
      centre.push_back(r.centre_error_m);
      strength.push_back(r.strength_error_mps);
      radius.push_back(r.radius_error_m);
    }
    if (r.identified) {
      ++s.identified;
      id_centre.push_back(r.identified_centre_error_m);
      drift.push_back(r.drift_error_mps);
    }
  }
  s.swath_half_width_m = s.passes > 0 ? max_offset_m(params) * s.detected / s.passes : 0.0;
  s.first_pass_centre_error_m = summarize_errors(centre);
  s.first_pass_strength_error_mps = summarize_errors(strength);
  s.first_pass_radius_error_m = summarize_errors(radius);
  s.identified_centre_error_m = summarize_errors(id_centre);
  s.identified_drift_error_mps = summarize_errors(drift);
  return s;
}

nlohmann::json to_json(const DetectionStatistics& s) {
  nlohmann::json bins = nlohmann::json::array();
  for (const OffsetBin& b : s.detection_rate_by_offset) {
    bins.push_back({{"offset_min_m", b.offset_min_m}, {"offset_max_m", b.offset_max_m},
                    {"passes", b.passes}, {"detection_rate", b.detection_rate}});
  }
  return {{"detection_rate_by_offset", bins},
          {"passes", s.passes},
          {"detected", s.detected},
          {"identified", s.identified},
          {"first_pass_centre_error_m", to_json(s.first_pass_centre_error_m)},
          {"first_pass_strength_error_mps", to_json(s.first_pass_strength_error_mps)},
          {"first_pass_radius_error_m", to_json(s.first_pass_radius_error_m)},
          {"identified_centre_error_m", to_json(s.identified_centre_error_m)},
          {"identified_drift_error_mps", to_json(s.identified_drift_error_mps)},
          {"swath_half_width_m", s.swath_half_width_m},
          {"widest_detection_m", s.widest_detection_m ? nlohmann::json(*s.widest_detection_m) : nlohmann::json(nullptr)},
          {"false_detections", s.false_detections},
          {"flight_s", s.flight_s}};
}

std::string detection_quality_markdown(const DetectionQualityParams& params,
                                       const DetectionStatistics& centroid,
                                       const DetectionStatistics& ekf) {
  char counts[256];
  std::snprintf(counts, sizeof counts,
                "\nDetected %d and %d of %d passes; identified %d and %d (centroid, ekf).\n",
                centroid.detected, ekf.detected, centroid.passes, centroid.identified,
                ekf.identified);
  return markdown_introduction(params) + markdown_rates(centroid, ekf) +
         markdown_errors(centroid, ekf) + counts +
         "\nA straight pass fixes the centre along its track only; two perpendicular passes fix "
         "the drift along the second one when the first was close to the centre, and the drift "
         "along the first pass needs a later pass (thermals/centre_track.hpp). The drift error "
         "after two passes is therefore about the first pass's cross-track offset divided by the "
         "time between the passes.\n";
}

std::vector<SensorComparison> run_sensor_comparison(const DetectionQualityParams& params) {
  if (params.sensor_cases.empty() || params.sensor_cases.front().enabled) {
    throw std::invalid_argument("bench-detect: the first sensor case must be the true altitude (off)");
  }
  std::vector<SensorComparison> out;
  for (const BarometerParams& barometer : params.sensor_cases) {
    const DetectionQualityRecords records = run_detection_quality(params, barometer);
    out.push_back({barometer, detection_statistics(records.centroid, params),
                   detection_statistics(records.ekf, params), fly_noise_flights(params, barometer)});
  }
  return out;
}

std::string sensor_label(const BarometerParams& b) {
  if (!b.enabled) return "true altitude";
  char text[160];
  std::snprintf(text, sizeof text, "σ %g m, %g m steps, lag %g s, every %g s", b.noise_sigma_m,
                b.quantum_m, b.lag_s, b.sample_period_s);
  return text;
}

nlohmann::json to_json(const SensorComparison& c) {
  const BarometerParams& b = c.barometer;
  return {{"sensor", {{"enabled", b.enabled}, {"noise_sigma_m", b.noise_sigma_m}, {"quantum_m", b.quantum_m},
                      {"lag_s", b.lag_s}, {"sample_period_s", b.sample_period_s}}},
          {"centroid", to_json(c.centroid)},
          {"ekf", to_json(c.ekf)},
          {"noise", {{"detections", c.noise.detections}, {"flight_s", c.noise.flight_s}}}};
}

namespace {

double per_hour(int count, double flight_s) { return flight_s > 0.0 ? count * 3600.0 / flight_s : 0.0; }

std::string sensor_summary_rows(std::span<const SensorComparison> comparisons) {
  std::string m;
  char line[512];
  for (const SensorComparison& c : comparisons) {
    const DetectionStatistics& s = c.centroid;
    const std::string widest = s.widest_detection_m ? std::to_string(int(std::lround(*s.widest_detection_m))) : "-";
    std::snprintf(line, sizeof line, "| %s | %d / %d | %.1f | %s | %.2f (%d in %.1f h) | %.2f (%d in %.0f h) | %s | %s |\n",
                  sensor_label(c.barometer).c_str(), s.detected, c.ekf.detected, s.swath_half_width_m,
                  widest.c_str(), per_hour(s.false_detections, s.flight_s), s.false_detections,
                  s.flight_s / 3600.0, per_hour(c.noise.detections, c.noise.flight_s), c.noise.detections,
                  c.noise.flight_s / 3600.0, format_error(s.first_pass_centre_error_m).c_str(),
                  format_error(c.ekf.first_pass_centre_error_m).c_str());
    m += line;
  }
  return m;
}

std::string sensor_rate_table(std::span<const SensorComparison> comparisons) {
  std::string m = "\n| offset (m) |";
  std::string rule = "|---|";
  for (const SensorComparison& c : comparisons) {
    m += " " + sensor_label(c.barometer) + " |";
    rule += "---|";
  }
  m += "\n" + rule + "\n";
  char cell[64];
  for (std::size_t b = 0; b < comparisons.front().centroid.detection_rate_by_offset.size(); ++b) {
    const OffsetBin& x = comparisons.front().centroid.detection_rate_by_offset[b];
    std::snprintf(cell, sizeof cell, "| %.0f-%.0f |", x.offset_min_m, x.offset_max_m);
    m += cell;
    for (const SensorComparison& c : comparisons) {
      std::snprintf(cell, sizeof cell, " %.2f |", c.centroid.detection_rate_by_offset.at(b).detection_rate);
      m += cell;
    }
    m += "\n";
  }
  return m;
}

}  // namespace

std::string sensor_comparison_markdown(const DetectionQualityParams& params,
                                       std::span<const SensorComparison> comparisons) {
  if (comparisons.empty()) return "";
  char intro[1024];
  std::snprintf(intro, sizeof intro,
                "\n## With a barometric altimeter (sensors.barometer)\n\n"
                "The same passes, with Algorithm 1 reading an altimeter instead of the true altitude "
                "(sim/altimeter.hpp: first-order lag, white noise, rounding, one sample per period). "
                "*Swath*: half the effective sweep width, the integral of the detection probability "
                "over the offset (%g m times the fraction detected); *widest*: the largest offset that "
                "detected. A *false detection* is a detection whose estimate lies within 1.5 R + 20 m "
                "of no true thermal, per hour of flight: in the passes, and in %d flights of %g h each "
                "in the same noise with no thermal at all (every detection false). Detected, swath, "
                "widest and the passes' false detections are the centroid runs'.\n\n",
                max_offset_m(params), params.noise_flights, params.noise_flight_s / 3600.0);
  return std::string(intro) +
         "| altimeter | detected (centroid / ekf) | swath (m) | widest (m) | false per hour, passes | "
         "false per hour, noise only | first-pass centre error, centroid (m) | ekf (m) |\n"
         "|---|---|---|---|---|---|---|---|\n" +
         sensor_summary_rows(comparisons) + "\nDetection rate on the first pass (centroid), by offset:\n" +
         sensor_rate_table(comparisons) +
         "\nAlgorithm 1 as the paper writes it ends a climb at the first sample that is not higher "
         "than the one before, and a sample equal to the highest moves the origin up to it: it "
         "needs an altitude that rises at every sample through the lift. Rounding to 1 m repeats "
         "values where the net climb is near 1 m per sample, noise adds dips, and a climb broken "
         "into pieces of at most H_threshold is missed; the lag moves the climb about lag_s "
         "along the track, and 4 s samples leave one or two in the lift, so the centroid has "
         "little to weigh. None of them makes a climb out of noise at this H_threshold.\n";
}

}  // namespace soarsim::sim::experiments
