// soarsim table's statistics on exact cases, its pairing, and its errors.

#include "soarsim/sim/sweep_table.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/temp_dir.hpp"

namespace soarsim::sim {
namespace {

TEST(SweepTable, StatisticsOnAnExactCase) {
  const Statistic s = statistic_of({1.0, 2.0, 3.0, 4.0});
  EXPECT_EQ(s.n, 4u);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_NEAR(s.sd, 1.2909944487, 1e-9);
  // t(3) 97.5 % quantile 3.182446305; half width 3.1824 * 1.2910 / 2.
  EXPECT_NEAR(s.ci_low, 2.5 - 2.05426026, 1e-6);
  EXPECT_NEAR(s.ci_high, 2.5 + 2.05426026, 1e-6);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  const Statistic one = statistic_of({7.0});
  EXPECT_DOUBLE_EQ(one.mean, 7.0);
  EXPECT_TRUE(std::isnan(one.sd));
  EXPECT_TRUE(std::isnan(one.ci_low));
}

/// A summary.csv with two swept keys (one a list value, quoted), two UAV counts, two runs.
std::string sweep_folder(const test::TempDir& dir) {
  std::string csv = "run,thermals.radius_m,thermals.peak_mps,mission_complete,elapsed_s,uavs,file\n";
  int index = 0;
  for (const char* radius : {"80", "150"}) {
    for (const char* uavs : {"1", "2"}) {
      for (int run = 0; run < 2; ++run) {
        const double elapsed = (std::string(radius) == "80" ? 100.0 : 90.0) + 10.0 * run + (std::string(uavs) == "2" ? -50.0 : 0.0);
        const int i = index++;
        csv += std::to_string(i) + "," + radius + ",\"[2, 3]\",1," + std::to_string(elapsed) + "," + uavs +
               ",p00" + std::to_string(i / 4) + "_uavs" + uavs + "_run000" + std::to_string(run) + ".h5\n";
      }
    }
  }
  dir.write("summary.csv", csv);
  return dir.path().string();
}

TEST(SweepTable, GroupsInTheSweepsOrderAndPairsRunsWithTheirReference) {
  test::TempDir dir;
  const SweepTable t = read_sweep_table(sweep_folder(dir));
  EXPECT_EQ(t.swept, (std::vector<std::string>{"thermals.radius_m", "thermals.peak_mps"}));
  EXPECT_EQ(t.rows[0][2], "[2, 3]");
  TableRequest q;
  q.by = {"thermals.radius_m", "uavs"};
  q.metrics = {"elapsed_s"};
  q.against = {{"thermals.radius_m", "80"}};
  const TableResult r = tabulate(t, q);
  ASSERT_EQ(r.groups.size(), 4u);
  EXPECT_EQ(r.groups[0].group, (std::vector<std::string>{"80", "1"}));
  EXPECT_DOUBLE_EQ(r.groups[0].stat.mean, 105.0);
  EXPECT_EQ(r.groups[2].group, (std::vector<std::string>{"150", "1"}));
  ASSERT_EQ(r.differences.size(), 2u);  // the reference itself is left out
  EXPECT_EQ(r.differences[0].group, (std::vector<std::string>{"150", "1"}));
  EXPECT_EQ(r.differences[0].stat.n, 2u);
  EXPECT_DOUBLE_EQ(r.differences[0].stat.mean, -10.0);
  EXPECT_DOUBLE_EQ(r.differences[0].stat.sd, 0.0);  // paired: the run-to-run spread cancels
  EXPECT_NE(table_markdown(r).find("Paired differences from thermals.radius_m=80"), std::string::npos);
  EXPECT_NE(table_csv(r).find("difference from thermals.radius_m=80,150,1,elapsed_s,2,-10,0,-10,-10,-10"),
            std::string::npos)
      << table_csv(r);
}

TEST(SweepTable, DefaultsAreTheSweptKeysAndUavs) {
  test::TempDir dir;
  TableRequest q;
  q.metrics = {"elapsed_s"};
  const TableResult r = tabulate(read_sweep_table(sweep_folder(dir)), q);
  EXPECT_EQ(r.by, (std::vector<std::string>{"thermals.radius_m", "thermals.peak_mps", "uavs"}));
}

TEST(SweepTable, RunsWithoutAValueAreLeftOutOfItsStatistics) {
  // wind_estimate_error_mps is NaN in a run that made no estimate.
  test::TempDir dir;
  dir.write("summary.csv",
            "run,atmosphere.wind.speed_mps,mission_complete,wind_estimate_error_mps,uavs,file\n"
            "0,3,1,0.5,1,a.h5\n1,3,1,nan,1,b.h5\n2,3,0,0.25,1,c.h5\n");
  TableRequest q;
  q.metrics = {"wind_estimate_error_mps"};
  const TableResult r = tabulate(read_sweep_table(dir.path().string()), q);
  ASSERT_EQ(r.groups.size(), 1u);
  EXPECT_EQ(r.groups[0].stat.n, 2u);
  EXPECT_DOUBLE_EQ(r.groups[0].stat.mean, 0.375);
}

TEST(SweepTable, BadRequestsAreErrors) {
  test::TempDir dir;
  const SweepTable t = read_sweep_table(sweep_folder(dir));
  const auto message = [&](TableRequest q) {
    try {
      tabulate(t, q);
    } catch (const SweepTableError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({{"nope"}, {"elapsed_s"}, {}}).find("--by: no column nope"), std::string::npos);
  EXPECT_NE(message({{"uavs"}, {"file"}, {}}).find("--metrics: file is not a number"), std::string::npos);
  EXPECT_NE(message({{"uavs"}, {"elapsed_s"}, {{"thermals.radius_m", "80"}}}).find("must be one of the --by"),
            std::string::npos);
  EXPECT_NE(message({{"thermals.radius_m"}, {"elapsed_s"}, {{"thermals.radius_m", "99"}}}).find("no run has"),
            std::string::npos);
  test::TempDir empty;
  EXPECT_THROW(read_sweep_table(empty.path().string()), SweepTableError);
}

}  // namespace
}  // namespace soarsim::sim
