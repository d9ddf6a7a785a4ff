// Our RRT* (planner/src/rrt_star.cpp) through deconflict(): its stall rule.
// (What its glide bound, its polish and the reverse order change is tested on
// the benchmark's own cases: tests/sim/experiments/rrt_star_cases_test.cpp.)

#include <gtest/gtest.h>

#include "soarsim/common/angles.hpp"
#include "soarsim/planner/deconfliction.hpp"

namespace soarsim::planner {
namespace {

DeconflictionParams rrt_star() {
  DeconflictionParams params;
  params.algorithm = DeconflictionAlgorithm::rrt_star;
  params.roundabout = false;  // the tree itself
  return params;
}

/// Two UAVs nearly head-on at altitude z_m over a leg of length_m, 10 m apart
/// across: one must give way by at least the horizontal minimum.
DeconflictionProblem head_on_at(double z_m, double length_m) {
  DeconflictionProblem p;
  p.uavs = {{UavId{0}, TimedState{0.0, Vec3(0, 0, z_m), 0.0, ThermalId::none()}, Vec2(length_m, 0)},
            {UavId{1}, TimedState{0.0, Vec3(length_m, 10, z_m), wrap_pi(kPi), ThermalId::none()}, Vec2(0, 10)}};
  return p;
}

void expect_solved_and_separated(const DeconflictionProblem& p, const DeconflictionResult& r) {
  ASSERT_EQ(r.status, DeconflictionStatus::solved);
  for (std::size_t k = 0; k < p.uavs.size(); ++k) {
    EXPECT_TRUE(check_flyable(r.trajectories[k], p).flyable) << k;
    for (const TimedState& s : r.trajectories[k]) ASSERT_GE(s.position_m.z(), p.glider.min_altitude_m) << k;
  }
  EXPECT_GE(min_separation(r.trajectories, p.others, p.separation), p.separation.horizontal_m);
}

TEST(RrtStar, ImprovingStopsAfterTheStallIterationsWithoutAShorterSolution) {
  DeconflictionProblem p = head_on_at(300.0, 1500.0);
  DeconflictionParams params = rrt_star();
  params.rrt_star_improve_iterations = 2000;
  params.rrt_star_stall_iterations = 0;  // never: the whole budget
  const DeconflictionResult full = deconflict(p, params, 4);
  expect_solved_and_separated(p, full);
  params.rrt_star_stall_iterations = 10;
  const DeconflictionResult stalled = deconflict(p, params, 4);
  expect_solved_and_separated(p, stalled);
  EXPECT_GT(full.iterations, 2000);
  EXPECT_LT(stalled.iterations, full.iterations / 4);
}

}  // namespace
}  // namespace soarsim::planner
