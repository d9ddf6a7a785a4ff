#include "soarsim/sim/autopilot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "soarsim/common/angles.hpp"

namespace soarsim::sim {

using planner::Waypoint;
using planner::WaypointKind;

std::string_view to_string(FlightMode mode) {
  switch (mode) {
    case FlightMode::glide: return "glide";
    case FlightMode::climb: return "climb";
    case FlightMode::hold: return "hold";
    case FlightMode::failed: return "failed";
  }
  return "?";
}

namespace {

bool same_target(const Waypoint& a, const Waypoint& b) {
  if (a.kind != b.kind) return false;
  switch (a.kind) {
    case WaypointKind::poi:
    case WaypointKind::thermal_point: return a.point == b.point;
    case WaypointKind::thermal_entry:
    case WaypointKind::thermal_exit: return a.thermal == b.thermal;
    case WaypointKind::hold:
      return (a.position_m - b.position_m).norm() < 1e-6 && a.hold_until_s == b.hold_until_s;
    case WaypointKind::start: return false;
  }
  return false;
}

Vec2 position_of(const GliderState& s) { return {s.x_m, s.y_m}; }

}  // namespace

Autopilot::Autopilot(const AutopilotParams& params, const GliderParams& glider)
    : params_(params), glider_(glider) {}

const Waypoint* Autopilot::active_waypoint() const {
  return active_ < plan_.waypoints.size() ? &plan_.waypoints[active_] : nullptr;
}

std::optional<ClimbState> Autopilot::climb_state() const {
  const Waypoint* w = active_waypoint();
  if (mode_ != FlightMode::climb || w == nullptr || w->kind != WaypointKind::thermal_exit) {
    return std::nullopt;
  }
  return ClimbState{w->thermal, climb_entry_s_, climb_entry_z_m_, w->position_m.z()};
}

std::optional<planner::Circling> Autopilot::circling(double t_s) const {
  planner::Circling c;
  c.t_s = t_s;
  c.direction = orbit_direction_;
  c.radius_m = params_.orbit_radius_m;
  const Waypoint* w = active_waypoint();
  if (mode_ == FlightMode::climb && w != nullptr && w->kind == WaypointKind::thermal_exit) {
    c.centre_m = w->horizontal_at(t_s) + centring_offset_;
    c.drift_mps = w->drift_mps + centring_drift_mps_;
    if (searching_) {
      c.radius_m = std::min(params_.search_radius_m,
                            params_.orbit_radius_m + params_.search_growth_mps * (t_s - search_start_s_));
      c.growth_mps = params_.search_growth_mps;
      c.max_radius_m = params_.search_radius_m;
    }
    return c;
  }
  if (mode_ == FlightMode::hold) {
    c.centre_m = hold_centre_;
    if (w != nullptr && w->kind == WaypointKind::hold) c.drift_mps = w->drift_mps;
    return c;
  }
  return std::nullopt;
}

void Autopilot::set_plan(planner::FlightPlan plan, const GliderState& state) {
  if (mode_ == FlightMode::failed) return;
  const Waypoint* current = active_waypoint();
  std::size_t first = plan.waypoints.empty() ? 0 : 1;  // waypoint 0 is the start
  // A climb in progress targets the exit that follows the entry.
  const bool climbing_same = mode_ == FlightMode::climb && current != nullptr &&
                             first < plan.waypoints.size() &&
                             plan.waypoints[first].kind == WaypointKind::thermal_entry &&
                             plan.waypoints[first].thermal == current->thermal;
  const bool same = current != nullptr && first < plan.waypoints.size() &&
                    same_target(*current, plan.waypoints[first]);
  // A plan that only says "hold where you are" leaves a hold in progress where it is.
  const bool hold_in_place = plan.kind == planner::PlanKind::hold && mode_ == FlightMode::hold;
  const Vec2 kept_centre = hold_centre_;
  plan_ = std::move(plan);
  active_ = first;
  if (hold_in_place) {
    for (Waypoint& w : plan_.waypoints) {
      if (w.kind == WaypointKind::hold) w.position_m.head<2>() = kept_centre;
    }
    return;
  }
  if (climbing_same) {
    active_ = first + 1;  // keep climbing toward the new plan's exit
    return;
  }
  if (same && (mode_ == FlightMode::hold || mode_ == FlightMode::glide)) return;  // same leg
  mode_ = FlightMode::glide;
  start_leg(position_of(state));
  if (active_waypoint() == nullptr) begin_orbit(state, position_of(state), plan_.created_s);
}

void Autopilot::start_leg(const Vec2& from) { leg_start_ = from; }

void Autopilot::set_maneuver(double start_s, std::vector<planner::ManeuverSegment> segments) {
  maneuver_ = std::move(segments);
  maneuver_start_s_ = start_s;
  maneuver_end_s_ = start_s;
  for (const auto& s : maneuver_) maneuver_end_s_ += s.duration_s;
  if (mode_ != FlightMode::failed) mode_ = FlightMode::glide;
}

bool Autopilot::maneuvering(double t_s) const { return t_s < maneuver_end_s_ - 1e-9; }

void Autopilot::start_climb(const GliderState& state, double t_s) {
  mode_ = FlightMode::climb;
  held_ = false;
  orbit_direction_ = 1.0;
  climb_entry_s_ = t_s;
  climb_entry_z_m_ = state.z_m;
  stall_window_start_s_ = t_s;
  stall_window_start_z_m_ = state.z_m;
  centring_offset_ = Vec2::Zero();
  centring_drift_mps_ = Vec2::Zero();
  centred_ = false;
  last_lift_offset_ = 1.0;  // nothing felt yet: as good as lost
  searching_ = false;  // the first orbit is flown where the thermal is believed
  lift_since_s_ = -1.0;
  orbit_start_s_ = t_s;
  orbit_samples_.clear();
}

// Around an orbit, climb rates within this of each other are even lift.
constexpr double kEvenLiftMps = 0.2;

void Autopilot::centre_on_lift(const GliderState& state, double t_s) {
  orbit_samples_.emplace_back(position_of(state), climb_rate_mps_);
  const double orbit_s = kTwoPi * params_.orbit_radius_m / glider_.airspeed_mps;
  if (params_.centring_gain <= 0.0 || t_s - orbit_start_s_ < orbit_s) return;
  double lowest = std::numeric_limits<double>::infinity();
  double highest = -lowest;
  Vec2 centre = Vec2::Zero();
  for (const auto& [p, rate] : orbit_samples_) {
    lowest = std::min(lowest, rate);
    highest = std::max(highest, rate);
    centre += p;
  }
  centre /= static_cast<double>(orbit_samples_.size());
  double weight = 0.0;
  Vec2 weighted = Vec2::Zero();
  for (const auto& [p, rate] : orbit_samples_) {
    weight += rate - lowest;
    weighted += (rate - lowest) * p;
  }
  // The lift-weighted centroid lies toward the thermal's core; even lift all
  // round puts it on the circle's centre.
  const bool felt_lift =
      std::any_of(orbit_samples_.begin(), orbit_samples_.end(),
                  [](const auto& sample) { return sample.second > 0.0; });
  if (!felt_lift && !centred_) {
    // Nothing all round where it was believed: search outward.
    searching_ = true;
    search_start_s_ = t_s;
  } else if (highest - lowest > kEvenLiftMps) {  // lift even all round: centred already
    const Vec2 shift = weighted / weight - centre;
    last_lift_offset_ = shift.norm() / params_.orbit_radius_m;
    centring_offset_ += params_.centring_gain * shift;
    centring_drift_mps_ += params_.centring_drift_gain * shift / (t_s - orbit_start_s_);
    centred_ = true;
    if (params_.centring_gain * shift.norm() > 10.0) {
      // Still moving toward the core: not a stall.
      stall_window_start_s_ = t_s;
      stall_window_start_z_m_ = state.z_m;
    }
  }
  orbit_start_s_ = t_s;
  orbit_samples_.clear();
}

std::optional<Vec2> Autopilot::centred_at(const Waypoint& exit, double t_s) const {
  if (!centred_) return std::nullopt;
  return Vec2(exit.horizontal_at(t_s) + centring_offset_);
}

double Autopilot::course_along_leg(const GliderState& state, const Vec2& target) const {
  const Vec2 here = position_of(state);
  const Vec2 leg = target - leg_start_;
  const double length = leg.norm();
  const Vec2 to_target = target - here;
  const double pursuit = std::atan2(to_target.y(), to_target.x());
  if (length < 1.0) return pursuit;
  const Vec2 u = leg / length;
  const Vec2 offset = here - leg_start_;
  // Past the end of the leg (the waypoint was missed): go for the point itself.
  if (u.dot(offset) > length) return pursuit;
  const double cross = u.x() * offset.y() - u.y() * offset.x();  // left of the leg: > 0
  return std::atan2(u.y(), u.x()) -
         params_.line_approach_rad * (2.0 / kPi) * std::atan(params_.line_gain_per_m * cross);
}

void Autopilot::begin_orbit(const GliderState& state, const Vec2& centre, double t_s) {
  mode_ = FlightMode::hold;
  hold_centre_ = centre;
  orbit_direction_ = 1.0;
  stall_window_start_s_ = t_s;
  stall_window_start_z_m_ = state.z_m;
}

double Autopilot::bank_for_turn_rate(double turn_rate_radps) const {
  return clamp_bank(glider_, std::atan(glider_.airspeed_mps * turn_rate_radps / kGravity_mps2));
}

double Autopilot::turn_rate_to(const GliderState& state, const Vec2& target) const {
  const Vec2 here = position_of(state);
  const double error = wrap_pi(course_along_leg(state, target) - state.heading_rad);
  // The circle flown at full bank toward the target: a target inside it cannot be
  // reached by turning, so fly straight until it is outside.
  const double side = error >= 0.0 ? 1.0 : -1.0;
  const double r_min = glider_.min_turn_radius_m();
  const Vec2 centre =
      here + side * r_min * Vec2(-std::sin(state.heading_rad), std::cos(state.heading_rad));
  if ((target - centre).norm() < 1.05 * r_min) return 0.0;
  return params_.heading_gain_per_s * error;
}

double Autopilot::orbit_turn_rate(const GliderState& state, const Vec2& centre,
                                  double radius_m) const {
  const Vec2 offset = position_of(state) - centre;
  const double d = offset.norm();
  const double rho = radius_m;
  const double lambda = orbit_direction_;
  const double phi = std::atan2(offset.y(), offset.x());
  const double course =
      phi + lambda * (0.5 * kPi + std::atan(params_.orbit_gain * (d - rho) / rho));
  const double feed_forward = lambda * glider_.airspeed_mps / rho;
  return feed_forward + params_.heading_gain_per_s * wrap_pi(course - state.heading_rad);
}

AutopilotOutput Autopilot::update(double t_s, const GliderState& state) {
  AutopilotOutput out;
  // The climb rate over the last step, for centring.
  const double step_s = last_t_s_ >= 0.0 && t_s > last_t_s_ ? t_s - last_t_s_ : 0.0;
  climb_rate_mps_ = step_s > 0.0 ? (state.z_m - last_z_m_) / step_s : 0.0;
  last_z_m_ = state.z_m;
  last_t_s_ = t_s;
  if (mode_ == FlightMode::failed) {
    out.command.vertical = VerticalMode::frozen;
    return out;
  }
  const Vec2 here = position_of(state);

  // A deconfliction maneuver overrides the plan while it lasts.
  if (maneuvering(t_s)) {
    double t = maneuver_start_s_;
    for (const auto& seg : maneuver_) {
      if (t_s < t + seg.duration_s - 1e-9) {
        out.command.bank_rad = bank_for_turn_rate(seg.turn_rate_radps);
        break;
      }
      t += seg.duration_s;
    }
    start_leg(here);
    return out;
  }

  // Walk through every waypoint already satisfied, then steer toward the next.
  for (;;) {
    const Waypoint* wp = active_waypoint();
    if (wp == nullptr) {
      if (mode_ != FlightMode::hold) begin_orbit(state, here, t_s);
      out.command.bank_rad = bank_for_turn_rate(orbit_turn_rate(state, hold_centre_));
      return out;
    }
    const Vec2 target = wp->horizontal_at(t_s);
    const double distance = (target - here).norm();
    switch (wp->kind) {
      case WaypointKind::start:
        ++active_;
        continue;
      case WaypointKind::poi:
      case WaypointKind::thermal_point:
        if (distance <= params_.waypoint_radius_m) {
          out.events.push_back({AutopilotEventKind::waypoint_reached, active_, *wp});
          start_leg(target);  // the next leg starts at this waypoint
          ++active_;
          continue;
        }
        mode_ = FlightMode::glide;
        out.command.bank_rad = bank_for_turn_rate(turn_rate_to(state, target));
        return out;
      case WaypointKind::thermal_entry:
        start_leg(target);  // a drifting centre: pursue it
        if (distance <= params_.orbit_radius_m) {
          out.events.push_back({AutopilotEventKind::waypoint_reached, active_, *wp, std::nullopt});
          out.events.push_back({AutopilotEventKind::climb_started, active_, *wp, std::nullopt});
          start_climb(state, t_s);
          ++active_;
          continue;
        }
        mode_ = FlightMode::glide;
        out.command.bank_rad = bank_for_turn_rate(turn_rate_to(state, target));
        return out;
      case WaypointKind::thermal_exit: {
        if (mode_ != FlightMode::climb) {
          // An exit without a climb in progress: it is where the climb would end.
          ++active_;
          continue;
        }
        if (state.z_m >= wp->position_m.z() - params_.exit_altitude_tolerance_m) {
          out.events.push_back(
              {AutopilotEventKind::waypoint_reached, active_, *wp, centred_at(*wp, t_s)});
          start_leg(here);
          mode_ = FlightMode::glide;
          ++active_;
          continue;
        }
        if (held_) {
          // Held level below another UAV (Engine::stack_climbers): circle on where
          // we were, and learn nothing about the lift from a climb we are not making.
          stall_window_start_s_ = t_s;
          stall_window_start_z_m_ = state.z_m;
          if (searching_) {
            search_start_s_ += step_s;  // the search's clock stops while held
            lift_since_s_ = -1.0;
          } else {
            centring_offset_ += step_s * centring_drift_mps_;
          }
          const double radius =
              searching_ ? std::min(params_.search_radius_m,
                                    params_.orbit_radius_m +
                                        params_.search_growth_mps * (t_s - search_start_s_))
                         : params_.orbit_radius_m;
          out.command.bank_rad =
              bank_for_turn_rate(orbit_turn_rate(state, target + centring_offset_, radius));
          out.command.vertical = VerticalMode::thermal_climb;
          return out;
        }
        // Search until lift is felt; then circle where it was felt, and centre.
        if (searching_) {
          lift_since_s_ = climb_rate_mps_ > 0.0 ? (lift_since_s_ < 0.0 ? t_s : lift_since_s_) : -1.0;
          if (lift_since_s_ >= 0.0 && t_s - lift_since_s_ >= params_.search_lift_s) {
            searching_ = false;
            centring_offset_ = here - target;  // circle where the lift is
            stall_window_start_s_ = t_s;
            stall_window_start_z_m_ = state.z_m;
            orbit_start_s_ = t_s;
            orbit_samples_.clear();
          } else if (t_s - search_start_s_ >= params_.search_timeout_s) {
            AutopilotEvent stalled{AutopilotEventKind::climb_stalled, active_, *wp, std::nullopt};
            stalled.lost = true;
            out.events.push_back(stalled);
            start_leg(here);
            mode_ = FlightMode::glide;
            ++active_;
            continue;
          } else {
            const double radius =
                std::min(params_.search_radius_m,
                         params_.orbit_radius_m + params_.search_growth_mps * (t_s - search_start_s_));
            out.command.bank_rad =
                bank_for_turn_rate(orbit_turn_rate(state, target + centring_offset_, radius));
            out.command.vertical = VerticalMode::thermal_climb;
            return out;
          }
        }
        if (t_s - stall_window_start_s_ >= params_.stall_window_s) {
          if (state.z_m - stall_window_start_z_m_ < params_.stall_min_gain_m) {
            AutopilotEvent stalled{AutopilotEventKind::climb_stalled, active_, *wp,
                                   centred_at(*wp, t_s)};
            stalled.lost = last_lift_offset_ > 0.3;
            out.events.push_back(stalled);
            start_leg(here);
            mode_ = FlightMode::glide;
            ++active_;
            continue;
          }
          stall_window_start_s_ = t_s;
          stall_window_start_z_m_ = state.z_m;
        }
        centring_offset_ += step_s * centring_drift_mps_;
        centre_on_lift(state, t_s);
        out.command.bank_rad =
            bank_for_turn_rate(orbit_turn_rate(state, target + centring_offset_));
        out.command.vertical = VerticalMode::thermal_climb;
        return out;
      }
      case WaypointKind::hold:
        if (t_s >= wp->hold_until_s) {
          out.events.push_back({AutopilotEventKind::waypoint_reached, active_, *wp});
          start_leg(here);
          ++active_;
          continue;
        }
        if (mode_ != FlightMode::hold) {
          mode_ = FlightMode::hold;
          orbit_direction_ = 1.0;
        }
        hold_centre_ = target;
        out.command.bank_rad = bank_for_turn_rate(orbit_turn_rate(state, hold_centre_));
        return out;
    }
  }
}

}  // namespace soarsim::sim
