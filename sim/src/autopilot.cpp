#include "soarsim/sim/autopilot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "soarsim/common/angles.hpp"
#include "soarsim/common/arc.hpp"
#include "soarsim/planner/ground_glide.hpp"
#include "soarsim/planner/local_path_planner.hpp"

namespace soarsim::sim {

using planner::Waypoint;
using planner::WaypointKind;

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

/// A hold is flown round its centre the way the UAV is already turning toward
/// it (counter-clockwise when the centre is on its left): joining the circle
/// then needs no reversal, which would swing it a turn's diameter outward.
double joining_direction(const GliderState& s, const Vec2& centre) {
  const Vec2 to = centre - position_of(s);
  const double left = std::cos(s.heading_rad) * to.y() - std::sin(s.heading_rad) * to.x();
  return left >= 0.0 ? 1.0 : -1.0;
}

/// The step the fence guard looks ahead at the first update (no previous one).
constexpr double kFirstStep_s = 0.1;

/// A stalled climb that sank this much over its window, at least, was in a
/// thermal that died (the default stall gain, 5 m; a top wobbles less).
constexpr double kSankAtLeast_m = 5.0;

}  // namespace

Autopilot::Autopilot(const AutopilotParams& params, const GliderParams& glider,
                     std::optional<planner::PlanarBounds> fence)
    : fence_(fence), params_(params), glider_(glider), centring_(params, glider.airspeed_mps) {
  if (fence_) guard_.emplace(*fence_, glider_.airspeed_mps, glider_.max_turn_rate_radps());
}

const Waypoint* Autopilot::active_waypoint() const {
  return active_ < plan_.waypoints.size() ? &plan_.waypoints[active_] : nullptr;
}

const Waypoint* Autopilot::entry_ahead() const {
  const Waypoint* w = active_waypoint();
  if (w != nullptr && w->kind == WaypointKind::hold && active_ + 1 < plan_.waypoints.size()) {
    w = &plan_.waypoints[active_ + 1];
  }
  return w != nullptr && w->kind == WaypointKind::thermal_entry ? w : nullptr;
}

std::optional<ClimbState> Autopilot::climb_state() const {
  const Waypoint* w = active_waypoint();
  if (mode_ != FlightMode::climb || w == nullptr || w->kind != WaypointKind::thermal_exit) {
    return std::nullopt;
  }
  return ClimbState{w->thermal, climb_entry_s_, climb_entry_z_m_, w->position_m.z()};
}

double Autopilot::measured_climb_mps() const {
  // Over the stall window so far (a circle's lift varies round it), else the last step.
  const double window_s = last_t_s_ - stall_window_start_s_;
  return window_s >= kClimbMeasure_s ? (last_z_m_ - stall_window_start_z_m_) / window_s : climb_rate_mps_;
}

std::optional<planner::Circling> Autopilot::circling(double t_s) const {
  planner::Circling c;
  c.t_s = t_s;
  c.direction = orbit_direction_;
  c.radius_m = params_.orbit_radius_m;
  const Waypoint* w = active_waypoint();
  if (mode_ == FlightMode::climb && w != nullptr && w->kind == WaypointKind::thermal_exit) {
    c.centre_m = w->horizontal_at(t_s) + centring_.offset_m();
    c.drift_mps = w->drift_mps + centring_.drift_mps();
    c.vertical_mps = measured_climb_mps();
    if (centring_.searching()) {
      c.radius_m = climbing_radius_m(t_s, c.centre_m);
      c.growth_mps = params_.search_growth_mps;
      c.max_radius_m = std::min(params_.search_radius_m, std::max(params_.orbit_radius_m, fence_room_m(c.centre_m)));
    }
    return c;
  }
  if (mode_ == FlightMode::hold) {
    c.centre_m = hold_centre_;
    c.radius_m = hold_radius_m();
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
  // A hold in progress whose new plan holds first again (replanned, its centre
  // moved a little) stays joined: choosing the orbit's direction afresh at every
  // replan could reverse it each time and fly the UAV straight through its hold.
  const bool holding_on = mode_ == FlightMode::hold && current != nullptr &&
                          current->kind == WaypointKind::hold && first < plan.waypoints.size() &&
                          plan.waypoints[first].kind == WaypointKind::hold;
  // A plan that only says "hold where you are" leaves a hold in progress where it is.
  const bool hold_in_place = plan.kind == planner::PlanKind::hold && mode_ == FlightMode::hold;
  const Vec2 kept_centre = hold_centre_;
  // Where the climb in progress believes its thermal now (its circle is offset from there).
  const Vec2 climbed_centre_m = climbing_same ? current->horizontal_at(plan.created_s) : Vec2::Zero();
  const Vec2 climbed_drift_mps = climbing_same ? current->drift_mps : Vec2::Zero();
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
    const Waypoint* exit = active_waypoint();
    if (climb_renamed_ && centring_.centred() && exit != nullptr && exit->kind == WaypointKind::thermal_exit) {
      centring_.rebase(exit->horizontal_at(plan_.created_s) - climbed_centre_m, exit->drift_mps - climbed_drift_mps);
    }
    climb_renamed_ = false;
    return;
  }
  if ((same && (mode_ == FlightMode::hold || mode_ == FlightMode::glide)) || holding_on) return;  // same leg
  mode_ = FlightMode::glide;
  waiting_outside_ = false;
  start_leg(position_of(state));
  if (active_waypoint() == nullptr) begin_orbit(state, position_of(state), plan_.created_s);
}

void Autopilot::rename_thermal(ThermalId from, ThermalId to) {
  const std::optional<ClimbState> climb = climb_state();
  if (climb && (climb->thermal == from || climb->thermal == to)) climb_renamed_ = true;
  for (Waypoint& w : plan_.waypoints) {
    if (w.thermal == from) w.thermal = to;
  }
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
  make_way_ = false;
  climb_renamed_ = false;
  orbit_direction_ = 1.0;
  climb_entry_s_ = t_s;
  climb_entry_z_m_ = state.z_m;
  stall_window_start_s_ = t_s;
  stall_window_start_z_m_ = state.z_m;
  centring_.start(t_s);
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
  hold_centre_ = inside_fence(centre, hold_radius_m() + glider_.min_turn_radius_m());
  orbit_direction_ = joining_direction(state, hold_centre_);
  stall_window_start_s_ = t_s;
  stall_window_start_z_m_ = state.z_m;
}

double Autopilot::bank_for_turn_rate(double turn_rate_radps) const {
  return clamp_bank(glider_, std::atan(glider_.airspeed_mps * turn_rate_radps / kGravity_mps2));
}

double Autopilot::turn_rate_to(const GliderState& state, const Vec2& target) const {
  const Vec2 here = position_of(state);
  const double error =
      wrap_pi(heading_for_course(course_along_leg(state, target), wind_mps_) - state.heading_rad);
  // The circle flown at full bank toward the target: a target inside it cannot be
  // reached by turning, so fly straight until it is outside.
  const double side = error >= 0.0 ? 1.0 : -1.0;
  const double r_min = glider_.min_turn_radius_m();
  const Vec2 left_normal(-std::sin(state.heading_rad), std::cos(state.heading_rad));
  const Vec2 centre = here + side * r_min * left_normal;
  if ((target - centre).norm() < 1.05 * r_min) return 0.0;
  return params_.heading_gain_per_s * error;
}

double Autopilot::orbit_turn_rate(const GliderState& state, const Vec2& centre, double radius_m,
                                  const Vec2& centre_drift_mps) const {
  const Vec2 offset = position_of(state) - centre;
  const double d = offset.norm();
  const double rho = radius_m;
  const double lambda = orbit_direction_;
  const double phi = std::atan2(offset.y(), offset.x());
  const double course =
      phi + lambda * (0.5 * kPi + std::atan(params_.orbit_gain * (d - rho) / rho));
  const double feed_forward = lambda * glider_.airspeed_mps / rho;
  // Still air is the paper's guidance exactly; in a wind, the wind relative to the centre.
  const Vec2 relative = wind_mps_.isZero(0.0) ? wind_mps_ : Vec2(wind_mps_ - centre_drift_mps);
  return feed_forward +
         params_.heading_gain_per_s * wrap_pi(heading_for_course(course, relative) - state.heading_rad);
}

double Autopilot::heading_for_course(double course_rad, const Vec2& wind_mps) const {
  return planner::heading_for_course(course_rad, wind_mps, glider_.airspeed_mps);
}

double Autopilot::hold_radius_m() const {
  return planner::hold_radius_m(params_.orbit_radius_m, glider_.airspeed_mps, wind_mps_.norm(),
                                kGravity_mps2 * std::tan(glider_.max_bank_rad));
}

Vec2 Autopilot::inside_fence(const Vec2& centre, double radius_m) const {
  if (!fence_) return centre;
  const planner::PlanarBounds room = fence_->inset(radius_m);
  return centre.cwiseMax(room.min_m).cwiseMin(room.max_m);
}

double Autopilot::fence_room_m(const Vec2& centre) const {
  if (!fence_) return std::numeric_limits<double>::infinity();
  return std::min({centre.x() - fence_->min_m.x(), fence_->max_m.x() - centre.x(), centre.y() - fence_->min_m.y(),
                   fence_->max_m.y() - centre.y()});
}

double Autopilot::climbing_radius_m(double t_s, const Vec2& centre) const {
  return std::min(centring_.radius_m(t_s), std::max(params_.orbit_radius_m, fence_room_m(centre)));
}

bool Autopilot::circle_in_fence(const Vec2& centre, double radius_m) const {
  return !fence_ || ((centre.array() - radius_m >= fence_->min_m.array()).all() &&
                     (centre.array() + radius_m <= fence_->max_m.array()).all());
}

double Autopilot::measure_climb_rate(double t_s, const GliderState& state) {
  const double step_s = last_t_s_ >= 0.0 && t_s > last_t_s_ ? t_s - last_t_s_ : 0.0;
  climb_rate_mps_ = step_s > 0.0 ? (state.z_m - last_z_m_) / step_s : 0.0;
  if (step_s > 0.0) {
    // The first rate measured starts the smoothing (not the 0 before it).
    const double gain = vario_started_ ? std::min(1.0, step_s / kVarioTime_s) : 1.0;
    vertical_rate_mps_ += gain * (climb_rate_mps_ - vertical_rate_mps_);
    vario_started_ = true;
  }
  last_z_m_ = state.z_m;
  last_t_s_ = t_s;
  return step_s;
}

AutopilotOutput Autopilot::update(double t_s, const GliderState& state) {
  AutopilotOutput out;
  // The climb rate over the last step, for centring.
  const Tick tick{t_s, measure_climb_rate(t_s, state), state, position_of(state)};
  const Vec2 wind = measured_wind(tick);
  last_here_m_ = tick.here_m;
  last_heading_rad_ = state.heading_rad;
  if (!wind_believed_ && tick.step_s > 0.0) {
    smoothed_wind_ = smoothed_wind_ ? Vec2(*smoothed_wind_ + std::min(1.0, tick.step_s / kMeasuredWindTime_s) *
                                                                  (wind - *smoothed_wind_))
                                    : wind;
    wind_mps_ = smoothed_wind_->norm() >= planner::WindBelief::kStillAir_mps ? *smoothed_wind_ : Vec2::Zero();
  }
  if (mode_ == FlightMode::failed) {
    out.command.vertical = VerticalMode::frozen;
    return out;
  }
  // A deconfliction maneuver overrides the plan while it lasts.
  if (maneuvering(t_s)) {
    fly_maneuver(tick, out);
    return out;
  }
  follow_plan(tick, out);
  // Outside a climb (whose circle the plan keeps inside) the fence guard has the
  // last word: the command stands only if an escape from the fence is left after it.
  if (guard_ && mode_ != FlightMode::climb) {
    const double rate = turn_rate_radps(glider_, out.command.bank_rad);
    const double dt = tick.step_s > 0.0 ? tick.step_s : kFirstStep_s;
    out.command.bank_rad = bank_for_turn_rate(guard_->turn_rate(tick.here_m, state.heading_rad, rate, dt, wind));
  }
  return out;
}

Vec2 Autopilot::measured_wind(const Tick& tick) const {
  // The wind triangle over the last step: the ground track flown less the arc
  // flown through the air (the turn rate from the heading's change). The
  // believed wind until there is a step to measure.
  if (!(tick.step_s > 0.0)) return wind_mps_;
  const Vec2 air_m = air_path_m(last_heading_rad_, tick.state.heading_rad, glider_.airspeed_mps, tick.step_s);
  return (tick.here_m - last_here_m_ - air_m) / tick.step_s;
}

void Autopilot::follow_plan(const Tick& tick, AutopilotOutput& out) {
  // Walk through every waypoint already satisfied, then steer toward the next.
  for (;;) {
    const Waypoint* wp = active_waypoint();
    if (wp == nullptr) {
      circle_at_end_of_plan(tick, out);
      return;
    }
    bool flying = false;
    switch (wp->kind) {
      case WaypointKind::start: ++active_; break;
      case WaypointKind::poi:
      case WaypointKind::thermal_point: flying = fly_to_point(tick, *wp, out); break;
      case WaypointKind::thermal_entry: flying = fly_to_entry(tick, *wp, out); break;
      case WaypointKind::thermal_exit: flying = climb_to_exit(tick, *wp, out); break;
      case WaypointKind::hold: flying = hold_at(tick, *wp, out); break;
    }
    if (flying) return;
  }
}

void Autopilot::fly_maneuver(const Tick& tick, AutopilotOutput& out) {
  double t = maneuver_start_s_;
  for (const auto& seg : maneuver_) {
    if (tick.t_s < t + seg.duration_s - 1e-9) {
      out.command.bank_rad = bank_for_turn_rate(seg.turn_rate_radps);
      break;
    }
    t += seg.duration_s;
  }
  start_leg(tick.here_m);
}

void Autopilot::circle_at_end_of_plan(const Tick& tick, AutopilotOutput& out) {
  if (mode_ != FlightMode::hold) begin_orbit(tick.state, tick.here_m, tick.t_s);
  out.command.bank_rad =
      bank_for_turn_rate(orbit_turn_rate(tick.state, hold_centre_, hold_radius_m(), Vec2::Zero()));
}

bool Autopilot::fly_to_point(const Tick& tick, const Waypoint& wp, AutopilotOutput& out) {
  const Vec2 target = wp.horizontal_at(tick.t_s);
  if ((target - tick.here_m).norm() <= params_.waypoint_radius_m) {
    out.events.push_back({AutopilotEventKind::waypoint_reached, active_, wp});
    start_leg(target);  // the next leg starts at this waypoint
    ++active_;
    return false;
  }
  glide_toward(tick, target, out);
  return true;
}

void Autopilot::glide_toward(const Tick& tick, const Vec2& target, AutopilotOutput& out) {
  mode_ = FlightMode::glide;
  out.command.bank_rad = bank_for_turn_rate(turn_rate_to(tick.state, target));
}

bool Autopilot::fly_to_entry(const Tick& tick, const Waypoint& wp, AutopilotOutput& out) {
  const Vec2 target = wp.horizontal_at(tick.t_s);
  start_leg(target);  // a drifting centre: pursue it
  const double to_centre_m = (target - tick.here_m).norm();
  const bool reached = to_centre_m <= params_.orbit_radius_m;
  // A closed gate stops the UAV where its circle outside begins (its far side,
  // and a turn's width to join it), before it is over the climber it waits for
  // or over the believed centre it would fly on to.
  if (entry_gate_) {
    const double wait_from_m = entry_gate_->clearance_m + 2.0 * hold_radius_m() + glider_.min_turn_radius_m();
    const double to_climber_m = (entry_gate_->climber_centre_m - tick.here_m).norm();
    if (waiting_outside_ || to_centre_m <= params_.orbit_radius_m + wait_from_m ||
        to_climber_m <= entry_gate_->climber_radius_m + wait_from_m) {
      wait_outside(tick, wp, out);
      return true;
    }
  }
  waiting_outside_ = false;
  if (reached) {
    out.events.push_back({AutopilotEventKind::waypoint_reached, active_, wp, std::nullopt});
    out.events.push_back({AutopilotEventKind::climb_started, active_, wp, std::nullopt});
    start_climb(tick.state, tick.t_s);
    ++active_;
    return false;
  }
  glide_toward(tick, target, out);
  return true;
}

void Autopilot::wait_outside(const Tick& tick, const Waypoint& wp, AutopilotOutput& out) {
  if (!waiting_outside_) {
    const Vec2& climber = entry_gate_->climber_centre_m;
    const Vec2 from = tick.here_m - climber;
    const Vec2 away = from.norm() > 1.0 ? Vec2(from.normalized())
                                        : Vec2(-std::cos(tick.state.heading_rad), -std::sin(tick.state.heading_rad));
    const double distance_m = entry_gate_->climber_radius_m + entry_gate_->clearance_m + hold_radius_m();
    begin_orbit(tick.state, climber + distance_m * away, tick.t_s);
    waiting_outside_ = true;
    out.events.push_back({AutopilotEventKind::entry_refused, active_, wp, std::nullopt});
  }
  out.command.bank_rad = bank_for_turn_rate(orbit_turn_rate(tick.state, hold_centre_, hold_radius_m(), Vec2::Zero()));
}

bool Autopilot::climb_to_exit(const Tick& tick, const Waypoint& wp, AutopilotOutput& out) {
  // An exit without a climb in progress: it is where the climb would end.
  if (mode_ != FlightMode::climb) {
    ++active_;
    return false;
  }
  const Vec2 believed = wp.horizontal_at(tick.t_s);
  if (tick.state.z_m >= wp.position_m.z() - params_.exit_altitude_tolerance_m) {
    end_climb({AutopilotEventKind::waypoint_reached, active_, wp, centring_.centred_at(believed)},
              tick, out);
    return false;
  }
  // The thermal (as believed, moved by the centring) has carried the climb so
  // near the fence that its circle, or the turn away from it, would cross: it
  // ends there, as at its top (the planners keep climbs as far inside).
  if (!circle_in_fence(believed + centring_.offset_m(),
                       planner::GlidePerformance::climb_margin_m(params_.orbit_radius_m, glider_.min_turn_radius_m(),
                                                                 wind_mps_.norm(), glider_.airspeed_mps))) {
    end_climb({AutopilotEventKind::waypoint_reached, active_, wp, centring_.centred_at(believed)},
              tick, out);
    return false;
  }
  if (make_way_) {
    make_way_ = false;
    end_climb({AutopilotEventKind::made_way, active_, wp, std::nullopt}, tick, out);
    return false;
  }
  if (held_) {
    circle_held(tick, wp, out);
    return true;
  }
  // Search until lift is felt; then circle where it was felt, and centre.
  if (centring_.searching()) {
    switch (centring_.search(tick.t_s, tick.here_m, believed, climb_rate_mps_)) {
      case SearchStep::found: restart_stall_window(tick); break;
      case SearchStep::timed_out: {
        AutopilotEvent lost{AutopilotEventKind::climb_stalled, active_, wp, std::nullopt};
        lost.lost = true;
        end_climb(lost, tick, out);
        return false;
      }
      case SearchStep::searching:
        command_climbing_circle(tick, wp, climbing_radius_m(tick.t_s, wp.horizontal_at(tick.t_s) + centring_.offset_m()), out);
        return true;
    }
  }
  if (stalled(tick)) {
    end_climb(stall_event(tick, wp, believed), tick, out);
    return false;
  }
  if (centring_.circle(tick.t_s, tick.step_s, tick.here_m, climb_rate_mps_)) {
    restart_stall_window(tick);  // still moving toward the core: not a stall
  }
  command_climbing_circle(tick, wp, params_.orbit_radius_m, out);
  return true;
}

void Autopilot::circle_held(const Tick& tick, const Waypoint& wp, AutopilotOutput& out) {
  // Held level below another UAV (planner::held_climbs): circle on where we
  // were, and learn nothing about the lift from a climb we are not making.
  restart_stall_window(tick);
  centring_.hold(tick.step_s);
  command_climbing_circle(tick, wp, climbing_radius_m(tick.t_s, wp.horizontal_at(tick.t_s) + centring_.offset_m()),
                          out);
}

AutopilotEvent Autopilot::stall_event(const Tick& tick, const Waypoint& wp, const Vec2& believed) const {
  // A climb that lost the lift (off the thermal, or the thermal died) does not
  // know where the centre is: only one that stalled at the top reports it. At
  // a top the circle holds its height; one that sank through the window, with
  // lift even all round (none), was in a thermal that died. (Sank by at least
  // kSankAtLeast_m: with a stall gain of 0 a top's wobble is no death.)
  AutopilotEvent stall{AutopilotEventKind::climb_stalled, active_, wp, std::nullopt};
  const double sank_m = std::max(params_.stall_min_gain_m, kSankAtLeast_m);
  const bool sank = tick.state.z_m - stall_window_start_z_m_ < -sank_m;
  stall.lost = centring_.last_lift_offset() > 0.3 || sank;
  if (!stall.lost) stall.centred_m = centring_.centred_at(believed);
  return stall;
}

bool Autopilot::stalled(const Tick& tick) {
  // Each full stall window: a climb that gained too little in it has stalled.
  if (tick.t_s - stall_window_start_s_ < params_.stall_window_s) return false;
  if (tick.state.z_m - stall_window_start_z_m_ < params_.stall_min_gain_m) return true;
  restart_stall_window(tick);
  return false;
}

void Autopilot::end_climb(AutopilotEvent event, const Tick& tick, AutopilotOutput& out) {
  out.events.push_back(std::move(event));
  start_leg(tick.here_m);
  mode_ = FlightMode::glide;
  ++active_;
}

void Autopilot::restart_stall_window(const Tick& tick) {
  stall_window_start_s_ = tick.t_s;
  stall_window_start_z_m_ = tick.state.z_m;
}

void Autopilot::command_climbing_circle(const Tick& tick, const Waypoint& wp, double radius_m,
                                        AutopilotOutput& out) const {
  // Round the believed thermal, moved by the centring, drifting as both do.
  const Vec2 centre = wp.horizontal_at(tick.t_s) + centring_.offset_m();
  out.command.bank_rad = bank_for_turn_rate(
      orbit_turn_rate(tick.state, centre, radius_m, wp.drift_mps + centring_.drift_mps()));
  out.command.vertical = VerticalMode::thermal_climb;
}

bool Autopilot::hold_at(const Tick& tick, const Waypoint& wp, AutopilotOutput& out) {
  if (tick.t_s >= wp.hold_until_s) {
    out.events.push_back({AutopilotEventKind::waypoint_reached, active_, wp});
    start_leg(tick.here_m);
    ++active_;
    return false;
  }
  const bool joining = mode_ != FlightMode::hold;
  mode_ = FlightMode::hold;
  hold_centre_ = inside_fence(wp.horizontal_at(tick.t_s), hold_radius_m() + glider_.min_turn_radius_m());
  if (joining) orbit_direction_ = joining_direction(tick.state, hold_centre_);
  out.command.bank_rad =
      bank_for_turn_rate(orbit_turn_rate(tick.state, hold_centre_, hold_radius_m(), wp.drift_mps));
  return true;
}

}  // namespace soarsim::sim
