// The deconfliction benchmark (soarsim bench-rrt) as library code: the planner
// list, each planner's outcome checked the same way, the statistics by class,
// the anytime curve and the tables; README's figures are results/bench_rrt.md's.

#include "soarsim/sim/experiments/deconfliction_benchmark.hpp"
#include "support/temp_dir.hpp"
#include "support/paths.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace soarsim::sim::experiments {
namespace {

std::vector<std::string> names_of(const std::vector<BenchmarkPlanner>& planners) {
  std::vector<std::string> names;
  for (const BenchmarkPlanner& p : planners) names.push_back(p.name);
  return names;
}

TEST(DeconflictionBenchmark, ThePlannerListIsOursFourWaysAndThePapers) {
  DeconflictionBenchmarkParams params;
  params.baseline_iterations = 1234;
  const std::vector<BenchmarkPlanner> planners = benchmark_planners(params);
  EXPECT_EQ(names_of(planners),
            (std::vector<std::string>{"ours_rrt_star", "ours_rrt_star_in_turn", "ours_rrt_shortcut", "ours_joint",
                                      "ours_rrt_star_long", "paper_rrtstar"}));
  using Setting = std::pair<std::string, std::string>;
  EXPECT_EQ(planners[0].settings[2], (Setting{"roundabout", "true"}));
  EXPECT_EQ(planners[1].settings[2], (Setting{"roundabout", "false"}));
  EXPECT_EQ(planners[4].name, kAnytimePlanner);  // the tree's curve: without the roundabout
  EXPECT_EQ(planners[4].settings[2], (Setting{"roundabout", "false"}));
  EXPECT_EQ(planners[4].settings.back(), (Setting{"rrt_star_improve_iterations", "3200"}));
  EXPECT_EQ(planners[4].settings[3], (Setting{"rrt_star_stall_iterations", "0"}));
  EXPECT_EQ(planners[5].settings.front(), (Setting{"iterations_per_uav", "1234"}));
  for (const BenchmarkPlanner& p : planners) EXPECT_TRUE(static_cast<bool>(p.solve)) << p.name;
}

std::vector<ConflictCase> first_cases(int n) {
  ConflictCaseDesign design;
  design.count = n;
  std::vector<ConflictCase> cases;
  for (const GeneratedCase& c : generate_conflict_cases(design)) cases.push_back(parse_conflict_case(c.file_name, c.text));
  return cases;
}

TEST(DeconflictionBenchmark, EveryPlannerIsCheckedTheSameWay) {
  DeconflictionBenchmarkParams params;
  params.baseline_iterations = 30;  // the baseline's outcome is checked, not its quality
  const std::vector<BenchmarkPlanner> planners = benchmark_planners(params);
  for (const ConflictCase& c : first_cases(3)) {
    const CaseRecord r = benchmark_case(c, planners);
    ASSERT_EQ(r.outcomes.size(), planners.size());
    EXPECT_EQ(r.case_class, c.case_class);
    EXPECT_GT(r.direct_length_m, 0.0);
    EXPECT_TRUE(r.outcomes[1].solved && r.outcomes[1].flyable && r.outcomes[1].separated) << r.file;
    for (const PlannerOutcome& o : r.outcomes) {
      EXPECT_TRUE(o.solved || (!o.flyable && !o.separated)) << r.file;
      EXPECT_EQ(o.solved, o.path_overhead.has_value()) << r.file;
      EXPECT_EQ(o.solved, o.length_m.has_value()) << r.file;
      EXPECT_GE(o.wall_s, 0.0);
    }
  }
}

TEST(DeconflictionBenchmark, OnTwoThreadsOnlyTheTimesChange) {
  DeconflictionBenchmarkParams params;
  params.dir = test::source_path("scenarios/rrt_cases");
  params.cases = 6;
  params.baseline_iterations = 100;
  const std::vector<BenchmarkPlanner> planners = benchmark_planners(params);
  const std::vector<CaseRecord> one = run_deconfliction_benchmark(params, planners);
  params.jobs = 2;
  const std::vector<CaseRecord> two = run_deconfliction_benchmark(params, planners);
  ASSERT_EQ(one.size(), 6u);
  ASSERT_EQ(two.size(), one.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(two[i].file, one[i].file);
    ASSERT_EQ(two[i].outcomes.size(), one[i].outcomes.size());
    for (std::size_t k = 0; k < one[i].outcomes.size(); ++k) {
      const PlannerOutcome &a = one[i].outcomes[k], &b = two[i].outcomes[k];
      EXPECT_EQ(b.solved, a.solved) << one[i].file << " " << planners[k].name;
      EXPECT_EQ(b.separated, a.separated);
      EXPECT_EQ(b.flyable, a.flyable);
      EXPECT_EQ(b.path_overhead, a.path_overhead) << one[i].file << " " << planners[k].name;
      EXPECT_EQ(b.iterations, a.iterations);
      EXPECT_EQ(b.failure, a.failure);
    }
  }
}

TEST(DeconflictionBenchmark, ScoreMeasuresOverheadAgainstTheDirectLengths) {
  ConflictCase c = first_cases(1).front();
  const std::vector<double> direct_m = direct_lengths_m(c);
  ASSERT_EQ(direct_m.size(), 2u);
  // A head-on case: about 2000 m each, ending within the goal radius.
  for (const double l : direct_m) EXPECT_NEAR(l, 2000.0 - c.problem.goal_radius_m, 20.0);
  PlannerRun run;
  run.solved = true;
  for (const planner::DeconflictionUav& u : c.problem.uavs) {
    const planner::TimedState s = u.start;
    planner::TimedState e = s;
    e.position_m.x() += 1.1 * direct_m[0] * std::cos(s.heading_rad);
    e.position_m.y() += 1.1 * direct_m[0] * std::sin(s.heading_rad);
    run.trajectories.push_back({s, e});
  }
  const PlannerOutcome o = score(c.problem, run, 0.5, {direct_m[0], direct_m[0]});
  EXPECT_TRUE(o.solved);
  EXPECT_FALSE(o.flyable) << "one straight jump is not flyable";
  EXPECT_NEAR(*o.path_overhead, 0.1, 1e-9);
  EXPECT_NEAR(*o.length_m, 2.2 * direct_m[0], 1e-6);
  run.trajectories.pop_back();
  EXPECT_FALSE(score(c.problem, run, 0.5, direct_m).solved) << "a trajectory per UAV, or nothing";
}

PlannerOutcome outcome(bool solved, double wall_s, double overhead) {
  PlannerOutcome o;
  o.solved = o.flyable = solved;
  o.separated = solved && overhead < 0.5;
  o.wall_s = wall_s;
  o.iterations = static_cast<std::int64_t>(wall_s * 100);
  if (solved) o.path_overhead = overhead;
  return o;
}

TEST(DeconflictionBenchmark, StatisticsMatchHandComputedValues) {
  std::vector<CaseRecord> records(4);
  const double wall_s[] = {1.0, 2.0, 3.0, 10.0};
  const bool solved[] = {true, true, false, true};
  const double overhead[] = {0.1, 0.6, 0.0, 0.2};
  for (std::size_t i = 0; i < 4; ++i) records[i].outcomes = {outcome(solved[i], wall_s[i], overhead[i])};
  const PlannerStatistics s = planner_statistics(records, 0, "p");
  EXPECT_EQ(s.planner, "p");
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
  EXPECT_DOUBLE_EQ(s.mean_iterations, 400.0);
}

TEST(DeconflictionBenchmark, NoCaseGivesZeroStatisticsAndOneCaseNoSpread) {
  EXPECT_EQ(planner_statistics({}, 0, "p").success_rate, 0.0);
  std::vector<CaseRecord> one(1);
  one[0].outcomes = {outcome(false, 1.5, 0.0)};
  const PlannerStatistics s = planner_statistics(one, 0, "p");
  EXPECT_DOUBLE_EQ(s.median_wall_s, 1.5);
  EXPECT_EQ(s.std_wall_s, 0.0);
  EXPECT_EQ(s.mean_overhead, 0.0);
}

std::vector<CaseRecord> two_classes() {
  std::vector<CaseRecord> records(3);
  records[0].case_class = "head-on";
  records[1].case_class = "area-edge";
  records[2].case_class = "head-on";
  for (CaseRecord& r : records) r.outcomes = {outcome(true, 0.004, 0.025), outcome(false, 1.0, 0.0)};
  records[1].outcomes[0] = outcome(false, 0.002, 0.0);
  return records;
}

TEST(DeconflictionBenchmark, StatisticsAreByClassInNameOrderThenOverall) {
  const std::vector<std::string> names = {"a", "b"};
  const DeconflictionStatistics s = deconfliction_statistics(two_classes(), names);
  ASSERT_EQ(s.classes.size(), 2u);
  EXPECT_EQ(s.classes[0].case_class, "area-edge");
  EXPECT_EQ(s.classes[0].cases, 1);
  EXPECT_EQ(s.classes[1].case_class, "head-on");
  EXPECT_EQ(s.classes[1].planners[0].solved, 2);
  EXPECT_EQ(s.overall.case_class, "overall");
  EXPECT_EQ(s.overall.cases, 3);
  EXPECT_EQ(s.overall.planners[0].solved, 2);
  EXPECT_EQ(s.overall.planners[1].planner, "b");
}

TEST(DeconflictionBenchmark, TheAnytimeCurveCountsIterationsFromTheFirstSolution) {
  std::vector<CaseRecord> records(3);
  for (CaseRecord& r : records) r.direct_length_m = 1000.0;
  records[0].outcomes = {outcome(true, 0.1, 0.1)};
  records[0].outcomes[0].progress = {{300, 1100.0}, {340, 1050.0}, {600, 1020.0}};
  records[1].outcomes = {outcome(true, 0.1, 0.1)};
  records[1].outcomes[0].progress = {{10, 1200.0}};
  records[2].outcomes = {outcome(false, 0.1, 0.0)};  // unsolved: left out
  const std::vector<AnytimeRow> curve = anytime_curve(records, 0);
  ASSERT_EQ(curve.size(), anytime_iterations().size());
  EXPECT_EQ(curve[0].iterations_after_first, 0);
  EXPECT_EQ(curve[0].cases, 2);
  EXPECT_NEAR(curve[0].mean_overhead, (0.1 + 0.2) / 2, 1e-12);
  EXPECT_EQ(curve[1].iterations_after_first, 50);
  EXPECT_NEAR(curve[1].mean_overhead, (0.05 + 0.2) / 2, 1e-12);
  EXPECT_EQ(curve[4].iterations_after_first, 400);
  EXPECT_NEAR(curve[4].mean_overhead, (0.02 + 0.2) / 2, 1e-12);
  EXPECT_EQ(anytime_curve({}, 0).front().cases, 0);
}

TEST(DeconflictionBenchmark, TablesAndJsonHaveEveryClassPlannerAndColumn) {
  const std::vector<std::string> names = {"ours_rrt_star", "paper_rrtstar"};
  const DeconflictionStatistics s = deconfliction_statistics(two_classes(), names);
  const std::string md = deconfliction_markdown_table(s.classes[1]);
  EXPECT_EQ(md.rfind("| planner | cases | success | flyable | separated | mean_s | std_s | median_s | p95_s | "
                     "overhead | iterations |\n|---|---|---|---|---|---|---|---|---|---|---|\n",
                     0),
            0u);
  EXPECT_NE(md.find("| ours_rrt_star | 2 | 1.00 | 1.00 | 1.00 | 0.0040 | 0.0000 | 0.0040 | 0.0040 | 2.5 % | 0 |"),
            std::string::npos) << md;
  EXPECT_NE(md.find("| paper_rrtstar | 2 | 0.00 | 0.00 | 0.00 | 1.0000 | 0.0000 | 1.0000 | 1.0000 | - | 100 |"),
            std::string::npos) << "no overhead measured: -";
  const std::string by_class = deconfliction_class_table(s);
  EXPECT_NE(by_class.find("| area-edge | ours_rrt_star | 1 | 0.00 |"), std::string::npos) << by_class;
  EXPECT_NE(by_class.find("| overall | paper_rrtstar | 3 |"), std::string::npos) << by_class;
  const std::vector<AnytimeRow> anytime = {{0, 2, 0.031}};
  EXPECT_NE(anytime_markdown_table(anytime).find("| 0 | 2 | 3.10 % |"), std::string::npos);
  EXPECT_NE(anytime_markdown_table(std::vector<AnytimeRow>{{50, 0, 0.0}}).find("| 50 | 0 | - |"), std::string::npos);
  const nlohmann::json j = to_json(s, anytime);
  for (const char* c : {"area-edge", "head-on"}) {
    for (const std::string& planner : names) {
      for (const char* key : {"cases", "success_rate", "flyable_rate", "separation_rate", "mean_s", "std_s",
                              "median_s", "p95_s", "mean_overhead", "mean_iterations"}) {
        EXPECT_TRUE(j["classes"][c][planner].contains(key)) << c << " " << planner << " " << key;
        EXPECT_TRUE(j["overall"][planner].contains(key)) << planner << " " << key;
      }
    }
  }
  EXPECT_EQ(j["anytime"]["planner"], "ours_rrt_star_long");
  EXPECT_EQ(j["anytime"]["points"][0]["cases"], 2);
}

/// The text between the overall table's markers, or a note that they are missing.
std::string overall_block(const std::string& text) {
  const std::size_t b = text.find(kOverallTableBegin);
  const std::size_t e = text.find(kOverallTableEnd);
  if (b == std::string::npos || e == std::string::npos || e < b) return "(markers not found)";
  return text.substr(b + kOverallTableBegin.size(), e - b - kOverallTableBegin.size());
}

TEST(DeconflictionBenchmark, ReadmeFiguresAreResultsBenchRrt) {
  const std::string results = overall_block(test::read_text(test::source_path("results/bench_rrt.md")));
  EXPECT_NE(results, "(markers not found)");
  EXPECT_EQ(overall_block(test::read_text(test::source_path("README.md"))), results)
      << "README.md's bench-rrt table differs from results/bench_rrt.md's; copy it with "
         "scripts/update-readme-results.sh (scripts/reproduce.sh does)";
}

}  // namespace
}  // namespace soarsim::sim::experiments
