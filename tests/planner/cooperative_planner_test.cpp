#include "soarsim/planner/cooperative_planner.hpp"

#include <gtest/gtest.h>

#include "support/planner_world.hpp"

namespace soarsim::planner {
namespace {

/// A far PoI and a thermal 300 m east of the UAVs, which wait to climb in it.
struct QueueWorld : test::PlannerWorld {
  CooperativePlanner team{LocalPathPlanner{LocalPlannerParams{}, GlidePerformance{}}};

  QueueWorld() {
    points.add_poi(Vec2(30000, 0));
    thermals.push_back(test::believed_thermal(0, Vec2(300, 0)));
  }

  PlannerView view(int uav, Vec3 position, double now) const { return PlannerWorld::view(position, now, uav); }

  Commitment commit(const PlannerView& v, LocalPlan proposal) {
    return team.commit(v, std::move(proposal), assigner, access);
  }
};

// One round as the engine runs it: both UAVs propose from one snapshot, then
// commit in ascending id. UAV 1, first in the thermal's queue, replans a second
// later and 2 m lower; UAV 0's slot, timed exactly d_safety behind it, is in the
// way of its entry. UAV 1 keeps its place, and UAV 0 moves back the next round.
TEST(CooperativePlanner, TheUavFirstInAThermalsQueueKeepsItsPlaceAndTheOneBehindMovesBack) {
  QueueWorld w;
  const PlannerView first_view = w.view(1, Vec3(0, 0, 190), 0.0);
  const ClimbSlot first = w.commit(first_view, w.team.propose(first_view)).plan.slots.at(0);
  const PlannerView behind_view = w.view(0, Vec3(0, 0, 190), 1.0);
  const ClimbSlot behind = w.commit(behind_view, w.team.propose(behind_view)).plan.slots.at(0);
  ASSERT_GT(behind.entry_s, first.entry_s);

  const PlannerView v0 = w.view(0, Vec3(0, 0, 190), 2.0);
  const PlannerView v1 = w.view(1, Vec3(0, 0, 188), 2.0);
  LocalPlan p0 = w.team.propose(v0);
  LocalPlan p1 = w.team.propose(v1);
  const Commitment c0 = w.commit(v0, std::move(p0));
  const Commitment c1 = w.commit(v1, std::move(p1));
  EXPECT_EQ(c1.replans, 0);
  const ClimbSlot ahead = c1.plan.slots.at(0);
  EXPECT_NEAR(ahead.entry_s, first.entry_s + 2.0, 1e-9);  // straight in on arrival
  EXPECT_DOUBLE_EQ(ahead.queued_s, 0.0);
  EXPECT_FALSE(slots_compatible(ahead, c0.plan.slots.at(0), 25.0));  // for one round

  const PlannerView next = w.view(0, Vec3(0, 0, 190), 3.0);
  const Commitment moved = w.commit(next, w.team.propose(next));
  ASSERT_EQ(moved.plan.slots.size(), 1u);
  EXPECT_DOUBLE_EQ(moved.plan.slots[0].queued_s, 1.0);
  EXPECT_GT(moved.plan.slots[0].entry_s, behind.entry_s);
  EXPECT_TRUE(slots_compatible(moved.plan.slots[0], ahead, 25.0 - 1e-6));
}

// A proposal made before a slot queued ahead of it was committed is planned again.
TEST(CooperativePlanner, AClimbThatNoLongerFitsASlotQueuedAheadIsPlannedAgain) {
  QueueWorld w;
  const PlannerView v1 = w.view(1, Vec3(0, 0, 190), 0.0);
  const PlannerView v2 = w.view(2, Vec3(0, 0, 190), 0.0);
  LocalPlan p2 = w.team.propose(v2);  // from the snapshot with the thermal empty
  EXPECT_FALSE(p2.slots.at(0).holds());
  w.commit(v1, w.team.propose(v1));   // UAV 1 in the same second: ahead, by id
  const Commitment c2 = w.commit(v2, std::move(p2));
  EXPECT_GE(c2.replans, 1);
  ASSERT_EQ(c2.plan.slots.size(), 1u);
  EXPECT_TRUE(slots_compatible(c2.plan.slots[0], w.access.others_in(ThermalId{0}, UavId{2}).at(0), 25.0 - 1e-6));
}

}  // namespace
}  // namespace soarsim::planner
