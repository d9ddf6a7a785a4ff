// bench-rrt's OMPL benchmark logs (sim/experiments/ompl_benchmark_log.cpp): the
// layout of ompl::tools::Benchmark's, one file per class. The CTest
// OmplLog.ReadsAsOmplBenchmarkStatisticsDoes parses what soarsim writes.

#include "soarsim/sim/experiments/ompl_benchmark_log.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace soarsim::sim::experiments {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<BenchmarkPlanner> two_planners() {
  return {{"ours", {{"strategy", "sequential"}, {"algorithm", "rrt_star"}}, {}}, {"paper", {}, {}}};
}

std::vector<CaseRecord> two_runs() {
  std::vector<CaseRecord> records(2);
  for (CaseRecord& r : records) {
    r.case_class = "head-on";
    PlannerOutcome solved;
    solved.solved = solved.flyable = solved.separated = true;
    solved.wall_s = 0.25;
    solved.iterations = 812;
    solved.path_overhead = 0.02;
    solved.length_m = 4000.5;
    PlannerOutcome failed;
    failed.wall_s = 1.5;
    failed.iterations = 5000;
    r.outcomes = {solved, failed};
  }
  return records;
}

TEST(OmplBenchmarkLog, HasOmplsLayoutOneRunPerCase) {
  OmplLogContext context;
  context.host = "host";
  context.date = "2026-12-15 06:00:00 UTC";
  context.setup = "soarsim bench-rrt";
  context.cpu_info = "a CPU";
  const std::vector<std::string> l =
      lines_of(ompl_benchmark_log("head-on", two_planners(), two_runs(), context));
  const std::vector<std::string> head = {"OMPL version 1.5.2", "Experiment head-on", "0 experiment properties",
                                         "Running on host", "Starting at 2026-12-15 06:00:00 UTC", "<<<|",
                                         "soarsim bench-rrt", "|>>>", "<<<|", "a CPU", "|>>>",
                                         "1 is the random seed", "0 seconds per run", "0 MB per run",
                                         "2 runs per planner", "3.5 seconds spent to collect the data",
                                         "1 enum type"};
  ASSERT_GT(l.size(), head.size());
  for (std::size_t i = 0; i < head.size(); ++i) EXPECT_EQ(l[i], head[i]) << i;
  EXPECT_EQ(l[17].rfind("status|Unknown status|Invalid start|", 0), 0u);
  EXPECT_EQ(l[18], "2 planners");
  EXPECT_EQ(l[19], "ours");
  EXPECT_EQ(l[20], "2 common properties");
  EXPECT_EQ(l[21], "algorithm = rrt_star") << "sorted, as OMPL's";
  EXPECT_EQ(l[23], "8 properties for each run");
  EXPECT_EQ(l[24], "flyable BOOLEAN");
  EXPECT_EQ(l[31], "time REAL");
  EXPECT_EQ(l[32], "2 runs");
  EXPECT_EQ(l[33], "1; 812; 0.02; 1; 4000.5; 1; 6; 0.25; ");
  EXPECT_EQ(l[35], ".");
  EXPECT_EQ(l[36], "paper");
  EXPECT_EQ(l[37], "0 common properties");
  EXPECT_EQ(l[47], "2 runs");
  EXPECT_EQ(l[48], "0; 5000; ; 0; ; 0; 4; 1.5; ") << "unsolved: no length, no overhead; Timeout";
  EXPECT_EQ(l.back(), ".");
}

TEST(OmplBenchmarkLog, OneFilePerClassNamedAfterIt) {
  EXPECT_EQ(ompl_log_path("results/bench_rrt.log", "head-on"), "results/bench_rrt_head-on.log");
  EXPECT_EQ(ompl_log_path("out", "x"), "out_x");
  std::vector<CaseRecord> records = two_runs();
  records[1].case_class = "area-edge";
  const std::string file = ::testing::TempDir() + "/ompl_log_test/b.log";
  const std::vector<std::string> written = write_ompl_benchmark_logs(file, two_planners(), records, {});
  ASSERT_EQ(written.size(), 2u);
  EXPECT_EQ(written[0], ompl_log_path(file, "area-edge"));
  std::ifstream f(written[1]);
  std::string first, second;
  std::getline(f, first);
  std::getline(f, second);
  EXPECT_EQ(second, "Experiment head-on");
}

}  // namespace
}  // namespace soarsim::sim::experiments
