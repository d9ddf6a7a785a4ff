#include "soarsim/planner/ground_glide.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace soarsim::planner {

GroundGlide::GroundGlide(double airspeed_mps, const Vec2& wind_mps)
    : airspeed_mps_(airspeed_mps), wind_mps_(wind_mps), still_(wind_mps.x() == 0.0 && wind_mps.y() == 0.0) {}

double GroundGlide::ground_speed_mps(const Vec2& track) const {
  const double n = track.norm();
  if (still_) return airspeed_mps_;
  if (n == 0.0) return airspeed_mps_ - wind_mps_.norm();  // no direction: the worst case
  const Vec2 u = track / n;
  const double along = u.dot(wind_mps_);
  const double across = u.x() * wind_mps_.y() - u.y() * wind_mps_.x();
  const double v2 = airspeed_mps_ * airspeed_mps_ - across * across;
  if (v2 <= 0.0) return 0.0;
  return std::max(0.0, along + std::sqrt(v2));
}

double GroundGlide::air_m(const Vec2& track, double ground_m) const {
  if (still_ || ground_m == 0.0) return ground_m;
  const double vg = ground_speed_mps(track);
  return vg > 0.0 ? ground_m * airspeed_mps_ / vg : std::numeric_limits<double>::infinity();
}

double GroundGlide::air_m(const Vec2& from, const Vec2& to) const {
  const Vec2 d = to - from;
  const double n2 = d.squaredNorm();
  if (still_ || n2 == 0.0) return std::sqrt(n2);
  // |d| V / Vg with Vg = (d.W + sqrt(V^2 |d|^2 - (d x W)^2)) / |d|.
  const double along = d.dot(wind_mps_);
  const double across = d.x() * wind_mps_.y() - d.y() * wind_mps_.x();
  const double v2 = airspeed_mps_ * airspeed_mps_ * n2 - across * across;
  const double inf = std::numeric_limits<double>::infinity();
  if (v2 <= 0.0) return inf;
  const double vg_n = along + std::sqrt(v2);  // ground speed times |d|
  return vg_n > 0.0 ? n2 * airspeed_mps_ / vg_n : inf;
}

double GroundGlide::intercept_air_m(const Vec2& offset_m, const Vec2& target_mps) const {
  const Vec2 u = target_mps - wind_mps_;  // the target's velocity through the air mass
  const double c = offset_m.squaredNorm();
  if (c == 0.0) return 0.0;
  if (u.x() == 0.0 && u.y() == 0.0) return std::sqrt(c);
  // (V^2 - |u|^2) T^2 - 2 (offset.u) T - |offset|^2 = 0, the least T > 0.
  const double a = airspeed_mps_ * airspeed_mps_ - u.squaredNorm();
  const double b = offset_m.dot(u);
  const double inf = std::numeric_limits<double>::infinity();
  double t_s = inf;
  if (a > 0.0) {
    t_s = (b + std::sqrt(b * b + a * c)) / a;
  } else if (b < 0.0) {  // as fast as the UAV through the air: met only head-on
    const double disc = b * b + a * c;
    if (a == 0.0) t_s = -c / (2.0 * b);
    else if (disc >= 0.0) t_s = (b + std::sqrt(disc)) / a;
  }
  return t_s == inf ? inf : airspeed_mps_ * t_s;
}

double GroundGlide::mean_air_factor() const {
  if (still_) return 1.0;
  const double k = wind_mps_.norm() / airspeed_mps_;
  if (k >= 1.0) return std::numeric_limits<double>::infinity();
  return 2.0 / std::numbers::pi * std::comp_ellint_2(k) / (1.0 - k * k);
}

double GroundGlide::least_air_m(double ground_m) const {
  if (still_) return ground_m;
  return ground_m * airspeed_mps_ / (airspeed_mps_ + wind_mps_.norm());
}

double heading_for_course(double course_rad, const Vec2& wind_mps, double airspeed_mps) {
  if (wind_mps.x() == 0.0 && wind_mps.y() == 0.0) return course_rad;  // still air: exactly
  const double crosswind = wind_mps.dot(Vec2(-std::sin(course_rad), std::cos(course_rad)));
  return course_rad - std::asin(std::clamp(crosswind / airspeed_mps, -1.0, 1.0));
}

}  // namespace soarsim::planner
