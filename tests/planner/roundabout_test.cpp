// The roundabout (planner/src/roundabout.cpp): where its centre is, which way
// the UAVs pass it, that it shares the detour, and that it is never taken
// where it would break a constraint.

#include "roundabout.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "soarsim/common/angles.hpp"
#include "soarsim/planner/deconfliction.hpp"

namespace soarsim::planner {
namespace {

DeconflictionUav uav(int id, Vec2 from, Vec2 to, double z_m = 300.0) {
  const Vec2 d = to - from;
  return {UavId{id}, TimedState{0.0, Vec3(from.x(), from.y(), z_m), std::atan2(d.y(), d.x()), ThermalId::none()}, to};
}

/// n UAVs 900 m from (1500, 1500), each flying through it to the far side.
DeconflictionProblem converging(int n) {
  DeconflictionProblem p;
  const Vec2 c(1500, 1500);
  for (int k = 0; k < n; ++k) {
    const Vec2 r = 900.0 * Vec2(std::cos(kTwoPi * k / n), std::sin(kTwoPi * k / n));
    p.uavs.push_back(uav(k, c + r, c - r));
  }
  return p;
}

DeconflictionParams rrt_star(bool roundabout) {
  DeconflictionParams params;
  params.algorithm = DeconflictionAlgorithm::rrt_star;
  params.roundabout = roundabout;
  return params;
}

double total_m(const std::vector<double>& v) {
  double sum = 0.0;
  for (const double x : v) sum += x;
  return sum;
}

void expect_good(const DeconflictionProblem& p, const DeconflictionResult& r) {
  ASSERT_EQ(r.status, DeconflictionStatus::solved);
  for (std::size_t k = 0; k < p.uavs.size(); ++k) {
    EXPECT_TRUE(check_flyable(r.trajectories[k], p).flyable) << k;
    EXPECT_LE((horizontal(r.trajectories[k].back().position_m) - p.uavs[k].goal_m).norm(), p.goal_radius_m + 1e-6);
    for (const TimedState& s : r.trajectories[k]) {
      ASSERT_GE(s.position_m.z(), p.glider.min_altitude_m) << k;
      if (p.area) ASSERT_TRUE(p.area->contains(horizontal(s.position_m))) << k;
    }
  }
  EXPECT_GE(min_separation(r.trajectories, p.others, p.separation), p.separation.horizontal_m);
}

TEST(Roundabout, ItsCentreIsWhereTheDirectPathsAreClosestTogether) {
  for (const int n : {2, 3, 5, 8}) {
    const auto c = roundabout_centre(converging(n));
    ASSERT_TRUE(c.has_value()) << n;
    EXPECT_NEAR((*c - Vec2(1500, 1500)).norm(), 0.0, 1e-6) << n;
  }
  DeconflictionProblem head_on;  // 20 m apart across: they meet half way, between the tracks
  head_on.uavs = {uav(0, Vec2(0, 0), Vec2(2000, 0)), uav(1, Vec2(2000, 20), Vec2(0, 20))};
  const auto h = roundabout_centre(head_on);
  ASSERT_TRUE(h.has_value());
  EXPECT_NEAR((*h - Vec2(1000, 10)).norm(), 0.0, 1e-6);
  DeconflictionProblem crossing;  // both 1000 m from the crossing
  crossing.uavs = {uav(0, Vec2(0, 0), Vec2(2000, 0)), uav(1, Vec2(1000, -1000), Vec2(1000, 1000))};
  const auto x = roundabout_centre(crossing);
  ASSERT_TRUE(x.has_value());
  EXPECT_NEAR((*x - Vec2(1000, 0)).norm(), 0.0, 1e-6);
  DeconflictionProblem parallel;  // never draw together
  parallel.uavs = {uav(0, Vec2(0, 0), Vec2(2000, 0)), uav(1, Vec2(0, 100), Vec2(2000, 100))};
  EXPECT_FALSE(roundabout_centre(parallel).has_value());
  DeconflictionProblem diverging;
  diverging.uavs = {uav(0, Vec2(0, 0), Vec2(-1000, 0)), uav(1, Vec2(10, 0), Vec2(1000, 0))};
  EXPECT_FALSE(roundabout_centre(diverging).has_value());
}

TEST(Roundabout, HeadOnBothKeepTheCentreOnTheirLeftAsTheRulesOfTheAirSay) {
  DeconflictionProblem p;
  p.uavs = {uav(0, Vec2(0, 0), Vec2(2000, 0)), uav(1, Vec2(2000, 10), Vec2(0, 10))};
  const DeconflictionResult r = deconflict(p, rrt_star(true), 1);
  expect_good(p, r);
  EXPECT_EQ(r.method, DeconflictionMethod::roundabout);
  EXPECT_EQ(r.iterations, 0);  // no tree grown
  const Vec2 centre(1000, 5);
  for (std::size_t k = 0; k < 2; ++k) {
    // Where it passes closest to the centre, the centre is on its left.
    const TimedState* closest = &r.trajectories[k].front();
    for (const TimedState& s : r.trajectories[k]) {
      if ((horizontal(s.position_m) - centre).norm() < (horizontal(closest->position_m) - centre).norm()) closest = &s;
    }
    const Vec2 to_centre = centre - horizontal(closest->position_m);
    const Vec2 heading(std::cos(closest->heading_rad), std::sin(closest->heading_rad));
    EXPECT_GT(heading.x() * to_centre.y() - heading.y() * to_centre.x(), 0.0) << k;  // left of the heading
  }
  EXPECT_LE(total_m(r.path_length_m), 1.01 * total_m(r.direct_length_m));
}

TEST(Roundabout, ConvergingUavsShareTheDetourThatGivingWayInTurnLaysOnTheLast) {
  for (const int n : {4, 6}) {
    const DeconflictionProblem p = converging(n);
    const DeconflictionResult round = deconflict(p, rrt_star(true), 2);
    const DeconflictionResult in_turn = deconflict(p, rrt_star(false), 2);
    expect_good(p, round);
    expect_good(p, in_turn);
    EXPECT_EQ(round.method, DeconflictionMethod::roundabout) << n;
    EXPECT_LT(total_m(round.path_length_m), total_m(in_turn.path_length_m)) << n;
    double worst_round = 0.0, worst_in_turn = 0.0;
    for (int k = 0; k < n; ++k) {
      worst_round = std::max(worst_round, round.path_length_m[k] / round.direct_length_m[k] - 1.0);
      worst_in_turn = std::max(worst_in_turn, in_turn.path_length_m[k] / in_turn.direct_length_m[k] - 1.0);
    }
    EXPECT_LT(worst_round, 0.02) << n;
    EXPECT_LT(worst_round, worst_in_turn) << n;
  }
}

TEST(Roundabout, IsNotTakenWhereItWouldLeaveTheArea) {
  // Head on along the area's north edge: UAV 1, flying west, would pass the
  // centre on its right, north of it, outside the area.
  DeconflictionProblem p;
  p.uavs = {uav(0, Vec2(0, 0), Vec2(2000, 0)), uav(1, Vec2(2000, 10), Vec2(0, 10))};
  p.area = PlanarBounds{Vec2(-500, -500), Vec2(2500, 20)};
  DeconflictionResult out;
  out.trajectories.resize(2);
  out.maneuvers.resize(2);
  out.path_length_m.resize(2);
  EXPECT_FALSE(plan_roundabout(p, rrt_star(true), out));
  const DeconflictionResult r = deconflict(p, rrt_star(true), 3);
  expect_good(p, r);
  EXPECT_NE(r.method, DeconflictionMethod::roundabout);
}

TEST(Roundabout, IsNotTakenThroughTrafficAtTheCentre) {
  // A UAV not replanned circles at the centre, 34 m round, sinking as they do,
  // at their height: every radius tried (35 to 70 m) passes within the minimum of it.
  DeconflictionProblem p = converging(4);
  PredictedPath circling{UavId{9}, {}};
  const double radius_m = p.glider.airspeed_mps / p.max_turn_rate_radps;
  for (double t = 0.0; t <= 200.0; t += 0.25) {
    const double a = t * p.max_turn_rate_radps;
    circling.samples.push_back(TimedState{t, Vec3(1500 + radius_m * std::cos(a), 1500 + radius_m * std::sin(a),
                                                          300 - p.glider.sink_rate_mps * t),
                                          a + kPi / 2, ThermalId::none()});
  }
  p.others = {circling};
  DeconflictionResult out;
  out.trajectories.resize(4);
  out.maneuvers.resize(4);
  out.path_length_m.resize(4);
  EXPECT_LT(radius_m, 35.0);
  EXPECT_FALSE(plan_roundabout(p, rrt_star(true), out));
  const DeconflictionResult r = deconflict(p, rrt_star(true), 4);
  expect_good(p, r);
  EXPECT_NE(r.method, DeconflictionMethod::roundabout);
}

}  // namespace
}  // namespace soarsim::planner
