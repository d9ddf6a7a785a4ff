#include "soarsim/thermals/centre_track.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "soarsim/common/angles.hpp"

namespace soarsim::thermals {
namespace {

/// A centroid-like pass measurement: exact along heading, the pass line's
/// cross-track position (offset metres from the true centre), at time t.
PassEstimate pass_at(const Vec2& true_centre, double heading, double offset, double t,
                     double cross_sigma = 10.0) {
  const Vec2 u(std::cos(heading), std::sin(heading));
  const Vec2 n(-u.y(), u.x());
  PassEstimate e;
  e.t_s = t;
  e.heading_rad = heading;
  e.centre_m = true_centre + offset * n;
  e.centre_covariance = 25.0 * u * u.transpose() + cross_sigma * cross_sigma * n * n.transpose();
  return e;
}

TEST(CentreTrack, OnePassGivesItsCentreAndNoDrift) {
  CentreTrack track;
  track.add(pass_at(Vec2(100, 200), 0.0, 0.0, 50.0));
  EXPECT_LT((track.centre_at(50.0) - Vec2(100, 200)).norm(), 1e-6);
  EXPECT_EQ(track.drift_mps(), Vec2::Zero());
}

TEST(CentreTrack, ATrackThatAbsorbsAnotherFitsAsIfItHadEveryPassInTimeOrder) {
  const Vec2 c(300, 400), v(1.0, -0.5);
  const auto at = [&](double heading, double t) { return pass_at(c + v * t, heading, 0.0, t); };
  CentreTrack all, first, second;
  for (const auto& [heading, t] : {std::pair{0.0, 0.0}, {1.57, 40.0}, {0.7, 80.0}, {2.2, 120.0}}) all.add(at(heading, t));
  first.add(at(0.0, 0.0));
  first.add(at(0.7, 80.0));
  second.add(at(1.57, 40.0));
  second.add(at(2.2, 120.0));
  first.absorb(second);
  EXPECT_EQ(first.passes(), 4u);
  EXPECT_EQ(first.reference_time_s(), 0.0);
  EXPECT_LT((first.centre_at(100.0) - all.centre_at(100.0)).norm(), 1e-9);
  EXPECT_LT((first.drift_mps() - all.drift_mps()).norm(), 1e-9);
  CentreTrack empty;
  first.absorb(empty);
  EXPECT_EQ(first.passes(), 4u);
}

TEST(CentreTrack, InABelievedWindOnePassDriftsWithItAndLaterPassesStillDecide) {
  CentreTrack track;
  track.set_drift_prior(Vec2(4.0, -2.0));
  track.add(pass_at(Vec2(100, 200), 0.0, 0.0, 50.0));
  EXPECT_LT((track.drift_mps() - Vec2(4.0, -2.0)).norm(), 1e-9);
  EXPECT_LT((track.centre_at(60.0) - Vec2(140, 180)).norm(), 1e-6);
  // Two crossing passes of a thermal drifting at 3 m/s east outweigh the prior
  // along the second pass (north) and leave the prior's part along the first.
  const Vec2 c0(500, 500), v(0.0, 3.0);
  CentreTrack seen(1.0);
  seen.set_drift_prior(Vec2(3.0, 0.0));
  seen.add(pass_at(c0, 0.0, 0.0, 100.0));
  seen.add(pass_at(c0 + v * 40.0, kPi / 2.0, 0.0, 140.0));
  EXPECT_NEAR(seen.drift_mps().y(), 3.0, 0.3);
  // A prior set after the passes refits them.
  CentreTrack later;
  later.add(pass_at(Vec2(100, 200), 0.0, 0.0, 50.0));
  later.set_drift_prior(Vec2(1.0, 1.0));
  EXPECT_LT((later.drift_mps() - Vec2(1.0, 1.0)).norm(), 1e-9);
}

TEST(CentreTrack, TwoPerpendicularCentralPassesGiveTheDriftAlongTheSecond) {
  // Drifting north at 0.5 m/s; first pass east through the centre, second pass
  // north (the paper's perpendicular TP line) 40 s later.
  const Vec2 c0(500, 500), v(0.0, 0.5);
  CentreTrack track(1.0);
  track.add(pass_at(c0, 0.0, 0.0, 100.0));
  track.add(pass_at(c0 + v * 40.0, kPi / 2.0, 0.0, 140.0));
  EXPECT_NEAR(track.drift_mps().y(), 0.5, 0.05);
  EXPECT_NEAR(track.drift_mps().x(), 0.0, 0.05);
}

TEST(CentreTrack, LaterPassesRecoverAnyDrift) {
  // Drift at 30 degrees; four passes in two directions over 300 s.
  const Vec2 c0(800, 300);
  const Vec2 v = 0.5 * Vec2(std::cos(0.5236), std::sin(0.5236));
  CentreTrack track(1.0);
  const double times[] = {0.0, 60.0, 200.0, 300.0};
  const double headings[] = {0.0, kPi / 2.0, 0.1, kPi / 2.0 + 0.2};
  for (int k = 0; k < 4; ++k) track.add(pass_at(c0 + v * times[k], headings[k], 0.0, times[k]));
  EXPECT_LT((track.drift_mps() - v).norm(), 0.1);
  EXPECT_LT((track.centre_at(300.0) - (c0 + v * 300.0)).norm(), 5.0);
}

}  // namespace
}  // namespace soarsim::thermals
