#include "soarsim/planner/point_assigner.hpp"

#include <gtest/gtest.h>

namespace soarsim::planner {
namespace {

using Kind = AssignmentDecision::Kind;

TEST(PointAssigner, AFreePointGoesToItsProposer) {
  PointAssigner pa(5.0);
  const std::vector<Proposal> plan = {{UavId{1}, PointId{7}, 100.0}};
  const auto d = pa.offer(plan);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].kind, Kind::assigned);
  EXPECT_EQ(pa.holder(PointId{7})->uav, UavId{1});
}

TEST(PointAssigner, HysteresisOfTVisit) {
  // Held with ETA 100 s and t_visit 5 s: better by 4 s does not take it, by 6 s does.
  PointAssigner pa(5.0);
  pa.offer(std::vector<Proposal>{{UavId{0}, PointId{3}, 100.0}});
  const auto by4 = pa.offer(std::vector<Proposal>{{UavId{1}, PointId{3}, 96.0}});
  EXPECT_EQ(by4.at(0).kind, Kind::rejected);
  EXPECT_EQ(by4.at(0).previous_holder, UavId{0});
  EXPECT_EQ(pa.holder(PointId{3})->uav, UavId{0});
  const auto by6 = pa.offer(std::vector<Proposal>{{UavId{1}, PointId{3}, 94.0}});
  EXPECT_EQ(by6.at(0).kind, Kind::reassigned);
  EXPECT_EQ(pa.holder(PointId{3})->uav, UavId{1});
  EXPECT_DOUBLE_EQ(pa.holder(PointId{3})->eta_s, 94.0);
}

TEST(PointAssigner, TheHolderRefreshesItsEtaAndDropsWhatItNoLongerPlans) {
  PointAssigner pa(5.0);
  pa.offer(std::vector<Proposal>{{UavId{0}, PointId{1}, 50.0}, {UavId{0}, PointId{2}, 80.0}});
  const auto d = pa.offer(std::vector<Proposal>{{UavId{0}, PointId{1}, 55.0}});
  EXPECT_EQ(d.at(0).kind, Kind::kept);
  EXPECT_DOUBLE_EQ(pa.holder(PointId{1})->eta_s, 55.0);
  EXPECT_FALSE(pa.holder(PointId{2}).has_value());
}

TEST(PointAssigner, AnOfferStopsAtItsFirstRejection) {
  PointAssigner pa(5.0);
  pa.offer(std::vector<Proposal>{{UavId{0}, PointId{2}, 10.0}});
  const auto d = pa.offer(std::vector<Proposal>{
      {UavId{1}, PointId{1}, 20.0}, {UavId{1}, PointId{2}, 30.0}, {UavId{1}, PointId{3}, 40.0}});
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[1].kind, Kind::rejected);
  EXPECT_FALSE(pa.holder(PointId{3}).has_value());
  EXPECT_EQ(pa.holder(PointId{1})->uav, UavId{1});
}

TEST(PointAssigner, ReleaseAndRemove) {
  PointAssigner pa(5.0);
  pa.offer(std::vector<Proposal>{{UavId{0}, PointId{1}, 10.0}});
  pa.offer(std::vector<Proposal>{{UavId{1}, PointId{2}, 10.0}});
  pa.release(UavId{0});
  EXPECT_FALSE(pa.holder(PointId{1}).has_value());
  pa.remove(PointId{2});
  EXPECT_FALSE(pa.holder(PointId{2}).has_value());
  EXPECT_TRUE(pa.would_win(PointId{2}, UavId{3}, 1e9));
}

}  // namespace
}  // namespace soarsim::planner
