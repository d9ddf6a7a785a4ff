#include "soarsim/sim/fence_guard.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "soarsim/common/angles.hpp"
#include "soarsim/common/arc.hpp"

namespace soarsim::sim {

namespace {

/// The escape is flown in steps of this (s) when it is checked.
constexpr double kEscapeStep_s = 0.25;

/// How far p is outside the box (0 inside).
double outside_m(const planner::PlanarBounds& box, const Vec2& p) {
  return std::max({box.min_m.x() - p.x(), p.x() - box.max_m.x(), box.min_m.y() - p.y(), p.y() - box.max_m.y(), 0.0});
}

}  // namespace

FenceGuard::FenceGuard(const planner::PlanarBounds& fence, double airspeed_mps, double max_turn_rate_radps,
                       double margin_m)
    : room_(fence.inset(margin_m)), margin_m_(margin_m), airspeed_mps_(airspeed_mps),
      max_turn_rate_radps_(max_turn_rate_radps) {}

double FenceGuard::reach_m(const Vec2& wind_mps, double dt_s) const {
  // A whole full-bank circle: its diameter, what the wind carries it meanwhile,
  // and one step at the fastest ground speed.
  const double circle_s = kTwoPi / max_turn_rate_radps_;
  return 2.0 * airspeed_mps_ / max_turn_rate_radps_ + wind_mps.norm() * circle_s +
         (airspeed_mps_ + wind_mps.norm()) * dt_s;
}

bool FenceGuard::clear_of_every_edge(const Vec2& p, const Vec2& wind_mps, double dt_s) const {
  // Rooms to the west, east, south and north edges, and the wind toward each.
  const std::array<double, 4> room_m = {p.x() - room_.min_m.x(), room_.max_m.x() - p.x(), p.y() - room_.min_m.y(),
                                        room_.max_m.y() - p.y()};
  const std::array<double, 4> wind_out_mps = {-wind_mps.x(), wind_mps.x(), -wind_mps.y(), wind_mps.y()};
  // Within a whole circle's reach of two edges (a corner, a narrow area) one
  // escape must clear both: only the full check tells.
  const double reach = reach_m(wind_mps, dt_s);
  if (std::count_if(room_m.begin(), room_m.end(), [&](double r) { return r <= reach; }) > 1) return false;
  // Near one edge only, the shorter escape from it turns at most half a circle:
  // one turn radius outward through the air, plus what the wind toward it
  // carries the UAV meanwhile, plus one step.
  const double half_circle_s = kPi / max_turn_rate_radps_;
  const double base_m = airspeed_mps_ / max_turn_rate_radps_ + (airspeed_mps_ + wind_mps.norm()) * dt_s;
  for (std::size_t e = 0; e < 4; ++e) {
    if (room_m[e] <= base_m + std::max(0.0, wind_out_mps[e]) * half_circle_s) return false;
  }
  return true;
}

double FenceGuard::escape_excursion_m(const Vec2& p, double heading_rad, double side, const Vec2& wind_mps) const {
  // The edges it is near, by their outward normals' signs; the escape is over
  // once the ground velocity points away from each of them.
  const double near_m = reach_m(wind_mps, 0.0);
  const bool west = p.x() - room_.min_m.x() < near_m, east = room_.max_m.x() - p.x() < near_m;
  const bool south = p.y() - room_.min_m.y() < near_m, north = room_.max_m.y() - p.y() < near_m;
  const double rate = side * max_turn_rate_radps_;
  const int steps = static_cast<int>(std::ceil(kTwoPi / max_turn_rate_radps_ / kEscapeStep_s)) + 1;
  ArcStepper arc(heading_rad, rate, airspeed_mps_, kEscapeStep_s);
  Vec2 at = p;
  double worst_m = outside_m(room_, p);
  for (int k = 0; k <= steps; ++k) {
    const Vec2 ground = airspeed_mps_ * Vec2(arc.cos_heading(), arc.sin_heading()) + wind_mps;
    const bool away = (!west || ground.x() >= 0.0) && (!east || ground.x() <= 0.0) &&
                      (!south || ground.y() >= 0.0) && (!north || ground.y() <= 0.0);
    if (away) break;
    at += arc.next() + kEscapeStep_s * wind_mps;
    worst_m = std::max(worst_m, outside_m(room_, at));
  }
  return worst_m;
}

double FenceGuard::turn_rate(const Vec2& here, double heading_rad, double rate_radps, double dt_s,
                             const Vec2& wind_mps) {
  const double room = std::min({here.x() - room_.min_m.x(), room_.max_m.x() - here.x(), here.y() - room_.min_m.y(),
                                room_.max_m.y() - here.y()});
  // Outside the fence itself the plan brings the UAV back; within the margin
  // the guard still holds (every escape from there turns it back in). Far
  // enough from every edge, no escape is needed.
  if (room < -margin_m_ || clear_of_every_edge(here, wind_mps, dt_s)) {
    side_ = 0.0;
    return rate_radps;
  }
  // Where one step of the command leads, and whether an escape is left from there.
  const ArcStep step = arc_step(heading_rad, rate_radps, airspeed_mps_, dt_s);
  const Vec2 next = here + step.displacement_m + dt_s * wind_mps;
  for (const double side : {side_ != 0.0 ? side_ : 1.0, side_ != 0.0 ? -side_ : -1.0}) {
    if (escape_excursion_m(next, step.heading_rad, side, wind_mps) <= 0.0) {
      side_ = 0.0;
      return rate_radps;
    }
  }
  // None: escape now, to the side that keeps it inside, or leaves it least far
  // out (the one it was escaping to on a tie, so the turn is not reversed).
  const double keep = side_ != 0.0 ? side_ : 1.0;
  const double keep_m = escape_excursion_m(here, heading_rad, keep, wind_mps);
  const double other_m = escape_excursion_m(here, heading_rad, -keep, wind_mps);
  side_ = other_m < keep_m ? -keep : keep;
  return side_ * max_turn_rate_radps_;
}

}  // namespace soarsim::sim
