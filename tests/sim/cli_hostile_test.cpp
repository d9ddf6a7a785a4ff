// Hostile and careless command lines (issue 15): numbers that are not finite,
// seeds the scenario files would refuse, outputs that must not be replaced or
// cannot be written, and a disk that fills up. Each is exit 2 (or 1 for a
// failure at run time) with one error line, and nothing half written.

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "support/paths.hpp"
#include "support/temp_dir.hpp"

namespace soarsim {
namespace {

namespace fs = std::filesystem;
using test::run_command;
using test::TempDir;

constexpr const char* kTiny = "uavs: {count: 1, z_m: 900}\npois: {count: 2}\n";

/// Exit 2, one error line matching `expected`, nothing on stdout.
void expect_refused(const test::CommandResult& r, const std::string& expected) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(test::line_count(r.err), 1) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex("^soarsim: error: .*" + expected))) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(CliHostile, NumbersThatAreNotFiniteAreRefused) {
  TempDir dir;
  dir.write("s.yaml", kTiny);
  const std::string field = test::soarsim_exe() + " field s.yaml --out f.h5 ";
  // CLI11 parses these as doubles, and a range check cannot refuse NaN: --time nan
  // ran forever, --altitude nan wrote a map of NaN.
  expect_refused(run_command("timeout 20 " + field + "--time nan", dir.path()), "--time.*finite");
  expect_refused(run_command(field + "--time inf", dir.path()), "--time.*finite");
  expect_refused(run_command(field + "--time 1e999", dir.path()), "--time.*finite");
  expect_refused(run_command(field + "--time 10 --altitude nan", dir.path()), "--altitude.*finite");
  expect_refused(run_command(field + "--time 10 --altitude -inf", dir.path()), "--altitude.*finite");
  expect_refused(run_command(test::soarsim_exe() + " bench-detect --passes 1 --out b.md --drift-sigma nan",
                             dir.path()),
                 "--drift-sigma.*finite");
  EXPECT_FALSE(fs::exists(dir.path() / "f.h5"));
  EXPECT_FALSE(fs::exists(dir.path() / "b.md"));
}

TEST(CliHostile, SeedsAreTakenAsTheScenarioFilesTakeThem) {
  TempDir dir;
  dir.write("s.yaml", kTiny);
  const std::string run = test::soarsim_exe() + " run s.yaml --json --out o.h5 --seed ";
  // CLI11's unsigned parser wrapped -1 to 2^64 - 1, read 0x10 as 16 and clamped
  // 2^64 to its largest value.
  for (const char* seed : {"-1", "0x10", "18446744073709551616", "1.5", "''", "1e3"}) {
    expect_refused(run_command(run + seed, dir.path()), "--seed");
  }
  EXPECT_FALSE(fs::exists(dir.path() / "o.h5"));
  const auto largest = run_command(run + "18446744073709551615", dir.path());
  ASSERT_EQ(largest.status, 0) << largest.err;
  EXPECT_NE(largest.out.find("\"seed\":18446744073709551615"), std::string::npos) << largest.out;
  const auto plus = run_command(run + "+16", dir.path());
  ASSERT_EQ(plus.status, 0) << plus.err;
  EXPECT_NE(plus.out.find("\"seed\":16"), std::string::npos) << plus.out;
}

TEST(CliHostile, AnOutputThatIsNotARegularFileIsNeverReplaced) {
  TempDir dir;
  dir.write("s.yaml", kTiny);
  ASSERT_EQ(run_command("mkfifo pipe", dir.path()).status, 0);
  expect_refused(run_command(test::soarsim_exe() + " run s.yaml --out pipe", dir.path()),
                 "pipe exists and is not a regular file");
  expect_refused(run_command(test::soarsim_exe() + " field s.yaml --time 1 --out pipe", dir.path()),
                 "not a regular file");
  EXPECT_TRUE(fs::is_fifo(dir.path() / "pipe"));
}

TEST(CliHostile, AnOutputInAFolderThatIsNotThereIsRefusedBeforeAnyWork) {
  TempDir dir;
  dir.write("s.yaml", kTiny);
  dir.write("plain", "a file\n");
  expect_refused(run_command(test::soarsim_exe() + " run s.yaml --out missing/o.h5", dir.path()),
                 "folder missing does not exist");
  expect_refused(run_command(test::soarsim_exe() + " run s.yaml --out plain/o.h5", dir.path()),
                 "plain is not a folder");
  expect_refused(run_command(test::soarsim_exe() + " field s.yaml --time 1 --out missing/f.h5", dir.path()),
                 "does not exist");
  EXPECT_FALSE(fs::exists(dir.path() / "missing"));
  // A sweep makes its folder, with missing parents, but not under a file, and
  // not at "" (which wrote summary.csv at the root of the file system).
  expect_refused(run_command(test::soarsim_exe() + " sweep s.yaml --runs 1 --uavs 1 --out ''", dir.path()),
                 "--out: an empty path");
  expect_refused(run_command(test::soarsim_exe() + " sweep s.yaml --runs 1 --uavs 1 --out plain/sub", dir.path()),
                 "plain is not a folder");
  expect_refused(run_command(test::soarsim_exe() + " sweep s.yaml --runs 1 --uavs 1 --out plain", dir.path()),
                 "plain exists and is not a folder");
  const auto nested = run_command(test::soarsim_exe() + " sweep s.yaml --runs 1 --uavs 1 --out a/b/c", dir.path());
  EXPECT_EQ(nested.status, 0) << nested.err;
  EXPECT_TRUE(fs::exists(dir.path() / "a" / "b" / "c" / "summary.csv"));
}

TEST(CliHostile, AUavCountGivenTwiceIsSweptOnce) {
  TempDir dir;
  dir.write("s.yaml", kTiny);
  const auto r = run_command(test::soarsim_exe() + " sweep s.yaml --runs 2 --uavs 1,1,1 --out sw", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(test::line_count(test::read_text(dir.path() / "sw" / "summary.csv")), 1 + 2);
}

TEST(CliHostile, AFullDiskIsExitOneNamingThePathAndTheReason) {
  // ulimit -f makes writes past 50 KiB fail (EFBIG) as a full disk does (ENOSPC):
  // the HDF5 file used to be half closed, and the library crashed at exit.
  TempDir dir;
  dir.write("s.yaml", kTiny);
  const auto r = run_command("ulimit -f 50; trap '' XFSZ; " + test::soarsim_exe() + " run s.yaml --out o.h5", dir.path());
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(test::line_count(r.err), 1) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex(R"(^soarsim: error: o\.h5: cannot be written \(File too large\))")))
      << r.err;
  for (const auto& e : fs::directory_iterator(dir.path())) EXPECT_EQ(e.path().filename(), "s.yaml");
}

TEST(CliHostile, AFolderThatCannotBeWrittenIsExitOneSayingWhy) {
  // sysfs refuses new files even to root (a chmod'ed folder would not stop root).
  TempDir dir;
  dir.write("s.yaml", kTiny);
  const auto r = run_command(test::soarsim_exe() + " run s.yaml --out /sys/soarsim_test.h5", dir.path());
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(test::line_count(r.err), 1) << r.err;
  EXPECT_TRUE(std::regex_search(
      r.err, std::regex(R"(^soarsim: error: /sys/soarsim_test\.h5: cannot be written \((Permission denied|Read-only file system)\))")))
      << r.err;
}

/// soarsim run on scenario text: exit 2 and one error line matching expected.
void expect_scenario_refused(const std::string& yaml, const std::string& expected) {
  TempDir dir;
  dir.write("s.yaml", yaml);
  expect_refused(run_command(test::soarsim_exe() + " run s.yaml --out o.h5", dir.path()), expected);
  EXPECT_FALSE(fs::exists(dir.path() / "o.h5"));
}

TEST(CliHostile, LimitsHoldWhateverTheFormOfTheList) {
  std::string uavs = "environment: {width_m: 100000, height_m: 100000}\nuavs:\n  list:\n";
  for (int i = 0; i < 1001; ++i) uavs += "    - {x_m: " + std::to_string(100 + 90 * i) + ", y_m: 500}\n";
  expect_scenario_refused(uavs, R"(s\.yaml:1004:7: uavs\.list\[1000\]: more than 1000 UAVs)");
  std::string pois = "pois:\n  list:\n";
  for (int i = 0; i < 100001; ++i) pois += "    - {x_m: 10, y_m: 10}\n";
  expect_scenario_refused(pois, R"(pois\.list\[100000\]: more than 100000 PoIs)");
}

TEST(CliHostile, StepsTooSmallOrTooFewAreRefused) {
  expect_scenario_refused("simulation: {dt_s: 1.0e-9}\n", R"(simulation\.dt_s: asks for 7\.2e\+12 steps \(duration_limit_s / dt_s\); at most 100000000)");
  // 1e-300 would have reached a double-to-int64 cast with no defined result.
  expect_scenario_refused("simulation: {dt_s: 1.0e-300}\n", R"(simulation\.dt_s: asks for)");
  expect_scenario_refused("simulation: {dt_s: 0.1, duration_limit_s: 0.05}\n",
                          R"(simulation\.duration_limit_s: the duration limit \(0\.05 s\) is shorter than one step)");
}

TEST(CliHostile, TheYamlItselfIsReadStrictly) {
  expect_scenario_refused("uavs: {count: 1}\n---\nuavs: {count: 2}\n", R"(s\.yaml:3:1: \(yaml\): a second YAML document)");
  expect_scenario_refused("simulation: {dt_s: !!str 0.1}\n", R"(simulation\.dt_s: expected a number, got "0\.1" tagged !!str)");
  // Keys that would break the one-line contract are printed escaped; an empty key shows as "".
  expect_scenario_refused("uavs: {\"a\\nb\": 1}\n", R"(uavs\.a\\nb: unknown key)");
  expect_scenario_refused("uavs: {\"a\\0b\": 1}\n", R"(uavs\.a\\x00b: unknown key)");
  expect_scenario_refused("uavs: {\"\": 1}\n", R"(uavs\.\"\": unknown key)");
}

TEST(CliHostile, AFileThatNeverEndsIsNotReadOn) {
  TempDir dir;
  expect_refused(run_command("timeout 20 " + test::soarsim_exe() + " run /dev/zero --out o.h5", dir.path()),
                 R"(/dev/zero:1:1: \(file\): larger than 16 MiB)");
}

TEST(CliHostile, AWindMapTooLargeForMemoryIsRefused) {
  TempDir dir;
  dir.write("s.yaml", "environment: {width_m: 100000, height_m: 100000, cell_size_m: 1}\n");
  expect_refused(run_command(test::soarsim_exe() + " field s.yaml --time 1 --out f.h5", dir.path()),
                 R"(s\.yaml: environment\.cell_size_m: the wind map would have 1e\+10 cells, at most 1e\+07)");
  EXPECT_FALSE(fs::exists(dir.path() / "f.h5"));
}

TEST(CliHostile, FlightLogsAndSweepSummariesThatNeverEndAreNotReadOn) {
  TempDir dir;
  expect_refused(run_command("timeout 20 " + test::soarsim_exe() + " igc /dev/zero", dir.path()),
                 R"(/dev/zero:1: a line longer than 4096 bytes: not an IGC file)");
  expect_refused(run_command("timeout 20 " + test::soarsim_exe() + " real-flights /dev/zero", dir.path()),
                 R"(/dev/zero:1: a line longer than 4096 bytes)");
  ASSERT_EQ(run_command("mkdir sw && ln -s /dev/zero sw/summary.csv", dir.path()).status, 0);
  expect_refused(run_command("timeout 20 " + test::soarsim_exe() + " table sw", dir.path()),
                 R"(sw/summary\.csv:1: a line longer than 65536 bytes: not a sweep summary)");
}

TEST(CliHostile, SymlinkLoopsAreBadInput) {
  TempDir dir;
  ASSERT_EQ(run_command("ln -s loop loop", dir.path()).status, 0);
  expect_refused(run_command(test::soarsim_exe() + " digest loop", dir.path()), "loop: .*symbolic links");
  expect_refused(run_command(test::soarsim_exe() + " bench-rrt --dir loop", dir.path()), "--dir: loop: .*symbolic links");
}

TEST(CliHostile, ATinyCheckStepInAConflictCaseIsRefused) {
  TempDir dir;
  dir.write("c.yaml",
            "uavs:\n  - {id: 0, x_m: 0, y_m: 0, z_m: 500, heading_rad: 0, goal_x_m: 1000, goal_y_m: 0}\n"
            "  - {id: 1, x_m: 1000, y_m: 0, z_m: 500, heading_rad: 3.14159, goal_x_m: 0, goal_y_m: 0}\n"
            "planner: {check_step_s: 1.0e-9}\n");
  expect_refused(run_command(test::soarsim_exe() + " resolve c.yaml", dir.path()), R"(check_step_s: must be >= 0\.01)");
}

TEST(CliHostile, ConflictCaseCoordinatesOutOfAnyAreaAreRefused) {
  // 1e300 m was taken, and the planner's distances overflowed to a fallback.
  TempDir dir;
  dir.write("c.yaml",
            "uavs:\n  - {id: 0, x_m: 1.0e300, y_m: 0, z_m: 500, heading_rad: 0, goal_x_m: 1000, goal_y_m: 0}\n"
            "  - {id: 1, x_m: 1000, y_m: 0, z_m: 500, heading_rad: 3.14159, goal_x_m: 0, goal_y_m: 0}\n");
  expect_refused(run_command(test::soarsim_exe() + " resolve c.yaml", dir.path()),
                 R"(c\.yaml:2:13: uavs\[0\]\.x_m: must be <= 1000000 \(got 1e\+300\))");
  expect_refused(run_command(test::soarsim_exe() + " bench-rrt --dir .", dir.path()), R"(uavs\[0\]\.x_m: must be <= 1000000)");
}

TEST(CliHostile, ASweepRemovesWhatAKilledSweepLeftHalfWritten) {
  TempDir dir;
  dir.write("s.yaml", kTiny);
  fs::create_directories(dir.path() / "sw");
  dir.write("sw/uavs1_run0000.h5.tmp-4242-0", "half an HDF5 file");
  dir.write("sw/notes.tmp-keep", "not ours");
  const auto r = run_command(test::soarsim_exe() + " sweep s.yaml --runs 1 --uavs 1 --out sw", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "sw" / "uavs1_run0000.h5.tmp-4242-0"));
  EXPECT_TRUE(fs::exists(dir.path() / "sw" / "notes.tmp-keep"));
  EXPECT_TRUE(fs::exists(dir.path() / "sw" / "uavs1_run0000.h5"));
}

}  // namespace
}  // namespace soarsim
