#pragma once
/// @file
/// A straight glide over the ground in a believed steady horizontal wind W, flown
/// as the autopilot flies its legs: heading into the crosswind (the wind
/// correction angle) so that air velocity plus wind points along the track. Along
/// a unit track u the ground speed is
///
///   Vg = u.W + sqrt(V^2 - (u x W)^2),
///
/// and the track can be flown only when the crosswind is below the airspeed and
/// Vg > 0. The planners read a leg's *air distance*, the distance flown through
/// the air mass to cover it, d V / Vg: its time is air / V and its altitude loss
/// (sink / V) air, so every still-air formula keeps its form, and a headwind leg
/// costs more than a tailwind one. In still air the air distance is d exactly.

#include <limits>

#include "soarsim/common/geometry.hpp"

namespace soarsim::planner {

/// The heading that flies a ground course in the wind (the wind correction
/// angle): across the course the air velocity cancels the crosswind,
/// V sin(h - course) = -crosswind. Exactly the course in still air; a crosswind
/// at or above the airspeed is flown at the largest correction, 90 degrees.
double heading_for_course(double course_rad, const Vec2& wind_mps, double airspeed_mps);

class GroundGlide {
 public:
  GroundGlide(double airspeed_mps, const Vec2& wind_mps);

  /// Ground speed along track (any nonzero vector); 0 when it cannot be flown.
  double ground_speed_mps(const Vec2& track) const;
  /// The air distance of ground_m along track (d in still air exactly);
  /// infinity when the track cannot be flown.
  double air_m(const Vec2& track, double ground_m) const;
  /// The air distance from `from` to `to`: air_m(to - from, |to - from|), with
  /// one square root (the planners' inner loops call it for every leg they try).
  double air_m(const Vec2& from, const Vec2& to) const;
  /// The air distance to meet a point offset_m away now that moves over the
  /// ground at target_mps. Through the air mass it moves at target - W, and the
  /// meeting time T solves |offset + (target - W) T| = V T: a point carried by the
  /// air mass itself is met after |offset| exactly. Infinity when it cannot be met.
  double intercept_air_m(const Vec2& offset_m, const Vec2& target_mps) const;
  /// The air distance per metre of ground averaged over every direction, for
  /// legs whose directions are not known yet (a tour's): the mean of V / Vg,
  /// (2/pi) E(k) / (1 - k^2) with k = |W| / V and E the complete elliptic integral
  /// of the second kind. 1 in still air, 1.17 for 6 m/s at 13.89 m/s; infinity
  /// when the wind is as fast as the airspeed.
  double mean_air_factor() const;
  /// A lower bound of the air distance of ground_m in any direction (tailwind).
  double least_air_m(double ground_m) const;

  bool still() const { return still_; }
  const Vec2& wind_mps() const { return wind_mps_; }

 private:
  double airspeed_mps_;
  Vec2 wind_mps_;
  bool still_;
};

}  // namespace soarsim::planner
