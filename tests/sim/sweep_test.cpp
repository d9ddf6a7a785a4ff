#include "soarsim/sim/sweep.hpp"
#include "soarsim/sim/run_digest.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <hdf5.h>

#include "soarsim/sim/run_output.hpp"
#include "support/temp_dir.hpp"
#include "support/paths.hpp"

namespace soarsim::sim {
namespace {

const std::string kSweep = R"(
simulation: {seed: 11, duration_limit_s: 1500}
environment: {width_m: 1200, height_m: 1200}
uavs: {count: 1, z_m: 700, min_spacing_m: 200}
pois: {count: 12, seed: 3}
thermals: {count: 4, seed: 3}
sweep: {uavs: [1, 2], runs: 3}
)";

Scenario parsed() { return parse_scenario_text("sweep_test.yaml", kSweep); }

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The CSV without its wall_s column (the only one that may change between runs).
/// The CSV without the columns the summary's field list marks as wall clock.
std::string without_wall(const std::string& csv) {
  const std::vector<std::string> wall = wall_clock_summary_keys();
  std::stringstream in(csv), out;
  std::string line;
  std::vector<bool> keep;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream l(line);
    std::string cell;
    while (std::getline(l, cell, ',')) cells.push_back(cell);
    if (keep.empty()) {
      for (const std::string& name : cells) {
        keep.push_back(std::find(wall.begin(), wall.end(), name) == wall.end());
      }
    }
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (c >= keep.size() || keep[c]) out << cells[c] << ',';
    }
    out << '\n';
  }
  return out.str();
}

TEST(Sweep, PlanGivesEachRunItsOwnSeedAndFile) {
  test::TempDir dir;
  const std::vector<SweepRun> plan = plan_sweep(parsed(), {1, 2}, 3, dir.path().string());
  ASSERT_EQ(plan.size(), 6u);
  std::set<std::uint64_t> seeds;
  std::set<std::string> files;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    EXPECT_EQ(plan[i].index, static_cast<int>(i));
    EXPECT_EQ(plan[i].uavs, i < 3 ? 1 : 2);
    EXPECT_EQ(plan[i].run, static_cast<int>(i % 3));
    seeds.insert(plan[i].seed);
    files.insert(plan[i].file);
  }
  // Run r draws the same for every UAV count; the files are apart.
  EXPECT_EQ(seeds.size(), 3u);
  EXPECT_EQ(plan[1].seed, plan[4].seed);
  EXPECT_EQ(files.size(), 6u);
  // A run's seed and file do not depend on the sweep it is in.
  const auto other = plan_sweep(parsed(), {2}, 5, dir.path().string());
  EXPECT_EQ(other[1].seed, plan[4].seed);
  EXPECT_EQ(other[1].file, plan[4].file);
}

TEST(Sweep, ResultsAreTheSameWhateverTheJobsAndRankSplit) {
  test::TempDir one, two, ranks;
  const Scenario s = parsed();
  const auto p1 = plan_sweep(s, {1, 2}, 3, one.path().string());
  const auto p2 = plan_sweep(s, {1, 2}, 3, two.path().string());
  const auto p3 = plan_sweep(s, {1, 2}, 3, ranks.path().string());
  execute_sweep({s}, p1, 1, 0, 1, nullptr);
  execute_sweep({s}, p2, 2, 0, 1, nullptr);
  // Two "ranks" of one job each, as mpirun -n 2 shares the runs.
  const auto r0 = execute_sweep({s}, p3, 1, 0, 2, nullptr);
  const auto r1 = execute_sweep({s}, p3, 1, 1, 2, nullptr);
  EXPECT_EQ(r0.size(), 3u);
  EXPECT_EQ(r1.size(), 3u);
  write_sweep_summary(p1, one.path().string());
  write_sweep_summary(p2, two.path().string());
  write_sweep_summary(p3, ranks.path().string());
  const std::string a = without_wall(read(one.file("summary.csv")));
  EXPECT_EQ(a, without_wall(read(two.file("summary.csv"))));
  EXPECT_EQ(a, without_wall(read(ranks.file("summary.csv"))));
  EXPECT_EQ(a.rfind("run,mission_complete,elapsed_s,pois_total,pois_visited,min_altitude_m,seed,uavs,", 0), 0u)
      << a.substr(0, 120);
  EXPECT_TRUE(std::filesystem::exists(one.file("summary.h5")));
}

TEST(Sweep, ARerunSkipsFinishedRunsAndRedoesPartialOnes) {
  test::TempDir dir;
  const Scenario s = parsed();
  const auto plan = plan_sweep(s, {1}, 3, dir.path().string());
  int ran = 0;
  execute_sweep({s}, plan, 1, 0, 1, [&](int, int, const SweepRecord&) { ++ran; });
  ASSERT_EQ(ran, 3);
  const auto first = std::filesystem::last_write_time(plan[0].file);
  // Run 1's file is truncated (a crash mid-write would leave no file at all, but
  // a copied or damaged one must not be trusted either).
  std::filesystem::resize_file(plan[1].file, 100);
  std::filesystem::remove(plan[2].file);
  ASSERT_FALSE(read_run_summary(plan[1].file).has_value());
  const auto again = execute_sweep({s}, plan, 1, 0, 1, nullptr);
  EXPECT_EQ(std::filesystem::last_write_time(plan[0].file), first);  // not run again
  ASSERT_TRUE(read_run_summary(plan[1].file).has_value());
  ASSERT_TRUE(read_run_summary(plan[2].file).has_value());
  EXPECT_EQ(again[1].summary.elapsed_s, read_run_summary(plan[1].file)->elapsed_s);
}

TEST(Sweep, ARerunRedoesFilesFromAnotherScenarioOrSeed) {
  test::TempDir dir;
  const Scenario s = parsed();
  const auto plan = plan_sweep(s, {1}, 2, dir.path().string());
  execute_sweep({s}, plan, 1, 0, 1, nullptr);
  EXPECT_TRUE(run_file_matches(plan[0].file, {plan[0].seed, 1, s.source_text, {}}));
  EXPECT_FALSE(run_file_matches(plan[0].file, {plan[0].seed + 1, 1, s.source_text, {}}));
  EXPECT_FALSE(run_file_matches(plan[0].file, {plan[0].seed, 2, s.source_text, {}}));
  EXPECT_FALSE(run_file_matches(plan[0].file, {plan[0].seed, 1, s.source_text + "#", {}}));
  EXPECT_FALSE(run_file_matches(dir.file("none.h5"), {plan[0].seed, 1, s.source_text, {}}));
  // A file from another build of soarsim is not reused either.
  {
    std::lock_guard<std::mutex> lock(hdf5_mutex());
    const hid_t f = H5Fopen(plan[1].file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t meta = H5Gopen2(f, "/meta", H5P_DEFAULT);
    H5Adelete(meta, "soarsim_build");
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate2(meta, "soarsim_build", type, space, H5P_DEFAULT, H5P_DEFAULT);
    const char* other = "another-build";
    H5Awrite(a, type, &other);
    H5Aclose(a);
    H5Sclose(space);
    H5Tclose(type);
    H5Gclose(meta);
    H5Fclose(f);
  }
  EXPECT_FALSE(run_file_matches(plan[1].file, {plan[1].seed, 1, s.source_text, {}}));
  EXPECT_TRUE(read_run_summary(plan[1].file).has_value());  // complete, but not ours
  // The full 64-bit seed survives the file (a double would round most of them).
  EXPECT_EQ(read_run_summary(plan[0].file)->seed, plan[0].seed);

  // The same folder swept with an edited scenario: every run is redone.
  std::string text = kSweep;
  text.replace(text.find("count: 12"), 9, "count: 10");
  const Scenario edited = parse_scenario_text("sweep_test.yaml", text);
  const auto redo = plan_sweep(edited, {1}, 2, dir.path().string());
  const auto records = execute_sweep({edited}, redo, 1, 0, 1, nullptr);
  for (const SweepRecord& r : records) {
    EXPECT_EQ(r.summary.pois_total, 10);
    EXPECT_TRUE(run_file_matches(r.run.file, {r.run.seed, 1, edited.source_text, {}}));
  }
}

TEST(Sweep, SummaryRefusesAMissingRun) {
  test::TempDir dir;
  const auto plan = plan_sweep(parsed(), {1}, 2, dir.path().string());
  EXPECT_THROW(write_sweep_summary(plan, dir.path().string()), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir.file("summary.csv")));
}

TEST(Sweep, PaperTableThreeSubsetKeepsSeparationAndCompletes) {
  // The CI subset of the paper's Table III: 2 runs for each of 1 to 5 UAVs.
  test::TempDir dir;
  const Scenario s = parse_scenario_file(test::source_path("scenarios/paper_table3.yaml"));
  const auto plan = plan_sweep(s, s.sweep.uav_counts, 2, dir.path().string());
  ASSERT_EQ(plan.size(), 10u);
  const auto records = execute_sweep({s}, plan, 2, 0, 1, nullptr);
  double one = 0.0, five = 0.0;
  for (const SweepRecord& r : records) {
    EXPECT_TRUE(r.summary.mission_complete) << r.run.file;
    EXPECT_EQ(r.summary.separation_losses, 0) << r.run.file;
    EXPECT_GE(r.summary.min_altitude_m, 80.0) << r.run.file;
    if (r.run.uavs == 1) one += r.summary.elapsed_s;
    if (r.run.uavs == 5) five += r.summary.elapsed_s;
  }
  EXPECT_LT(five, 0.5 * one);  // more UAVs, shorter missions
}

}  // namespace
}  // namespace soarsim::sim

namespace soarsim::sim {
namespace {

// ---- Grids: sweep.set and --set ----

TEST(SweepGrid, IsTheCartesianProductLastKeyFastest) {
  const auto points = grid_points({{"a", {"1", "2"}}, {"b", {"x", "y", "z"}}});
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(points[0], (std::vector<ScenarioSetting>{{"a", "1"}, {"b", "x"}}));
  EXPECT_EQ(points[1], (std::vector<ScenarioSetting>{{"a", "1"}, {"b", "y"}}));
  EXPECT_EQ(points[5], (std::vector<ScenarioSetting>{{"a", "2"}, {"b", "z"}}));
  EXPECT_EQ(grid_points({}).size(), 1u);
}

TEST(SweepGrid, GridPointsShareTheRunSeeds) {
  test::TempDir dir;
  const auto plan = plan_sweep(parsed(), {1, 2}, 3, dir.path().string(), 2);
  ASSERT_EQ(plan.size(), 12u);
  EXPECT_EQ(plan[0].point, 0);
  EXPECT_EQ(plan[6].point, 1);
  EXPECT_EQ(std::filesystem::path(plan[7].file).filename(), "p001_uavs1_run0001.h5");
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(plan[i].seed, plan[i + 6].seed);
}

TEST(SweepGrid, TheScenarioFileMayHoldTheGrid) {
  const Scenario s = parse_scenario_text(
      "g.yaml", "sweep:\n  runs: 2\n  set:\n    thermals.radius_m: [80, 150]\n    thermals.peak_mps: [[2, 3], 3]\n");
  ASSERT_EQ(s.sweep.grid.size(), 2u);
  EXPECT_EQ(s.sweep.grid[0].key, "thermals.radius_m");
  EXPECT_EQ(s.sweep.grid[0].values, (std::vector<std::string>{"80", "150"}));
  EXPECT_EQ(s.sweep.grid[1].values, (std::vector<std::string>{"[2, 3]", "3"}));
}

TEST(ScenarioSettings, ApplyOverTheFileAndNameTheSettingInErrors) {
  const Scenario s = parse_scenario_text("s.yaml", "thermals: {radius_m: 80}\n",
                                         {{"thermals.radius_m", "150"}, {"environment.width_m", "2500"}});
  EXPECT_EQ(s.thermals.field.draw.radius_m.min, 150.0);
  EXPECT_EQ(s.environment.width_m, 2500.0);
  EXPECT_EQ(settings_text(s.settings), "thermals.radius_m=150;environment.width_m=2500");
  const auto error = [](const std::vector<ScenarioSetting>& k) {
    try {
      parse_scenario_text("s.yaml", "uavs: {count: 2}\n", k);
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error({{"thermals.radius_m", "-5"}}), "--set thermals.radius_m=-5: thermals.radius_m: must be > 0 (got -5)");
  EXPECT_EQ(error({{"uavs.count.x", "1"}}), "--set uavs.count.x=1: uavs.count: is not a mapping: no key can be set inside it");
  EXPECT_NE(error({{"uavs.cuont", "3"}}).find("--set uavs.cuont=3: uavs.cuont: unknown key"), std::string::npos);
  EXPECT_NE(error({{"uavs.count", "[1"}}).find("--set uavs.count=[1: uavs.count: the value is not YAML"),
            std::string::npos);
}

TEST(SweepGrid, SummaryHasOneColumnPerSweptKeyAndASettingChangeRunsAgain) {
  test::TempDir dir;
  const std::vector<SweepAxis> axes{{"thermals.radius_m", {"80", "120"}}};
  std::vector<Scenario> points;
  for (const auto& k : grid_points(axes)) points.push_back(parse_scenario_text("sweep_test.yaml", kSweep, k));
  const auto plan = plan_sweep(points[0], {1}, 2, dir.path().string(), points.size());
  execute_sweep(points, plan, 2, 0, 1, nullptr);
  write_sweep_summary(plan, dir.path().string(), axes);
  const std::string csv = read(dir.file("summary.csv"));
  EXPECT_EQ(csv.rfind("run,thermals.radius_m,mission_complete,", 0), 0u) << csv.substr(0, 80);
  EXPECT_NE(csv.find("\n2,120,"), std::string::npos);
  // The same files with another setting are not reused.
  std::vector<Scenario> changed{parse_scenario_text("sweep_test.yaml", kSweep, {{"thermals.radius_m", "81"}}),
                                points[1]};
  int ran = 0;
  for (const SweepRun& r : plan) {
    const Scenario& p = changed[static_cast<std::size_t>(r.point)];
    ran += !run_file_matches(r.file, {r.seed, r.uavs, p.source_text, settings_text(p.settings)});
  }
  EXPECT_EQ(ran, 2);  // the two runs of point 0
}

}  // namespace
}  // namespace soarsim::sim
