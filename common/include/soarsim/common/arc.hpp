#pragma once
/// @file
/// The exact constant-turn-rate arc (models.md §2): a UAV at constant airspeed
/// turning at a constant rate flies a circle of radius v / r; at a rate near 0, a
/// straight line. Conventions as in angles.hpp (heading from the x axis,
/// counter-clockwise; a positive turn rate turns left).

#include <cmath>

#include "soarsim/common/geometry.hpp"

namespace soarsim {

/// Where a constant-turn-rate step ends, relative to where it began.
struct ArcStep {
  Vec2 displacement_m = Vec2::Zero();  ///< horizontal, in the world frame
  double heading_rad = 0.0;            ///< heading_rad + turn_rate_radps * dt_s, not wrapped
};

/// Turn rates below this (rad/s) are flown as a straight line: v / r would lose
/// all precision and the arc's chord equals the straight segment to far below a
/// millimetre over any step we take.
inline constexpr double kStraightTurnRate_radps = 1e-9;

/// The exact arc flown over dt_s from heading_rad at airspeed_mps and a constant
/// turn_rate_radps: (v / r)(sin h1 - sin h0, -(cos h1 - cos h0)), straight when
/// |r| < kStraightTurnRate_radps.
inline ArcStep arc_step(double heading_rad, double turn_rate_radps, double airspeed_mps,
                        double dt_s) {
  const double h0 = heading_rad;
  const double h1 = h0 + turn_rate_radps * dt_s;
  const double v = airspeed_mps;
  ArcStep step;
  step.heading_rad = h1;
  if (std::abs(turn_rate_radps) < kStraightTurnRate_radps) {
    step.displacement_m = Vec2(v * dt_s * std::cos(h0), v * dt_s * std::sin(h0));
  } else {
    const double radius_m = v / turn_rate_radps;  // signed: > 0 turning left
    step.displacement_m = Vec2(radius_m * (std::sin(h1) - std::sin(h0)),
                               -(radius_m * (std::cos(h1) - std::cos(h0))));
  }
  return step;
}

}  // namespace soarsim
