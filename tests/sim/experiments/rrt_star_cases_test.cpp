// Our RRT* on the benchmark's own conflict cases (scenarios/rrt_cases), where
// results/bench_rrt.md measures it: what the glide bound, the polish of the
// solution, the reverse order and the roundabout each change.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "soarsim/planner/deconfliction.hpp"
#include "soarsim/sim/conflict_case.hpp"
#include "support/paths.hpp"

namespace soarsim::sim {
namespace {

ConflictCase rrt_star_case(int k) {
  char name[64];
  std::snprintf(name, sizeof name, "scenarios/rrt_cases/case_%03d.yaml", k);
  ConflictCase c = load_conflict_case(test::source_path(name));
  c.params.algorithm = planner::DeconflictionAlgorithm::rrt_star;
  c.params.roundabout = false;  // the tree, planned in turn (the roundabout's own tests below)
  return c;
}

double total_m(const std::vector<double>& v) {
  double sum = 0.0;
  for (const double x : v) sum += x;
  return sum;
}

void expect_good(const ConflictCase& c, const planner::DeconflictionResult& r) {
  ASSERT_EQ(r.status, planner::DeconflictionStatus::solved);
  for (const planner::Trajectory& t : r.trajectories) {
    EXPECT_TRUE(planner::check_flyable(t, c.problem).flyable);
    for (const planner::TimedState& s : t) ASSERT_GE(s.position_m.z(), c.problem.glider.min_altitude_m);
  }
  EXPECT_GE(planner::min_separation(r.trajectories, c.problem.others, c.problem.separation),
            c.problem.separation.horizontal_m);
}

TEST(RrtStarCases, ALowCrossingIsFoundWithinTheGlideWithoutRestarts) {
  // Case 162: two UAVs 42 m above the minimum cross 450 m on. Sampling the
  // whole box, the tree restarted four times and took 3,792 iterations; with
  // samples and nodes kept within the glide it takes well under one budget.
  const ConflictCase c = rrt_star_case(162);
  const planner::DeconflictionResult r = planner::deconflict(c.problem, c.params, c.seed);
  expect_good(c, r);
  EXPECT_LT(r.iterations, c.params.restart_iterations);
}

TEST(RrtStarCases, ALowHeadOnDetourIsShortcutAndRelaxedCloseToTheDirectPath) {
  // Case 132: head-on 55 m above the minimum. The tree's own detour for the
  // UAV giving way was 16 % longer than its direct path; polished, under 6 %.
  const ConflictCase c = rrt_star_case(132);
  const planner::DeconflictionResult r = planner::deconflict(c.problem, c.params, c.seed);
  expect_good(c, r);
  for (std::size_t k = 0; k < r.path_length_m.size(); ++k) {
    EXPECT_LT(r.path_length_m[k], 1.06 * r.direct_length_m[k]) << "UAV " << k;
  }
}

TEST(RrtStarCases, WhenGivingWayCostsMuchTheShorterOrderIsKeptWhicheverWayTheUavsAreListed) {
  // Case 126: four UAVs converge on one thermal from four sides. In id order
  // the plan is more than 5 % longer than the direct paths, so the reverse
  // order is planned too and is shorter. Listing the UAVs the other way round
  // swaps which order is tried first, and the same plan is kept.
  const ConflictCase c = rrt_star_case(126);
  const planner::DeconflictionResult r = planner::deconflict(c.problem, c.params, c.seed);
  expect_good(c, r);
  EXPECT_EQ(r.method, planner::DeconflictionMethod::sequential_reversed);
  ConflictCase listed = c;
  std::reverse(listed.problem.uavs.begin(), listed.problem.uavs.end());
  const planner::DeconflictionResult s = planner::deconflict(listed.problem, listed.params, listed.seed);
  expect_good(listed, s);
  EXPECT_EQ(s.method, planner::DeconflictionMethod::sequential);
  EXPECT_DOUBLE_EQ(total_m(s.path_length_m), total_m(r.path_length_m));
}

TEST(RrtStarCases, ARoundaboutSharesWhatGivingWayInTurnCostsUavsConvergingOnOneThermal) {
  // The same case 126: planned in turn, the shorter order still leaves the
  // plan more than 5 % longer than the direct paths. Around the thermal, every
  // UAV keeping it on its left, no UAV flies more than 3 % farther.
  ConflictCase c = rrt_star_case(126);
  const planner::DeconflictionResult in_turn = planner::deconflict(c.problem, c.params, c.seed);
  c.params.roundabout = true;
  const planner::DeconflictionResult round = planner::deconflict(c.problem, c.params, c.seed);
  expect_good(c, round);
  EXPECT_EQ(round.method, planner::DeconflictionMethod::roundabout);
  EXPECT_GT(total_m(in_turn.path_length_m), 1.05 * total_m(in_turn.direct_length_m));
  EXPECT_LT(total_m(round.path_length_m), total_m(in_turn.path_length_m));
  for (std::size_t k = 0; k < round.path_length_m.size(); ++k) {
    EXPECT_LT(round.path_length_m[k], 1.03 * round.direct_length_m[k]) << "UAV " << k;
  }
}

}  // namespace
}  // namespace soarsim::sim
