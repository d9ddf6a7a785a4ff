#include "soarsim/planner/dubins_glide.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "soarsim/common/angles.hpp"
#include "soarsim/common/random.hpp"

namespace soarsim::planner {
namespace {

constexpr double kV = 13.89;
constexpr double kRate = 0.41;  // about Table I's at 30 degrees of bank

TEST(DubinsGlide, EveryPathEndsAtItsTargetPose) {
  const DubinsGlide steer(kV, kRate);
  RandomStream rng(3, "test.dubins");
  for (int i = 0; i < 20000; ++i) {
    const Pose2 from{Vec2(rng.uniform(-300, 300), rng.uniform(-300, 300)), rng.uniform(-kPi, kPi)};
    const Vec2 to(rng.uniform(-300, 300), rng.uniform(-300, 300));
    const double heading = i % 2 ? rng.uniform(-kPi, kPi) : std::atan2(to.y() - from.position_m.y(), to.x() - from.position_m.x());
    const GlideEdge e = steer.steer(from.position_m, from.heading_rad, to, heading);
    ASSERT_LE(e.segments.size(), 3u);
    const Pose2 end = steer.pose_along(from, e, e.length_m);
    ASSERT_LT((end.position_m - to).norm(), 1e-6) << i;
    ASSERT_LT(std::abs(wrap_pi(end.heading_rad - heading)), 1e-6) << i;
    ASSERT_NEAR(e.length_m, steer.length_m(from.position_m, from.heading_rad, to, heading), 1e-9);
    // Never shorter than the straight line, and every turn at the limit.
    ASSERT_GE(e.length_m, (to - from.position_m).norm() - 1e-9);
    for (const ManeuverSegment& s : e.segments) {
      ASSERT_TRUE(s.turn_rate_radps == 0.0 || std::abs(std::abs(s.turn_rate_radps) - kRate) < 1e-12);
    }
  }
}

TEST(DubinsGlide, ExactCases) {
  const DubinsGlide steer(kV, kRate);
  const double r = steer.turn_radius_m();
  EXPECT_NEAR(r, kV / kRate, 1e-12);
  // Straight ahead: a straight line.
  EXPECT_NEAR(steer.length_m(Vec2(0, 0), 0.0, Vec2(500, 0), 0.0), 500.0, 1e-9);
  // A U-turn onto the parallel track two radii to the left: half a circle.
  EXPECT_NEAR(steer.length_m(Vec2(0, 0), 0.0, Vec2(0, 2 * r), kPi), kPi * r, 1e-9);
  // Behind, facing the same way: a full loop is never needed beyond 2 pi r + distance.
  EXPECT_LE(steer.length_m(Vec2(0, 0), 0.0, Vec2(-10, 0), 0.0), kTwoPi * r + 10.0 + 1e-9);
  // A quarter turn left onto a point one radius ahead and one to the left.
  EXPECT_NEAR(steer.length_m(Vec2(0, 0), 0.0, Vec2(r, r), kPi / 2), kPi / 2 * r, 1e-9);
}

TEST(DubinsGlide, TruncatedEdgesKeepTheirFirstPart) {
  const DubinsGlide steer(kV, kRate);
  const GlideEdge e = steer.steer(Vec2(0, 0), 0.0, Vec2(-200, 300), 1.0);
  const GlideEdge cut = DubinsGlide::truncated(e, 0.4 * e.length_m, kV);
  EXPECT_NEAR(cut.length_m, 0.4 * e.length_m, 1e-9);
  const Pose2 a = steer.pose_along({}, e, 0.4 * e.length_m), b = steer.pose_along({}, cut, cut.length_m);
  EXPECT_LT((a.position_m - b.position_m).norm(), 1e-9);
}

TEST(DubinsGlide, FlownEdgesSinkAtTheGlideSlopeAndTakeLengthOverAirspeed) {
  DeconflictionProblem p;
  p.glider.airspeed_mps = kV;
  p.max_turn_rate_radps = kRate;
  const DubinsGlide steer(kV, kRate);
  const GlideEdge e = steer.steer(Vec2(0, 0), 0.0, Vec2(300, 200), -1.0);
  const TimedState start{10.0, Vec3(0, 0, 500), 0.0, ThermalId::none()};
  const TimedState end = fly_segments(start, e.segments, 0.25, p, [](const TimedState&) { return true; });
  EXPECT_NEAR(end.t_s - start.t_s, e.length_m / kV, 1e-9);
  EXPECT_NEAR(end.position_m.z(), 500.0 - p.glider.sink_rate_mps * e.length_m / kV, 1e-9);
  EXPECT_LT((horizontal(end.position_m) - Vec2(300, 200)).norm(), 1e-6);
}

TEST(DubinsGlide, InAWindAFlownTurnIsATrochoidCarriedByTheAirMass) {
  // A whole turn at the bank limit closes in the air: over the ground it ends
  // displaced by the wind over its duration, and at each moment it is the still-air
  // arc plus the wind's displacement so far.
  DeconflictionProblem calm, windy;
  for (DeconflictionProblem* p : {&calm, &windy}) {
    p->glider.airspeed_mps = kV;
    p->max_turn_rate_radps = kRate;
  }
  windy.wind_mps = Vec2(-3.0, 4.5);
  const double turn_s = kTwoPi / kRate;
  const std::vector<ManeuverSegment> circle = {{turn_s, kRate}};
  const TimedState start{5.0, Vec3(100, 200, 500), 0.3, ThermalId::none()};
  TimedState still = start;
  const TimedState end = fly_segments(start, circle, 0.25, windy, [&](const TimedState& s) {
    still = advance_glide(still, kRate, s.t_s - still.t_s, calm);
    const Vec2 carried = windy.wind_mps * (s.t_s - start.t_s);
    EXPECT_LT((horizontal(s.position_m) - horizontal(still.position_m) - carried).norm(), 1e-9);
    EXPECT_NEAR(s.heading_rad, still.heading_rad, 1e-12);
    return true;
  });
  EXPECT_LT((horizontal(end.position_m) - (horizontal(start.position_m) + windy.wind_mps * turn_s)).norm(), 1e-6);
  EXPECT_NEAR(end.position_m.z(), 500.0 - windy.glider.sink_rate_mps * turn_s, 1e-9);
}

}  // namespace
}  // namespace soarsim::planner
