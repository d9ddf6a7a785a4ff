// The deconfliction benchmark (soarsim make-rrt-cases, bench-rrt) as library
// code: the generated cases, each planner's outcome on them, the statistics and
// the table.

#include "soarsim/sim/experiments/deconfliction_benchmark.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace soarsim::sim::experiments {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<GeneratedCase> three_cases() {
  ConflictCaseDesign design;
  design.count = 3;
  return generate_conflict_cases(design);
}

TEST(DeconflictionBenchmark, GeneratesTheCheckedInCasesFromTheirSeed) {
  const std::vector<GeneratedCase> cases = three_cases();
  ASSERT_EQ(cases.size(), 3u);
  const std::vector<ConflictKind> kinds = {ConflictKind::head_on, ConflictKind::crossing,
                                           ConflictKind::near_miss};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    EXPECT_EQ(cases[i].index, static_cast<int>(i));
    EXPECT_EQ(cases[i].kind, kinds[i]);
    const std::string path = std::string(SOARSIM_SOURCE_DIR) + "/scenarios/rrt_cases/" + cases[i].file_name;
    EXPECT_EQ(cases[i].text, read_text(path)) << path;
    EXPECT_TRUE(direct_paths_conflict(parse_conflict_case(cases[i].file_name, cases[i].text),
                                      ConflictCaseDesign{}.direct_horizon_s));
  }
}

TEST(DeconflictionBenchmark, OutcomesAndStatisticsAgree) {
  DeconflictionBenchmarkParams params;
  params.baseline_iterations = 30;  // the baseline's outcome is checked, not its quality
  std::vector<CaseRecord> records;
  for (const GeneratedCase& c : three_cases()) {
    records.push_back(benchmark_case(parse_conflict_case(c.file_name, c.text), params));
  }
  for (const CaseRecord& r : records) {
    EXPECT_TRUE(r.sequential.solved) << r.file;
    EXPECT_TRUE(r.sequential.flyable) << r.file;
    EXPECT_TRUE(r.sequential.separated) << r.file;
    for (const PlannerOutcome* o : {&r.sequential, &r.joint, &r.baseline}) {
      EXPECT_TRUE(o->solved || (!o->flyable && !o->separated)) << r.file;
      EXPECT_EQ(o->solved, o->path_overhead.has_value()) << r.file;
      EXPECT_GE(o->wall_s, 0.0);
    }
  }
  const DeconflictionStatistics s = deconfliction_statistics(records);
  for (const auto& [stats, planner] : {std::pair{&s.sequential, &CaseRecord::sequential},
                                       std::pair{&s.joint, &CaseRecord::joint},
                                       std::pair{&s.baseline, &CaseRecord::baseline}}) {
    int solved = 0, flyable = 0, separated = 0;
    for (const CaseRecord& r : records) {
      solved += (r.*planner).solved;
      flyable += (r.*planner).flyable;
      separated += (r.*planner).separated;
    }
    EXPECT_EQ(stats->cases, 3);
    EXPECT_EQ(stats->solved, solved);
    EXPECT_EQ(stats->flyable, flyable);
    EXPECT_EQ(stats->separated, separated);
    EXPECT_DOUBLE_EQ(stats->success_rate, solved / 3.0);
    EXPECT_DOUBLE_EQ(stats->separation_rate, separated / 3.0);
  }
}

PlannerOutcome outcome(bool solved, double wall_s, double overhead) {
  PlannerOutcome o;
  o.solved = o.flyable = solved;
  o.separated = solved && overhead < 0.5;
  o.wall_s = wall_s;
  if (solved) o.path_overhead = overhead;
  return o;
}

TEST(DeconflictionBenchmark, StatisticsMatchHandComputedValues) {
  std::vector<CaseRecord> records(4);
  const double wall_s[] = {1.0, 2.0, 3.0, 10.0};
  const bool solved[] = {true, true, false, true};
  const double overhead[] = {0.1, 0.6, 0.0, 0.2};
  for (std::size_t i = 0; i < 4; ++i) records[i].joint = outcome(solved[i], wall_s[i], overhead[i]);
  const PlannerStatistics s = planner_statistics(records, &CaseRecord::joint);
  EXPECT_EQ(s.cases, 4);
  EXPECT_EQ(s.solved, 3);
  EXPECT_EQ(s.separated, 2);
  EXPECT_DOUBLE_EQ(s.success_rate, 0.75);
  EXPECT_DOUBLE_EQ(s.separation_rate, 0.5);
  EXPECT_DOUBLE_EQ(s.mean_wall_s, 4.0);
  // Deviations -3, -2, -1, 6: squares 50, over n - 1 = 3.
  EXPECT_DOUBLE_EQ(s.std_wall_s, std::sqrt(50.0 / 3.0));
  EXPECT_DOUBLE_EQ(s.median_wall_s, 2.5);
  EXPECT_DOUBLE_EQ(s.p95_wall_s, 3.0 + 0.85 * 7.0);  // h = 0.95 * 3 = 2.85
  EXPECT_DOUBLE_EQ(s.mean_overhead, 0.3);            // over the solved cases only
}

TEST(DeconflictionBenchmark, NoCaseGivesZeroStatisticsAndOneCaseNoSpread) {
  EXPECT_EQ(planner_statistics({}, &CaseRecord::joint).success_rate, 0.0);
  std::vector<CaseRecord> one(1);
  one[0].baseline = outcome(false, 1.5, 0.0);
  const PlannerStatistics s = planner_statistics(one, &CaseRecord::baseline);
  EXPECT_DOUBLE_EQ(s.median_wall_s, 1.5);
  EXPECT_EQ(s.std_wall_s, 0.0);
  EXPECT_EQ(s.mean_overhead, 0.0);
}

TEST(DeconflictionBenchmark, TableAndJsonHaveEveryPlannerAndColumn) {
  std::vector<CaseRecord> records(2);
  for (CaseRecord& r : records) r.sequential = r.joint = outcome(true, 0.004, 0.025);
  const DeconflictionStatistics s = deconfliction_statistics(records);
  const std::string md = deconfliction_markdown_table(s);
  EXPECT_EQ(md.rfind("| planner | success | flyable | separated | mean_s | std_s | median_s | p95_s | overhead |\n"
                     "|---|---|---|---|---|---|---|---|---|\n",
                     0),
            0u);
  EXPECT_NE(md.find("| ours_sequential | 1.00 | 1.00 | 1.00 | 0.0040 | 0.0000 | 0.0040 | 0.0040 | 2.5 % |"),
            std::string::npos) << md;
  EXPECT_NE(md.find("| ours_joint | 1.00 |"), std::string::npos);
  EXPECT_NE(md.find("| baseline_rrtstar | 0.00 | 0.00 | 0.00 |"), std::string::npos);
  const nlohmann::json j = to_json(s);
  for (const char* planner : {"ours_sequential", "ours_joint", "baseline_rrtstar"}) {
    for (const char* key : {"cases", "success_rate", "flyable_rate", "separation_rate", "mean_s",
                            "std_s", "median_s", "p95_s", "mean_overhead"}) {
      EXPECT_TRUE(j[planner].contains(key)) << planner << " " << key;
    }
  }
}

}  // namespace
}  // namespace soarsim::sim::experiments
