#include "soarsim/sim/run_output.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "soarsim/sim/schema.hpp"
#include "support/temp_dir.hpp"

namespace soarsim::sim {
namespace {

std::vector<double> read_doubles(hid_t file, const char* path) {
  const hid_t set = H5Dopen2(file, path, H5P_DEFAULT);
  EXPECT_GE(set, 0) << path;
  const hid_t space = H5Dget_space(set);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  std::vector<double> v(static_cast<std::size_t>(n));
  if (n > 0) H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(space);
  H5Dclose(set);
  return v;
}

double read_attribute(hid_t file, const char* object, const char* name) {
  double v = std::numeric_limits<double>::quiet_NaN();
  const hid_t attr = H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT);
  EXPECT_GE(attr, 0) << object << " " << name;
  H5Aread(attr, H5T_NATIVE_DOUBLE, &v);
  H5Aclose(attr);
  return v;
}

bool exists(hid_t file, const char* path) { return H5Lexists(file, path, H5P_DEFAULT) > 0; }

/// The schema's path for UAV 0 ("/uavs/<id>" -> "/uavs/0").
std::string concrete(std::string path) {
  const std::size_t at = path.find("<id>");
  if (at != std::string::npos) path.replace(at, 4, "0");
  return path;
}

std::vector<std::string> compound_members(hid_t file, const std::string& path) {
  std::vector<std::string> names;
  const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  if (set < 0) return names;
  const hid_t type = H5Dget_type(set);
  for (int i = 0; i < H5Tget_nmembers(type); ++i) {
    char* name = H5Tget_member_name(type, static_cast<unsigned>(i));
    names.emplace_back(name);
    H5free_memory(name);
  }
  H5Tclose(type);
  H5Dclose(set);
  return names;
}

// Every object and field of the schema is in the file, as its layout says.
void expect_schema_layout(hid_t f) {
  for (const ObjectSchema& o : run_file_schema()) {
    const std::string path = concrete(o.path);
    ASSERT_TRUE(exists(f, path.c_str())) << path;
    std::vector<std::string> expected;
    for (const FieldInfo& field : o.fields) expected.emplace_back(field.name);
    if (o.layout == Layout::table) {
      EXPECT_EQ(compound_members(f, path), expected) << path;
      continue;
    }
    for (const std::string& name : expected) {
      if (o.layout == Layout::arrays) {
        EXPECT_TRUE(exists(f, (path + "/" + name).c_str())) << path << "/" << name;
      } else {
        EXPECT_GT(H5Aexists_by_name(f, path.c_str(), name.c_str(), H5P_DEFAULT), 0) << path << "@" << name;
      }
    }
  }
}

TEST(RunOutput, WritesTheDocumentedLayout) {
  test::TempDir dir;
  const Scenario s = resolve_scenario(
      parse_scenario_text("out.yaml",
                          "environment: {origin: {latitude_deg: 37.4, longitude_deg: -6.0}}\n"
                          "uavs: {count: 2, z_m: 900}\npois: {count: 5}\n",
                          {{"thermals.radius_m", "90"}}),  // a setting: /meta settings too
      {});
  const RunResult r = Engine(s).run();
  const std::string path = dir.file("nested/run.h5");
  write_run_file(path, s, r);

  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  expect_schema_layout(f);
  EXPECT_TRUE(exists(f, "/uavs/1/z_m"));
  std::vector<double> z, t;
  for (const TrackSample& k : r.log.tracks[0]) z.push_back(k.z_m);
  for (const TrackSample& k : r.log.tracks[1]) t.push_back(k.t_s);
  EXPECT_EQ(read_doubles(f, "/uavs/0/z_m"), z);
  EXPECT_EQ(read_doubles(f, "/uavs/1/t_s"), t);
  EXPECT_EQ(read_attribute(f, "/summary", "mission_complete"), 1.0);
  EXPECT_EQ(read_attribute(f, "/summary", "elapsed_s"), r.summary.elapsed_s);
  EXPECT_EQ(read_attribute(f, "/summary", "pois_total"), 5.0);
  EXPECT_EQ(read_attribute(f, "/summary", "pois_visited"), 5.0);
  EXPECT_EQ(read_attribute(f, "/summary", "min_altitude_m"), r.summary.min_altitude_m);
  EXPECT_GE(read_attribute(f, "/summary", "wall_s"), 0.0);
  EXPECT_EQ(read_attribute(f, "/meta", "seed"), 1.0);
  EXPECT_DOUBLE_EQ(read_attribute(f, "/meta", "origin_latitude_deg"), 37.4);
  H5Fclose(f);
  // No temporary file is left next to it.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path() / "nested")) {
    ++files;
    EXPECT_EQ(e.path().filename(), "run.h5");
  }
  EXPECT_EQ(files, 1);
}

TEST(RunOutput, ASummaryReadsBackAsItWasWritten) {
  test::TempDir dir;
  const Scenario s = resolve_scenario(parse_scenario_text("out.yaml", "uavs: {count: 2, z_m: 900}\npois: {count: 5}\n"), {});
  const RunResult r = Engine(s).run();
  write_run_file(dir.file("run.h5"), s, r);
  const std::optional<RunSummary> back = read_run_summary(dir.file("run.h5"));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(to_json(*back).dump(), [&] {
    nlohmann::json j = to_json(r.summary);
    j["per_uav"] = nlohmann::json::array();  // read_run_summary reads the scalar keys
    return j.dump();
  }());
}

TEST(RunOutput, AFailedWriteLeavesNothingBehind) {
  test::TempDir dir;
  const std::string path = dir.file("run.h5");
  EXPECT_THROW(write_atomically(path,
                                [](const std::string& temporary) {
                                  std::ofstream(temporary) << "partial";
                                  throw std::runtime_error("disk full");
                                }),
               std::runtime_error);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(RunOutput, AFailedWriteKeepsTheOldFile) {
  test::TempDir dir;
  const std::string path = dir.write("run.h5", "old");
  EXPECT_THROW(write_atomically(path, [](const std::string&) { throw std::runtime_error("x"); }),
               std::runtime_error);
  std::ifstream in(path);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "old");
}

}  // namespace
}  // namespace soarsim::sim
