#include "soarsim/planner/fence_guard.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cmath>

#include "soarsim/common/angles.hpp"
#include "soarsim/common/arc.hpp"

namespace soarsim::planner {

namespace {

/// How far p is outside the box (0 inside).
double outside_m(const PlanarBounds& box, const Vec2& p) {
  return std::max({box.min_m.x() - p.x(), p.x() - box.max_m.x(), box.min_m.y() - p.y(), p.y() - box.max_m.y(), 0.0});
}

}  // namespace

FenceGuard::FenceGuard(const PlanarBounds& fence, double airspeed_mps, double max_turn_rate_radps,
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
  // Away from an edge: the ground velocity's component toward it is <= 0; at an
  // instant where it is zero, its sign as the turn goes on (the derivative's).
  const auto away = [&](double vx, double vy, double dvx, double dvy) {
    const double x = vx != 0.0 ? vx : dvx, y = vy != 0.0 ? vy : dvy;
    return (!west || x >= 0.0) && (!east || x <= 0.0) && (!south || y >= 0.0) && (!north || y <= 0.0);
  };
  const double cos0 = std::cos(heading_rad), sin0 = std::sin(heading_rad);
  double worst_m = outside_m(room_, p);
  if (away(airspeed_mps_ * cos0 + wind_mps.x(), airspeed_mps_ * sin0 + wind_mps.y(), 0.0, 0.0)) return worst_m;
  // In closed form: the turn is a trochoid over the ground, and both whether its
  // ground velocity points away from an edge and how far out toward an edge it
  // is change course only where a component of that velocity is zero. So the
  // escape ends at one of those instants, and is farthest out at one of them
  // or where a whole circle ends (no way out within one: the wind is too strong).
  struct Event {
    double t_s, cos_h, sin_h;
    enum class Zero { east_component, north_component, none } zero;  ///< the component that is zero then
  };
  std::array<Event, 5> events{};
  std::size_t count = 0;
  const double rate = side * max_turn_rate_radps_;
  // Headings where V cos(h - phase) = -wind: phase + a and phase - a.
  const auto add_zeros = [&](double wind_component, double phase_rad, Event::Zero zero) {
    const double c = -wind_component / airspeed_mps_;
    if (std::abs(c) > 1.0) return;
    const double a = std::acos(c), s = std::sqrt(1.0 - c * c);
    for (const double sign : {1.0, -1.0}) {
      double turned = side * (phase_rad + sign * a - heading_rad);
      turned -= kTwoPi * std::floor(turned / kTwoPi);  // into [0, 2 pi)
      if (turned >= kTwoPi) turned = 0.0;               // (rounding at the top)
      // cos and sin of the heading: (c, +-s) for the east zeros, (-+s, c) for the north ones.
      const double t_s = turned / max_turn_rate_radps_;
      events[count++] = zero == Event::Zero::east_component ? Event{t_s, c, sign * s, zero} : Event{t_s, -sign * s, c, zero};
    }
  };
  add_zeros(wind_mps.x(), 0.0, Event::Zero::east_component);
  add_zeros(wind_mps.y(), 0.5 * kPi, Event::Zero::north_component);
  events[count++] = Event{kTwoPi / max_turn_rate_radps_, cos0, sin0, Event::Zero::none};  // the circle closes
  std::sort(events.begin(), events.begin() + static_cast<std::ptrdiff_t>(count),
            [](const Event& a, const Event& b) { return a.t_s < b.t_s; });
  const double radius_m = airspeed_mps_ / rate;
  for (std::size_t i = 0; i < count; ++i) {
    const Event& e = events[i];
    const Vec2 at = p + radius_m * Vec2(e.sin_h - sin0, cos0 - e.cos_h) + e.t_s * wind_mps;
    worst_m = std::max(worst_m, outside_m(room_, at));
    const double vx = e.zero == Event::Zero::east_component ? 0.0 : airspeed_mps_ * e.cos_h + wind_mps.x();
    const double vy = e.zero == Event::Zero::north_component ? 0.0 : airspeed_mps_ * e.sin_h + wind_mps.y();
    if (away(vx, vy, -rate * e.sin_h, rate * e.cos_h)) break;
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

}  // namespace soarsim::planner
