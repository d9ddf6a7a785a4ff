#include "soarsim/planner/local_path_planner.hpp"

#include <gtest/gtest.h>

#include "support/planner_world.hpp"

namespace soarsim::planner {
namespace {

using World = test::PlannerWorld;

BelievedThermal thermal(int id, Vec2 centre, double strength = 3.0) {
  return test::believed_thermal(id, centre, strength);
}

LocalPlan plan(const World& w, Vec3 position, double now = 0.0) {
  const LocalPathPlanner planner{LocalPlannerParams{}, GlidePerformance{}};
  return planner.plan(w.view(position, now));
}

TEST(LocalPathPlanner, TwoWaypointPlanToTheReachablePoi) {
  World w;
  w.points.add_poi(Vec2(1000, 0));
  w.points.add_poi(Vec2(400, 0));
  const LocalPlan p = plan(w, Vec3(0, 0, 500));
  ASSERT_TRUE(p.feasible);
  EXPECT_EQ(p.plan.kind, PlanKind::to_point);
  ASSERT_EQ(p.plan.waypoints.size(), 2u);
  EXPECT_EQ(p.plan.waypoints[1].point, PointId{1});  // the nearer
  ASSERT_EQ(p.proposals.size(), 1u);
  EXPECT_NEAR(p.proposals[0].eta_s, 400.0 / 13.89, 1e-9);
  EXPECT_NEAR(p.plan.waypoints[1].position_m.z(), 500.0 - 400.0 * 1.11 / 13.89, 1e-9);
}

TEST(LocalPathPlanner, ThreeWaypointPlanWhenOnlyAThermalIsReachable) {
  // 2 km to the PoI needs 160 m of height; 100 m above the minimum: climb first,
  // and even the climb's top (1000 m) is reachable only from the thermal.
  World w;
  w.points.add_poi(Vec2(30000, 0));
  w.thermals.push_back(thermal(0, Vec2(300, 0)));
  const LocalPlan p = plan(w, Vec3(0, 0, 180));
  ASSERT_TRUE(p.feasible);
  EXPECT_EQ(p.plan.kind, PlanKind::thermal);
  ASSERT_EQ(p.plan.waypoints.size(), 3u);
  EXPECT_EQ(p.plan.waypoints[1].kind, WaypointKind::thermal_entry);
  EXPECT_EQ(p.plan.waypoints[2].kind, WaypointKind::thermal_exit);
  EXPECT_DOUBLE_EQ(p.plan.waypoints[2].position_m.z(), 1000.0);
  EXPECT_TRUE(p.proposals.empty());
  ASSERT_EQ(p.slots.size(), 1u);
}

TEST(LocalPathPlanner, FourWaypointPlanClimbsThenGoesToThePoi) {
  World w;
  w.points.add_poi(Vec2(3000, 0));
  w.thermals.push_back(thermal(0, Vec2(300, 0)));
  const LocalPlan p = plan(w, Vec3(0, 0, 250));
  ASSERT_TRUE(p.feasible);
  EXPECT_EQ(p.plan.kind, PlanKind::thermal_to_point);
  ASSERT_EQ(p.plan.waypoints.size(), 4u);
  EXPECT_EQ(p.plan.waypoints[3].kind, WaypointKind::poi);
  // Cost is time, the climb included: ETA = glide + climb + glide.
  const double climb = (1000.0 - (250.0 - (300.0 - 40.0) * 1.11 / 13.89)) / 1.9;
  EXPECT_NEAR(p.proposals.at(0).eta_s, (260.0 + 2700.0) / 13.89 + climb, 0.5);
}

TEST(LocalPathPlanner, TheLastTaskNeedsNoReserveForAnOnwardThermal) {
  // 1.5 km to the PoI costs 132 m; from 250 m the UAV arrives at 118 m, short of
  // the 100 m reserve plus the glide back to the thermal, but the mission ends there.
  World w;
  w.points.add_poi(Vec2(1500, 0));
  w.thermals.push_back(thermal(0, Vec2(-600, 0)));
  const LocalPlan last = plan(w, Vec3(0, 0, 250));
  ASSERT_TRUE(last.feasible);
  EXPECT_EQ(last.plan.kind, PlanKind::to_point);
  // With another task left, the reserve holds: climb first.
  w.points.add_poi(Vec2(1500, 3000));
  EXPECT_NE(plan(w, Vec3(0, 0, 250)).plan.kind, PlanKind::to_point);
}

TEST(LocalPathPlanner, AClimbMustGainTheMinimum) {
  // 10 m below the 1000 m ceiling over the thermal: not worth a climb; 40 m is.
  World w;
  w.points.add_poi(Vec2(30000, 0));
  w.thermals.push_back(thermal(0, Vec2(0, 0)));
  EXPECT_EQ(plan(w, Vec3(0, 0, 990)).plan.kind, PlanKind::to_point);  // unreachable, but no climb
  EXPECT_EQ(plan(w, Vec3(0, 0, 960)).plan.kind, PlanKind::thermal);
}

TEST(LocalPathPlanner, NothingReachableIsInfeasibleAndHeadsForTheNearestPoi) {
  World w;
  w.points.add_poi(Vec2(5000, 0));
  w.points.add_poi(Vec2(9000, 0));
  const LocalPlan p = plan(w, Vec3(0, 0, 150));
  EXPECT_FALSE(p.feasible);
  ASSERT_EQ(p.plan.waypoints.size(), 2u);
  EXPECT_EQ(p.plan.waypoints[1].point, PointId{0});
}

TEST(LocalPathPlanner, PointsHeldByOthersNeedABetterEta) {
  World w;
  w.points.add_poi(Vec2(400, 0));
  w.points.add_poi(Vec2(900, 0));
  w.assigner.offer(std::vector<Proposal>{{UavId{1}, PointId{0}, 20.0}});  // 400 m: ETA 28.8 s
  const LocalPlan p = plan(w, Vec3(0, 0, 500));
  EXPECT_EQ(p.plan.waypoints.at(1).point, PointId{1});
}

TEST(LocalPathPlanner, ThermalPointsAreOneLineFromTheNearerEnd) {
  World w;
  w.points.add_thermal_points(ThermalId{4}, {Vec2(500, 300), Vec2(500, 150), Vec2(500, 0)}, Vec2::Zero(),
                              UavId::none(), 0.0);
  const LocalPlan p = plan(w, Vec3(0, 0, 500));
  ASSERT_EQ(p.plan.waypoints.size(), 4u);
  EXPECT_EQ(p.plan.waypoints[1].position_m.y(), 0.0);  // TP2 is nearer: flown backwards
  EXPECT_EQ(p.plan.waypoints[3].position_m.y(), 300.0);
  EXPECT_EQ(p.proposals.size(), 3u);
}

TEST(LocalPathPlanner, WhenAltitudeIsScarceAThermalsPointsComeFirst) {
  World w;
  w.points.add_poi(Vec2(200, 0));  // nearer than the thermal points
  for (int k = 0; k < 10; ++k) w.points.add_poi(Vec2(2000 + 100 * k, 2000 - 150 * k));
  w.points.add_thermal_points(ThermalId{4}, {Vec2(0, 300), Vec2(0, 450), Vec2(0, 600)}, Vec2::Zero(),
                              UavId::none(), 0.0);
  // Plenty of height: the nearest task.
  const LocalPlan high = plan(w, Vec3(0, 0, 5000));
  ASSERT_TRUE(high.feasible);
  EXPECT_EQ(high.plan.waypoints[1].kind, WaypointKind::poi);
  // Less than the remaining tour needs (about 5 km of glide): identifying a
  // thermal is worth the detour.
  const LocalPlan low = plan(w, Vec3(0, 0, 300));
  ASSERT_TRUE(low.feasible);
  EXPECT_EQ(low.plan.waypoints[1].kind, WaypointKind::thermal_point);
  // With the bonus off, the nearest again.
  LocalPlannerParams no_bonus;
  no_bonus.scarce_thermal_point_bonus_s = 0.0;
  const LocalPlan plain = LocalPathPlanner{no_bonus, GlidePerformance{}}.plan(w.view(Vec3(0, 0, 300)));
  EXPECT_EQ(plain.plan.waypoints[1].kind, WaypointKind::poi);
}

TEST(LocalPathPlanner, AThermalSeenOnceIsClimbedOnlyWhenAltitudeIsScarceByDefault) {
  // Ten PoIs over 2 km x 2 km need about 500 m of glide; a thermal detected on one
  // pass, not identified, lies on the way.
  World w;
  for (int k = 0; k < 10; ++k) w.points.add_poi(Vec2(2000 + 100 * k, 2000 - 150 * k));
  BelievedThermal seen_once = thermal(0, Vec2(300, 0));
  seen_once.identified = false;
  seen_once.passes = 1;
  w.thermals.push_back(seen_once);
  const auto climbs = [&](UnidentifiedClimbs rule, double z_m) {
    LocalPlannerParams params;
    params.climb_in_unidentified = rule;
    const LocalPlan p = LocalPathPlanner{params, GlidePerformance{}}.plan(w.view(Vec3(0, 0, z_m)));
    return !p.slots.empty();
  };
  // 220 m above the minimum: scarce. The default climbs, the paper's reading does not.
  EXPECT_EQ(LocalPlannerParams{}.climb_in_unidentified, UnidentifiedClimbs::when_scarce);
  EXPECT_TRUE(climbs(UnidentifiedClimbs::when_scarce, 300.0));
  EXPECT_TRUE(climbs(UnidentifiedClimbs::always, 300.0));
  EXPECT_FALSE(climbs(UnidentifiedClimbs::never, 300.0));
  // Identified, the paper's reading climbs too.
  w.thermals[0].identified = true;
  w.thermals[0].passes = 2;
  EXPECT_TRUE(climbs(UnidentifiedClimbs::never, 300.0));
}

TEST(LocalPathPlanner, AThermalSeenOnceIsClimbedByAUavThatCannotReachItsNearestTaskWhateverItsShareOfTheTour) {
  // Ten PoIs 2 km away, shared by a team of 20: the team's share of the tour is
  // a few metres of height, but the nearest PoI is more than this UAV has.
  World w;
  for (int k = 0; k < 10; ++k) w.points.add_poi(Vec2(2000 + 10 * k, 10 * k));
  BelievedThermal seen_once = thermal(0, Vec2(-300, 0));
  seen_once.identified = false;
  seen_once.passes = 1;
  w.thermals.push_back(seen_once);
  const GlidePerformance glider;
  const double to_nearest_m = LocalPlannerParams{}.safety_coefficient * glider.glide_slope() * 2000.0;
  const auto plan_at = [&](double above_m) {
    PlannerView v = w.view(Vec3(0, 0, glider.min_altitude_m + above_m));
    v.team_size = 20;
    return LocalPathPlanner{LocalPlannerParams{}, glider}.plan(v);
  };
  // Short of the nearest PoI: it climbs in the thermal seen once, behind it.
  const LocalPlan short_of_it = plan_at(to_nearest_m - 20.0);
  ASSERT_EQ(short_of_it.slots.size(), 1u);
  EXPECT_EQ(short_of_it.slots[0].thermal, ThermalId{0});
  // With the height to reach it and the thermal reserve: it flies on.
  const LocalPlan enough = plan_at(to_nearest_m + 150.0);
  EXPECT_TRUE(enough.slots.empty());
  EXPECT_EQ(enough.plan.waypoints[1].kind, WaypointKind::poi);
}

/// A far PoI, a thermal 300 m east and UAV 1 climbing in it from 150 m at
/// t = 0: 16 m above where a UAV from the origin at 190 m arrives, so it waits.
ClimbSlot add_busy_thermal(World& w) {
  w.points.add_poi(Vec2(30000, 0));
  w.thermals.push_back(thermal(0, Vec2(300, 0)));
  ClimbSlot busy;
  busy.uav = UavId{1};
  busy.thermal = ThermalId{0};
  busy.entry_s = 0.0;
  busy.entry_z_m = 150.0;
  busy.top_m = 1000.0;
  w.access.set(UavId{1}, {busy});
  return busy;
}

TEST(LocalPathPlanner, WaitsOutsideWhenTheThermalManagerSaysSo) {
  World w;
  const ClimbSlot busy = add_busy_thermal(w);
  const LocalPlan p = plan(w, Vec3(0, 0, 190));
  ASSERT_TRUE(p.feasible);
  ASSERT_GE(p.plan.waypoints.size(), 4u);
  EXPECT_EQ(p.plan.waypoints[1].kind, WaypointKind::hold);
  EXPECT_EQ(p.plan.waypoints[2].kind, WaypointKind::thermal_entry);
  ASSERT_EQ(p.slots.size(), 1u);
  EXPECT_TRUE(slots_compatible(p.slots[0], busy, 25.0 - 1e-6));
}

/// How far from a believed centre a hold circle is placed first: outside the
/// thermal's radius (80 m here) by hold_offset_m, and far enough for a UAV on
/// it (its circle and a turn to join it) to keep the hold clearance from a
/// climber's orbit round the centre.
double first_hold_distance_m() {
  const GlidePerformance g;
  return std::max(80.0 + LocalPlannerParams{}.hold_offset_m,
                  2.0 * g.orbit_radius_m + g.tightest_turn_radius_m() + PlannerView{}.hold_clearance_m);
}

TEST(LocalPathPlanner, TwoWaitingAtOneThermalAtOnceHoldOnCirclesApart) {
  // As above, and a third UAV already waits where this one would: on the side
  // it comes from, at the same time and altitudes. This one holds on a circle
  // clear of that one's (two hold circles and the horizontal minimum apart),
  // outside the thermal, and its slot says where.
  World w;
  add_busy_thermal(w);
  const LocalPlan alone = plan(w, Vec3(0, 0, 190));
  ASSERT_EQ(alone.slots.size(), 1u);
  ASSERT_TRUE(alone.slots[0].holds());
  const Vec2 first_offset = alone.slots[0].hold_offset_m;
  EXPECT_NEAR(first_offset.x(), -first_hold_distance_m(), 1e-9);  // the side it comes from
  EXPECT_NEAR(first_offset.y(), 0.0, 1e-9);
  EXPECT_NEAR(alone.plan.waypoints[1].position_m.x(), 300.0 + first_offset.x(), 1e-9);

  ClimbSlot waiting = alone.slots[0];
  waiting.uav = UavId{2};
  waiting.entry_s += 200.0;   // it waits longer, so this one's hold overlaps all of it,
  waiting.entry_z_m -= 40.0;  // and enters below this one's climb
  w.access.set(UavId{2}, {waiting});
  const LocalPlan p = plan(w, Vec3(0, 0, 190));
  ASSERT_EQ(p.slots.size(), 1u);
  ASSERT_TRUE(p.slots[0].holds());
  const Vec2 offset = p.slots[0].hold_offset_m;
  const double spacing_m = 2.0 * GlidePerformance{}.orbit_radius_m + PlannerView{}.horizontal_separation_m;
  EXPECT_GE((offset - waiting.hold_offset_m).norm(), spacing_m);
  EXPECT_GE(offset.norm(), first_hold_distance_m() - 1e-9);
  EXPECT_NEAR((p.plan.waypoints[1].position_m.head<2>() - Vec2(300, 0) - offset).norm(), 0.0, 1e-9);

  // Held far above this one's altitudes, the other is no obstacle: the side it comes from again.
  waiting.entry_z_m = 190.0 + 25.0;
  waiting.hold_z_m = waiting.entry_z_m + 10.0;
  w.access.set(UavId{2}, {waiting});
  const LocalPlan clear = plan(w, Vec3(0, 0, 190));
  ASSERT_EQ(clear.slots.size(), 1u);
  EXPECT_NEAR((clear.slots[0].hold_offset_m - first_offset).norm(), 0.0, 1e-9);
}

// Stress mission 3335 of seed 3: a UAV held outside a thermal 145 m from its
// believed centre, just clear of a climber's orbit round that centre on paper;
// the climber circled nearer (centring), the hold drifted with the belief and
// the UAV joining its circle swung in a turn's width toward the climber: they
// passed at 49.98 m, 24 m apart in altitude. A hold keeps clear of where the
// climbers report circling, with the turn to join it.
TEST(LocalPathPlanner, AHoldKeepsClearOfTheCircleAClimberReports) {
  World w;
  const ClimbSlot busy = add_busy_thermal(w);
  const LocalPlan unreported = plan(w, Vec3(0, 0, 190));
  ASSERT_EQ(unreported.slots.size(), 1u);
  ASSERT_TRUE(unreported.slots[0].holds());
  EXPECT_NEAR(unreported.slots[0].hold_offset_m.x(), -first_hold_distance_m(), 1e-9);

  // The climber reports its circle centred 100 m west of the believed centre,
  // on the side this UAV comes from.
  const GlidePerformance g;
  const ClimbCircle circle{busy.uav, busy.thermal, 0.0, Vec2(200, 0), Vec2::Zero(), g.orbit_radius_m, 150.0};
  PlannerView v = w.view(Vec3(0, 0, 190));
  v.climb_circles = std::span(&circle, 1);
  const LocalPlan p = LocalPathPlanner{LocalPlannerParams{}, g}.plan(v);
  ASSERT_EQ(p.slots.size(), 1u);
  ASSERT_TRUE(p.slots[0].holds());
  const Vec2 hold_centre = Vec2(300, 0) + p.slots[0].hold_offset_m;
  const double needed_m = 2.0 * g.orbit_radius_m + g.tightest_turn_radius_m() + v.hold_clearance_m;
  EXPECT_GE((hold_centre - circle.centre_m).norm(), needed_m - 1e-9);
  EXPECT_NEAR((p.plan.waypoints[1].position_m.head<2>() - hold_centre).norm(), 0.0, 1e-9);
}

/// UAV uav's plan from position at now in w, its slots set in w's Thermal Manager.
LocalPlan plan_and_hold_slots(World& w, int uav, Vec3 position, double now) {
  const LocalPlan p = LocalPathPlanner{LocalPlannerParams{}, GlidePerformance{}}.plan(w.view(position, now, uav));
  w.access.set(UavId{uav}, p.slots);
  return p;
}

// Stress mission 6591 of seed 1: a UAV holding outside a thermal replanned every
// second, and each plan put the hold circle on the side the UAV was then, so the
// circle chased the UAV round, 10 m a second, off the path its conflicts were
// predicted on (a neighbour's maneuver planned 55.7 m clear passed at 49.9 m).
TEST(LocalPathPlanner, AUavThatHoldsOutsideAThermalKeepsItsHoldCircleWhenItReplansFromElsewhereOnIt) {
  World w;
  add_busy_thermal(w);
  const LocalPlan first = plan_and_hold_slots(w, 0, Vec3(0, 0, 190), 0.0);
  ASSERT_EQ(first.slots.size(), 1u);
  ASSERT_TRUE(first.slots[0].holds());
  const Vec2 offset = first.slots[0].hold_offset_m;
  // A quarter of the way round its circle, a few seconds on.
  const double r = GlidePerformance{}.orbit_radius_m;
  const Vec3 on_circle(300.0 + offset.x(), offset.y() + r, 188.0);
  const LocalPlan again = plan_and_hold_slots(w, 0, on_circle, 3.0);
  ASSERT_EQ(again.slots.size(), 1u);
  ASSERT_TRUE(again.slots[0].holds());
  EXPECT_NEAR((again.slots[0].hold_offset_m - offset).norm(), 0.0, 1e-9);
  EXPECT_NEAR((again.plan.waypoints[1].position_m.head<2>() - Vec2(300, 0) - offset).norm(), 0.0, 1e-9);
  // A UAV new to the thermal, from there, holds on the side it comes from.
  w.access.clear(UavId{0});
  const LocalPlan fresh = plan_and_hold_slots(w, 0, on_circle, 3.0);
  ASSERT_EQ(fresh.slots.size(), 1u);
  EXPECT_GT((fresh.slots[0].hold_offset_m - offset).norm(), 1.0);
}

// Stress missions 5181 and 9675 of seed 2: two UAVs waiting at one thermal
// swapped places at every replanning (a slot is timed at exactly d_safety behind
// the UAV ahead, whose replanning a second later and 2 m lower then no longer
// fitted in front of it), waited longer each time, and lost separation.
TEST(LocalPathPlanner, AUavAheadInAThermalsQueueKeepsItsPlaceAndTheOneBehindMovesBack) {
  World w;
  w.points.add_poi(Vec2(30000, 0));
  w.thermals.push_back(thermal(0, Vec2(300, 0)));
  // UAV 1 is first to the thermal (queued at t = 0); UAV 0, a second later at
  // the same height, is timed d_safety behind it (queued at t = 1).
  const ClimbSlot first = plan_and_hold_slots(w, 1, Vec3(0, 0, 190), 0.0).slots.at(0);
  const ClimbSlot behind = plan_and_hold_slots(w, 0, Vec3(0, 0, 190), 1.0).slots.at(0);
  EXPECT_DOUBLE_EQ(first.queued_s, 0.0);
  EXPECT_DOUBLE_EQ(behind.queued_s, 1.0);
  EXPECT_GT(behind.entry_s, first.entry_s);
  EXPECT_NEAR(first.z_at(behind.entry_s) - behind.entry_z_m, 25.0, 1e-3);

  // UAV 1 replans a second later and 2 m lower: straight in on arrival, still
  // first, though that no longer fits in front of UAV 0's slot.
  const ClimbSlot replanned = plan_and_hold_slots(w, 1, Vec3(0, 0, 188), 1.0).slots.at(0);
  EXPECT_DOUBLE_EQ(replanned.queued_s, 0.0);
  EXPECT_FALSE(replanned.holds());
  EXPECT_NEAR(replanned.entry_s, first.entry_s + 1.0, 1e-9);
  EXPECT_FALSE(slots_compatible(replanned, behind, 25.0));
  // A UAV new to the thermal with that request would have gone behind UAV 0.
  World fresh = w;
  fresh.access.clear(UavId{1});
  const ClimbSlot newcomer = plan_and_hold_slots(fresh, 2, Vec3(0, 0, 188), 1.0).slots.at(0);
  EXPECT_GT(newcomer.entry_s, behind.entry_s);

  // UAV 0 replans and moves back behind it, keeping its own place in the queue.
  const ClimbSlot moved = plan_and_hold_slots(w, 0, Vec3(0, 0, 190), 2.0).slots.at(0);
  EXPECT_DOUBLE_EQ(moved.queued_s, 1.0);
  EXPECT_GT(moved.entry_s, behind.entry_s);
  EXPECT_TRUE(slots_compatible(moved, replanned, 25.0 - 1e-6));
}

TEST(LocalPathPlanner, TiesAreBrokenByPointOrder) {
  World w;
  w.points.add_poi(Vec2(0, 500));
  w.points.add_poi(Vec2(500, 0));
  EXPECT_EQ(plan(w, Vec3(0, 0, 500)).plan.waypoints.at(1).point, PointId{0});
}

TEST(LocalPathPlanner, AClimbInProgressCarriesOn) {
  World w;
  w.points.add_poi(Vec2(3000, 0));
  w.thermals.push_back(thermal(0, Vec2(0, 0)));
  PlannerView v = w.view(Vec3(40, 0, 400));
  v.climbing_in = ThermalId{0};
  v.climbing_exit_m = 1000.0;
  v.climbing_entry_s = -50.0;
  v.climbing_entry_z_m = 305.0;
  const LocalPlan p = LocalPathPlanner{LocalPlannerParams{}, GlidePerformance{}}.plan(v);
  ASSERT_GE(p.plan.waypoints.size(), 3u);
  EXPECT_EQ(p.plan.waypoints[1].kind, WaypointKind::thermal_entry);
  EXPECT_EQ(p.plan.waypoints[2].kind, WaypointKind::thermal_exit);
}

TEST(LocalPathPlanner, AClimbEndsWhereItsThermalDriftsOutOfTheArea) {
  // The climb to 1000 m would take the drifting thermal 1.3 km east, out of the
  // area: it ends where its circle, and the turn away from it, still fit inside
  // the area's edge, lower, and no climb starts outside that.
  World w;
  w.points.add_poi(Vec2(30000, 0));
  BelievedThermal t = thermal(0, Vec2(300, 0));
  t.drift_mps = Vec2(3.0, 0.0);
  w.thermals.push_back(t);
  PlannerView v = w.view(Vec3(0, 0, 180));
  const LocalPathPlanner planner{LocalPlannerParams{}, GlidePerformance{}};
  const LocalPlan open = planner.plan(v);
  ASSERT_EQ(open.plan.kind, PlanKind::thermal);
  EXPECT_DOUBLE_EQ(open.plan.waypoints[2].position_m.z(), 1000.0);
  v.area = PlanarBounds{Vec2(-1000, -1000), Vec2(1000, 1000)};
  const LocalPlan bounded = planner.plan(v);
  ASSERT_EQ(bounded.plan.kind, PlanKind::thermal);
  const Waypoint& exit = bounded.plan.waypoints[2];
  EXPECT_LT(exit.position_m.z(), 700.0);
  EXPECT_GT(exit.position_m.z(), 400.0);
  const double margin_m = GlidePerformance{}.climb_margin_m(0.0);  // 40 m circle, 34 m turn
  EXPECT_NEAR(margin_m, 40.0 + 13.89 / paper::kMaxTurnRate_radps, 1e-12);
  EXPECT_NEAR(exit.horizontal_at(exit.eta_s).x(), 1000.0 - margin_m, 1e-6);
  ASSERT_EQ(bounded.slots.size(), 1u);
  EXPECT_DOUBLE_EQ(bounded.slots[0].top_m, exit.position_m.z());
  // In a wind the turn away drifts toward the edge: half a full-bank turn's time
  // of it more (3 m/s x pi x 34 m / 13.89 m/s = 23 m).
  v.wind_mps = Vec2(3.0, 0.0);
  const double windy_margin_m = GlidePerformance{}.climb_margin_m(3.0);
  EXPECT_NEAR(windy_margin_m - margin_m, 3.0 * kPi / paper::kMaxTurnRate_radps, 1e-12);
  const LocalPlan windy = planner.plan(v);
  ASSERT_EQ(windy.plan.kind, PlanKind::thermal);
  EXPECT_NEAR(windy.plan.waypoints[2].horizontal_at(windy.plan.waypoints[2].eta_s).x(), 1000.0 - windy_margin_m,
              1e-6);
  v.wind_mps = Vec2::Zero();
  // A thermal already drifting out before the UAV gets there is not climbed in.
  v.area = PlanarBounds{Vec2(-1000, -1000), Vec2(320, 1000)};
  EXPECT_FALSE(planner.plan(v).feasible);
}

/// PoIs 0 and 1 at x = -500 and +500 m, for a UAV at the origin.
World two_pois_500_m_either_side() {
  World w;
  w.points.add_poi(Vec2(-500, 0));
  w.points.add_poi(Vec2(500, 0));
  return w;
}

TEST(LocalPathPlanner, InAWindTheDownwindPoiIsNearerAndItsEtaIsAtGroundSpeed) {
  // Two PoIs 500 m away either side; 4 m/s toward +x: the downwind one is reached
  // at 13.89 + 4 m/s, and its altitude loss is the sink over that shorter time.
  // By ETA alone (no cost to go) it is the one planned.
  const World w = two_pois_500_m_either_side();
  PlannerView v = w.view(Vec3(0, 0, 500));
  v.wind_mps = Vec2(4.0, 0.0);
  LocalPlannerParams by_eta;
  by_eta.wind_cost_to_go = false;
  const LocalPlan p = LocalPathPlanner{by_eta, GlidePerformance{}}.plan(v);
  ASSERT_EQ(p.plan.waypoints.size(), 2u);
  EXPECT_EQ(p.plan.waypoints[1].point, PointId{1});
  EXPECT_NEAR(p.proposals.at(0).eta_s, 500.0 / 17.89, 1e-9);
  EXPECT_NEAR(p.plan.waypoints[1].position_m.z(), 500.0 - 1.11 * 500.0 / 17.89, 1e-9);
  // Against the wind it would be the other one.
  v.wind_mps = Vec2(-4.0, 0.0);
  const LocalPlan q = LocalPathPlanner{by_eta, GlidePerformance{}}.plan(v);
  EXPECT_EQ(q.plan.waypoints.at(1).point, PointId{0});
}

TEST(LocalPathPlanner, InAWindTheUpwindPoiComesFirstWhenTheTourThroughBothIsQuickerSo) {
  // The same two PoIs in 4 m/s toward +x. Upwind first takes 500 / 9.89 +
  // 1000 / 17.89 = 106.5 s for both, downwind first 500 / 17.89 + 1000 / 9.89 =
  // 129.1 s: with the wind's cost to go the plan takes the upwind one, though it
  // is further by air, and its ETA is still its own (at 9.89 m/s).
  const World w = two_pois_500_m_either_side();
  PlannerView v = w.view(Vec3(0, 0, 500));
  v.wind_mps = Vec2(4.0, 0.0);
  const LocalPlan p = LocalPathPlanner{LocalPlannerParams{}, GlidePerformance{}}.plan(v);
  ASSERT_EQ(p.plan.waypoints.size(), 2u);
  EXPECT_EQ(p.plan.waypoints[1].point, PointId{0});
  EXPECT_NEAR(p.proposals.at(0).eta_s, 500.0 / 9.89, 1e-9);
  // Against the wind the upwind one is the other.
  v.wind_mps = Vec2(-4.0, 0.0);
  const LocalPlan q = LocalPathPlanner{LocalPlannerParams{}, GlidePerformance{}}.plan(v);
  EXPECT_EQ(q.plan.waypoints.at(1).point, PointId{1});
}

TEST(LocalPathPlanner, AHeadwindLegThatStillAirWouldReachIsOutOfReach) {
  // 2 km needs 1.1 x 160 m in still air: 200 m above the minimum is enough. Into
  // 6 m/s it needs 1.1 x 1.11 x 2000 / 7.89 = 310 m: out of reach.
  World w;
  w.points.add_poi(Vec2(2000, 0));
  PlannerView v = w.view(Vec3(0, 0, 300));
  ASSERT_TRUE(LocalPathPlanner(LocalPlannerParams{}, GlidePerformance{}).plan(v).feasible);
  v.wind_mps = Vec2(-6.0, 0.0);
  EXPECT_FALSE(LocalPathPlanner(LocalPlannerParams{}, GlidePerformance{}).plan(v).feasible);
  v.wind_mps = Vec2(6.0, 0.0);  // with it: easily
  EXPECT_TRUE(LocalPathPlanner(LocalPlannerParams{}, GlidePerformance{}).plan(v).feasible);
}

TEST(LocalPathPlanner, InAWindThermalPointsAreMetWhereTheyHaveDrifted) {
  // Points made at t = 0 moving with a 6 m/s wind: planned at 20 s, they are 120 m
  // downwind; carried by the air mass, each is met after its distance now (air),
  // and each waypoint is where its point will be then, moving with it.
  World w;
  const Vec2 wind(6.0, 0.0);
  w.points.add_thermal_points(ThermalId{4}, {Vec2(500, -150), Vec2(500, 0), Vec2(500, 150)}, wind,
                              UavId::none(), 0.0);
  PlannerView v = w.view(Vec3(0, 0, 500), 20.0);
  v.wind_mps = wind;
  const LocalPathPlanner planner{LocalPlannerParams{}, GlidePerformance{}};
  const LocalPlan p = planner.plan(v);
  ASSERT_EQ(p.plan.waypoints.size(), 4u);
  const double v_air = GlidePerformance{}.airspeed_mps;
  const double eta1 = 20.0 + Vec2(620, -150).norm() / v_air;
  const Waypoint& tp1 = p.plan.waypoints[1];
  EXPECT_EQ(tp1.kind, WaypointKind::thermal_point);
  EXPECT_NEAR(tp1.eta_s, eta1, 1e-9);
  EXPECT_NEAR((tp1.horizontal_at(eta1) - Vec2(500 + 6.0 * eta1, -150)).norm(), 0.0, 1e-9);
  EXPECT_EQ(tp1.drift_mps, wind);
  // Along the line: 150 m of air each, as in still air.
  EXPECT_NEAR(p.plan.waypoints[2].eta_s - eta1, 150.0 / v_air, 1e-9);
  EXPECT_NEAR(p.plan.waypoints[3].eta_s - eta1, 300.0 / v_air, 1e-9);
  const Waypoint& tp2 = p.plan.waypoints[3];
  EXPECT_NEAR(tp2.horizontal_at(tp2.eta_s).x(), 500.0 + 6.0 * tp2.eta_s, 1e-9);
  // Fixed over the ground instead, they would be met upwind of that.
  World fixed;
  fixed.points.add_thermal_points(ThermalId{4}, {Vec2(500, -150), Vec2(500, 0), Vec2(500, 150)},
                                  Vec2::Zero(), UavId::none(), 0.0);
  PlannerView f = fixed.view(Vec3(0, 0, 500), 20.0);
  f.wind_mps = wind;
  EXPECT_DOUBLE_EQ(planner.plan(f).plan.waypoints[1].horizontal_at(eta1).x(), 500.0);
}

TEST(LocalPathPlanner, InAWindAScarceUavClimbsThoughTheThermalCarriesItFromItsPoints) {
  // Thirty PoIs upwind need more height than the UAV has. A climb in a thermal
  // drifting at 6 m/s carries the UAV downwind, and it must fly that back into the
  // wind: at 6 m/s a net metre costs 3.17 times its still-air 1 / climb rate, and a
  // metre gained is worth that (times the weight), so it climbs. Valued at the
  // still-air 1 / climb rate (a weight of 1.2 / 3.17 here), it would pass the
  // thermal by.
  World w;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 6; ++j) w.points.add_poi(Vec2(-1500.0 - 500.0 * i, -1000.0 + 400.0 * j));
  }
  BelievedThermal t = thermal(0, Vec2(-300, 200));
  t.drift_mps = Vec2(6.0, 0.0);
  w.thermals.push_back(t);
  PlannerView v = w.view(Vec3(0, 0, 600));
  v.wind_mps = Vec2(6.0, 0.0);
  const LocalPlan p = LocalPathPlanner{LocalPlannerParams{}, GlidePerformance{}}.plan(v);
  ASSERT_TRUE(p.feasible);
  EXPECT_EQ(p.plan.kind, PlanKind::thermal_to_point);
  EXPECT_EQ(p.plan.waypoints.at(1).kind, WaypointKind::thermal_entry);
  LocalPlannerParams still_air_value;
  still_air_value.scarce_altitude_weight = 1.2 / 3.17;
  const LocalPlan q = LocalPathPlanner{still_air_value, GlidePerformance{}}.plan(v);
  EXPECT_EQ(q.plan.kind, PlanKind::to_point);
}

TEST(LocalPathPlanner, ThermalPointsCarriedOutOfTheAreaAreNotFlown) {
  // The line would be met east of x = 700: outside the area, so the PoI instead.
  // (By ETA alone, with no cost to go, the line downwind is the nearer task.)
  World w;
  const Vec2 wind(6.0, 0.0);
  w.points.add_poi(Vec2(-600, 0));
  w.points.add_thermal_points(ThermalId{4}, {Vec2(500, -150), Vec2(500, 0), Vec2(500, 150)}, wind,
                              UavId::none(), 0.0);
  PlannerView v = w.view(Vec3(0, 0, 500), 20.0);
  v.wind_mps = wind;
  LocalPlannerParams by_eta;
  by_eta.wind_cost_to_go = false;
  const LocalPathPlanner planner{by_eta, GlidePerformance{}};
  ASSERT_EQ(planner.plan(v).plan.waypoints.at(1).kind, WaypointKind::thermal_point);
  v.area = PlanarBounds{Vec2(-1000, -1000), Vec2(700, 1000)};
  const LocalPlan p = planner.plan(v);
  ASSERT_EQ(p.plan.waypoints.size(), 2u);
  EXPECT_EQ(p.plan.waypoints[1].kind, WaypointKind::poi);
}

TEST(LocalPathPlanner, WithNothingInReachTheNearestTaskHeadedForIsInTheArea) {
  // Too low for any task: the UAV heads for the nearest anyway, but not for
  // thermal points outside the area when a PoI inside is there to head for.
  World w;
  w.points.add_poi(Vec2(-900, 0));
  w.points.add_thermal_points(ThermalId{4}, {Vec2(300, -150), Vec2(300, 0), Vec2(300, 150)}, Vec2::Zero(),
                              UavId::none(), 0.0);
  PlannerView v = w.view(Vec3(0, 0, GlidePerformance{}.min_altitude_m + 5.0), 20.0);
  const LocalPathPlanner planner{LocalPlannerParams{}, GlidePerformance{}};
  const LocalPlan free = planner.plan(v);
  ASSERT_FALSE(free.feasible);
  ASSERT_EQ(free.plan.waypoints.at(1).kind, WaypointKind::thermal_point);
  v.area = PlanarBounds{Vec2(-1000, -1000), Vec2(200, 1000)};
  const LocalPlan fenced = planner.plan(v);
  ASSERT_EQ(fenced.plan.waypoints.size(), 2u);
  EXPECT_EQ(fenced.plan.waypoints[1].kind, WaypointKind::poi);
}

}  // namespace
}  // namespace soarsim::planner
