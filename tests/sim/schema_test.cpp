#include "soarsim/sim/schema.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "soarsim/sim/run_digest.hpp"
#include "soarsim/sim/summary.hpp"
#include "support/temp_dir.hpp"
#include "support/paths.hpp"

namespace soarsim::sim {
namespace {

/// The text between README's markers around the run-file table.
std::string readme_table() {
  const std::string text = test::read_text(test::source_path("README.md"));
  const std::string begin = "<!-- soarsim schema --markdown: begin -->\n";
  const std::string end = "<!-- soarsim schema --markdown: end -->";
  const std::size_t b = text.find(begin);
  const std::size_t e = text.find(end);
  if (b == std::string::npos || e == std::string::npos || e < b) return "(markers not found)";
  return text.substr(b + begin.size(), e - b - begin.size());
}

TEST(Schema, ReadmeRunFileTableIsTheSchema) {
  EXPECT_EQ(readme_table(), to_markdown(run_file_schema()))
      << "README.md's run-file table differs from `soarsim schema --markdown`; "
         "regenerate it with scripts/update-readme-schema.sh";
}

TEST(Schema, EveryObjectHasAUniquePathAndUniqueFieldNames) {
  std::set<std::string> paths;
  for (const ObjectSchema& o : run_file_schema()) {
    EXPECT_TRUE(paths.insert(o.path).second) << o.path;
    std::set<std::string_view> names;
    for (const FieldInfo& f : o.fields) EXPECT_TRUE(names.insert(f.name).second) << o.path << " " << f.name;
    EXPECT_FALSE(o.fields.empty()) << o.path;
  }
  // Every event table the log holds is in the schema.
  EXPECT_TRUE(paths.contains("/events/rrt_resolution"));
  EXPECT_TRUE(paths.contains("/events/plan_deferred"));
  EXPECT_TRUE(paths.contains("/events/thermal_points_expired"));
}

TEST(Schema, WallClockValuesAreMarkedWhereverTheyAre) {
  const auto& s = run_file_schema();
  const FieldInfo* wall_us = find_field(s, "/events/rrt_resolution", "wall_us");
  ASSERT_NE(wall_us, nullptr);
  EXPECT_TRUE(wall_us->wall_clock);
  ASSERT_NE(find_field(s, "/summary", "planner_p99_us"), nullptr);
  EXPECT_TRUE(find_field(s, "/summary", "planner_p99_us")->wall_clock);
  EXPECT_TRUE(find_field(s, "/profile", "integrate_s")->wall_clock);
  EXPECT_FALSE(find_field(s, "/summary", "elapsed_s")->wall_clock);
  // A numbered UAV group matches the schema's <id>.
  ASSERT_NE(find_field(s, "/uavs/12", "z_m"), nullptr);
  EXPECT_EQ(find_field(s, "/uavs/12", "nope"), nullptr);
  EXPECT_TRUE(find_field(s, "/meta", "soarsim_build")->provenance);
  // The summary's wall-clock keys come from the same list.
  EXPECT_EQ(wall_clock_summary_keys(), (std::vector<std::string>{"wall_s", "planner_median_us", "planner_p99_us"}));
}

TEST(Schema, EnumFieldsListTheirNames) {
  const FieldInfo* method = find_field(run_file_schema(), "/events/rrt_resolution", "method");
  ASSERT_NE(method, nullptr);
  ASSERT_EQ(method->enum_names.size(), 7u);
  EXPECT_EQ(method->enum_names[1], "sequential_reversed");
  EXPECT_EQ(method->enum_names[6], "roundabout");  // new methods go at the end: old files keep their codes
  const nlohmann::json j = to_json(run_file_schema());
  ASSERT_TRUE(j.is_array());
  EXPECT_EQ(j.front()["path"], "/meta");
}

}  // namespace
}  // namespace soarsim::sim
