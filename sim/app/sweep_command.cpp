// soarsim sweep SCENARIO.yaml [--runs N] [--uavs LIST] [--jobs J] --out DIR
//
// Under mpirun (OpenMPI) the runs are shared across the ranks (run i on rank
// i % size), each rank on its own threads; rank 0 writes the summary once all
// are done. Results are the same with any number of jobs or ranks.

#include <mpi.h>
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

#include "commands.hpp"
#include "soarsim/planner/ompl_seed.hpp"
#include "soarsim/sim/sweep.hpp"

namespace soarsim::app {
namespace {

struct SweepOptions {
  std::string scenario;
  std::optional<int> runs;
  std::vector<int> uavs;
  int jobs = 0;
  std::string out;
};

struct Mpi {
  int rank = 0, size = 1;
  bool active = false;
  Mpi() {
    // Only under mpirun: a plain run needs no MPI at all.
    if (std::getenv("OMPI_COMM_WORLD_SIZE") == nullptr && std::getenv("PMI_SIZE") == nullptr) return;
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    active = true;
  }
  void barrier() const {
    if (active) MPI_Barrier(MPI_COMM_WORLD);
  }
  ~Mpi() {
    if (active) MPI_Finalize();
  }
};

int sweep(const SweepOptions& o) {
  const sim::Scenario parsed = sim::parse_scenario_file(o.scenario);
  if (std::filesystem::exists(o.out) && !std::filesystem::is_directory(o.out)) {
    print_error("--out: " + o.out + " exists and is not a folder");
    return kExitBadInput;
  }
  const std::vector<int> counts = o.uavs.empty() ? parsed.sweep.uav_counts : o.uavs;
  const int runs = o.runs.value_or(parsed.sweep.runs);
  const std::vector<sim::SweepRun> plan = sim::plan_sweep(parsed, counts, runs, o.out);
  const Mpi mpi;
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
  sim::execute_sweep(parsed, plan, jobs, mpi.rank, mpi.size, progress);
  mpi.barrier();
  if (mpi.rank != 0) return kExitOk;
  const std::vector<sim::SweepRecord> records = sim::write_sweep_summary(plan, o.out);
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
  cmd->add_option("--jobs", options->jobs, "Threads (default: the machine's cores)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--out", options->out, "Output folder")->required();
  return [options] { return sweep(*options); };
}

}  // namespace soarsim::app
