// A plan depends on the case and its seed alone: not on how OMPL seeded the
// pivot selectors of the nearest-neighbour structures (GNAT) it builds, which
// depends on how many OMPL random generators the process made before (other
// threads' plans, for one). CI once found an ours_rrt_star_long plan on
// converging-many case 125 2.4 m longer when two threads built their
// structures in another order.

#include <gtest/gtest.h>

#include <ompl/util/RandomNumbers.h>

#include <cstdio>
#include <memory>
#include <vector>

#include "soarsim/planner/deconfliction.hpp"
#include "soarsim/sim/conflict_case.hpp"
#include "soarsim/sim/engine.hpp"
#include "soarsim/sim/experiments/stress.hpp"
#include "soarsim/sim/scenario.hpp"
#include "support/paths.hpp"

namespace soarsim::sim {
namespace {

std::vector<double> lengths_m(const ConflictCase& c, const planner::DeconflictionParams& params) {
  const planner::DeconflictionResult r = planner::deconflict(c.problem, params, c.seed);
  EXPECT_EQ(r.status, planner::DeconflictionStatus::solved);
  return r.path_length_m;
}

void expect_independent_of_other_generators(const ConflictCase& c, const planner::DeconflictionParams& params) {
  const std::vector<double> first = lengths_m(c, params);
  for (int shift : {1, 7, 40}) {
    // Each generator made here takes the next seed of OMPL's process-wide
    // sequence, so the next plan's GNAT pivots are drawn from other seeds.
    std::vector<std::unique_ptr<ompl::RNG>> others;
    for (int i = 0; i < shift; ++i) others.push_back(std::make_unique<ompl::RNG>());
    EXPECT_EQ(lengths_m(c, params), first) << shift << " generators made between the plans";
  }
}

TEST(RrtStarDeterminism, APlanDoesNotDependOnOmplsOtherRandomGenerators) {
  const ConflictCase c = load_conflict_case(test::source_path("scenarios/rrt_cases/case_125.yaml"));
  planner::DeconflictionParams params = c.params;
  params.algorithm = planner::DeconflictionAlgorithm::rrt_star;
  params.rrt_star_improve_iterations = 3200;  // ours_rrt_star_long, where CI saw it
  expect_independent_of_other_generators(c, params);
}

TEST(RrtStarDeterminism, SoDoesAnRrtWithShortcutsPlan) {
  for (int k = 0; k < 180; k += 4) {  // every class, a fourth of the cases
    char name[64];
    std::snprintf(name, sizeof name, "scenarios/rrt_cases/case_%03d.yaml", k);
    const ConflictCase c = load_conflict_case(test::source_path(name));
    planner::DeconflictionParams params = c.params;
    params.algorithm = planner::DeconflictionAlgorithm::rrt_shortcut;
    SCOPED_TRACE(name);
    expect_independent_of_other_generators(c, params);
  }
}

TEST(RrtStarDeterminism, AJointTreesTiedNearestIsFound) {
  // Stress mission 194 of seed 1 ties two nodes of a joint RRT's tree for the
  // nearest to a sample. GNAT's radius query at exactly that distance returned
  // neither, and the planner stepped from a node that did not exist (SIGSEGV);
  // the neighbours now come from k-nearest queries alone. Flown to its end.
  const experiments::StressMission m = experiments::stress_mission(1, 194);
  Engine engine(resolve_scenario(parse_scenario_text("m000194.yaml", m.yaml), {}));
  const RunResult r = engine.run();
  EXPECT_GT(r.summary.rrt_calls, 0);
}

}  // namespace
}  // namespace soarsim::sim
