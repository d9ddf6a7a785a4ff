// The soarsim executable as a user meets it: exit statuses, error lines, outputs.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <cmath>
#include <regex>
#include <sstream>

#include "support/temp_dir.hpp"
#include "support/paths.hpp"

namespace soarsim {
namespace {

using test::run_command;
using test::TempDir;


TEST(Cli, HelpExitsZero) {
  TempDir dir;
  const auto top = run_command(test::soarsim_exe() + " --help", dir.path());
  EXPECT_EQ(top.status, 0);
  EXPECT_NE(top.out.find("run"), std::string::npos);
  const auto run = run_command(test::soarsim_exe() + " run --help", dir.path());
  EXPECT_EQ(run.status, 0);
  EXPECT_NE(run.out.find("--seed"), std::string::npos);
  EXPECT_NE(run.out.find("--uavs"), std::string::npos);
  EXPECT_NE(run.out.find("--json"), std::string::npos);
}

TEST(Cli, UsageErrorsExitTwo) {
  TempDir dir;
  EXPECT_EQ(run_command(test::soarsim_exe(), dir.path()).status, 2);
  EXPECT_EQ(run_command(test::soarsim_exe() + " frobnicate", dir.path()).status, 2);
  dir.write("ok.yaml", "uavs: {count: 1}\n");
  const auto bad_number = run_command(test::soarsim_exe() + " run ok.yaml --uavs many", dir.path());
  EXPECT_EQ(bad_number.status, 2);
  EXPECT_EQ(bad_number.err.rfind("soarsim: error: ", 0), 0u) << bad_number.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "results"));
}

struct BadInput {
  const char* name;
  const char* yaml;  ///< nullptr: the file does not exist
  const char* expected_line;  ///< regex for the stderr line
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

class CliBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliBadInput, ExitsTwoWithOneErrorLineAndNoOutput) {
  TempDir dir;
  const BadInput& c = GetParam();
  if (c.yaml != nullptr) dir.write("s.yaml", c.yaml);
  const auto r = run_command(test::soarsim_exe() + " run s.yaml --out out.h5", dir.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(test::line_count(r.err), 1) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex(c.expected_line))) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "out.h5"));
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    EXPECT_EQ(e.path().filename(), "s.yaml");
  }
}

INSTANTIATE_TEST_SUITE_P(
    EveryClass, CliBadInput,
    ::testing::Values(
        BadInput{"unknown_key", "uavs: {count: 1, colour: red}\n",
                 R"(^soarsim: error: s\.yaml:1:18: uavs\.colour: unknown key)"},
        BadInput{"wrong_type", "simulation: {dt_s: abc}\n",
                 R"(^soarsim: error: s\.yaml:1:14: simulation\.dt_s: expected a number)"},
        BadInput{"missing_required", "pois: {list: [{x_m: 3}]}\n",
                 R"(^soarsim: error: s\.yaml:1:15: pois\.list\[0\]: missing required value)"},
        BadInput{"out_of_range", "separation: {horizontal_m: -5}\n",
                 R"(^soarsim: error: s\.yaml:1:14: separation\.horizontal_m: must be >= 0)"},
        BadInput{"not_finite", "simulation: {dt_s: .nan}\n",
                 R"(^soarsim: error: s\.yaml:1:14: simulation\.dt_s: must be a finite number)"},
        BadInput{"not_whole_steps", "sensors: {barometer: {enabled: true, sample_period_s: 0.15}}\n",
                 R"(^soarsim: error: s\.yaml:1:38: sensors\.barometer\.sample_period_s: must be a whole number)"},
        BadInput{"syntax", "simulation: {dt_s: 0.1\n",
                 R"(^soarsim: error: s\.yaml:\d+:\d+: \(yaml\): syntax error)"},
        BadInput{"missing_file", nullptr,
                 R"(^soarsim: error: s\.yaml:1:1: \(file\): cannot read the file)"}),
    [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(Cli, RunWritesItsFileAndPrintsJson) {
  TempDir dir;
  dir.write("s.yaml", "uavs: {count: 2, z_m: 900}\npois: {count: 4}\n");
  const auto r = run_command(test::soarsim_exe() + " run s.yaml --seed 3 --uavs 3 --json", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"mission_complete", "elapsed_s", "pois_total", "pois_visited",
                          "min_altitude_m", "wall_s", "seed", "uavs"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["seed"], 3);
  EXPECT_EQ(j["uavs"], 3);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "results" / "runs" / "s.h5"));
}

TEST(Cli, RunPrintsAReadableSummary) {
  TempDir dir;
  dir.write("s.yaml", "uavs: {count: 1, z_m: 900}\npois: {count: 2}\n");
  const auto r = run_command(test::soarsim_exe() + " run s.yaml --out o.h5", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("PoIs"), std::string::npos);
  EXPECT_NE(r.out.find("o.h5"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "o.h5"));
}

TEST(Cli, FieldWritesTheWindMapAndTheTruth) {
  TempDir dir;
  dir.write("s.yaml", "thermals: {count: 5, birth_probability: 0}\n");
  const auto r = run_command(test::soarsim_exe() + " field s.yaml --time 600 --out f.h5", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("5 thermals alive"), std::string::npos) << r.out;
  const auto dump = run_command("h5ls -r f.h5", dir.path());
  if (dump.status == 0) {
    EXPECT_NE(dump.out.find("/wind_map/w              Dataset {200, 200}"), std::string::npos)
        << dump.out;
    EXPECT_NE(dump.out.find("/thermals/truth"), std::string::npos);
  }
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "f.h5"));
}

TEST(Cli, FieldWritesEveryThermalModel) {
  const auto dump_available = run_command("h5dump --version", ".").status == 0;
  for (const std::string model : {"paper", "allen", "gaussian", "lenschow", "bubble"}) {
    TempDir dir;
    dir.write("s.yaml", "thermals: {model: " + model +
                            ", count: 5, birth_probability: 0, decay: constant, "
                            "max_altitude_m: 1500, noise_std_mps: 0}\n");
    const auto r = run_command(
        test::soarsim_exe() + " field s.yaml --time 100 --altitude 500 --out f.h5", dir.path());
    ASSERT_EQ(r.status, 0) << model << ": " << r.err;
    ASSERT_TRUE(std::filesystem::exists(dir.path() / "f.h5")) << model;
    if (!dump_available) continue;
    // The map holds the model's lift: its strongest cell is well above the still air.
    const auto dump = run_command("h5dump -d /wind_map/w -m %.3f f.h5", dir.path());
    ASSERT_EQ(dump.status, 0) << dump.err;
    double strongest = 0.0;
    const std::regex number(R"((-?[0-9]+\.[0-9]+))");
    for (auto it = std::sregex_iterator(dump.out.begin(), dump.out.end(), number);
         it != std::sregex_iterator(); ++it) {
      strongest = std::max(strongest, std::stod((*it)[1]));
    }
    EXPECT_GT(strongest, 0.5) << model;
  }
}

TEST(Cli, AnOutputPathThatIsAFolderIsBadInput) {
  TempDir dir;
  dir.write("s.yaml", "simulation: {duration_limit_s: 60}\nuavs: {count: 1}\n");
  std::filesystem::create_directory(dir.path() / "folder");
  for (const std::string cmd : {" run s.yaml --out folder", " field s.yaml --time 10 --out folder"}) {
    const auto r = run_command(test::soarsim_exe() + cmd, dir.path());
    EXPECT_EQ(r.status, 2) << cmd;
    EXPECT_EQ(r.err, "soarsim: error: --out: folder is a folder, not a file\n") << cmd;
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir.path() / "folder"));
}

TEST(Cli, FieldBadInputExitsTwo) {
  TempDir dir;
  dir.write("s.yaml", "thermals: {birth_probability: 2}\n");
  const auto r = run_command(test::soarsim_exe() + " field s.yaml --time 10 --out f.h5", dir.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "soarsim: error: s.yaml:1:12: thermals.birth_probability: must be <= 1 (got 2)\n");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "f.h5"));
  EXPECT_EQ(run_command(test::soarsim_exe() + " field s.yaml", dir.path()).status, 2);  // --time is required
  EXPECT_EQ(run_command(test::soarsim_exe() + " field s.yaml --time -5", dir.path()).status, 2);
}

TEST(Cli, ResolveSolvesTheHeadOnCaseAsJson) {
  TempDir dir;
  dir.write("case.yaml", R"(uavs:
  - {id: 0, x_m: 0, y_m: 0, z_m: 300, heading_rad: 0, goal_x_m: 2000, goal_y_m: 0}
  - {id: 1, x_m: 2000, y_m: 0, z_m: 300, heading_rad: -3.14159, goal_x_m: 0, goal_y_m: 0}
)");
  for (const char* algorithm : {"rrt_star", "rrt_shortcut"}) {
    const auto a = run_command(test::soarsim_exe() + " resolve case.yaml --json --algorithm " + algorithm, dir.path());
    ASSERT_EQ(a.status, 0) << a.err;
    EXPECT_TRUE(nlohmann::json::parse(a.out)["solved"].get<bool>()) << algorithm;
  }
  EXPECT_EQ(run_command(test::soarsim_exe() + " resolve case.yaml --algorithm rrt", dir.path()).status, 2);
  const auto r = run_command(test::soarsim_exe() + " resolve case.yaml --json", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["solved"].get<bool>());
  for (const char* key : {"solve_time_s", "iterations", "trajectories", "path_length_m",
                          "direct_length_m", "min_separation_m"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_GE(j["min_separation_m"].get<double>(), 50.0);
  ASSERT_EQ(j["trajectories"].size(), 2u);
  const double goals[2][2] = {{2000, 0}, {0, 0}};
  for (int k = 0; k < 2; ++k) {
    const auto& pts = j["trajectories"][k]["points"];
    ASSERT_GE(pts.size(), 2u);
    EXPECT_DOUBLE_EQ(pts[0]["x_m"].get<double>(), k == 0 ? 0.0 : 2000.0);
    EXPECT_DOUBLE_EQ(pts[0]["z_m"].get<double>(), 300.0);
    for (std::size_t i = 1; i < pts.size(); ++i) {
      EXPECT_LE(pts[i]["t_s"].get<double>() - pts[i - 1]["t_s"].get<double>(), 1.0 + 1e-9);
    }
    const auto& last = pts.back();
    EXPECT_LE(std::hypot(last["x_m"].get<double>() - goals[k][0], last["y_m"].get<double>() - goals[k][1]),
              30.0 + 1e-6);
  }
}

TEST(Cli, BenchRrtRunsTheNamedPlannersOnly) {
  TempDir dir;
  ASSERT_EQ(run_command("mkdir cases", dir.path()).status, 0);
  dir.write("cases/case.yaml", R"(class: head-on
uavs:
  - {id: 0, x_m: 0, y_m: 0, z_m: 300, heading_rad: 0, goal_x_m: 2000, goal_y_m: 0}
  - {id: 1, x_m: 2000, y_m: 0, z_m: 300, heading_rad: -3.14159, goal_x_m: 0, goal_y_m: 0}
)");
  const auto r = run_command(test::soarsim_exe() + " bench-rrt --dir cases --planners ours_rrt_shortcut,ours_rrt_star",
                             dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("| head-on | ours_rrt_star | 1 | 1.00 | 1.00 | 1.00 |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| head-on | ours_rrt_shortcut | 1 | 1.00 | 1.00 | 1.00 |"), std::string::npos) << r.out;
  // In the list's order, and nothing else: no paper planner, no anytime curve.
  EXPECT_LT(r.out.find("| ours_rrt_star |"), r.out.find("| ours_rrt_shortcut |"));
  for (const char* absent : {"paper_rrtstar", "ours_joint", "ours_rrt_star_long", "ours_rrt_star_in_turn", "Anytime curve"}) {
    EXPECT_EQ(r.out.find(absent), std::string::npos) << absent;
  }
  const auto bad = run_command(test::soarsim_exe() + " bench-rrt --dir cases --planners ours_rrt_star,rrt", dir.path());
  EXPECT_EQ(bad.status, 2);
  EXPECT_TRUE(bad.out.empty()) << bad.out;
  EXPECT_NE(bad.err.find("--planners: no planner named 'rrt' (the planners: ours_rrt_star, ours_rrt_star_in_turn, "
                         "ours_rrt_shortcut, ours_joint, ours_rrt_star_long, paper_rrtstar)"),
            std::string::npos)
      << bad.err;
}

TEST(Cli, ResolveBadCaseExitsTwoNamingTheKey) {
  TempDir dir;
  dir.write("case.yaml", "uavs:\n  - {id: 0, x_m: 0, y_m: 0, z_m: 300, heading_rad: 0, goal_x_m: 20}\n");
  const auto r = run_command(test::soarsim_exe() + " resolve case.yaml", dir.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(test::line_count(r.err), 1);
  EXPECT_NE(r.err.find("case.yaml:2:5: uavs[0]: missing required value uavs[0].goal_y_m"),
            std::string::npos)
      << r.err;
  dir.write("case.yaml", "uavs: []\nplanner: {strategy: fastest}\n");
  const auto e = run_command(test::soarsim_exe() + " resolve case.yaml", dir.path());
  EXPECT_EQ(e.status, 2);
  EXPECT_NE(e.err.find("uavs: the list is empty"), std::string::npos) << e.err;
  dir.write("case.yaml", "uavs:\n  - {id: 0, x_m: 0, y_m: 0, z_m: 300, heading_rad: 0, goal_x_m: 20, goal_y_m: 0}\nplanner: {strategy: fastest}\n");
  const auto s = run_command(test::soarsim_exe() + " resolve case.yaml", dir.path());
  EXPECT_EQ(s.status, 2);
  EXPECT_NE(s.err.find("planner.strategy: unknown value"), std::string::npos) << s.err;
}

TEST(Cli, DigestComparesARunWithASavedDigest) {
  TempDir dir;
  dir.write("s.yaml", "simulation: {duration_limit_s: 120}\nuavs: {count: 2}\npois: {count: 3}\n");
  ASSERT_EQ(run_command(test::soarsim_exe() + " run s.yaml --out a.h5", dir.path()).status, 0);
  ASSERT_EQ(run_command(test::soarsim_exe() + " run s.yaml --out b.h5", dir.path()).status, 0);
  ASSERT_EQ(run_command(test::soarsim_exe() + " run s.yaml --seed 2 --out c.h5", dir.path()).status, 0);
  const auto d = run_command(test::soarsim_exe() + " digest a.h5", dir.path());
  ASSERT_EQ(d.status, 0);
  EXPECT_TRUE(std::regex_search(d.out, std::regex("^/uavs/0/z_m [0-9a-f]{16}$", std::regex::multiline)))
      << d.out;
  dir.write("a.digest", d.out);
  // The same scenario and seed again: the same digest, though wall times differ.
  const auto same = run_command(test::soarsim_exe() + " digest b.h5 --against a.digest", dir.path());
  EXPECT_EQ(same.status, 0) << same.out;
  // Another seed: exit 1, naming what changed.
  const auto other = run_command(test::soarsim_exe() + " digest c.h5 --against a.digest", dir.path());
  EXPECT_EQ(other.status, 1);
  EXPECT_NE(other.out.find("changed  /uavs/0/x_m"), std::string::npos) << other.out;
  // Bad input: exit 2 with one error line.
  const auto missing = run_command(test::soarsim_exe() + " digest nothing.h5", dir.path());
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(missing.err.rfind("soarsim: error: nothing.h5", 0), 0u) << missing.err;
  dir.write("text.h5", "not HDF5\n");
  EXPECT_EQ(run_command(test::soarsim_exe() + " digest text.h5", dir.path()).status, 2);
  dir.write("bad.digest", "not a digest\n");
  EXPECT_EQ(run_command(test::soarsim_exe() + " digest a.h5 --against bad.digest", dir.path()).status, 2);
}

TEST(Cli, ACrowdedRunWithConflictsHasOneDigestInTwoProcesses) {
  // Eight UAVs on the golden mission's small field: conflicts the RRT resolves.
  // Each process seeds OMPL afresh; their run files must not differ.
  TempDir dir;
  const std::string scenario = test::source_path("tests/golden/short_mission.yaml");
  std::string digests[2];
  for (int k = 0; k < 2; ++k) {
    const std::string out = k == 0 ? "a.h5" : "b.h5";
    const auto r = run_command(test::soarsim_exe() + " run " + scenario + " --uavs 8 --json --out " + out, dir.path());
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_GT(j["rrt_calls"].get<int>(), 0) << "the scenario must exercise the deconfliction";
    const auto d = run_command(test::soarsim_exe() + " digest " + out, dir.path());
    ASSERT_EQ(d.status, 0) << d.err;
    digests[k] = d.out;
  }
  EXPECT_GT(test::line_count(digests[0]), 10);
  EXPECT_EQ(digests[0], digests[1]);
}

TEST(Cli, SweepWritesOneFilePerRunAndASummaryAndResumes) {
  TempDir dir;
  dir.write("s.yaml",
            "simulation: {seed: 2, duration_limit_s: 1200}\n"
            "environment: {width_m: 1000, height_m: 1000}\n"
            "uavs: {z_m: 600, min_spacing_m: 200}\n"
            "pois: {count: 8, seed: 1}\n"
            "thermals: {count: 3, seed: 1}\n"
            "sweep: {uavs: [1, 2], runs: 2}\n");
  const auto r = run_command(test::soarsim_exe() + " sweep s.yaml --jobs 2 --out sw", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("4 runs"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("4/4 runs done"), std::string::npos) << r.err;  // plain lines off a terminal
  const auto csv = run_command("cat sw/summary.csv", dir.path());
  EXPECT_EQ(test::line_count(csv.out), 5);
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "sw" /
                                        ("uavs" + std::to_string(1 + i / 2) + "_run000" +
                                         std::to_string(i % 2) + ".h5")));
  }
  // Options override the file; a rerun skips what is done and adds the rest.
  const auto more = run_command(test::soarsim_exe() + " sweep s.yaml --uavs 1,2 --runs 3 --jobs 1 --out sw", dir.path());
  ASSERT_EQ(more.status, 0) << more.err;
  EXPECT_EQ(test::line_count(run_command("cat sw/summary.csv", dir.path()).out), 7);
}

TEST(Cli, SweepBadInputExitsTwo) {
  TempDir dir;
  dir.write("s.yaml", "sweep: {uavs: [1, 0], runs: 2}\n");
  const auto r = run_command(test::soarsim_exe() + " sweep s.yaml --out sw", dir.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("s.yaml:1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("uavs"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "sw"));
  EXPECT_EQ(run_command(test::soarsim_exe() + " sweep s.yaml", dir.path()).status, 2);  // --out is required
  dir.write("ok.yaml", "uavs: {count: 1}\n");
  EXPECT_EQ(run_command(test::soarsim_exe() + " sweep ok.yaml --runs 0 --out sw", dir.path()).status, 2);
  dir.write("taken", "a file where the folder would go\n");
  const auto taken = run_command(test::soarsim_exe() + " sweep ok.yaml --runs 1 --out taken", dir.path());
  EXPECT_EQ(taken.status, 2);
  EXPECT_EQ(taken.err.rfind("soarsim: error: --out: taken exists and is not a folder", 0), 0u) << taken.err;
}

}  // namespace
}  // namespace soarsim

namespace soarsim {
namespace {

TEST(CliSweepGrid, SetSweepsAGridAndTableSummarisesItWithPairedDifferences) {
  test::TempDir dir;
  dir.write("s.yaml", "simulation: {duration_limit_s: 300}\nuavs: {count: 1, z_m: 600}\npois: {count: 3, seed: 1}\n"
                      "thermals: {seed: 1}\n");
  const auto sweep = test::run_command(test::soarsim_exe() +
                                           " sweep s.yaml --set thermals.radius_m=80,150 --runs 2 --jobs 2 --out out",
                                       dir.path());
  ASSERT_EQ(sweep.status, 0) << sweep.err;
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "out" / "p001_uavs1_run0001.h5"));
  const auto table = test::run_command(test::soarsim_exe() +
                                           " table out --by thermals.radius_m --metrics elapsed_s"
                                           " --against thermals.radius_m=80 --format json",
                                       dir.path());
  ASSERT_EQ(table.status, 0) << table.err;
  const auto j = nlohmann::json::parse(table.out);
  EXPECT_EQ(j["groups"].size(), 2u);
  EXPECT_EQ(j["differences"][0]["n"], 2);
  // A value the file would refuse: exit 2 before any run, naming the setting.
  const auto bad = test::run_command(test::soarsim_exe() + " sweep s.yaml --set thermals.radius_m=80,-1 --out bad",
                                     dir.path());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--set thermals.radius_m=-1: thermals.radius_m: must be > 0"), std::string::npos) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "bad"));
  EXPECT_EQ(test::run_command(test::soarsim_exe() + " table bad", dir.path()).status, 2);
}

/// The cell of column `key` in line `row` (1: the header) of CSV text without quotes.
std::string column_of(const std::string& csv, const std::string& key, int row) {
  std::vector<std::vector<std::string>> lines;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    for (std::string c; std::getline(l, c, ',');) cells.push_back(c);
    lines.push_back(cells);
  }
  const auto at = std::find(lines.at(0).begin(), lines.at(0).end(), key);
  return lines.at(static_cast<std::size_t>(row - 1)).at(static_cast<std::size_t>(at - lines[0].begin()));
}

TEST(Cli, StressRunsItsFamilyAndRepeatsItsReport) {
  TempDir dir;
  const std::string stress = test::soarsim_exe() + " stress --missions 6 --seed 3 --jobs 2 --out st";
  const auto first = run_command(stress, dir.path());
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_NE(first.out.find("stress: 6 missions"), std::string::npos) << first.out;
  const std::string csv = test::read_text(dir.path() / "st" / "stress.csv");
  const std::string md = test::read_text(dir.path() / "st" / "stress.md");
  EXPECT_EQ(test::line_count(csv), 7);
  EXPECT_NE(md.find("soarsim stress --missions 6 --seed 3 --out st"), std::string::npos);
  EXPECT_NE(md.find("| losses of separation"), std::string::npos);
  // Each mission's scenario runs on its own as the same mission.
  ASSERT_TRUE(std::filesystem::exists(dir.path() / "st" / "missions" / "m000005.yaml"));
  const auto again = run_command(test::soarsim_exe() + " run st/missions/m000002.yaml --json --out r.h5", dir.path());
  // (mission 2 is row 4: the header, then missions 0, 1, 2)
  ASSERT_EQ(again.status, 0) << again.err;
  const auto j = nlohmann::json::parse(again.out);
  EXPECT_EQ(j["separation_losses"], std::stoll(column_of(csv, "separation_losses", 4)));
  EXPECT_EQ(j["steps"], std::stoll(column_of(csv, "steps", 4)));
  // Resumed from its run files: the same rows; run afresh: the same report and
  // rows but for the wall-clock columns.
  ASSERT_EQ(run_command(stress, dir.path()).status, 0);
  EXPECT_EQ(test::read_text(dir.path() / "st" / "stress.csv"), csv);
  std::filesystem::remove_all(dir.path() / "st");
  ASSERT_EQ(run_command(stress, dir.path()).status, 0);
  EXPECT_EQ(test::read_text(dir.path() / "st" / "stress.md"), md);
  const std::string fresh = test::read_text(dir.path() / "st" / "stress.csv");
  for (const char* key : {"elapsed_s", "min_altitude_m", "closest_approach_m", "area_excursions", "rrt_calls"}) {
    for (int row = 2; row <= 7; ++row) EXPECT_EQ(column_of(fresh, key, row), column_of(csv, key, row)) << key;
  }
}

}  // namespace
}  // namespace soarsim
