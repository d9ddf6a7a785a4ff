#pragma once
/// @file
/// A real flight's analysis as an HDF5 file in the run layout (README, "Flight
/// file"): /meta (with the geodetic origin), /uavs/0 (the flight's track; mode
/// climb while circling in a climb), /events/thermal_detected (the detections of
/// the chosen signal, centroid estimates, truth_id -1: there is no truth),
/// /detections (both estimators), /climbs. scripts/results.py reads it like a run.

#include <string>
#include <tuple>

#include "soarsim/flightlog/analysis.hpp"
#include "soarsim/sim/record.hpp"

namespace soarsim::sim {

struct FlightMeta {
  std::string soarsim_version;
  std::string soarsim_build;
  std::string source_file;
  std::int64_t flight = 0;
  flightlog::AltitudeSource altitude_source = flightlog::AltitudeSource::pressure;
  flightlog::AltitudeSignal signal = flightlog::AltitudeSignal::total_energy;
  std::string frame;
  static constexpr RecordInfo info{"meta", "what made the flight file"};
  static constexpr auto fields() {
    using R = FlightMeta;
    return std::tuple{field("soarsim_version", &R::soarsim_version, "", ""),
                      field("soarsim_build", &R::soarsim_build, "", "the git commit built").as_provenance(),
                      field("source_file", &R::source_file, "", "the IGC file read").as_provenance(),
                      field("flight", &R::flight, "", "which flight of the file (1-based)"),
                      field("altitude_source", &R::altitude_source, "", "pressure or GNSS altitude"),
                      field("signal", &R::signal, "", "what /events/thermal_detected ran on"),
                      field("frame", &R::frame, "", "axes and angle conventions")};
  }
};

struct ClimbRecord {
  double start_s = 0.0, end_s = 0.0, x_m = 0.0, y_m = 0.0, gain_m = 0.0, climb_mps = 0.0;
  std::int64_t circles = 0;
  double circling_radius_m = 0.0, drift_x_mps = 0.0, drift_y_mps = 0.0;
  static constexpr RecordInfo info{"climbs", "a circling climb of the flight"};
  static constexpr auto fields() {
    using R = ClimbRecord;
    return std::tuple{field("start_s", &R::start_s, "s", "after the file's first fix"),
                      field("end_s", &R::end_s, "s", ""),
                      field("x_m", &R::x_m, "m", "mean position while circling"),
                      field("y_m", &R::y_m, "m", ""),
                      field("gain_m", &R::gain_m, "m", ""),
                      field("climb_mps", &R::climb_mps, "m/s", "gain over duration"),
                      field("circles", &R::circles, "", "full circles"),
                      field("circling_radius_m", &R::circling_radius_m, "m", ""),
                      field("drift_x_mps", &R::drift_x_mps, "m/s", "the circles' centres' drift"),
                      field("drift_y_mps", &R::drift_y_mps, "m/s", "")};
  }
};

struct FlightDetectionRecord {
  double t_s = 0.0, x_m = 0.0, y_m = 0.0, z_m = 0.0;
  double centroid_x_m = 0.0, centroid_y_m = 0.0, centroid_w_mps = 0.0, centroid_radius_m = 0.0;
  double ekf_x_m = 0.0, ekf_y_m = 0.0, ekf_w_mps = 0.0, ekf_radius_m = 0.0;
  static constexpr RecordInfo info{"detections", "a detection with both estimators' estimates"};
  static constexpr auto fields() {
    using R = FlightDetectionRecord;
    return std::tuple{field("t_s", &R::t_s, "s", ""), field("x_m", &R::x_m, "m", "the glider"),
                      field("y_m", &R::y_m, "m", ""), field("z_m", &R::z_m, "m", "its altitude"),
                      field("centroid_x_m", &R::centroid_x_m, "m", "centre by the centroid"),
                      field("centroid_y_m", &R::centroid_y_m, "m", ""),
                      field("centroid_w_mps", &R::centroid_w_mps, "m/s", ""),
                      field("centroid_radius_m", &R::centroid_radius_m, "m", ""),
                      field("ekf_x_m", &R::ekf_x_m, "m", "centre by the EKF"), field("ekf_y_m", &R::ekf_y_m, "m", ""),
                      field("ekf_w_mps", &R::ekf_w_mps, "m/s", ""),
                      field("ekf_radius_m", &R::ekf_radius_m, "m", "")};
  }
};

/// Writes the flight file atomically. @throws std::runtime_error on an I/O or HDF5 failure.
void write_flight_file(const std::string& path, const std::string& source_file,
                       const flightlog::FlightAnalysis& analysis, flightlog::AltitudeSignal signal);

}  // namespace soarsim::sim
