#include "soarsim/common/arc.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "soarsim/common/angles.hpp"

namespace soarsim {
namespace {

constexpr double kAirspeed_mps = 13.89;

TEST(ArcStep, AFullCircleReturnsToItsStart) {
  const double radius_m = 40.0;
  const double rate = kAirspeed_mps / radius_m;
  const ArcStep s = arc_step(0.7, rate, kAirspeed_mps, kTwoPi / rate);
  EXPECT_NEAR(s.displacement_m.norm(), 0.0, 1e-9);
  EXPECT_NEAR(s.heading_rad, 0.7 + kTwoPi, 1e-12);
}

TEST(ArcStep, AQuarterTurnLeftAtRadiusREndsAtRightAndAhead) {
  // Heading east, turning left (counter-clockwise) on a circle centred R north:
  // a quarter turn ends R east and R north, heading north.
  const double radius_m = 50.0;
  const double rate = kAirspeed_mps / radius_m;
  const ArcStep s = arc_step(0.0, rate, kAirspeed_mps, 0.5 * kPi / rate);
  EXPECT_NEAR(s.displacement_m.x(), radius_m, 1e-9);
  EXPECT_NEAR(s.displacement_m.y(), radius_m, 1e-9);
  EXPECT_NEAR(s.heading_rad, 0.5 * kPi, 1e-12);
}

TEST(ArcStep, AQuarterTurnRightMirrorsTheLeftOne) {
  const double radius_m = 50.0;
  const double rate = -kAirspeed_mps / radius_m;
  const ArcStep s = arc_step(0.5 * kPi, rate, kAirspeed_mps, 0.5 * kPi / -rate);
  // Heading north, turning right: ends R east and R north, heading east.
  EXPECT_NEAR(s.displacement_m.x(), radius_m, 1e-9);
  EXPECT_NEAR(s.displacement_m.y(), radius_m, 1e-9);
  EXPECT_NEAR(s.heading_rad, 0.0, 1e-12);
}

TEST(ArcStep, ATurnRateTendingToZeroTendsToTheStraightLine) {
  const double heading = 1.1, dt = 5.0;
  const Vec2 straight = arc_step(heading, 0.0, kAirspeed_mps, dt).displacement_m;
  EXPECT_NEAR(straight.x(), kAirspeed_mps * dt * std::cos(heading), 1e-12);
  EXPECT_NEAR(straight.y(), kAirspeed_mps * dt * std::sin(heading), 1e-12);
  // Just above the straight threshold the arc formula agrees with the line.
  for (const double rate : {1e-3, 1e-5, 1e-7, 2.0 * kStraightTurnRate_radps}) {
    const Vec2 arc = arc_step(heading, rate, kAirspeed_mps, dt).displacement_m;
    EXPECT_NEAR((arc - straight).norm(), 0.0, 0.5 * kAirspeed_mps * dt * dt * rate + 1e-6)
        << "rate " << rate;
  }
}

TEST(ArcStep, EveryStepFliesItsAirspeedTimesItsDuration) {
  // The chord of an arc of angle a and radius R is 2 R sin(a / 2).
  const double rate = 0.3, dt = 4.0;
  const double chord = 2.0 * (kAirspeed_mps / rate) * std::sin(0.5 * rate * dt);
  EXPECT_NEAR(arc_step(-2.0, rate, kAirspeed_mps, dt).displacement_m.norm(), chord, 1e-9);
}

TEST(ArcStepper, StepsAreArcStepsFromTheHeadingReached) {
  // Two full circles at the bank limit's rate in 0.25 s steps (and a straight
  // leg, and a turn below the straight threshold): each step equals arc_step
  // from the heading reached, and the circle closes on its start.
  for (const double rate : {0.405, -0.2, 0.0, 0.5 * kStraightTurnRate_radps}) {
    const double dt = 0.25;
    double heading = 1.1;
    Vec2 at = Vec2::Zero(), exact = Vec2::Zero();
    ArcStepper stepper(heading, rate, kAirspeed_mps, dt);
    const int steps = rate == 0.405 ? static_cast<int>(std::round(2.0 * kTwoPi / (rate * dt))) : 800;
    for (int k = 0; k < steps; ++k) {
      const Vec2 step = stepper.next();
      const ArcStep reference = arc_step(heading, rate, kAirspeed_mps, dt);
      EXPECT_NEAR((step - reference.displacement_m).norm(), 0.0, 1e-9) << "rate " << rate << " step " << k;
      at += step;
      exact += reference.displacement_m;
      heading = reference.heading_rad;
    }
    EXPECT_NEAR((at - exact).norm(), 0.0, 1e-8) << "rate " << rate;
  }
  // The closed circle: 2 turns of exactly 2 pi each come back to the start.
  const double rate = kTwoPi / 40.0;  // one turn in 40 s = 160 steps
  ArcStepper stepper(0.3, rate, kAirspeed_mps, 0.25);
  Vec2 at = Vec2::Zero();
  for (int k = 0; k < 320; ++k) at += stepper.next();
  EXPECT_NEAR(at.norm(), 0.0, 1e-9);
}

}  // namespace
}  // namespace soarsim
