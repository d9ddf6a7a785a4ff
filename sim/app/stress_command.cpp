// soarsim stress [--missions N] [--seed S] [--jobs J] --out DIR
//
// Random crowded missions from a seeded family (sim/experiments/stress.hpp), run
// as a sweep runs its runs: on J threads, shared across ranks under mpirun,
// resumed from the run files a killed stress run left. DIR gets each mission's
// scenario (missions/mNNNNNN.yaml) and run file, stress.csv (one row per
// mission) and stress.md (the report).

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "mpi_session.hpp"
#include "soarsim/planner/ompl_seed.hpp"
#include "soarsim/sim/experiments/stress.hpp"
#include "soarsim/sim/run_output.hpp"
#include "soarsim/sim/scenario.hpp"
#include "soarsim/sim/sweep.hpp"

namespace soarsim::app {
namespace {

namespace ex = sim::experiments;
namespace fs = std::filesystem;

struct StressOptions {
  int missions = 100;
  std::uint64_t seed = 1;
  int jobs = 0;
  std::string out;
};

std::string mission_name(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "m%06d", index);
  return name;
}

int stress(const StressOptions& o) {
  if (!output_folder_usable(o.out)) return kExitBadInput;
  const Mpi mpi;
  const fs::path missions_dir = fs::path(o.out) / "missions";
  std::vector<ex::StressMission> missions;
  std::vector<sim::Scenario> points;
  std::vector<sim::SweepRun> runs;
  for (int i = 0; i < o.missions; ++i) {
    missions.push_back(ex::stress_mission(o.seed, i));
    const std::string yaml_path = (missions_dir / (mission_name(i) + ".yaml")).string();
    points.push_back(sim::parse_scenario_text(yaml_path, missions.back().yaml));
    sim::SweepRun run;
    run.index = run.point = i;
    run.uavs = missions.back().uavs;
    run.seed = points.back().simulation.seed;
    run.file = (fs::path(o.out) / (mission_name(i) + ".h5")).string();
    runs.push_back(run);
  }
  if (mpi.rank == 0) {
    fs::create_directories(missions_dir);
    sim::remove_stale_temporaries(o.out);
    sim::remove_stale_temporaries(missions_dir.string());
    for (int i = 0; i < o.missions; ++i) {
      sim::write_text_atomically((missions_dir / (mission_name(i) + ".yaml")).string(), missions[i].yaml);
    }
  }
  mpi.barrier();
  planner::seed_ompl(o.seed);
  const int jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const auto start = std::chrono::steady_clock::now();
  sim::execute_sweep(points, runs, jobs, mpi.rank, mpi.size, [&](int done, int total, const sim::SweepRecord& last) {
    if (done % 100 != 0 && done != total) return;
    std::fprintf(stderr, "stress%s: %d/%d missions done (mission %d: %lld losses)\n",
                 mpi.active ? (" rank " + std::to_string(mpi.rank)).c_str() : "", done, total, last.run.index,
                 static_cast<long long>(last.summary.separation_losses));
  });
  mpi.barrier();
  if (mpi.rank != 0) return kExitOk;
  std::vector<ex::StressRecord> records;
  for (const sim::SweepRecord& r : sim::write_sweep_summary(runs, o.out)) {
    records.push_back({missions[static_cast<std::size_t>(r.run.index)], r.summary});
  }
  const std::string command = "soarsim stress --missions " + std::to_string(o.missions) + " --seed " +
                              std::to_string(o.seed) + " --out " + o.out;
  sim::write_text_atomically((fs::path(o.out) / "stress.csv").string(), ex::stress_csv(records));
  sim::write_text_atomically((fs::path(o.out) / "stress.md").string(), ex::stress_markdown(records, command));
  std::int64_t losses = 0, excursions = 0, landouts = 0;
  for (const ex::StressRecord& r : records) {
    losses += r.summary.separation_losses;
    excursions += r.summary.area_excursions;
    landouts += r.summary.uavs_failed;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "stress: " << records.size() << " missions, " << losses << " losses of separation, " << excursions
            << " excursions, " << landouts << " land-outs in " << wall << " s wall\n"
            << "output      " << o.out << "/stress.md, " << o.out << "/stress.csv\n";
  return kExitOk;
}

}  // namespace

Command add_stress_command(CLI::App& app) {
  auto options = std::make_shared<StressOptions>();
  CLI::App* cmd = app.add_subcommand(
      "stress", "Random crowded missions from a seeded family: losses of separation, excursions, land-outs.");
  cmd->add_option("--missions", options->missions, "Missions (default 100, at most 100000)")->check(CLI::Range(1, 100000));
  add_seed_option(*cmd, options->seed, "The family's seed (default 1); mission i depends on it and i only");
  cmd->add_option("--jobs", options->jobs, "Threads (default: the machine's cores)")->check(CLI::Range(1, 1024));
  cmd->add_option("--out", options->out, "Output folder")->required();
  return [options] { return stress(*options); };
}

}  // namespace soarsim::app
