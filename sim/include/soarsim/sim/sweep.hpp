#pragma once
/// @file
/// Seeded Monte Carlo sweeps (soarsim sweep): a list of runs, each a UAV count
/// and a seed derived from (scenario seed, run number), so results are the same
/// whatever the number of jobs or MPI ranks. Run r has the same seed for every
/// UAV count (common random numbers: the counts are compared on the same draws),
/// and a longer sweep extends a shorter one. Each run writes its own HDF5 file,
/// named by UAV count and run number; a run whose file is complete is not run
/// again (files are written atomically, and one that cannot be read is run again).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "soarsim/sim/scenario.hpp"
#include "soarsim/sim/summary.hpp"

namespace soarsim::sim {

struct SweepRun {
  int index = 0;          ///< position in the sweep (how runs are shared among ranks)
  int point = 0;          ///< grid point (0 without a grid)
  int uavs = 1;
  int run = 0;            ///< run number within its UAV count
  std::uint64_t seed = 0;
  std::string file;       ///< its HDF5 file in the sweep folder
};

/// The grid's points: the Cartesian product of the axes' values, in order, the
/// last axis fastest; one empty point without axes.
std::vector<std::vector<ScenarioSetting>> grid_points(const std::vector<SweepAxis>& axes);

/// Every grid point of parsed (its text, with its own settings and then the
/// point's applied over it), each resolved once for every UAV count (the
/// scenario's own if counts is empty) and dropped: a key or value the file would
/// refuse is bad input before any run, not in the middle of a sweep.
/// @throws ScenarioError
std::vector<Scenario> parse_sweep_points(const Scenario& parsed, const std::vector<SweepAxis>& axes,
                                         const std::vector<int>& counts);

/// The runs: for each grid point, for each UAV count (the scenario's own if counts
/// is empty; a count given twice counts once), runs runs, in that order; run r's seed is stream_key(scenario seed,
/// "sweep.run", r) at every point and count (paired comparisons).
std::vector<SweepRun> plan_sweep(const Scenario& parsed, const std::vector<int>& counts, int runs,
                                 const std::string& folder, std::size_t grid_size = 1);

/// Removes what killed runs left in folder: write_atomically's temporary files
/// (NAME.tmp-PID-N). Run before any run of a sweep starts, on one process only:
/// a live writer's temporaries would go too. Returns the paths removed.
std::vector<std::string> remove_stale_temporaries(const std::string& folder);

/// Runs one (resolving the parsed scenario with the run's UAV count and seed) and
/// writes its file; returns its summary.
RunSummary run_sweep_run(const Scenario& parsed, const SweepRun& run);

struct SweepRecord {
  SweepRun run;
  RunSummary summary;
};

/// Runs the runs whose index is i with i % stride == offset (an MPI rank's share),
/// on jobs threads, skipping those with a complete file; progress(done, total,
/// last) after each. points[run.point] is the run's parsed scenario (its grid
/// point's settings applied).
std::vector<SweepRecord> execute_sweep(
    const std::vector<Scenario>& points, const std::vector<SweepRun>& runs, int jobs, int offset, int stride,
    const std::function<void(int done, int total, const SweepRecord& last)>& progress);

/// The summary's scalar keys as CSV columns ("a,b,..."), and one summary's
/// values in that order (enums by name, doubles to 10 significant digits).
std::string summary_csv_keys();
std::string summary_csv_values(const RunSummary& summary);

/// summary.csv's text: a header (run, one column per swept key, every summary key
/// in the field list's order, file), then one row per record; enums by name.
std::string summary_csv(const std::vector<SweepRecord>& records, const std::vector<SweepAxis>& axes = {},
                        const std::vector<std::vector<ScenarioSetting>>& points = {{}});

/// Reads every run's file and writes folder/summary.csv and folder/summary.h5
/// (atomically), with one column per swept key. @throws std::runtime_error if a
/// run's file is missing or partial.
std::vector<SweepRecord> write_sweep_summary(const std::vector<SweepRun>& runs, const std::string& folder,
                                             const std::vector<SweepAxis>& axes = {});

}  // namespace soarsim::sim
