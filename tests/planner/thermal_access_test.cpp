#include "soarsim/planner/thermal_access.hpp"

#include <gtest/gtest.h>

namespace soarsim::planner {
namespace {

ClimbSlot slot(int uav, double entry_s, double entry_z, double rate = 1.9, double top = 1000.0) {
  ClimbSlot s;
  s.uav = UavId{uav};
  s.thermal = ThermalId{0};
  s.entry_s = entry_s;
  s.entry_z_m = entry_z;
  s.climb_rate_mps = rate;
  s.top_m = top;
  return s;
}

TEST(ThermalAccess, CrossingClimbersAreUnsafe) {
  // A slow climber entered at 400 m; a fast one entering below at 350 m overtakes it.
  EXPECT_FALSE(slots_compatible(slot(0, 0, 400, 1.0), slot(1, 0, 350, 3.0), 25.0));
  // Same rate, 50 m apart: never closer than 50 m.
  EXPECT_TRUE(slots_compatible(slot(0, 0, 400), slot(1, 0, 350), 25.0));
  // 20 m apart is below d_safety.
  EXPECT_FALSE(slots_compatible(slot(0, 0, 400), slot(1, 0, 380), 25.0));
  // Not in the thermal at the same time.
  EXPECT_TRUE(slots_compatible(slot(0, 0, 400, 1.9, 500), slot(1, 60, 400), 25.0));
  ClimbSlot other = slot(1, 0, 400);
  other.thermal = ThermalId{1};
  EXPECT_TRUE(slots_compatible(slot(0, 0, 400), other, 25.0));
}

TEST(ThermalAccess, EntriesAreSpacedByDSafety) {
  // UAV 0 entered at t = 0 at 300 m, climbing 1.9 m/s. UAV 1 arrives at t = 0 at
  // 300 m too: it must wait outside (sinking 1.11 m/s) until 25 m below it.
  const ClimbSlot first = slot(0, 0, 300);
  ClimbRequest r;
  r.uav = UavId{1};
  r.thermal = ThermalId{0};
  r.arrival_s = 0.0;
  r.arrival_z_m = 300.0;
  r.sink_mps = 1.11;
  r.climb_rate_mps = 1.9;
  r.top_m = 1000.0;
  r.lowest_entry_z_m = 90.0;
  const auto s = earliest_safe_slot(r, std::span<const ClimbSlot>(&first, 1), 25.0);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->entry_s, 25.0 / (1.9 + 1.11), 1e-3);
  EXPECT_NEAR(first.z_at(s->entry_s) - s->entry_z_m, 25.0, 1e-3);
  EXPECT_TRUE(slots_compatible(first, *s, 25.0 - 1e-6));
  // Arriving 40 m below, it enters at once.
  r.arrival_z_m = 260.0;
  const auto now = earliest_safe_slot(r, std::span<const ClimbSlot>(&first, 1), 25.0);
  ASSERT_TRUE(now.has_value());
  EXPECT_DOUBLE_EQ(now->entry_s, 0.0);
}

ClimbRequest arriving(int uav, double arrival_s, double arrival_z_m, double margin_m) {
  ClimbRequest r;
  r.uav = UavId{uav};
  r.thermal = ThermalId{0};
  r.arrival_s = arrival_s;
  r.arrival_z_m = arrival_z_m;
  r.sink_mps = 1.11;
  r.climb_rate_mps = 1.9;
  r.top_m = 1000.0;
  r.lowest_entry_z_m = 90.0;
  r.margin_m = margin_m;
  return r;
}

// Stress missions 5181 and 9675 of seed 2: two UAVs waiting at one thermal
// swapped places at every replanning, and lost separation on their circles.
TEST(ThermalAccess, AUavAheadThatReplansALittleLaterAndLowerKeepsItsPlace) {
  for (const double margin_m : {0.0, 10.0}) {
    // UAV 0 arrives first, at t = 0 at 300 m; UAV 1 at the same time and height
    // is timed behind it, d_safety plus the margin below.
    const std::optional<ClimbSlot> ahead = earliest_safe_slot(arriving(0, 0.0, 300.0, margin_m), {}, 25.0);
    ASSERT_TRUE(ahead.has_value());
    const std::optional<ClimbSlot> behind =
        earliest_safe_slot(arriving(1, 0.0, 300.0, margin_m), std::span<const ClimbSlot>(&*ahead, 1), 25.0);
    ASSERT_TRUE(behind.has_value());
    EXPECT_NEAR(ahead->z_at(behind->entry_s) - behind->entry_z_m, 25.0 + margin_m, 1e-3);
    // UAV 0 replans a second later, 2 m lower, keeping its place.
    ClimbRequest again = arriving(0, 1.0, 298.0, margin_m);
    again.keeps_place = true;
    const std::optional<ClimbSlot> replanned =
        earliest_safe_slot(again, std::span<const ClimbSlot>(&*behind, 1), 25.0);
    ASSERT_TRUE(replanned.has_value());
    if (margin_m == 0.0) {
      EXPECT_GT(replanned->entry_s, behind->entry_s);  // timed at exactly d_safety: it goes behind
    } else {
      EXPECT_DOUBLE_EQ(replanned->entry_s, 1.0);  // straight in, still ahead
      EXPECT_TRUE(slots_compatible(*replanned, *behind, 25.0));
    }
  }
}

TEST(ThermalAccess, AUavNewToAThermalKeepsTheMarginFromEverySlotThere) {
  const ClimbSlot first = slot(0, 0, 300);
  // 30 m below the climber: clear of d_safety (25 m), not of the 10 m margin too.
  EXPECT_DOUBLE_EQ(earliest_safe_slot(arriving(1, 0.0, 270.0, 0.0), std::span<const ClimbSlot>(&first, 1), 25.0)->entry_s, 0.0);
  const std::optional<ClimbSlot> s = earliest_safe_slot(arriving(1, 0.0, 270.0, 10.0), std::span<const ClimbSlot>(&first, 1), 25.0);
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(first.z_at(s->entry_s) - s->entry_z_m, 35.0, 1e-3);
  // One whose plan already held a slot there is checked at d_safety alone.
  ClimbRequest placed = arriving(1, 0.0, 270.0, 10.0);
  placed.keeps_place = true;
  EXPECT_DOUBLE_EQ(earliest_safe_slot(placed, std::span<const ClimbSlot>(&first, 1), 25.0)->entry_s, 0.0);
}

TEST(ThermalAccess, ASlotKeepsClearOfClimbsBegunAndOfSlotsQueuedBeforeIt) {
  ClimbSlot mine = slot(1, 50, 300);
  mine.queued_s = 10.0;
  ClimbSlot other = slot(0, 60, 250);
  other.queued_s = 5.0;  // queued first
  EXPECT_TRUE(keeps_clear_of(mine, other, 20.0));
  EXPECT_FALSE(keeps_clear_of(other, mine, 20.0));  // the earlier need not make way
  other.queued_s = 10.0;                            // the same time: by UAV id
  EXPECT_TRUE(keeps_clear_of(mine, other, 20.0));
  EXPECT_FALSE(keeps_clear_of(other, mine, 20.0));
  other.queued_s = 15.0;  // queued later ...
  EXPECT_FALSE(keeps_clear_of(mine, other, 20.0));
  EXPECT_TRUE(keeps_clear_of(mine, other, 60.0));  // ... but its climb has begun
}

TEST(ThermalAccess, WaitingThatWouldGoTooLowIsRefused) {
  const ClimbSlot first = slot(0, 0, 300, 0.3);
  ClimbRequest r;
  r.uav = UavId{1};
  r.thermal = ThermalId{0};
  r.arrival_z_m = 300.0;
  r.climb_rate_mps = 1.9;  // would overtake: must wait until the first leaves
  r.top_m = 1000.0;
  r.lowest_entry_z_m = 250.0;
  EXPECT_FALSE(earliest_safe_slot(r, std::span<const ClimbSlot>(&first, 1), 25.0).has_value());
}

TEST(ThermalAccess, RenamingAThermalMovesItsSlotsAndNoOthers) {
  ThermalAccess access;
  access.set(UavId{0}, {ClimbSlot{UavId{0}, ThermalId{2}, 10.0, 300.0}, ClimbSlot{UavId{0}, ThermalId{5}, 90.0, 400.0}});
  access.set(UavId{1}, {ClimbSlot{UavId{1}, ThermalId{5}, 20.0, 320.0}});
  access.rename(ThermalId{5}, ThermalId{2});
  EXPECT_EQ(access.others_in(ThermalId{2}, UavId{9}).size(), 3u);
  EXPECT_TRUE(access.others_in(ThermalId{5}, UavId{9}).empty());
  access.rename(ThermalId{7}, ThermalId{2});  // no slots there: nothing
  EXPECT_EQ(access.all().size(), 3u);
}

TEST(ThermalAccess, SlotsPerUavAreReplaced) {
  ThermalAccess access;
  access.set(UavId{0}, {slot(0, 0, 300)});
  access.set(UavId{1}, {slot(1, 10, 200)});
  access.set(UavId{0}, {slot(0, 50, 400)});
  EXPECT_EQ(access.all().size(), 2u);
  const auto others = access.others_in(ThermalId{0}, UavId{1});
  ASSERT_EQ(others.size(), 1u);
  EXPECT_DOUBLE_EQ(others[0].entry_s, 50.0);
  access.clear(UavId{0});
  EXPECT_TRUE(access.others_in(ThermalId{0}, UavId{1}).empty());
}

}  // namespace
}  // namespace soarsim::planner

namespace soarsim::planner {
namespace {

StackedUav climber(int id, Vec3 at, int thermal, double rate_mps, bool climbing = true) {
  StackedUav s;
  s.uav = UavId{id};
  s.climbing = climbing;
  s.circling_in = ThermalId{thermal};
  s.position_m = at;
  s.climb_rate_mps = rate_mps;
  return s;
}

TEST(HeldClimbs, AClimberIsHeldBelowASlowerOneOrOneWithinTheMinimumAndNotBelowAFastOneClearOfIt) {
  const ClimbStackRule rule;
  // 20 m below, 80 m across on the same orbit: one stack whatever the distance now.
  std::vector<StackedUav> s = {climber(0, Vec3(0, 0, 500), 1, 1.9), climber(1, Vec3(80, 0, 520), 1, 0.5)};
  auto held = held_climbs(s, rule);
  ASSERT_TRUE(held[0].has_value());
  EXPECT_EQ(held[0]->above, UavId{1});
  EXPECT_DOUBLE_EQ(held[0]->gap_m, 20.0);
  EXPECT_FALSE(held[1].has_value());
  // The one above climbs at the nominal rate, 30 m up (more than the minimum,
  // within the stacking gap): it keeps ahead, nobody is held.
  s[1].climb_rate_mps = 1.9;
  s[1].position_m.z() = 530.0;
  EXPECT_FALSE(held_climbs(s, rule)[0].has_value());
  // 20 m up, inside the minimum: climbing on at its rate would keep the loss,
  // so the one below is held however fast the one above climbs.
  s[1].position_m.z() = 520.0;
  s[1].climb_rate_mps = 2.5;
  ASSERT_TRUE(held_climbs(s, rule)[0].has_value());
  EXPECT_EQ(held_climbs(s, rule)[0]->above, UavId{1});
  s[1].position_m.z() = 500.0 + rule.minimum_gap_m;
  EXPECT_FALSE(held_climbs(s, rule)[0].has_value());
  // Above the vertical gap: free.
  s[1].climb_rate_mps = 0.5;
  s[1].position_m.z() = 500.0 + rule.vertical_gap_m;
  EXPECT_FALSE(held_climbs(s, rule)[0].has_value());
}

TEST(HeldClimbs, ClimbersOnOrbitsThatComeCloseAreOneStackThoughTheirThermalsDiffer) {
  // Two beliefs of one thermal 110 m apart, 40 m orbits: the circles pass 30 m
  // apart once a turn. Now the UAVs are on the far sides, 190 m apart, and no
  // horizontal test alone would hold the lower one until it is too late.
  const ClimbStackRule rule;
  std::vector<StackedUav> s = {climber(0, Vec3(-40, 0, 815), 1, 1.9), climber(1, Vec3(150, 0, 824), 2, 0.5)};
  EXPECT_FALSE(held_climbs(s, rule)[0].has_value());  // not circling as far as the rule knows
  s[0].orbit_centre_m = Vec2(0, 0);
  s[0].orbit_radius_m = 40.0;
  s[1].orbit_centre_m = Vec2(110, 0);
  s[1].orbit_radius_m = 40.0;
  ASSERT_TRUE(held_climbs(s, rule)[0].has_value());
  // Orbits that stay further apart than the reach: separate stacks.
  s[1].orbit_centre_m = Vec2(80.0 + rule.horizontal_reach_m + 1.0, 0);
  s[1].position_m.x() = s[1].orbit_centre_m.x() + 40.0;
  EXPECT_FALSE(held_climbs(s, rule)[0].has_value());
}

TEST(HeldClimbs, AUavGlidingInAboveAClimberHoldsItOnceWithinReachOfItsCircle) {
  // Mission 3023 of stress seed 1: a maneuver made UAV 1 late for its slot, and it
  // glides in sinking 1 m/s, 34 m above UAV 0 rising 1.9 m/s on its 30 m circle.
  // Not circling yet, 85 m across: only its way into the same thermal makes the two one stack.
  const ClimbStackRule rule;
  StackedUav below = climber(0, Vec3(30, 0, 376), 7, 1.9);
  below.orbit_centre_m = Vec2(0, 0);
  below.orbit_radius_m = 30.0;
  StackedUav above = climber(1, Vec3(-85, 0, 410), 0, -1.0, false);
  above.circling_in = ThermalId::none();
  std::vector<StackedUav> s = {below, above};
  EXPECT_FALSE(held_climbs(s, rule)[0].has_value());  // bound elsewhere, 115 m away
  s[1].entering = ThermalId{7};
  ASSERT_TRUE(held_climbs(s, rule)[0].has_value());
  EXPECT_EQ(held_climbs(s, rule)[0]->above, UavId{1});
  EXPECT_DOUBLE_EQ(held_climbs(s, rule)[0]->gap_m, 34.0);
  // Farther out than the reach from the climber's circle: not yet.
  s[1].position_m.x() = -(30.0 + rule.horizontal_reach_m + 1.0);
  EXPECT_FALSE(held_climbs(s, rule)[0].has_value());
  // Bound for another thermal, however near: the horizontal test alone, as before.
  s[1].position_m.x() = -85.0;
  s[1].entering = ThermalId{8};
  EXPECT_FALSE(held_climbs(s, rule)[0].has_value());
  // Entering below the climber: nothing to hold.
  s[1].entering = ThermalId{7};
  s[1].position_m.z() = 350.0;
  EXPECT_FALSE(held_climbs(s, rule)[0].has_value());
}

TEST(HeldClimbs, AClimberSinkingOntoOneItHoldsBelowMakesWay) {
  // Stress mission 4819 of seed 1: UAV 1 sank at 1.3 m/s off the core, 35 m above
  // UAV 0, which it held level in good lift; held, UAV 0 could not get out of its way.
  const ClimbStackRule rule;
  std::vector<StackedUav> s = {climber(0, Vec3(0, 0, 886), 3, 1.9), climber(1, Vec3(40, 0, 921), 3, -1.3)};
  s[1].climb_age_s = rule.make_way_after_s;
  std::vector<std::optional<HeldClimb>> held = held_climbs(s, rule);
  ASSERT_TRUE(held[0].has_value());
  EXPECT_EQ(climbs_making_way(s, held, rule), (std::vector<bool>{false, true}));
  // A climb just begun still has the glide's sink in its rate (mission 9645: a UAV
  // made way at once, replanned into the thermal and made way again, sinking on).
  s[1].climb_age_s = rule.make_way_after_s - 1.0;
  EXPECT_EQ(climbs_making_way(s, held, rule), (std::vector<bool>{false, false}));
  s[1].climb_age_s = rule.make_way_after_s;
  // Not sinking (slower than nominal, so still holding): it climbs on.
  s[1].climb_rate_mps = 0.5;
  held = held_climbs(s, rule);
  ASSERT_TRUE(held[0].has_value());
  EXPECT_EQ(climbs_making_way(s, held, rule), (std::vector<bool>{false, false}));
  // Sinking, but holding nobody (far above the stacking gap): its own stall rule decides.
  s[1].climb_rate_mps = -1.3;
  s[1].position_m.z() = 886.0 + rule.vertical_gap_m + 1.0;
  held = held_climbs(s, rule);
  EXPECT_FALSE(held[0].has_value());
  EXPECT_EQ(climbs_making_way(s, held, rule), (std::vector<bool>{false, false}));
  // Not circling in a thermal (gliding past): nothing to end.
  s[1].position_m.z() = 921.0;
  s[1].circling_in = ThermalId::none();
  s[1].climbing = false;
  held = held_climbs(s, rule);
  ASSERT_TRUE(held[0].has_value());  // within 65 m, sinking: it holds the climber below
  EXPECT_EQ(climbs_making_way(s, held, rule), (std::vector<bool>{false, false}));
}

}  // namespace
}  // namespace soarsim::planner
