#include "soarsim/sim/sweep.hpp"

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "hdf5_file.hpp"
#include "soarsim/common/random.hpp"
#include "soarsim/sim/engine.hpp"
#include "soarsim/sim/run_output.hpp"

namespace soarsim::sim {

std::vector<SweepRun> plan_sweep(const Scenario& parsed, const std::vector<int>& counts, int runs,
                                 const std::string& folder) {
  std::vector<int> uavs = counts;
  if (uavs.empty()) uavs = {static_cast<int>(parsed.uavs.list.empty() ? parsed.uavs.count : parsed.uavs.list.size())};
  std::vector<SweepRun> out;
  for (const int n : uavs) {
    for (int r = 0; r < runs; ++r) {
      SweepRun run;
      run.index = static_cast<int>(out.size());
      run.uavs = n;
      run.run = r;
      run.seed = stream_key(parsed.simulation.seed, "sweep.run", static_cast<std::uint64_t>(r)).value;
      char name[64];
      std::snprintf(name, sizeof name, "uavs%d_run%04d.h5", n, r);
      run.file = (std::filesystem::path(folder) / name).string();
      out.push_back(run);
    }
  }
  return out;
}

RunSummary run_sweep_run(const Scenario& parsed, const SweepRun& run) {
  const Scenario s = resolve_scenario(parsed, {.seed = run.seed, .uav_count = run.uavs});
  const RunResult r = Engine(s).run();
  write_run_file(run.file, s, r);
  return r.summary;
}

std::vector<SweepRecord> execute_sweep(
    const Scenario& parsed, const std::vector<SweepRun>& runs, int jobs, int offset, int stride,
    const std::function<void(int, int, const SweepRecord&)>& progress) {
  std::vector<const SweepRun*> mine;
  for (const SweepRun& r : runs) {
    if (r.index % stride == offset) mine.push_back(&r);
  }
  std::vector<SweepRecord> records(mine.size());
  std::atomic<std::size_t> next{0};
  std::mutex report;
  int done = 0;
  std::exception_ptr error;
  const auto worker = [&] {
    for (std::size_t k = next++; k < mine.size(); k = next++) {
      try {
        const SweepRun& run = *mine[k];
        // A complete file from an earlier sweep of this same scenario text, seed,
        // UAV count and soarsim version stands; anything else is run again.
        std::optional<RunSummary> summary;
        if (run_file_matches(run.file, {run.seed, run.uavs, parsed.source_text})) {
          summary = read_run_summary(run.file);
        }
        if (!summary) summary = run_sweep_run(parsed, run);
        records[k] = SweepRecord{run, *summary};
        std::lock_guard<std::mutex> lock(report);
        ++done;
        if (progress) progress(done, static_cast<int>(mine.size()), records[k]);
      } catch (...) {
        std::lock_guard<std::mutex> lock(report);
        if (!error) error = std::current_exception();
        next = mine.size();
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < std::max(1, jobs); ++j) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  return records;
}

std::vector<SweepRecord> write_sweep_summary(const std::vector<SweepRun>& runs,
                                             const std::string& folder) {
  std::vector<SweepRecord> records;
  for (const SweepRun& run : runs) {
    const std::optional<RunSummary> s = read_run_summary(run.file);
    if (!s) throw std::runtime_error("sweep: " + run.file + " is missing or incomplete");
    records.push_back({run, *s});
  }
  std::ostringstream csv;
  csv << "run,uavs,seed,mission_complete,elapsed_s,thermals_detected,thermals_identified,"
         "separation_losses,min_altitude_m,wall_s,pois_visited,pois_total,uavs_failed,detections,"
         "false_detections,thermal_climbs,conflicts_detected,rrt_calls,rrt_failures,file\n";
  csv.precision(10);
  std::vector<double> rows;
  for (const SweepRecord& r : records) {
    const RunSummary& s = r.summary;
    csv << r.run.index << ',' << r.run.uavs << ',' << r.run.seed << ',' << (s.mission_complete ? 1 : 0)
        << ',' << s.elapsed_s << ',' << s.thermals_detected << ',' << s.thermals_identified << ','
        << s.separation_losses << ',' << s.min_altitude_m << ',' << s.wall_s << ',' << s.pois_visited
        << ',' << s.pois_total << ',' << s.uavs_failed << ',' << s.detections << ','
        << s.false_detections << ',' << s.thermal_climbs << ',' << s.conflicts_detected << ','
        << s.rrt_calls << ',' << s.rrt_failures << ','
        << std::filesystem::path(r.run.file).filename().string() << '\n';
    rows.insert(rows.end(), {static_cast<double>(r.run.index), static_cast<double>(r.run.uavs),
                             static_cast<double>(s.mission_complete), s.elapsed_s,
                             static_cast<double>(s.thermals_detected),
                             static_cast<double>(s.thermals_identified),
                             static_cast<double>(s.separation_losses), s.min_altitude_m, s.wall_s});
  }
  write_atomically((std::filesystem::path(folder) / "summary.csv").string(), [&](const std::string& tmp) {
    std::ofstream out(tmp);
    out << csv.str();
    if (!out) throw std::runtime_error("cannot write " + tmp);
  });
  std::lock_guard<std::mutex> lock(hdf5_mutex());
  write_atomically((std::filesystem::path(folder) / "summary.h5").string(), [&](const std::string& tmp) {
    h5::File file(tmp);
    std::vector<std::uint64_t> seeds;
    for (const SweepRecord& r : records) seeds.push_back(r.run.seed);
    file.root().write_table("runs",
                            {{"run", true}, {"uavs", true}, {"mission_complete", true},
                             {"elapsed_s", false}, {"thermals_detected", true},
                             {"thermals_identified", true}, {"separation_losses", true},
                             {"min_altitude_m", false}, {"wall_s", false}},
                            rows);
    std::vector<std::int64_t> seed_column(seeds.begin(), seeds.end());
    file.root().write("seed", seed_column);
    file.root().attribute("columns", std::string("see summary.csv; seed as int64 bits"));
    file.close();
  });
  return records;
}

}  // namespace soarsim::sim
