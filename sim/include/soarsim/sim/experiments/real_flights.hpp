#pragma once
/// @file
/// Real flights through the paper's detection (soarsim igc; results/real_flights.md):
/// one flight's analysis as JSON, a table over many files' flights, and a
/// scenario of the day a flight was flown (its climbs as thermals).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "soarsim/flightlog/analysis.hpp"
#include "soarsim/flightlog/igc.hpp"

namespace soarsim::sim::experiments {

/// One flight's analysis as the `soarsim igc --json` object: flight, detections
/// (of `signal`), climbs, wind, scores (of `signal`) and scores_by_signal.
nlohmann::json flight_json(const flightlog::IgcFile& file, const flightlog::FlightAnalysis& a,
                           flightlog::AltitudeSignal signal);

/// One row of results/real_flights.md.
struct RealFlightRow {
  std::string file;
  int flight = 0;  ///< 1-based
  int flights_in_file = 0;
  double duration_s = 0.0;
  std::size_t fixes = 0;
  double cadence_s = 0.0;  ///< median time between fixes
  flightlog::AltitudeSource altitude_source = flightlog::AltitudeSource::pressure;
  bool airspeed_logged = false;
  int climbs = 0;         ///< all circling climbs
  int scored_climbs = 0;  ///< at least 60 s at 0.5 m/s or more
  flightlog::Scores plain, total_energy;
  /// Total energy through Algorithm 1 as the paper writes it: a climb detected only at its end.
  flightlog::Scores total_energy_at_end;
  std::optional<double> scatter_centroid_m, scatter_ekf_m;
  std::optional<Vec2> wind_mps;
};

/// Every flight of one file.
std::vector<RealFlightRow> real_flight_rows(const std::string& path, const flightlog::AnalysisParams& params = {});

/// The table of results/real_flights.md (markdown), with the command line that made it.
/// params: those the rows were made with.
std::string real_flights_markdown(const std::vector<RealFlightRow>& rows, const std::string& command,
                                  const flightlog::AnalysisParams& params = {});

/// A scenario (YAML text) of the day of a flight: its climbs as thermals (centre,
/// strength = climb rate + sink, radius_m each, alive from a minute before the
/// climb began), one UAV starting where the flight started, heading along its
/// first track, at the launch altitude above the ground the field is modelled on;
/// the area is the flight's bounding box grown by margin_m, the origin the frame's
/// geodetic point shifted to the box's corner.
struct DayScenarioParams {
  double thermal_radius_m = 150.0;
  double margin_m = 1000.0;
  int uavs = 3;
};
std::string day_scenario_yaml(const flightlog::IgcFile& file, const flightlog::FlightAnalysis& a,
                              const DayScenarioParams& params, const std::string& command);

}  // namespace soarsim::sim::experiments
