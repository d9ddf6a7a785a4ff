// soarsim igc and real-flights as a user meets them: JSON, the flight file, the
// scenario of the day (and a run on it), and bad input.

#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>

#include "support/temp_dir.hpp"
#include "support/paths.hpp"

namespace soarsim {
namespace {

using test::run_command;
using test::TempDir;


TEST(CliIgc, JsonHasTheDocumentedObject) {
  TempDir dir;
  const auto r = run_command(test::soarsim_exe() + " igc " + test::igc_data("napret.igc") + " --json", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"fixes", "duration_s", "origin_lat_deg", "origin_lon_deg", "altitude_source"}) {
    EXPECT_TRUE(j["flight"].contains(key)) << key;
  }
  EXPECT_EQ(j["flight"]["altitude_source"], "pressure");
  ASSERT_FALSE(j["detections"].empty());
  for (const char* key : {"t_s", "lat_deg", "lon_deg", "x_m", "y_m", "z_m", "w_mps", "centre_x_m", "centre_y_m",
                          "radius_m"}) {
    EXPECT_TRUE(j["detections"][0].contains(key)) << key;
  }
  ASSERT_FALSE(j["climbs"].empty());
  for (const char* key : {"start_s", "end_s", "lat_deg", "lon_deg", "climb_mps", "gain_m", "drift_east_mps",
                          "drift_north_mps"}) {
    EXPECT_TRUE(j["climbs"][0].contains(key)) << key;
  }
  EXPECT_TRUE(j["wind"].contains("east_mps"));
  for (const char* key : {"climbs", "climbs_detected", "recall", "unconfirmed_per_hour"}) {
    EXPECT_TRUE(j["scores"].contains(key)) << key;
  }
  // Near Napret (46.2 N, 12.8 E): the origin is the first fix.
  EXPECT_NEAR(j["flight"]["origin_lat_deg"].get<double>(), 46.2097, 1e-3);
  EXPECT_NEAR(j["detections"][0]["lat_deg"].get<double>(), 46.2, 0.2);
}

TEST(CliIgc, TheSecondFlightOfAFileAndOneThatIsNotThere) {
  TempDir dir;
  const auto second = run_command(test::soarsim_exe() + " igc " + test::igc_data("flight_with_middle_landing.igc") + " --flight 2 --json",
                                  dir.path());
  ASSERT_EQ(second.status, 0) << second.err;
  EXPECT_GT(nlohmann::json::parse(second.out)["flight"]["start_s"].get<double>(), 3600.0);
  const auto third = run_command(test::soarsim_exe() + " igc " + test::igc_data("flight_with_middle_landing.igc") + " --flight 3 --out f.h5",
                                 dir.path());
  EXPECT_EQ(third.status, 2);
  EXPECT_NE(third.err.find("no flight 3 (the file holds 2 flights)"), std::string::npos) << third.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "f.h5"));
}

TEST(CliIgc, MalformedFileExitsTwoNamingTheLineAndWritesNothing) {
  TempDir dir;
  dir.write("bad.igc",
            "AXXX\nHFDTE090319\nB1200004612584N01249706EA0098801046\nB12000146125\n");
  const auto r = run_command(test::soarsim_exe() + " igc bad.igc --out f.h5 --scenario s.yaml", dir.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(test::line_count(r.err), 1) << r.err;
  EXPECT_TRUE(std::regex_search(r.err, std::regex("^soarsim: error: bad\\.igc:4: B record is 12 characters long")))
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "f.h5"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "s.yaml"));
  const auto missing = run_command(test::soarsim_exe() + " igc nowhere.igc", dir.path());
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("nowhere.igc: cannot be read"), std::string::npos) << missing.err;
  const auto signal = run_command(test::soarsim_exe() + " igc " + test::igc_data("napret.igc") + " --signal vario", dir.path());
  EXPECT_EQ(signal.status, 2);
}

bool has(hid_t file, const char* path) { return H5Lexists(file, path, H5P_DEFAULT) > 0; }

TEST(CliIgc, WritesAFlightFileInTheRunLayout) {
  TempDir dir;
  const auto r = run_command(test::soarsim_exe() + " igc " + test::igc_data("olsztyn.igc") + " --out f.h5", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const hid_t file = H5Fopen(dir.file("f.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  for (const char* path : {"/meta", "/uavs", "/uavs/0", "/uavs/0/t_s", "/uavs/0/z_m", "/uavs/0/mode", "/events",
                           "/events/thermal_detected", "/events/thermal_identified", "/detections", "/climbs"}) {
    EXPECT_TRUE(has(file, path)) << path;
  }
  EXPECT_GT(H5Aexists_by_name(file, "/meta", "origin_latitude_deg", H5P_DEFAULT), 0);
  H5Fclose(file);
}

TEST(CliIgc, TheScenarioOfTheDayLoadsAndRuns) {
  TempDir dir;
  const auto r = run_command(test::soarsim_exe() + " igc " + test::igc_data("napret.igc") + " --scenario day.yaml", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string yaml = test::read_text(dir.path() / "day.yaml");
  EXPECT_NE(yaml.find("origin: {latitude_deg:"), std::string::npos);
  EXPECT_GT(std::count(yaml.begin(), yaml.end(), '\n'), 20);
  const auto run = run_command(test::soarsim_exe() + " run day.yaml --out run.h5 --json", dir.path());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "run.h5"));
}

TEST(CliIgc, SustainedClimbZeroIsAlgorithmOneAsWrittenAndBadValuesAreRefused) {
  TempDir dir;
  const auto recall = [&](const std::string& option) {
    const auto r = run_command(test::soarsim_exe() + " igc " + test::igc_data("olsztyn.igc") + " --json" + option,
                               dir.path());
    EXPECT_EQ(r.status, 0) << r.err;
    return nlohmann::json::parse(r.out)["scores"]["recall"].get<double>();
  };
  const double written = recall(" --sustained-climb 0"), sustained = recall("");
  EXPECT_LT(written, 0.5);
  EXPECT_GE(sustained, 0.8);
  for (const char* bad : {"-1", "nan", "4000", "x"}) {
    const auto r = run_command(test::soarsim_exe() + " igc " + test::igc_data("olsztyn.igc") +
                                   " --sustained-climb " + bad, dir.path());
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find("--sustained-climb"), std::string::npos) << r.err;
  }
}

TEST(CliIgc, RealFlightsTabulatesEveryFlight) {
  TempDir dir;
  const auto r = run_command(test::soarsim_exe() + " real-flights " + test::igc_data("napret.igc") + " " +
                                 test::igc_data("flight_with_middle_landing.igc") + " --out t.md",
                             dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string table = test::read_text(dir.path() / "t.md");
  EXPECT_NE(table.find("| napret.igc | 1 of 1 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| flight_with_middle_landing.igc | 2 of 2 |"), std::string::npos) << table;
}

}  // namespace
}  // namespace soarsim
