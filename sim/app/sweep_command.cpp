// soarsim sweep SCENARIO.yaml [--set KEY=V1,V2,...]... [--runs N] [--uavs LIST] [--jobs J] --out DIR
//
// Under mpirun (OpenMPI) the runs are shared across the ranks (run i on rank
// i % size), each rank on its own threads; rank 0 writes the summary once all
// are done. Results are the same with any number of jobs or ranks.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include "cli_checks.hpp"
#include "mpi_session.hpp"
#include "commands.hpp"
#include "soarsim/planner/ompl_seed.hpp"
#include "soarsim/sim/sweep.hpp"

namespace soarsim::app {
namespace {

struct SweepOptions {
  std::string scenario;
  std::optional<int> runs;
  std::vector<int> uavs;
  std::vector<std::string> set;  ///< KEY=V1,V2,...
  int jobs = 0;
  std::string out;
};

/// KEY=V1,V2,... as an axis: values split at commas outside brackets, so that a
/// list value ([80, 100]) is one value.
std::optional<sim::SweepAxis> axis_of(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) return std::nullopt;
  sim::SweepAxis axis{text.substr(0, eq), {}};
  int depth = 0;
  std::string value;
  for (const char c : text.substr(eq + 1)) {
    depth += (c == '[' || c == '{') - (c == ']' || c == '}');
    if (c == ',' && depth == 0) {
      axis.values.push_back(value);
      value.clear();
    } else {
      value += c;
    }
  }
  axis.values.push_back(value);
  for (std::string& v : axis.values) {
    v.erase(0, v.find_first_not_of(' '));
    v.erase(v.find_last_not_of(' ') + 1);
    if (v.empty()) return std::nullopt;
  }
  return axis;
}

/// The grid: --set replaces the file's sweep.set (as --uavs its counts). False
/// (the error printed) on a malformed or repeated --set.
bool grid_of(const std::vector<std::string>& set, std::vector<sim::SweepAxis>& axes) {
  if (!set.empty()) axes.clear();
  for (const std::string& text : set) {
    const std::optional<sim::SweepAxis> axis = axis_of(text);
    if (!axis) {
      print_error("--set " + text + ": expected KEY=VALUE[,VALUE...], such as thermals.radius_m=80,150");
      return false;
    }
    for (const sim::SweepAxis& a : axes) {
      if (a.key == axis->key) {
        print_error("--set " + text + ": " + a.key + " is set twice");
        return false;
      }
    }
    axes.push_back(*axis);
  }
  return true;
}

int sweep(const SweepOptions& o) {
  const sim::Scenario parsed = sim::parse_scenario_file(o.scenario);
  if (!output_folder_usable(o.out)) return kExitBadInput;
  const std::vector<int> counts = o.uavs.empty() ? parsed.sweep.uav_counts : o.uavs;
  const int runs = o.runs.value_or(parsed.sweep.runs);
  std::vector<sim::SweepAxis> axes = parsed.sweep.grid;
  if (!grid_of(o.set, axes)) return kExitBadInput;
  const std::vector<sim::Scenario> points = sim::parse_sweep_points(parsed, axes, counts);
  const std::vector<sim::SweepRun> plan = sim::plan_sweep(parsed, counts, runs, o.out, points.size());
  const Mpi mpi;
  // What a killed sweep left half written goes first, before any rank writes.
  if (mpi.rank == 0) sim::remove_stale_temporaries(o.out);
  mpi.barrier();
  // One OMPL seed for the process, the sweep's; no result depends on it (README, Determinism).
  planner::seed_ompl(parsed.simulation.seed);
  const int jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const bool terminal = isatty(STDERR_FILENO) != 0;
  const auto start = std::chrono::steady_clock::now();
  const auto progress = [&](int done, int total, const sim::SweepRecord& last) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double eta = done > 0 ? elapsed * (total - done) / done : 0.0;
    if (terminal) {
      const int width = 30, filled = width * done / std::max(1, total);
      std::fprintf(stderr, "\r[%s%s] %d/%d runs, %.1f s, ETA %.1f s ", std::string(static_cast<std::size_t>(filled), '#').c_str(),
                   std::string(static_cast<std::size_t>(width - filled), '.').c_str(), done, total, elapsed, eta);
      if (done == total) std::fprintf(stderr, "\n");
    } else {
      std::fprintf(stderr, "sweep%s: %d/%d runs done (run %d: %d UAVs, %s, %.1f s); ETA %.1f s\n",
                   mpi.active ? (" rank " + std::to_string(mpi.rank)).c_str() : "", done, total,
                   last.run.index, last.run.uavs, last.summary.mission_complete ? "complete" : "not complete",
                   last.summary.elapsed_s, eta);
    }
  };
  sim::execute_sweep(points, plan, jobs, mpi.rank, mpi.size, progress);
  mpi.barrier();
  if (mpi.rank != 0) return kExitOk;
  const std::vector<sim::SweepRecord> records = sim::write_sweep_summary(plan, o.out, axes);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  int complete = 0;
  std::int64_t losses = 0;
  for (const auto& r : records) {
    complete += r.summary.mission_complete;
    losses += r.summary.separation_losses;
  }
  std::cout << "sweep " << o.scenario << ": " << records.size() << " runs (" << complete
            << " complete, " << losses << " losses of separation) in " << wall << " s wall, "
            << jobs << " jobs" << (mpi.active ? " x " + std::to_string(mpi.size) + " ranks" : "")
            << "\noutput      " << o.out << "/summary.csv, " << o.out << "/summary.h5\n";
  return kExitOk;
}

}  // namespace

Command add_sweep_command(CLI::App& app) {
  auto options = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Seeded Monte Carlo sweep: one HDF5 file per run, summary.csv and summary.h5.");
  cmd->add_option("scenario", options->scenario, "Scenario file (YAML)")->required();
  cmd->add_option("--runs", options->runs, "Runs per UAV count (default: the scenario's sweep.runs)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--uavs", options->uavs, "UAV counts, e.g. 1,2,3 (default: the scenario's sweep.uavs)")
      ->delimiter(',')
      ->check(CLI::Range(1, 1000));
  cmd->add_option("--set", options->set,
                  "Sweep a scenario key over values, KEY=V1,V2,... (repeatable: the Cartesian product; "
                  "replaces the scenario's sweep.set)");
  cmd->add_option("--jobs", options->jobs, "Threads (default: the machine's cores)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--out", options->out, "Output folder")->required();
  return [options] { return sweep(*options); };
}

}  // namespace soarsim::app
