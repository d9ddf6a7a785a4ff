#pragma once
/// @file
/// Writing outputs: one HDF5 file per run (layout in README.md, "Run file"),
/// always atomically: a temporary file next to the target, renamed onto it only
/// once complete, so a failed run never leaves a partial file behind.

#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include "soarsim/sim/engine.hpp"
#include "soarsim/sim/scenario.hpp"

namespace soarsim::sim {

/// The soarsim version string written into every file.
const char* version();

/// This build's identity: its git commit, with a hash of uncommitted changes
/// ("<commit>-dirty-<hash>"), or "unknown" outside a git checkout. Written into
/// every run file (/meta soarsim_build).
const char* build_id();

/// Debian's serial HDF5 library is not thread-safe: every use of it holds this.
std::mutex& hdf5_mutex();

/// The /summary of a complete run file, or none if the file is missing, partial
/// or not a run file (a sweep does not trust it then).
std::optional<RunSummary> read_run_summary(const std::string& path);

/// What a run file must have been made from for a sweep to reuse it.
struct RunIdentity {
  std::uint64_t seed = 0;
  int uavs = 0;
  std::string scenario_yaml;  ///< the scenario file's text
  std::string settings;       ///< settings_text of the keys set over it
};

/// True if the file at path is a run file written by this soarsim version and
/// build from exactly this identity (seed, UAV count, scenario text, settings); false
/// otherwise, including when it is missing or unreadable.
bool run_file_matches(const std::string& path, const RunIdentity& identity);

/// Calls write(temporary_path), then renames the temporary file onto path.
/// Creates path's parent folders. Never replaces what is not a regular file (a
/// device node, a FIFO, a folder). If anything fails, the temporary file is
/// removed, path is untouched, and a std::runtime_error names path and the reason.
void write_atomically(const std::string& path,
                      const std::function<void(const std::string& temporary_path)>& write);

/// Writes contents (text or bytes) to a new file at path, or throws
/// std::runtime_error saying why it cannot (the system's reason: no space left,
/// file too large, permission denied, ...).
void write_whole_file(const std::string& path, std::string_view contents);

/// write_whole_file through write_atomically.
void write_text_atomically(const std::string& path, const std::string& text);

/// Writes a run's HDF5 file at path, atomically.
/// @throws std::runtime_error on an I/O or HDF5 failure.
void write_run_file(const std::string& path, const Scenario& scenario, const RunResult& result);

/// Writes the wind map of `field` at t_s and altitude z_m (README, "Field file"):
/// /wind_map/w (ny x nx), /wind_map/x_m, /wind_map/y_m, and /thermals/truth, one
/// row per thermal alive at t_s. @pre field.time_s() <= t_s
/// The most cells a wind map may have (80 MB of values: 1 m cells over 3 km), for
/// `soarsim field` and soarsim.field_map.
inline constexpr double kMaxWindMapCells = 1e7;
/// How many cells the scenario's wind map has (at its environment.cell_size_m).
double wind_map_cells(const EnvironmentParams& environment);

void write_field_file(const std::string& path, const Scenario& scenario,
                      const thermals::truth::ThermalField& field, double t_s, double z_m);

}  // namespace soarsim::sim
