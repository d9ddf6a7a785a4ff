#include "soarsim/sim/run_file.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "soarsim/sim/run_output.hpp"
#include "support/same_records.hpp"
#include "support/scenario_text.hpp"
#include "support/temp_dir.hpp"

namespace soarsim::sim {
namespace {

using test::same_records;

// Thermals, detections, climbs, two UAVs meeting: most event kinds have rows.
const std::string kBusyRun = R"(
simulation: {seed: 4, duration_limit_s: 900}
environment: {width_m: 1500, height_m: 1500, origin: {latitude_deg: 37.4, longitude_deg: -6.0, altitude_m: 10}}
uavs: {count: 3, z_m: 600}
pois: {count: 6}
)";

std::string message_of(const std::string& path) {
  try {
    (void)read_run_file(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(RunFile, WhatIsReadBackIsWhatTheRunHeld) {
  const test::TempDir dir;
  const Scenario s = test::scenario(kBusyRun);
  const RunResult result = Engine(s).run();
  write_run_file(dir.file("run.h5"), s, result);
  const RunFile held = run_file_of(s, result);
  const RunFile read = read_run_file(dir.file("run.h5"));

  EXPECT_EQ(read.meta.scenario_yaml, held.meta.scenario_yaml);
  EXPECT_EQ(read.meta.seed, 4u);
  ASSERT_TRUE(read.origin.has_value());
  EXPECT_EQ(read.origin->origin_latitude_deg, 37.4);
  EXPECT_EQ(to_json(read.summary), to_json(held.summary));
  EXPECT_EQ(read.summary.per_uav.size(), 3u);
  EXPECT_TRUE(test::same_tracks(read.log, held.log));
  EXPECT_TRUE(test::same_events(read.log, held.log));
  EXPECT_TRUE(same_records(read.log.thermal_track, held.log.thermal_track));
  EXPECT_TRUE(same_records(read.pois, held.pois));
  EXPECT_TRUE(same_records(read.thermals, held.thermals));
  // Not an empty comparison: the run has rows where it matters.
  EXPECT_GT(read.log.tracks[0].size(), 100u);
  EXPECT_GT(read.log.events.of<PoiVisitedEvent>().size(), 0u);
  EXPECT_GT(read.log.events.of<ThermalDetectedEvent>().size(), 0u);
  EXPECT_GT(read.thermals.size(), 0u);
}

TEST(RunFile, AFileThatIsNotARunIsAnErrorNamingItAndWhatIsMissing) {
  const test::TempDir dir;
  EXPECT_NE(message_of(dir.file("none.h5")).find("none.h5: no such file"), std::string::npos);
  const std::string text = dir.write("text.h5", "not HDF5\n");
  EXPECT_NE(message_of(text).find("not an HDF5 file"), std::string::npos);
  const Scenario s = test::scenario(kBusyRun);
  thermals::truth::ThermalField field(s.thermals.field, s.initial_thermals, s.field_seed());
  write_field_file(dir.file("field.h5"), s, field, 0.0, 600.0);
  const std::string field_message = message_of(dir.file("field.h5"));
  EXPECT_NE(field_message.find("field.h5: /summary"), std::string::npos) << field_message;
}

TEST(RunFile, AFileMissingADatasetNamesIt) {
  const test::TempDir dir;
  const Scenario s = test::scenario(R"(
simulation: {duration_limit_s: 20}
uavs: {list: [{x_m: 100, y_m: 100, z_m: 900}]}
pois: {list: [{x_m: 1900, y_m: 1900}]}
)");
  const RunResult result = Engine(s).run();
  write_run_file(dir.file("run.h5"), s, result);
  ASSERT_EQ(std::system(("h5copy -i " + dir.file("run.h5") + " -o " + dir.file("cut.h5") +
                         " -s /meta -d /meta && h5copy -i " + dir.file("run.h5") + " -o " + dir.file("cut.h5") +
                         " -s /summary -d /summary")
                            .c_str()),
            0);
  const std::string m = message_of(dir.file("cut.h5"));
  EXPECT_NE(m.find("cut.h5: /uavs/0/t_s: missing"), std::string::npos) << m;
}

}  // namespace
}  // namespace soarsim::sim
