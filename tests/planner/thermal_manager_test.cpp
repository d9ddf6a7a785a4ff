#include "soarsim/planner/thermal_manager.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "soarsim/planner/points.hpp"
#include "soarsim/planner/shared_belief.hpp"
#include "soarsim/planner/thermal_access.hpp"
#include "soarsim/thermals/updraft.hpp"

namespace soarsim::planner {
namespace {

constexpr double kSink = 13.89 * 0.0799147;

/// A noise-free straight pass through a paper-mode thermal centred at `centre`.
DetectionReport pass_through(Vec2 centre, double heading, double t0, int uav = 0) {
  const Vec2 u(std::cos(heading), std::sin(heading));
  thermals::ThermalDetector d(thermals::DetectorParams{1.0, 15.0});
  double z = 500.0;
  for (int k = 0; k <= 400; ++k) {
    const Vec2 p = centre + (-280.0 + 1.389 * k) * u;
    z += 0.1 * (thermals::paper_updraft(3.0, 80.0, (p - centre).norm()) - kSink);
    if (auto pass = d.step({t0 + 0.1 * k, Vec3(p.x(), p.y(), z), heading})) {
      return DetectionReport{UavId{uav}, *pass, kSink};
    }
  }
  ADD_FAILURE() << "no detection";
  return {};
}

TEST(ThermalManager, FirstPassCreatesABeliefSecondIdentifiesLaterRefine) {
  ThermalManager tm(ThermalManagerParams{});
  const std::vector<DetectionReport> first = {pass_through(Vec2(1000, 1000), 0.0, 0.0)};
  auto u = tm.learn(first);
  ASSERT_EQ(u.size(), 1u);
  EXPECT_EQ(u[0].kind, ThermalUpdate::Kind::first_detection);
  EXPECT_FALSE(u[0].thermal.identified);
  EXPECT_EQ(tm.thermals().size(), 1u);

  const std::vector<DetectionReport> second = {pass_through(Vec2(1000, 1000), 1.57, 60.0, 1)};
  u = tm.learn(second);
  ASSERT_EQ(u.size(), 1u);
  EXPECT_EQ(u[0].kind, ThermalUpdate::Kind::identification);
  EXPECT_TRUE(u[0].thermal.identified);
  EXPECT_EQ(u[0].thermal.passes, 2);
  EXPECT_EQ(tm.thermals().size(), 1u);
  EXPECT_LT((u[0].thermal.centre_at(60.0) - Vec2(1000, 1000)).norm(), 3.0);
  EXPECT_NEAR(u[0].thermal.strength_mps, 3.0, 0.1);
  EXPECT_NEAR(u[0].thermal.radius_m, 80.0, 5.0);

  const std::vector<DetectionReport> third = {pass_through(Vec2(1000, 1000), 0.8, 120.0)};
  EXPECT_EQ(tm.learn(third).at(0).kind, ThermalUpdate::Kind::refinement);
}

/// The same pass through a thermal that a steady wind carries, as the UAV (carried
/// too) records it over the ground.
DetectionReport pass_in_wind(Vec2 centre, double heading, const Vec2& wind, bool believed) {
  const Vec2 u(std::cos(heading), std::sin(heading));
  thermals::ThermalDetector d(thermals::DetectorParams{1.0, 15.0});
  double z = 500.0;
  for (int k = 0; k <= 400; ++k) {
    const double t = 0.1 * k;
    const Vec2 air = centre + (-280.0 + 1.389 * k) * u;  // relative to the air mass
    const Vec2 ground = air + wind * t;
    z += 0.1 * (thermals::paper_updraft(3.0, 80.0, (air - centre).norm()) - kSink);
    if (auto pass = d.step({t, Vec3(ground.x(), ground.y(), z), heading})) {
      return DetectionReport{UavId{0}, *pass, kSink, believed ? wind : Vec2::Zero()};
    }
  }
  ADD_FAILURE() << "no detection";
  return {};
}

TEST(ThermalManager, InABelievedWindAPassIsEstimatedInTheAirMass) {
  // 6 m/s behind a pass stretches its chord over the ground by (V + W) / V: taken
  // over the ground the radius comes out far too large; in the air mass right.
  const Vec2 wind(6.0, 0.0);
  ThermalManager ground(ThermalManagerParams{}), air(ThermalManagerParams{});
  const std::vector<DetectionReport> g = {pass_in_wind(Vec2(1000, 1000), 0.0, wind, false)};
  const std::vector<DetectionReport> a = {pass_in_wind(Vec2(1000, 1000), 0.0, wind, true)};
  const ThermalUpdate over_ground = ground.learn(g).at(0);
  const ThermalUpdate in_air = air.learn(a).at(0);
  EXPECT_GT(over_ground.pass.radius_m, 95.0);
  EXPECT_NEAR(in_air.pass.radius_m, 80.0, 5.0);
  // The centre at the centroid's time is where the thermal was then, either way.
  const Vec2 truth = Vec2(1000, 1000) + wind * in_air.pass.t_s;
  EXPECT_LT((in_air.pass.centre_m - truth).norm(), 3.0);
  // With the wind as the drift prior, the one-pass belief drifts with it.
  air.set_drift_prior(wind);
  EXPECT_LT((air.thermals().at(0).drift_mps - wind).norm(), 1e-9);
}

TEST(ThermalManager, AThermalFirstSeenInAKnownWindDriftsWithItAtOnce) {
  // The wind already believed when a thermal is first seen is its drift from that
  // pass on: its centre, and the thermal points made from it, move with the air.
  const Vec2 wind(4.0, -3.0);
  ThermalManager m(ThermalManagerParams{});
  m.set_drift_prior(wind);
  const std::vector<DetectionReport> a = {pass_in_wind(Vec2(1000, 1000), 0.0, wind, true)};
  const ThermalUpdate u = m.learn(a).at(0);
  ASSERT_EQ(u.kind, ThermalUpdate::Kind::first_detection);
  EXPECT_LT((u.thermal.drift_mps - wind).norm(), 1e-9);
  EXPECT_LT((m.thermals().at(0).drift_mps - wind).norm(), 1e-9);
  const Vec2 truth_later = Vec2(1000, 1000) + wind * (u.pass.t_s + 60.0);
  EXPECT_LT((m.thermals().at(0).centre_at(u.pass.t_s + 60.0) - truth_later).norm(), 3.0);
}

TEST(ThermalManager, FarPassesAreOtherThermalsWithNewIds) {
  ThermalManager tm(ThermalManagerParams{});
  const std::vector<DetectionReport> two = {pass_through(Vec2(500, 500), 0.0, 0.0, 0),
                                            pass_through(Vec2(1500, 500), 0.0, 0.0, 1)};
  const auto u = tm.learn(two);
  ASSERT_EQ(u.size(), 2u);
  EXPECT_EQ(u[0].thermal.id, ThermalId{0});
  EXPECT_EQ(u[1].thermal.id, ThermalId{1});
  EXPECT_EQ(u[1].thermal.detected_by, UavId{1});
}

TEST(ThermalManager, BeliefExpiresAfterItsLifetimeAndIdsAreNotReused) {
  ThermalManagerParams params;
  params.belief_lifetime_s = 100.0;
  ThermalManager tm(params);
  const std::vector<DetectionReport> first = {pass_through(Vec2(500, 500), 0.0, 0.0)};
  tm.learn(first);
  EXPECT_TRUE(tm.expire(50.0).empty());
  const auto gone = tm.expire(200.0);
  ASSERT_EQ(gone.size(), 1u);
  EXPECT_TRUE(tm.thermals().empty());
  const std::vector<DetectionReport> again = {pass_through(Vec2(500, 500), 0.0, 300.0)};
  EXPECT_EQ(tm.learn(again).at(0).thermal.id, ThermalId{1});
}

/// A wide thermal's first passes can fall farther apart than the association
/// distance (two beliefs); once their centres come within it they are one.
TEST(ThermalManager, BeliefsWhoseCentresComeWithinTheAssociationDistanceBecomeTheOlderOne) {
  ThermalManager tm(ThermalManagerParams{});
  const std::vector<DetectionReport> two = {pass_through(Vec2(500, 500), 0.0, 0.0, 0),
                                            pass_through(Vec2(500, 670), 0.0, 0.0, 1)};
  tm.learn(two);
  ASSERT_EQ(tm.thermals().size(), 2u);
  tm.access().set(UavId{3}, {ClimbSlot{UavId{3}, ThermalId{1}, 50.0, 300.0}});
  tm.access().set(UavId{4}, {ClimbSlot{UavId{4}, ThermalId{0}, 60.0, 320.0}});
  EXPECT_TRUE(tm.merge_coincident(30.0).empty()) << "170 m apart: two thermals";
  tm.climb_stalled(ThermalId{1}, 700.0, false);

  // A climber centres belief 1 on lift 60 m from belief 0's centre.
  tm.centred(ThermalId{1}, 40.0, Vec2(500, 560), 5.0);
  const auto merges = tm.merge_coincident(40.0);
  ASSERT_EQ(merges.size(), 1u);
  EXPECT_EQ(merges[0].absorbed, ThermalId{1});
  const BelievedThermal& one = merges[0].thermal;
  EXPECT_EQ(one.id, ThermalId{0});
  EXPECT_EQ(one.passes, 2);
  EXPECT_FALSE(one.identified) << "neither belief was identified";
  EXPECT_EQ(one.believed_top_m, 700.0);
  EXPECT_EQ(one.detected_by, UavId{0});
  ASSERT_EQ(tm.thermals().size(), 1u);
  EXPECT_EQ(tm.thermals()[0].id, ThermalId{0});
  EXPECT_EQ(tm.find(ThermalId{1}), nullptr);
  // Its centre is fitted to both beliefs' measurements: between them, nearest
  // the centring (the tightest).
  const Vec2 c = one.centre_at(40.0);
  EXPECT_GT(c.y(), 500.0);
  EXPECT_LT((c - Vec2(500, 560)).norm(), 20.0);
  // The absorbed belief's slots are the merged one's: one queue.
  EXPECT_EQ(tm.access().others_in(ThermalId{0}, UavId{9}).size(), 2u);
  EXPECT_TRUE(tm.access().others_in(ThermalId{1}, UavId{9}).empty());
  // A later pass there is a pass through it again, and identifies it.
  const std::vector<DetectionReport> again = {pass_through(Vec2(500, 560), 1.57, 90.0, 2)};
  const ThermalUpdate u = tm.learn(again).at(0);
  EXPECT_EQ(u.thermal.id, ThermalId{0});
  EXPECT_EQ(u.kind, ThermalUpdate::Kind::identification);
  EXPECT_EQ(tm.created(), 2) << "no id is reused";
}

TEST(ThermalManager, BeliefsThatOnlyDriftTogetherUnseenStayTwo) {
  // Belief 0 drifts east at about 2 m/s (two passes 120 m apart a minute apart);
  // belief 1 was seen once, 400 m east of it, and stays. Their extrapolated
  // centres meet, but nobody has seen either there: two thermals' drifts can be
  // believed wrong, so that is no evidence that they are one.
  ThermalManager tm(ThermalManagerParams{});
  const std::vector<DetectionReport> first = {pass_through(Vec2(500, 500), 1.57, 0.0, 0),
                                              pass_through(Vec2(900, 500), 1.57, 0.0, 1)};
  tm.learn(first);
  const std::vector<DetectionReport> second = {pass_through(Vec2(620, 500), 0.0, 60.0, 0)};
  tm.learn(second);
  ASSERT_EQ(tm.thermals().size(), 2u);
  EXPECT_TRUE(tm.merge_coincident(90.0).empty());
  const double t = 200.0;
  ASSERT_LT((tm.find(ThermalId{0})->centre_at(t) - tm.find(ThermalId{1})->centre_at(t)).norm(), 150.0);
  EXPECT_TRUE(tm.merge_coincident(t).empty());
  EXPECT_EQ(tm.thermals().size(), 2u);
  // Once a climber centres on one there, they are one.
  tm.centred(ThermalId{1}, t, tm.find(ThermalId{1})->centre_at(t), 10.0);
  EXPECT_EQ(tm.merge_coincident(t).size(), 1u);
}

TEST(ThermalManager, SeveralBeliefsOfOneThermalChainIntoOne) {
  ThermalManagerParams params;
  params.association_distance_m = 60.0;
  ThermalManager tm(params);
  const std::vector<DetectionReport> three = {pass_through(Vec2(500, 500), 0.0, 0.0, 0),
                                              pass_through(Vec2(500, 580), 0.0, 0.0, 1),
                                              pass_through(Vec2(500, 660), 0.0, 0.0, 2)};
  tm.learn(three);
  ASSERT_EQ(tm.thermals().size(), 3u);
  EXPECT_TRUE(tm.merge_coincident(30.0).empty());
  tm.centred(ThermalId{1}, 40.0, Vec2(500, 540), 1.0);
  tm.centred(ThermalId{2}, 40.0, Vec2(500, 570), 1.0);
  const auto merges = tm.merge_coincident(40.0);
  ASSERT_EQ(merges.size(), 2u);
  EXPECT_EQ(merges[0].absorbed, ThermalId{1});
  EXPECT_EQ(merges[1].absorbed, ThermalId{2});
  EXPECT_EQ(merges[1].thermal.passes, 3);
  ASSERT_EQ(tm.thermals().size(), 1u);
  EXPECT_EQ(tm.thermals()[0].id, ThermalId{0});
}

TEST(ThermalManager, AMergeKeepsWhatEitherBeliefKnew) {
  ThermalManager tm(ThermalManagerParams{});
  const std::vector<DetectionReport> first = {pass_through(Vec2(500, 500), 0.0, 0.0, 0)};
  tm.learn(first);
  const std::vector<DetectionReport> second = {pass_through(Vec2(500, 500), 1.57, 30.0, 1)};
  tm.learn(second);  // belief 0, identified
  const std::vector<DetectionReport> apart = {pass_through(Vec2(500, 680), 0.0, 40.0, 2)};
  tm.learn(apart);  // belief 1, 180 m off
  tm.climb_stalled(ThermalId{0}, 0.0, true);
  ASSERT_TRUE(tm.find(ThermalId{0})->lost);
  const double first_detected_s = tm.find(ThermalId{0})->first_detected_s;
  tm.centred(ThermalId{1}, 70.0, Vec2(500, 520), 2.0);
  const auto merges = tm.merge_coincident(70.0);
  ASSERT_EQ(merges.size(), 1u);
  const BelievedThermal& one = merges[0].thermal;
  EXPECT_TRUE(one.identified);
  EXPECT_EQ(one.passes, 3);
  EXPECT_FALSE(one.lost) << "lift was centred on there since";
  EXPECT_EQ(one.first_detected_s, first_detected_s);
  EXPECT_EQ(one.last_observed_s, 70.0);
}

/// How many open thermal points the belief has for thermal.
int open_points_of(const SharedBelief& b, ThermalId thermal) {
  int n = 0;
  for (std::size_t i = 0; i < b.points().size(); ++i) {
    const MissionPoint& p = b.points()[i];
    if (p.kind == PointKind::thermal_point && p.thermal == thermal && p.open()) ++n;
  }
  return n;
}

TEST(SharedBelief, ABeliefMergedIntoAnotherLosesItsThermalPoints) {
  SharedBelief belief(SharedBeliefParams{}, {});
  const std::vector<UavReport> reports = {UavReport{UavId{0}, 0.0, Vec3(500, 300, 500)},
                                          UavReport{UavId{1}, 0.0, Vec3(500, 870, 500)}};
  const std::vector<DetectionReport> two = {pass_through(Vec2(500, 500), 0.0, 0.0, 0),
                                            pass_through(Vec2(500, 670), 0.0, 0.0, 1)};
  SharedBelief::Learnt learnt = belief.learn(30.0, two, reports);
  ASSERT_EQ(learnt.updates.size(), 2u);
  EXPECT_TRUE(learnt.merged.empty());
  EXPECT_EQ(open_points_of(belief, ThermalId{0}), 3);
  EXPECT_EQ(open_points_of(belief, ThermalId{1}), 3);
  belief.thermal_manager().centred(ThermalId{1}, 35.0, Vec2(500, 560), 5.0);
  learnt = belief.learn(36.0, {}, reports);
  ASSERT_EQ(learnt.merged.size(), 1u);
  EXPECT_EQ(learnt.merged[0].absorbed, ThermalId{1});
  EXPECT_EQ(open_points_of(belief, ThermalId{1}), 0);
  EXPECT_EQ(open_points_of(belief, ThermalId{0}), 3) << "still unidentified: its points are still to fly";
}

TEST(ThermalManager, EkfEstimatorIsSelectable) {
  ThermalManagerParams params;
  params.estimator = thermals::EstimatorKind::ekf;
  ThermalManager tm(params);
  const std::vector<DetectionReport> first = {pass_through(Vec2(700, 300), 0.4, 0.0)};
  const auto u = tm.learn(first);
  EXPECT_LT((u[0].pass.centre_m - Vec2(700, 300)).norm(), 15.0);
  EXPECT_GT(u[0].pass.strength_mps, 1.5);
}

TEST(MissionPoints, ThermalPointsAreAddedAssignedAndDropped) {
  MissionPoints points;
  points.add_poi(Vec2(0, 0));
  const auto ids = points.add_thermal_points(ThermalId{3}, {Vec2(1, 1), Vec2(2, 2), Vec2(3, 3)}, Vec2::Zero(),
                                             UavId{2}, 0.0);
  EXPECT_EQ(ids[0], PointId{1});
  EXPECT_EQ(points.size(), 4u);
  EXPECT_EQ(points[2].sequence, 1);
  EXPECT_EQ(points[3].assigned_to, UavId{2});
  points.visit(1, 10.0, UavId{2});
  EXPECT_EQ(points.drop_thermal_points(ThermalId{3}).size(), 2u);
  EXPECT_FALSE(points[2].open());
  EXPECT_TRUE(points[1].visited);
  EXPECT_EQ(points.unvisited_pois(), 1u);
}

TEST(MissionPoints, ThermalPointsMoveWithTheirDriftAndPoisStay) {
  MissionPoints points;
  points.add_poi(Vec2(7, 8));
  points.add_thermal_points(ThermalId{1}, {Vec2(0, 0), Vec2(0, 150), Vec2(0, 300)}, Vec2(6, -2),
                            UavId::none(), 100.0);
  EXPECT_EQ(points[0].position_at(500.0), Vec2(7, 8));
  EXPECT_EQ(points[1].position_at(100.0), Vec2(0, 0));  // where they were made
  EXPECT_EQ(points[2].position_at(110.0), Vec2(60, 130));
  EXPECT_EQ(points[3].position_at(90.0), Vec2(-60, 320));
}

TEST(MissionPoints, ThermalPointsExpireAtTheirAgeUnlessFlownOrDropped) {
  MissionPoints points;
  points.add_thermal_points(ThermalId{1}, {Vec2(1, 1), Vec2(2, 2), Vec2(3, 3)}, Vec2::Zero(), UavId::none(), 10.0);
  points.add_thermal_points(ThermalId{2}, {Vec2(4, 4), Vec2(5, 5), Vec2(6, 6)}, Vec2::Zero(), UavId::none(), 50.0);
  points.visit(0, 20.0, UavId{0});  // TP1 of thermal 1 flown
  EXPECT_EQ(points.next_thermal_point_expiry_s(300.0), 310.0);
  EXPECT_TRUE(points.expire_thermal_points(309.9, 300.0).points.empty());
  const MissionPoints::Expired e = points.expire_thermal_points(310.0, 300.0);
  EXPECT_EQ(e.thermals, std::vector<ThermalId>{ThermalId{1}});
  EXPECT_EQ(e.points, (std::vector<PointId>{PointId{1}, PointId{2}}));
  EXPECT_TRUE(points[0].visited);  // a visited point stays visited
  EXPECT_TRUE(points[1].dropped);
  EXPECT_EQ(points.next_thermal_point_expiry_s(300.0), 350.0);
  EXPECT_EQ(points.expire_thermal_points(400.0, 300.0).thermals, std::vector<ThermalId>{ThermalId{2}});
  EXPECT_TRUE(std::isinf(points.next_thermal_point_expiry_s(300.0)));
}

}  // namespace
}  // namespace soarsim::planner
