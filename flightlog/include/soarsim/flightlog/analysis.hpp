#pragma once
/// @file
/// Algorithm 1 and the estimators on a real flight, scored against the flight's
/// own circling climbs (climbs.hpp).
///
/// The detector runs along the logged altitude at the log's cadence, or at a
/// resampled step (linear between fixes), on one of two signals:
///  - plain: the altitude, as the paper's UAVs use it;
///  - total energy: altitude + v^2 / 2g, v the true airspeed where the logger
///    records TAS, else the ground speed. A pilot's pull-up trades speed for
///    height and leaves it unchanged, so it is not taken for lift.
/// A gap in the log longer than max_gap_s restarts the detector. Each detection
/// is estimated by the centroid estimator and by the EKF (started from the
/// centroid's estimate), with the glider's sink rate, a parameter here (the
/// simulated UAVs know theirs; a real glider's depends on its polar and speed).
///
/// Scores: a scored climb (at least min_climb_s long at min_climb_mps or more)
/// counts as detected when a detection falls between before_s before its start
/// and after_s after its start, the glider then within radius_m of the climb's
/// first circle (the circles drift with the wind: the mean centre may be far). A detection with
/// no climb (of any size) starting within unconfirmed_s of it is unconfirmed: a
/// pilot may fly through lift without circling, so these are not all false.

#include <optional>
#include <tuple>
#include <vector>

#include "soarsim/common/enum_names.hpp"
#include "soarsim/common/geometry.hpp"
#include "soarsim/common/param.hpp"
#include "soarsim/flightlog/climbs.hpp"
#include "soarsim/flightlog/flight.hpp"
#include "soarsim/thermals/detector.hpp"
#include "soarsim/thermals/ekf.hpp"
#include "soarsim/thermals/pass_estimate.hpp"

namespace soarsim::flightlog {

enum class AltitudeSignal : std::uint8_t { plain, total_energy };
inline constexpr std::array<std::string_view, 2> kAltitudeSignalNames = {"plain", "total_energy"};
constexpr std::span<const std::string_view> enum_names(AltitudeSignal) { return kAltitudeSignalNames; }

struct ScoreParams {
  double before_s = 60.0;
  double after_s = 30.0;
  double radius_m = 300.0;
  double unconfirmed_s = 120.0;
  double min_climb_s = 60.0;
  double min_climb_mps = 0.5;
};

/// Algorithm 1 for a circling glider: a climb is detected once it has lasted most of
/// a sailplane's circle (20 to 30 s), not only when it ends (detector.hpp).
inline thermals::DetectorParams flight_detector() {
  thermals::DetectorParams d;
  d.sustained_climb_s = 20.0;
  return d;
}

struct AnalysisParams {
  thermals::DetectorParams detector = flight_detector();
  thermals::CentroidParams centroid;
  thermals::EkfParams ekf;
  CirclingParams circling;
  ScoreParams scores;
  double sink_rate_mps = 0.7;         ///< a sailplane's at thermalling speed
  double max_gap_s = 10.0;            ///< a longer gap restarts the detector
  std::optional<double> resample_step_s;  ///< none: at the log's cadence
};

struct Detection {
  double t_s = 0.0;
  Vec3 position_m = Vec3::Zero();     ///< the glider's, at detection (z: its altitude)
  thermals::PassEstimate centroid;
  thermals::PassEstimate ekf;
};

struct Scores {
  int climbs = 0;            ///< scored climbs
  int climbs_detected = 0;
  double recall = 0.0;       ///< climbs_detected / climbs (0 without climbs)
  int detections = 0;
  int unconfirmed = 0;
  double unconfirmed_per_hour = 0.0;
};

/// The signal Algorithm 1 reads, sample by sample (resampled if asked). The total
/// energy without TAS needs the wind: found from the flight's climbs if not given.
std::vector<thermals::AltitudeSample> detector_input(const Flight& flight, AltitudeSignal signal,
                                                     const AnalysisParams& params,
                                                     std::optional<Vec2> wind_mps = std::nullopt);

/// Algorithm 1 along the flight, each detection estimated both ways.
std::vector<Detection> detect_thermals(const Flight& flight, AltitudeSignal signal, const AnalysisParams& params,
                                       std::optional<Vec2> wind_mps = std::nullopt);

/// Scores detections against climbs over a flight of duration_s.
Scores score(const std::vector<Climb>& climbs, const std::vector<Detection>& detections, double duration_s,
             const ScoreParams& params);

/// Whether a climb is one the scores count (long and strong enough).
bool scored(const Climb& climb, const ScoreParams& params);

/// The spread of the centre estimates of the passes attributed to one climb
/// (within its time and radius_m): the RMS distance from their mean, the median
/// over climbs with two passes or more; none without such a climb.
std::optional<double> centre_scatter_m(const std::vector<Climb>& climbs, const std::vector<Detection>& detections,
                                       bool ekf, const ScoreParams& params);

struct FlightAnalysis {
  Flight flight;
  std::vector<Climb> climbs;
  std::optional<Vec2> wind_mps;
  std::vector<Detection> plain, total_energy;
  Scores plain_scores, total_energy_scores;
  const std::vector<Detection>& detections(AltitudeSignal s) const {
    return s == AltitudeSignal::plain ? plain : total_energy;
  }
  const Scores& scores(AltitudeSignal s) const {
    return s == AltitudeSignal::plain ? plain_scores : total_energy_scores;
  }
};

/// Climbs, wind, both signals' detections and scores.
FlightAnalysis analyse_flight(Flight flight, const AnalysisParams& params = {});

}  // namespace soarsim::flightlog
