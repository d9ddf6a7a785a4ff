#include "soarsim/planner/paper_rrtstar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "soarsim/common/angles.hpp"

namespace soarsim::planner {
namespace {

TimedState at(double x, double y, double z, double heading) {
  return TimedState{0.0, Vec3(x, y, z), heading, ThermalId::none()};
}

void expect_flown_to_goal(const DeconflictionProblem& p, const PaperRrtStarResult& r, std::size_t k) {
  const Trajectory& t = r.trajectories[k];
  ASSERT_GE(t.size(), 2u);
  EXPECT_EQ(t.front().position_m, p.uavs[k].start.position_m);
  EXPECT_LE((horizontal(t.back().position_m) - p.uavs[k].goal_m).norm(), p.goal_radius_m + 1e-6);
  const Flyability f = check_flyable(t, p);
  EXPECT_TRUE(f.flyable) << "turn " << f.worst_turn_rate_radps << " track " << f.worst_track_error_rad;
  // Time follows from length at the airspeed, altitude from the glide slope.
  const double duration_s = t.back().t_s - t.front().t_s;
  EXPECT_NEAR(duration_s, r.path_length_m[k] / p.glider.airspeed_mps, 1e-6);
  EXPECT_NEAR(t.front().position_m.z() - t.back().position_m.z(), p.glider.sink_rate_mps * duration_s, 1e-6);
  EXPECT_GE(r.path_length_m[k], (horizontal(p.uavs[k].start.position_m) - p.uavs[k].goal_m).norm() -
                                    p.goal_radius_m - 1e-6);
}

TEST(PaperRrtStar, AloneItFliesToItsGoalOnDubinsPaths) {
  DeconflictionProblem p;
  p.uavs = {{UavId{0}, at(0, 0, 400, kPi / 2), Vec2(800, 0)}};  // pointing away from the goal
  PaperRrtStarParams params;
  params.iterations = 600;
  const PaperRrtStarResult r = paper_rrtstar(p, params);
  ASSERT_TRUE(r.solved);
  expect_flown_to_goal(p, r, 0);
  EXPECT_EQ(r.iterations, 600);  // RRT* optimises until its budget ends
}

TEST(PaperRrtStar, OneUavAgainstOneMovingUavKeepsSeparation) {
  // UAV 0 flies east along y = 0; the traffic flies west along y = 10 towards it.
  DeconflictionProblem p;
  p.uavs = {{UavId{0}, at(0, 0, 400, 0.0), Vec2(1200, 0)}};
  PredictedPath traffic{UavId{7}, {}};
  for (double t = 0.0; t <= 150.0; t += 0.25) {
    traffic.samples.push_back(TimedState{t, Vec3(1400.0 - p.glider.airspeed_mps * t, 10.0, 400.0 - 1.1 * t), kPi,
                                         ThermalId::none()});
  }
  p.others = {traffic};
  PaperRrtStarParams params;
  params.iterations = 1500;
  const PaperRrtStarResult r = paper_rrtstar(p, params);
  ASSERT_TRUE(r.solved);
  expect_flown_to_goal(p, r, 0);
  EXPECT_GE(min_separation(r.trajectories, p.others, p.separation), p.separation.horizontal_m);
}

TEST(PaperRrtStar, WithoutEnoughHeightThereIsNoPathAndItSaysWhy) {
  // 1000 m to go with 60 m above the minimum: a glide of 750 m at most.
  DeconflictionProblem p;
  p.uavs = {{UavId{0}, at(0, 0, p.glider.min_altitude_m + 60.0, 0.0), Vec2(1000, 0)}};
  PaperRrtStarParams params;
  params.iterations = 300;
  const PaperRrtStarResult r = paper_rrtstar(p, params);
  EXPECT_FALSE(r.solved);
  EXPECT_EQ(r.unsolved_uav, 0u);
  EXPECT_GT(r.rejected.below_minimum, 0);
  EXPECT_EQ(r.rejected.separation, 0);
}

TEST(PaperRrtStar, PlansStayInsideTheArea) {
  DeconflictionProblem p;
  p.uavs = {{UavId{0}, at(0, 0, 400, kPi), Vec2(900, 0)}};  // pointing out of the area
  p.area = PlanarBounds{Vec2(-60.0, -300.0), Vec2(1000.0, 300.0)};
  PaperRrtStarParams params;
  params.iterations = 800;
  const PaperRrtStarResult r = paper_rrtstar(p, params);
  ASSERT_TRUE(r.solved);
  for (const TimedState& s : r.trajectories[0]) EXPECT_TRUE(p.area->contains(horizontal(s.position_m)));
}

TEST(PaperRrtStar, APlanDependsOnItsSeedOnlyNotOnWhatRanBeforeOrBeside) {
  DeconflictionProblem p;
  p.uavs = {{UavId{0}, at(0, 0, 400, kPi / 2), Vec2(800, 0)}};
  PaperRrtStarParams params;
  params.iterations = 300;
  params.seed = 11;
  const PaperRrtStarResult first = paper_rrtstar(p, params);
  PaperRrtStarParams other = params;
  other.seed = 12;
  const PaperRrtStarResult reseeded = paper_rrtstar(p, other);  // OMPL drawn in between
  PaperRrtStarResult beside;
  std::thread t([&] { beside = paper_rrtstar(p, other); });    // and on another thread at once
  const PaperRrtStarResult again = paper_rrtstar(p, params);
  t.join();
  ASSERT_TRUE(first.solved && again.solved && reseeded.solved);
  EXPECT_EQ(again.path_length_m, first.path_length_m);
  EXPECT_EQ(beside.path_length_m, reseeded.path_length_m);
  EXPECT_NE(reseeded.path_length_m, first.path_length_m);  // another seed, other samples
}

}  // namespace
}  // namespace soarsim::planner
