// FenceGuard: the escape's geometry in still air and in a wind, and the
// invariant it exists for (whatever the autopilot asks, the UAV stays inside).
#include "soarsim/planner/fence_guard.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "soarsim/common/angles.hpp"
#include "soarsim/common/arc.hpp"
#include "soarsim/common/random.hpp"

namespace soarsim::planner {
namespace {

constexpr double kGuardV_mps = 13.89;
constexpr double kGuardRate_radps = 0.408;  // 30 degrees of bank at 13.89 m/s
const double kGuardRadius_m = kGuardV_mps / kGuardRate_radps;
const planner::PlanarBounds kGuardFence{Vec2::Zero(), Vec2(1000.0, 1000.0)};

TEST(FenceGuard, AnEscapeStraightAtAnEdgeReachesOneTurnRadiusOnInStillAir) {
  // Heading straight at the south edge: a quarter turn either way, which
  // reaches one turn radius further south.
  const FenceGuard guard(kGuardFence, kGuardV_mps, kGuardRate_radps);
  const double edge_m = FenceGuard::kMargin_m;  // the inset edge
  for (const double side : {1.0, -1.0}) {
    EXPECT_EQ(guard.escape_excursion_m(Vec2(500.0, edge_m + kGuardRadius_m + 0.5), -0.5 * kPi, side, Vec2::Zero()), 0.0);
    EXPECT_NEAR(guard.escape_excursion_m(Vec2(500.0, edge_m + kGuardRadius_m - 10.0), -0.5 * kPi, side, Vec2::Zero()), 10.0,
                1e-9);
  }
  // Flying along the edge, or away from it, there is nothing to escape.
  EXPECT_EQ(guard.escape_excursion_m(Vec2(500.0, edge_m + 1.0), 0.0, 1.0, Vec2::Zero()), 0.0);
  EXPECT_EQ(guard.escape_excursion_m(Vec2(500.0, edge_m + 1.0), 0.5 * kPi, -1.0, Vec2::Zero()), 0.0);
}

TEST(FenceGuard, ATailwindTowardTheEdgeNeedsTheTrochoidsRoom) {
  // 6 m/s toward the south edge, heading at it: the turn must go on until the
  // ground velocity points north, cos(rate t) = -W / V, and the UAV has gone
  // R sin(rate t) + W t further south by then.
  const double w = 6.0;
  const double t = std::acos(-w / kGuardV_mps) / kGuardRate_radps;
  const double reach_m = kGuardRadius_m * std::sin(kGuardRate_radps * t) + w * t;
  const FenceGuard guard(kGuardFence, kGuardV_mps, kGuardRate_radps);
  const Vec2 wind(0.0, -w);
  const double edge_m = FenceGuard::kMargin_m;
  EXPECT_EQ(guard.escape_excursion_m(Vec2(500.0, edge_m + reach_m + 1.0), -0.5 * kPi, 1.0, wind), 0.0);
  EXPECT_NEAR(guard.escape_excursion_m(Vec2(500.0, edge_m + reach_m - 15.0), -0.5 * kPi, 1.0, wind), 15.0, 1e-9);
  // A headwind from the edge shortens it to less than one turn radius.
  EXPECT_EQ(guard.escape_excursion_m(Vec2(500.0, edge_m + kGuardRadius_m - 5.0), -0.5 * kPi, 1.0, -wind), 0.0);
}

/// The escape flown in small steps: the turn goes on until the ground velocity
/// points away from every edge within near_m, and the excursion is the farthest
/// it gets outside the inset fence on the way (at most one circle).
double stepped_excursion_m(const Vec2& start, double heading, double side, const Vec2& wind, double near_m) {
  const planner::PlanarBounds room = kGuardFence.inset(FenceGuard::kMargin_m);
  const auto outside = [&](const Vec2& p) {
    return std::max({room.min_m.x() - p.x(), p.x() - room.max_m.x(), room.min_m.y() - p.y(),
                     p.y() - room.max_m.y(), 0.0});
  };
  const bool west = start.x() - room.min_m.x() < near_m, east = room.max_m.x() - start.x() < near_m;
  const bool south = start.y() - room.min_m.y() < near_m, north = room.max_m.y() - start.y() < near_m;
  constexpr double kFineStep_s = 1e-4;
  Vec2 p = start;
  double worst = outside(p);
  for (double t = 0.0; t <= kTwoPi / kGuardRate_radps; t += kFineStep_s) {
    const double h = heading + side * kGuardRate_radps * t;
    const Vec2 ground = kGuardV_mps * Vec2(std::cos(h), std::sin(h)) + wind;
    if ((!west || ground.x() >= 0.0) && (!east || ground.x() <= 0.0) && (!south || ground.y() >= 0.0) &&
        (!north || ground.y() <= 0.0))
      break;
    p += kFineStep_s * ground;
    worst = std::max(worst, outside(p));
  }
  return worst;
}

TEST(FenceGuard, TheClosedFormEscapeMatchesTheEscapeFlownInSmallSteps) {
  // Near a corner and along one edge, in winds up to above the airspeed (no way
  // out within a circle), both turn directions.
  const FenceGuard guard(kGuardFence, kGuardV_mps, kGuardRate_radps);
  RandomStream rng(3, "test.fence_guard.closed_form");
  int outside = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const double speed = rng.uniform(0.0, 15.0), direction = rng.uniform(-kPi, kPi);
    const Vec2 wind = speed * Vec2(std::cos(direction), std::sin(direction));
    const Vec2 p(rng.uniform(-20.0, 250.0), trial % 2 == 0 ? rng.uniform(-20.0, 250.0) : 500.0);
    const double heading = rng.uniform(-kPi, kPi), side = trial % 3 == 0 ? -1.0 : 1.0;
    // The guard's own reach: a circle's diameter and its drift.
    const double near_m = 2.0 * kGuardRadius_m + speed * kTwoPi / kGuardRate_radps;
    const double expected_m = stepped_excursion_m(p, heading, side, wind, near_m);
    EXPECT_NEAR(guard.escape_excursion_m(p, heading, side, wind), expected_m, 0.01) << "trial " << trial;
    if (expected_m > 1.0) ++outside;
  }
  EXPECT_GT(outside, 60);  // many cases go out: the comparison is not of zeros
}

TEST(FenceGuard, FarFromTheEdgesTheCommandStands) {
  FenceGuard guard(kGuardFence, kGuardV_mps, kGuardRate_radps);
  EXPECT_EQ(guard.turn_rate(Vec2(500.0, 500.0), -0.5 * kPi, 0.1, 0.1, Vec2(5.0, 0.0)), 0.1);
  EXPECT_EQ(guard.escaping_side(), 0.0);
}

TEST(FenceGuard, WhateverTheAutopilotAsksTheUavStaysInside) {
  // A command that always steers for a point 300 m outside the fence, from
  // random starts well inside it, in random steady winds up to 6 m/s: flown
  // for 3 minutes in 0.1 s steps of exact arcs, the UAV never leaves the fence.
  RandomStream rng(7, "test.fence_guard");
  for (int trial = 0; trial < 200; ++trial) {
    FenceGuard guard(kGuardFence, kGuardV_mps, kGuardRate_radps);
    const double speed = rng.uniform(0.0, 6.0), direction = rng.uniform(-kPi, kPi);
    const Vec2 wind = speed * Vec2(std::cos(direction), std::sin(direction));
    Vec2 p(rng.uniform(300.0, 700.0), rng.uniform(300.0, 700.0));
    double heading = rng.uniform(-kPi, kPi);
    const double bearing = rng.uniform(-kPi, kPi);
    const Vec2 lure = Vec2(500.0, 500.0) + 800.0 * Vec2(std::cos(bearing), std::sin(bearing));
    double worst_m = 0.0;
    for (int step = 0; step < 1800; ++step) {
      const Vec2 d = lure - p;
      const double error = wrap_pi(std::atan2(d.y(), d.x()) - heading);
      const double wanted = std::clamp(0.5 * error, -kGuardRate_radps, kGuardRate_radps);
      const double rate = guard.turn_rate(p, heading, wanted, 0.1, wind);
      ASSERT_LE(std::abs(rate), kGuardRate_radps + 1e-12);
      const ArcStep arc = arc_step(heading, rate, kGuardV_mps, 0.1);
      p += arc.displacement_m + 0.1 * wind;
      heading = wrap_pi(arc.heading_rad);
      worst_m = std::max({worst_m, -p.x(), p.x() - 1000.0, -p.y(), p.y() - 1000.0});
    }
    EXPECT_LE(worst_m, 0.0) << "trial " << trial << ", wind " << speed << " m/s toward " << direction;
  }
}

}  // namespace
}  // namespace soarsim::planner
