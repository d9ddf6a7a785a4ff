#pragma once
/// @file
/// The exact constant-turn-rate arc (models.md §2): a UAV at constant airspeed
/// turning at a constant rate flies a circle of radius v / r; at a rate near 0, a
/// straight line. Conventions as in angles.hpp (heading from the x axis,
/// counter-clockwise; a positive turn rate turns left).

#include <cmath>

#include "soarsim/common/angles.hpp"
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

/// The air side of the wind triangle: the path flown through the air over dt_s
/// from heading from_rad to heading to_rad, turning at a constant rate the
/// shorter way round (arc_step's arc). A UAV's ground displacement less this,
/// over dt_s, is the wind it flew in. Zero when dt_s <= 0.
inline Vec2 air_path_m(double from_rad, double to_rad, double airspeed_mps, double dt_s) {
  if (!(dt_s > 0.0)) return Vec2::Zero();
  return arc_step(from_rad, wrap_pi(to_rad - from_rad) / dt_s, airspeed_mps, dt_s).displacement_m;
}

/// The displacements of successive equal steps of one constant-turn-rate arc,
/// as arc_step gives them, without a sine or cosine per step: the heading's
/// cosine and sine are rotated by the step's turn (angle addition), so a
/// segment costs one sincos for its start and one for its step.
class ArcStepper {
 public:
  ArcStepper(double heading_rad, double turn_rate_radps, double airspeed_mps, double dt_s)
      : cos_(std::cos(heading_rad)), sin_(std::sin(heading_rad)),
        cos_step_(std::cos(turn_rate_radps * dt_s)), sin_step_(std::sin(turn_rate_radps * dt_s)),
        straight_(std::abs(turn_rate_radps) < kStraightTurnRate_radps),
        step_m_(airspeed_mps * dt_s), radius_m_(straight_ ? 0.0 : airspeed_mps / turn_rate_radps) {}

  /// The cosine and sine of the heading the next step starts from.
  double cos_heading() const { return cos_; }
  double sin_heading() const { return sin_; }

  /// The next step's displacement (horizontal, world frame).
  Vec2 next() {
    // The heading turns even on a straight step (by a rate below the threshold).
    const double c1 = cos_ * cos_step_ - sin_ * sin_step_;
    const double s1 = sin_ * cos_step_ + cos_ * sin_step_;
    const Vec2 d = straight_ ? Vec2(step_m_ * cos_, step_m_ * sin_)
                             : Vec2(radius_m_ * (s1 - sin_), -(radius_m_ * (c1 - cos_)));
    cos_ = c1;
    sin_ = s1;
    return d;
  }

 private:
  double cos_, sin_;
  double cos_step_, sin_step_;
  bool straight_;
  double step_m_, radius_m_;
};

}  // namespace soarsim
