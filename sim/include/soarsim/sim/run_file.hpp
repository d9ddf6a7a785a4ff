#pragma once
/// @file
/// A run file read back: the typed records `write_run_file` wrote, by the same
/// field lists (record.hpp), for readers that are not HDF5-aware (the Python
/// module's `read_run`, tools). What a finished run holds in memory converts to
/// the same shape (`run_file_of`), so a run and its file read alike.

#include <optional>
#include <string>
#include <vector>

#include "soarsim/sim/engine.hpp"
#include "soarsim/sim/flight_file.hpp"
#include "soarsim/sim/run_log.hpp"
#include "soarsim/sim/run_meta.hpp"
#include "soarsim/sim/scenario.hpp"
#include "soarsim/sim/summary.hpp"

namespace soarsim::sim {

struct RunFile {
  RunMeta meta;
  std::optional<OriginMeta> origin;  ///< with environment.origin
  std::string settings;              ///< key=value;... applied over the scenario text ("" if none)
  RunSummary summary;                ///< with per_uav
  RunLog log;                        ///< tracks (by UAV id), events, true thermal centres
  std::vector<PoiRecord> pois;       ///< every PoI at the end
  std::vector<ThermalRecord> thermals;  ///< every thermal that lived, at its birth
};

/// Reads a run file. @throws std::runtime_error naming the file and what in it
/// is missing or unreadable (a field file, a partial or a foreign file)
RunFile read_run_file(const std::string& path);

/// A real flight's file (write_flight_file) read back.
struct FlightFile {
  FlightMeta meta;
  std::vector<TrackSample> track;                   ///< /uavs/0
  std::vector<ThermalDetectedEvent> detections;     ///< /events/thermal_detected
  std::vector<ClimbRecord> climbs;                  ///< /climbs
};

/// Is the HDF5 file at path a flight file (its /meta names its IGC source)?
/// False for a run file, or a file that cannot be read.
bool is_flight_file(const std::string& path);
/// Reads a flight file. @throws std::runtime_error as read_run_file
FlightFile read_flight_file(const std::string& path);

/// What write_run_file would write of this run, without writing it.
RunFile run_file_of(const Scenario& scenario, const RunResult& result);

/// The /meta attributes a run of scenario gets.
RunMeta run_meta_of(const Scenario& scenario);
/// The PoIs of points (thermal points left out), as /pois holds them.
std::vector<PoiRecord> poi_records(const std::vector<planner::MissionPoint>& points);
/// Thermals at their birth, as /thermals/all holds them.
std::vector<ThermalRecord> birth_records(const std::vector<thermals::truth::Thermal>& thermals);

/// The thermals of field alive at t_s, where they are and how strong then (a
/// field file's /thermals/truth).
std::vector<ThermalRecord> alive_records(const thermals::truth::ThermalField& field, double t_s);

}  // namespace soarsim::sim
