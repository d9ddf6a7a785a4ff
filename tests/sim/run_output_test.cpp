#include "soarsim/sim/run_output.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <vector>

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

TEST(RunOutput, WritesTheDocumentedLayout) {
  test::TempDir dir;
  const Scenario s = resolve_scenario(
      parse_scenario_text("out.yaml", "uavs: {count: 2, z_m: 900}\npois: {count: 5}\n"), {});
  const RunResult r = Engine(s).run();
  const std::string path = dir.file("nested/run.h5");
  write_run_file(path, s, r);

  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  for (const char* p : {"/meta", "/uavs/0/t_s", "/uavs/0/x_m", "/uavs/0/y_m", "/uavs/0/z_m",
                        "/uavs/0/heading_rad", "/uavs/0/mode", "/uavs/1/z_m", "/pois/x_m",
                        "/pois/y_m", "/pois/visit_t_s", "/pois/visitor", "/events/poi_visited",
                        "/events/uav_failed", "/summary", "/summary/per_uav"}) {
    EXPECT_TRUE(exists(f, p)) << p;
  }
  EXPECT_EQ(read_doubles(f, "/uavs/0/z_m"), r.log.tracks[0].z_m);
  EXPECT_EQ(read_doubles(f, "/uavs/1/t_s"), r.log.tracks[1].t_s);
  EXPECT_EQ(read_attribute(f, "/summary", "mission_complete"), 1.0);
  EXPECT_EQ(read_attribute(f, "/summary", "elapsed_s"), r.summary.elapsed_s);
  EXPECT_EQ(read_attribute(f, "/summary", "pois_total"), 5.0);
  EXPECT_EQ(read_attribute(f, "/summary", "pois_visited"), 5.0);
  EXPECT_EQ(read_attribute(f, "/summary", "min_altitude_m"), r.summary.min_altitude_m);
  EXPECT_GE(read_attribute(f, "/summary", "wall_s"), 0.0);
  EXPECT_EQ(read_attribute(f, "/meta", "seed"), 1.0);
  EXPECT_GT(H5Aexists_by_name(f, "/meta", "scenario_yaml", H5P_DEFAULT), 0);
  EXPECT_GT(H5Aexists_by_name(f, "/meta", "soarsim_version", H5P_DEFAULT), 0);
  H5Fclose(f);
  // No temporary file is left next to it.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path() / "nested")) {
    ++files;
    EXPECT_EQ(e.path().filename(), "run.h5");
  }
  EXPECT_EQ(files, 1);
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
