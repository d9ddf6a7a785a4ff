#include "soarsim/planner/conflict.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include "soarsim/common/angles.hpp"
#include "soarsim/planner/local_path_planner.hpp"

namespace soarsim::planner {
namespace {

TEST(Conflict, CylinderGeometryIsExact) {
  const SeparationMinima m;  // 50 m, 25 m
  const Vec3 a(0, 0, 300);
  EXPECT_TRUE(separation_lost(a, Vec3(49, 0, 300), m));
  EXPECT_FALSE(separation_lost(a, Vec3(51, 0, 300), m));
  EXPECT_TRUE(separation_lost(a, Vec3(0, 0, 324), m));
  EXPECT_FALSE(separation_lost(a, Vec3(0, 0, 326), m));
  EXPECT_FALSE(separation_lost(a, Vec3(49, 0, 326), m));  // both must be below at once
  EXPECT_TRUE(separation_lost(a, Vec3(30, 38, 276), m));  // 48.4 m and 24 m
  EXPECT_FALSE(separation_lost(a, Vec3(50, 0, 300), m));  // strictly below
}

/// A climb plan: start, the entry at entry_m (passed once the climb is on), the exit at exit_m.
FlightPlan climb_plan(const Vec3& entry_m, const Vec3& exit_m) {
  FlightPlan p;
  Waypoint start, entry, exit;
  start.kind = WaypointKind::start;
  entry.kind = WaypointKind::thermal_entry;
  entry.position_m = entry_m;
  exit.kind = WaypointKind::thermal_exit;
  exit.position_m = exit_m;
  p.waypoints = {start, entry, exit};
  return p;
}

FlightPlan straight_to(const Vec2& goal) {
  FlightPlan p;
  Waypoint start;
  start.kind = WaypointKind::start;
  Waypoint w;
  w.kind = WaypointKind::poi;
  w.position_m = Vec3(goal.x(), goal.y(), 0.0);
  p.waypoints = {start, w};
  return p;
}

TEST(Conflict, AVerticalSpreadGrowsFromNothingTowardTheDoubtTimesItsTime) {
  // 2 m/s of doubt held for 10 s: at most 20 m off, 1 - 1/e of that after 10 s.
  EXPECT_EQ(vertical_spread_m(2.0, 10.0, 0.0), 0.0);
  EXPECT_NEAR(vertical_spread_m(2.0, 10.0, 10.0), 20.0 * (1.0 - std::exp(-1.0)), 1e-12);
  EXPECT_NEAR(vertical_spread_m(2.0, 10.0, 1000.0), 20.0, 1e-9);
  EXPECT_NEAR(vertical_spread_m(2.0, 10.0, 1.0), 1.903, 1e-3);  // about the rate, at first
  // Sink nobody believes in is as doubtful as lift; no time, no doubt.
  EXPECT_EQ(vertical_spread_m(-2.0, 10.0, 7.0), vertical_spread_m(2.0, 10.0, 7.0));
  EXPECT_EQ(vertical_spread_m(2.0, 0.0, 7.0), 0.0);
  EXPECT_EQ(vertical_spread_m(2.0, 10.0, -1.0), 0.0);
}

// Mission 4870 of stress seed 1: two gliders head-on, 30 m apart in height, the
// lower one climbing at 2 m/s in lift nobody believed in. Predicted gliding, they
// passed as clear by height; they met 2.3 m apart, 24 m in height.
TEST(Conflict, HeadOnPathsClearByHeightConflictWhenOnesAltitudeIsInDoubt) {
  const GlidePerformance g;
  const UavReport a{UavId{0}, 0.0, Vec3(0, 0, 300), 0.0, true};
  const UavReport b{UavId{1}, 0.0, Vec3(600, 0, 331), kPi, true};
  std::vector<PredictedPath> paths = {predict_path(a, straight_to({2000, 0}), g, GuidanceParams{}, 60, 1),
                                      predict_path(b, straight_to({-2000, 0}), g, GuidanceParams{}, 60, 1)};
  EXPECT_TRUE(find_conflicts(paths, SeparationMinima{}).empty());  // 31 m apart in height
  // They pass at 21.6 s: 2 m/s of doubt held for 10 s spreads a's altitude by
  // 17.3 m at 20 s, past the 6 m the 31 m gap leaves over the 25 m minimum.
  spread_vertically(paths[0], 2.0, 10.0);
  EXPECT_NEAR(paths[0].samples[20].vertical_spread_m, 20.0 * (1.0 - std::exp(-2.0)), 1e-9);
  const std::vector<Conflict> doubted = find_conflicts(paths, SeparationMinima{});
  ASSERT_EQ(doubted.size(), 1u);
  EXPECT_EQ(doubted[0].t_s, 20.0);  // the first sample under 50 m (44 m), 31 m apart in height
  // conflicts_with_any reads the spreads the same way (and its boxes reach that far).
  EXPECT_TRUE(conflicts_with_any(paths[1], std::span(paths).first(1), SeparationMinima{}));
  // A doubt too small to close the gap changes nothing.
  spread_vertically(paths[0], 0.5, 10.0);
  EXPECT_TRUE(find_conflicts(paths, SeparationMinima{}).empty());
}

TEST(Conflict, PredictedHeadOnPathsConflictAndParallelOnesDoNot) {
  const GlidePerformance g;
  const UavReport a{UavId{0}, 0.0, Vec3(0, 0, 300), 0.0, true};
  const UavReport b{UavId{1}, 0.0, Vec3(2000, 10, 305), kPi, true};
  const UavReport c{UavId{2}, 0.0, Vec3(0, 200, 300), 0.0, true};
  const std::vector<PredictedPath> paths = {predict_path(a, straight_to({2000, 0}), g, GuidanceParams{}, 100, 1),
                                            predict_path(b, straight_to({0, 10}), g, GuidanceParams{}, 100, 1),
                                            predict_path(c, straight_to({2000, 200}), g, GuidanceParams{}, 100, 1)};
  const std::vector<Conflict> conflicts = find_conflicts(paths, SeparationMinima{});
  ASSERT_EQ(conflicts.size(), 1u);
  EXPECT_EQ(conflicts[0].a, UavId{0});
  EXPECT_EQ(conflicts[0].b, UavId{1});
  EXPECT_NEAR(conflicts[0].t_s, (2000.0 - 50.0) / (2.0 * 13.89), 1.5);
  // A path is the glider's: constant speed, the glide slope.
  const Trajectory& s = paths[0].samples;
  EXPECT_NEAR(s[10].position_m.x(), 138.9, 1e-6);
  EXPECT_NEAR(s[10].position_m.z(), 300.0 - 11.1, 1e-6);
}

// A UAV gliding through a thermal it believes in rises with it, as the autopilot
// will fly it and as maneuvers are planned. In stress a UAV gliding under one
// circling in a shared thermal was predicted to sink, climbed at 1.5 m/s into
// its height band and lost separation (mission 6383: 14 m apart, 25 m below).
TEST(Conflict, APredictionGlidesThroughTheLiftItIsGivenAndClimbsAtTheGlidersRate) {
  const GlidePerformance g;
  const UavReport a{UavId{0}, 0.0, Vec3(0, 0, 300), 0.0, true};
  // 2 m/s of lift between x = 100 m and 300 m (as the UAV flies east at 13.89 m/s).
  const BelievedLift lift = [](const Vec2& p, double) { return p.x() >= 100.0 && p.x() < 300.0 ? 2.0 : 0.0; };
  const Trajectory still = predict_path(a, straight_to({2000, 0}), g, GuidanceParams{}, 40, 1).samples;
  const Trajectory lifted =
      predict_path(a, straight_to({2000, 0}), g, GuidanceParams{}, 40, 1, 1, std::nullopt, Vec2::Zero(), lift).samples;
  ASSERT_EQ(still.size(), lifted.size());
  // Steps begun in the lift (x at the step's start in [100, 300)) gain 2 m each.
  int lifted_steps = 0;
  for (std::size_t k = 1; k < still.size(); ++k) {
    const double x = lifted[k - 1].position_m.x();
    lifted_steps += x >= 100.0 && x < 300.0;
    EXPECT_EQ(lifted[k].position_m.head<2>(), still[k].position_m.head<2>());  // the same track
  }
  EXPECT_EQ(lifted_steps, 14);  // x = 111.1 ... 291.7: 14 steps start inside
  EXPECT_NEAR(lifted.back().position_m.z() - still.back().position_m.z(), 2.0 * lifted_steps, 1e-9);
  // A climb's rate is the glider's, not the lift's: circling in a thermal ignores it.
  FlightPlan climb;
  Waypoint start, entry, exit;
  start.kind = WaypointKind::start;
  entry.kind = WaypointKind::thermal_entry;
  entry.thermal = ThermalId{3};
  entry.position_m = Vec3(0, 0, 300);
  exit = entry;
  exit.kind = WaypointKind::thermal_exit;
  exit.position_m.z() = 1000.0;
  climb.waypoints = {start, entry, exit};
  const Trajectory circled =
      predict_path(a, climb, g, GuidanceParams{}, 20, 1, 1, std::nullopt, Vec2::Zero(),
                   [](const Vec2&, double) { return 5.0; })
          .samples;
  EXPECT_NEAR(circled.back().position_m.z() - 300.0, 20.0 * g.climb_rate_mps, 1e-9);
}

TEST(Conflict, APredictionFollowsTheCircleBeingFlownAndStartsAtTheActiveWaypoint) {
  const GlidePerformance g;
  // A search circle of 100 m round (0, 0), growing 1.5 m/s up to 130 m, drifting east.
  Circling c;
  c.centre_m = Vec2(0, 0);
  c.drift_mps = Vec2(0.5, 0.0);
  c.radius_m = 100.0;
  c.growth_mps = 1.5;
  c.max_radius_m = 130.0;
  const FlightPlan p = climb_plan(Vec3(500, 500, 0), Vec3(0, 0, 1000));  // the entry passed: the climb is on
  const UavReport u{UavId{0}, 0.0, Vec3(100, 0, 300), 0.5 * kPi, true};
  const PredictedPath path = predict_path(u, p, g, GuidanceParams{}, 40.0, 1.0, 2, c);
  ASSERT_EQ(path.samples.size(), 41u);
  // Flown as the autopilot flies it, it keeps within metres of the growing,
  // drifting circle (the vector field lags the growth a little) and goes round it.
  double turned_rad = 0.0;
  for (std::size_t k = 0; k < path.samples.size(); ++k) {
    const TimedState& s = path.samples[k];
    const Vec2 centre = Vec2(0.5 * s.t_s, 0.0);
    const double r = std::min(130.0, 100.0 + 1.5 * s.t_s);
    EXPECT_NEAR((horizontal(s.position_m) - centre).norm(), r, 10.0) << "t " << s.t_s;
    EXPECT_NEAR(s.position_m.z(), 300.0 + g.climb_rate_mps * s.t_s, 1e-9);
    if (k > 0) turned_rad += wrap_pi(s.heading_rad - path.samples[k - 1].heading_rad);
  }
  EXPECT_GT(turned_rad, 3.0);  // anticlockwise, about 40 s of a 100 to 130 m circle
  // Without the circle, it would first fly to the entry it has passed.
  const PredictedPath from_start = predict_path(u, p, g, GuidanceParams{}, 40.0, 1.0);
  EXPECT_GT(horizontal(from_start.samples.back().position_m).norm(), 300.0);
}

TEST(Conflict, AClimbInProgressIsPredictedRisingAsFastAsItsAutopilotMeasuresIt) {
  // A UAV circling in a climb but still searching for the core sinks: predicted
  // at its measured rate while this circle lasts, not at the glider's climb rate
  // (stress mission 4595: the climb predicted rising passed 25 m under a UAV it
  // was sinking onto). A later climb rises at the glider's rate.
  const GlidePerformance g;
  Circling c;
  c.centre_m = Vec2(0, 0);
  c.radius_m = 40.0;
  c.vertical_mps = -1.1;
  const FlightPlan p = climb_plan(Vec3(0, 0, 0), Vec3(0, 0, 1000));
  const UavReport u{UavId{0}, 0.0, Vec3(40, 0, 300), 0.5 * kPi, true};
  const PredictedPath sinking = predict_path(u, p, g, GuidanceParams{}, 20.0, 1.0, 2, c);
  EXPECT_NEAR(sinking.samples.back().position_m.z(), 300.0 - 1.1 * 20.0, 1e-9);
  c.vertical_mps.reset();
  const PredictedPath nominal = predict_path(u, p, g, GuidanceParams{}, 20.0, 1.0, 2, c);
  EXPECT_NEAR(nominal.samples.back().position_m.z(), 300.0 + 20.0 * g.climb_rate_mps, 1e-9);
}

TEST(Conflict, AClimbAheadIsPredictedRoundTheThermalCentreAsTheAutopilotCirclesIt) {
  // Gliding east to a thermal 400 m ahead (believed centre (500, 0), drifting
  // north): once its entry is reached (40 m short of the centre) the autopilot
  // circles the centre at the orbit radius, not a circle through the entry
  // point, whose far side is 80 m from the centre.
  const GlidePerformance g;
  const GuidanceParams guidance;
  Waypoint start, entry, exit;
  start.kind = WaypointKind::start;
  entry.kind = WaypointKind::thermal_entry;
  entry.thermal = ThermalId{2};
  entry.position_m = Vec3(500, 0, 250);
  entry.drift_mps = Vec2(0.0, 1.0);
  exit = entry;
  exit.kind = WaypointKind::thermal_exit;
  exit.position_m.z() = 1000.0;
  FlightPlan p;
  p.waypoints = {start, entry, exit};
  const UavReport u{UavId{0}, 0.0, Vec3(100, 0, 300), 0.0, true};
  const PredictedPath path = predict_path(u, p, g, guidance, 150.0, 1.0);
  int circling = 0;
  for (const TimedState& s : path.samples) {
    if (!s.climbing_in.valid()) continue;
    ++circling;
    // From half an orbit after the entry, on the orbit round the drifting centre.
    if (s.t_s < 460.0 / g.airspeed_mps + 10.0) continue;
    const Vec2 centre = entry.horizontal_at(s.t_s);
    EXPECT_NEAR((horizontal(s.position_m) - centre).norm(), guidance.orbit_radius_m, 4.0) << "t " << s.t_s;
  }
  EXPECT_GT(circling, 100);
}

TEST(Conflict, TwoClimbersInOneThermalAreTheThermalManagers) {
  PredictedPath a{UavId{0}, {TimedState{0.0, Vec3(0, 0, 300), 0.0, ThermalId{4}}}};
  PredictedPath b{UavId{1}, {TimedState{0.0, Vec3(10, 0, 310), 0.0, ThermalId{4}}}};
  std::vector<PredictedPath> paths = {a, b};
  EXPECT_TRUE(find_conflicts(paths, SeparationMinima{}).empty());
  // By its rule: closer than d_safety vertically is a conflict there too.
  EXPECT_EQ(find_conflicts(paths, SeparationMinima{}, 25.0).size(), 1u);
  EXPECT_TRUE(find_conflicts(paths, SeparationMinima{}, 5.0).empty());
  paths[1].samples[0].climbing_in = ThermalId::none();
  EXPECT_EQ(find_conflicts(paths, SeparationMinima{}).size(), 1u);
}

// A crowd of random paths on one time grid (some circling in shared thermals,
// one empty, one with a NaN sample): the sweep over boxes must find every pair's
// first conflict that comparing every pair sample by sample finds, and
// conflicts_with_any must agree with it for each path against the rest.
TEST(Conflict, TheSweepFindsWhatComparingEveryPairFinds) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<PredictedPath> paths;
  for (int k = 0; k < 150; ++k) {
    PredictedPath p;
    p.uav = UavId{k};
    Vec3 at(1500 * u(rng), 1500 * u(rng), 500 + 60 * u(rng));
    double h = 6.3 * u(rng);
    const ThermalId thermal = u(rng) < 0.2 ? ThermalId{static_cast<int>(3 * u(rng))} : ThermalId::none();
    const int n = k == 7 ? 0 : 2 + static_cast<int>(18 * u(rng));
    for (int s = 0; s < n; ++s) {
      p.samples.push_back(TimedState{static_cast<double>(s), at, h, thermal});
      h += 0.4 * (u(rng) - 0.5);
      at += Vec3(14 * std::cos(h), 14 * std::sin(h), 2 * (u(rng) - 0.6));
    }
    if (k == 9) p.samples[1].position_m.x() = std::nan("");
    paths.push_back(std::move(p));
  }
  const SeparationMinima minima{50.0, 25.0};
  const double thermal_vertical_m = 40.0;
  const auto reference = [&](const PredictedPath& a, const PredictedPath& b) -> std::optional<double> {
    for (std::size_t s = 0; s < std::min(a.samples.size(), b.samples.size()); ++s) {
      const bool same = a.samples[s].climbing_in.valid() && a.samples[s].climbing_in == b.samples[s].climbing_in;
      const SeparationMinima rule = same ? SeparationMinima{minima.horizontal_m, thermal_vertical_m} : minima;
      if (separation_lost(a.samples[s].position_m, b.samples[s].position_m, rule)) return a.samples[s].t_s;
    }
    return std::nullopt;
  };
  std::vector<Conflict> expected;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    for (std::size_t j = i + 1; j < paths.size(); ++j) {
      if (const std::optional<double> t = reference(paths[i], paths[j])) {
        expected.push_back(Conflict{paths[i].uav, paths[j].uav, *t});
      }
    }
  }
  const std::vector<Conflict> found = find_conflicts(paths, minima, thermal_vertical_m);
  ASSERT_EQ(found.size(), expected.size());
  ASSERT_GT(found.size(), 20u);
  for (std::size_t c = 0; c < found.size(); ++c) {
    EXPECT_EQ(found[c].a, expected[c].a);
    EXPECT_EQ(found[c].b, expected[c].b);
    EXPECT_EQ(found[c].t_s, expected[c].t_s);
  }
  for (std::size_t i = 0; i < paths.size(); ++i) {
    std::vector<PredictedPath> others = paths;
    others.erase(others.begin() + static_cast<std::ptrdiff_t>(i));
    const bool any = std::any_of(expected.begin(), expected.end(),
                                 [&](const Conflict& c) { return c.a == paths[i].uav || c.b == paths[i].uav; });
    EXPECT_EQ(conflicts_with_any(paths[i], others, minima, thermal_vertical_m), any) << "path " << i;
  }
}

TEST(Conflict, GroupsMergePairsThatShareAUav) {
  const std::vector<Conflict> c = {{UavId{0}, UavId{3}, 0, 0, 0}, {UavId{1}, UavId{2}, 0, 0, 0},
                                   {UavId{2}, UavId{3}, 0, 0, 0}, {UavId{5}, UavId{6}, 0, 0, 0}};
  const auto groups = conflict_groups(c);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0], (std::vector<UavId>{UavId{0}, UavId{1}, UavId{2}, UavId{3}}));
  EXPECT_EQ(groups[1], (std::vector<UavId>{UavId{5}, UavId{6}}));
}

TEST(Conflict, APredictionReachesWaypointsWithinTheAutopilotsRadius) {
  // East to (200, 0), then north: a larger waypoint radius turns north sooner.
  const GlidePerformance g;
  FlightPlan p = straight_to({200, 0});
  Waypoint north = p.waypoints[1];
  north.position_m = Vec3(200, 500, 0);
  p.waypoints.push_back(north);
  const UavReport u{UavId{0}, 0.0, Vec3(0, 0, 300), 0.0, true};
  GuidanceParams wide;
  wide.waypoint_radius_m = 100.0;
  const PredictedPath tight_path = predict_path(u, p, g, GuidanceParams{}, 10.0, 1.0);
  const PredictedPath wide_path = predict_path(u, p, g, wide, 10.0, 1.0);
  // 30 m: still flying east at 10 s (139 m flown); 100 m: turning north since 8 s.
  EXPECT_NEAR(tight_path.samples.back().position_m.y(), 0.0, 1e-9);
  EXPECT_GT(wide_path.samples.back().position_m.y(), 5.0);
}

TEST(Conflict, APredictionCirclesAtTheAutopilotsOrbitRadius) {
  // No waypoint left: the UAV circles at airspeed / orbit_radius_m and is back
  // where it began after one orbit.
  const GlidePerformance g;
  GuidanceParams guidance;
  guidance.orbit_radius_m = 60.0;
  FlightPlan p;
  p.waypoints = {Waypoint{}};
  p.waypoints[0].kind = WaypointKind::start;
  const UavReport u{UavId{0}, 0.0, Vec3(10, 20, 300), 0.3, true};
  const double orbit_s = kTwoPi * guidance.orbit_radius_m / g.airspeed_mps;
  const PredictedPath path = predict_path(u, p, g, guidance, orbit_s, orbit_s / 100.0);
  double farthest_m = 0.0;
  for (const TimedState& s : path.samples) {
    farthest_m = std::max(farthest_m, horizontal(s.position_m - u.position_m).norm());
  }
  EXPECT_NEAR(farthest_m, 2.0 * guidance.orbit_radius_m, 0.1);  // the diameter
  EXPECT_NEAR(horizontal(path.samples.back().position_m - u.position_m).norm(), 0.0, 1e-6);
}

}  // namespace
}  // namespace soarsim::planner
