#pragma once
/// @file
/// Angle conventions used everywhere in soarsim: x east, y north, z up (m);
/// heading measured from the x axis, counter-clockwise, in radians.

#include <cmath>
#include <numbers>

namespace soarsim {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// Standard gravity (m/s^2).
inline constexpr double kGravity_mps2 = 9.80665;

constexpr double deg_to_rad(double deg) { return deg * (kPi / 180.0); }
constexpr double rad_to_deg(double rad) { return rad * (180.0 / kPi); }

/// Wraps any finite angle into [-pi, pi).
inline double wrap_pi(double angle_rad) {
  double wrapped = std::fmod(angle_rad + kPi, kTwoPi);
  if (wrapped < 0.0) wrapped += kTwoPi;
  wrapped -= kPi;
  // fmod can round a value just below 2 pi up to exactly pi.
  return wrapped >= kPi ? wrapped - kTwoPi : wrapped;
}

}  // namespace soarsim
