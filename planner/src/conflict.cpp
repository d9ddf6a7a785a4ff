#include "soarsim/planner/conflict.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "soarsim/common/angles.hpp"
#include "soarsim/common/arc.hpp"
#include "soarsim/planner/ground_glide.hpp"
#include "soarsim/planner/local_path_planner.hpp"

namespace soarsim::planner {

bool separation_lost(const Vec3& a, const Vec3& b, const SeparationMinima& minima) {
  const double dx = a.x() - b.x(), dy = a.y() - b.y();
  return dx * dx + dy * dy < minima.horizontal_m * minima.horizontal_m &&
         std::abs(a.z() - b.z()) < minima.vertical_m;
}

TimedState state_at(const Trajectory& trajectory, double t_s) {
  if (trajectory.empty()) return {};
  if (t_s <= trajectory.front().t_s) return trajectory.front();
  if (t_s >= trajectory.back().t_s) return trajectory.back();
  const auto it = std::upper_bound(trajectory.begin(), trajectory.end(), t_s,
                                   [](double t, const TimedState& s) { return t < s.t_s; });
  const TimedState& b = *it;
  const TimedState& a = *(it - 1);
  const double f = (t_s - a.t_s) / (b.t_s - a.t_s);
  TimedState s = a;
  s.t_s = t_s;
  s.position_m = a.position_m + f * (b.position_m - a.position_m);
  s.heading_rad = wrap_pi(a.heading_rad + f * wrap_pi(b.heading_rad - a.heading_rad));
  s.vertical_spread_m = a.vertical_spread_m + f * (b.vertical_spread_m - a.vertical_spread_m);
  return s;
}

double vertical_spread_m(double doubt_mps, double doubt_s, double elapsed_s) {
  if (doubt_mps == 0.0 || !(doubt_s > 0.0) || !(elapsed_s > 0.0)) return 0.0;  // most UAVs: no exp
  return std::abs(doubt_mps) * doubt_s * -std::expm1(-elapsed_s / doubt_s);
}

void spread_vertically(PredictedPath& path, double doubt_mps, double doubt_s) {
  if (path.samples.empty()) return;
  const double t0 = path.samples.front().t_s;
  for (TimedState& s : path.samples) s.vertical_spread_m = vertical_spread_m(doubt_mps, doubt_s, s.t_s - t0);
}

namespace {

/// Circles are predicted in steps this long (the autopilot steers at every engine step).
constexpr double kCircleStep_s = 0.25;

/// What to fly over one prediction step.
struct StepCommand {
  double turn_rate_radps = 0.0;
  double vertical_mps = 0.0;
  Vec2 carried_mps = Vec2::Zero();  ///< the air's (or the circled centre's) velocity
};

/// One UAV's path along its plan, step by step: the autopilot's behaviour at each
/// kind of waypoint (GuidanceParams), flown as exact arcs or along the circle the
/// autopilot is flying now.
class PathPrediction {
 public:
  PathPrediction(const UavReport& uav, const FlightPlan& plan, const GlidePerformance& glider,
                 const GuidanceParams& guidance, std::size_t first,
                 const std::optional<Circling>& circling, const Vec2& wind_mps,
                 const BelievedLift& believed_lift, const std::optional<FenceGuard>& fence)
      : plan_(plan), glider_(glider), guidance_(guidance), circling_(circling), wind_mps_(wind_mps),
        believed_lift_(believed_lift), fence_(fence),
        state_{uav.t_s, uav.position_m, uav.heading_rad, ThermalId::none()},
        // No tighter than the orbit: the rate the autopilot circles at.
        max_rate_radps_(glider.airspeed_mps / std::max(guidance.orbit_radius_m, 1.0)),
        active_(std::max<std::size_t>(first, 1)),
        on_circle_(circling.has_value()) {}

  Trajectory run(double horizon_s, double step_s) {
    Trajectory samples{state_};
    const double end = state_.t_s + horizon_s;
    while (state_.t_s < end - 1e-9) {
      const double dt = std::min(step_s, end - state_.t_s);
      std::optional<StepCommand> c = command(dt);
      if (!c) continue;  // a waypoint reached: the next one decides this step
      // Gliding or holding, the glider rises and sinks with the air it believes in.
      if (believed_lift_ && !state_.climbing_in.valid()) {
        c->vertical_mps += believed_lift_(horizontal(state_.position_m), state_.t_s);
      }
      if (on_circle_) {
        fly_autopilot_circle(c->vertical_mps, dt);
      } else {
        fly_guarded(*c, dt);
      }
      samples.push_back(state_);
    }
    return samples;
  }

 private:
  const Waypoint* active_waypoint() const {
    return active_ < plan_.waypoints.size() ? &plan_.waypoints[active_] : nullptr;
  }

  /// This step's command at the active waypoint; nullopt when it is reached first.
  std::optional<StepCommand> command(double dt) {
    const Waypoint* w = active_waypoint();
    const bool circling_now =
        w == nullptr || w->kind == WaypointKind::hold || w->kind == WaypointKind::thermal_exit;
    // The circle flown now lasts while the first circling phase does.
    if (on_circle_ && !circling_now) on_circle_ = false;
    state_.climbing_in = ThermalId::none();
    if (!on_circle_ && w != nullptr && w->kind == WaypointKind::thermal_exit) begin_climb(*w);
    if (circling_now) return circle_command(w);
    return leg_command(*w, dt);
  }

  /// A climb begins (its entry reached): from now on the circle the autopilot
  /// starts (sim::Autopilot::start_climb), anticlockwise round the believed
  /// centre at the orbit radius, drifting with it, joined by its orbit's field,
  /// not a circle through where the UAV is.
  void begin_climb(const Waypoint& exit) {
    Circling c;
    c.t_s = state_.t_s;
    c.centre_m = exit.horizontal_at(state_.t_s);
    c.drift_mps = exit.drift_mps;
    c.radius_m = guidance_.orbit_radius_m;
    circling_ = c;
    on_circle_ = true;
  }

  /// Circling: a hold, the end of the plan, or a climb.
  StepCommand circle_command(const Waypoint* w) {
    StepCommand c{max_rate_radps_, -glider_.sink_rate_mps};
    if (w != nullptr && w->kind == WaypointKind::thermal_exit) {
      state_.climbing_in = w->thermal;
      // The climb flown now rises as fast as it does; a climb begun later at the glider's rate.
      c.vertical_mps = on_circle_ && circling_ && circling_->vertical_mps ? *circling_->vertical_mps
                                                                         : glider_.climb_rate_mps;
      c.carried_mps = w->drift_mps;
      if (state_.position_m.z() >= w->position_m.z()) ++active_;
    } else if (w != nullptr && w->kind == WaypointKind::hold) {
      if (state_.t_s >= w->hold_until_s) ++active_;
    }
    return c;
  }

  /// Toward a point: reached within the autopilot's radius (a thermal's entry
  /// within its orbit), else a turn toward it as fast as the orbit's rate.
  std::optional<StepCommand> leg_command(const Waypoint& w, double dt) {
    const Vec2 to = w.horizontal_at(state_.t_s) - horizontal(state_.position_m);
    const double reach_m = w.kind == WaypointKind::thermal_entry ? guidance_.orbit_radius_m
                                                                 : guidance_.waypoint_radius_m;
    if (to.norm() <= reach_m || w.kind == WaypointKind::start) {
      ++active_;
      return std::nullopt;
    }
    const double heading = heading_for_course(std::atan2(to.y(), to.x()), wind_mps_, glider_.airspeed_mps);
    const double error = wrap_pi(heading - state_.heading_rad);
    return StepCommand{std::clamp(error / dt, -max_rate_radps_, max_rate_radps_),
                       -glider_.sink_rate_mps, wind_mps_};
  }

  /// Round the autopilot's circle as the autopilot flies it (sim::Autopilot's
  /// orbit vector field: course toward the circle, then along it, the turn rate
  /// within the bank limit), in steps of at most kCircleStep_s: a UAV that has
  /// just entered, inside its circle or heading across it, is not put on the
  /// circle at once. Its centre drifts and a search's radius grows.
  void fly_autopilot_circle(double vertical_mps, double dt) {
    const Circling& c = *circling_;
    const double end_s = state_.t_s + dt;
    while (state_.t_s < end_s - 1e-9) {
      const double step = std::min(kCircleStep_s, end_s - state_.t_s);
      const double r = std::max(1.0, std::min(c.max_radius_m > 0.0 ? c.max_radius_m : std::numeric_limits<double>::infinity(),
                                              c.radius_m + c.growth_mps * (state_.t_s - c.t_s)));
      const Vec2 centre = c.centre_m + c.drift_mps * (state_.t_s - c.t_s);
      const Vec2 offset = horizontal(state_.position_m) - centre;
      const double phi = std::atan2(offset.y(), offset.x());
      const double course =
          phi + c.direction * (0.5 * kPi + std::atan(guidance_.orbit_gain * (offset.norm() - r) / r));
      // Still air: the paper's guidance exactly; in a wind, the wind relative to the centre.
      const Vec2 relative = wind_mps_.isZero(0.0) ? wind_mps_ : Vec2(wind_mps_ - c.drift_mps);
      const double heading = heading_for_course(course, relative, glider_.airspeed_mps);
      const double rate = c.direction * glider_.airspeed_mps / r +
                          guidance_.heading_gain_per_s * wrap_pi(heading - state_.heading_rad);
      const double bounded = std::clamp(rate, -glider_.max_turn_rate_radps, glider_.max_turn_rate_radps);
      fly_arc(StepCommand{guarded_rate(bounded, step), vertical_mps, wind_mps_}, step);
    }
  }

  /// The turn rate the autopilot's fence guard lets it fly for dt (the rate
  /// asked for without a fence, or in a climb, whose circle the plan keeps inside).
  double guarded_rate(double rate_radps, double dt) {
    if (!fence_ || state_.climbing_in.valid()) return rate_radps;
    return fence_->turn_rate(horizontal(state_.position_m), state_.heading_rad, rate_radps, dt, wind_mps_);
  }

  /// One step of a leg, as the autopilot flies it with its fence guard: where an
  /// escape may be needed within the step, the guard decides every kCircleStep_s
  /// (the autopilot's at every engine step), so a turn away from the edge, the
  /// long way round included, is followed; elsewhere the step is one arc.
  void fly_guarded(StepCommand c, double dt) {
    const bool near_edge =
        fence_ && !state_.climbing_in.valid() && !fence_->clear(horizontal(state_.position_m), wind_mps_, dt);
    const double asked_radps = c.turn_rate_radps;
    if (!near_edge) {
      c.turn_rate_radps = guarded_rate(asked_radps, dt);
      fly_arc(c, dt);
      return;
    }
    const double end_s = state_.t_s + dt;
    while (state_.t_s < end_s - 1e-9) {
      const double step = std::min(kCircleStep_s, end_s - state_.t_s);
      c.turn_rate_radps = guarded_rate(asked_radps, step);
      fly_arc(c, step);
    }
  }

  void fly_arc(const StepCommand& c, double dt) {
    const ArcStep arc = arc_step(state_.heading_rad, c.turn_rate_radps, glider_.airspeed_mps, dt);
    state_.position_m.x() += arc.displacement_m.x() + c.carried_mps.x() * dt;
    state_.position_m.y() += arc.displacement_m.y() + c.carried_mps.y() * dt;
    state_.heading_rad = wrap_pi(arc.heading_rad);
    state_.position_m.z() += c.vertical_mps * dt;
    state_.t_s += dt;
  }

  const FlightPlan& plan_;
  const GlidePerformance& glider_;
  const GuidanceParams& guidance_;
  std::optional<Circling> circling_;  ///< the autopilot's now, then each climb's as it begins
  Vec2 wind_mps_;
  const BelievedLift& believed_lift_;
  std::optional<FenceGuard> fence_;  ///< the autopilot's, as it is now (its escape side too)
  TimedState state_;
  double max_rate_radps_;
  std::size_t active_;
  bool on_circle_;
};

}  // namespace

PredictedPath predict_path(const UavReport& uav, const FlightPlan& plan,
                           const GlidePerformance& glider, const GuidanceParams& guidance,
                           double horizon_s, double step_s, std::size_t first,
                           const std::optional<Circling>& circling, const Vec2& wind_mps,
                           const BelievedLift& believed_lift, const std::optional<FenceGuard>& fence) {
  PredictedPath path;
  path.uav = uav.id;
  path.samples = PathPrediction(uav, plan, glider, guidance, first, circling, wind_mps, believed_lift, fence)
                     .run(horizon_s, step_s);
  return path;
}

namespace {

/// The box a path lies in (empty: inverted, apart from everything).
struct PathBox {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());
};

PathBox box_of(const PredictedPath& p) {
  PathBox b;
  for (const TimedState& s : p.samples) {
    const Vec3 spread(0.0, 0.0, s.vertical_spread_m);
    b.lo = b.lo.cwiseMin(s.position_m - spread);
    b.hi = b.hi.cwiseMax(s.position_m + spread);
  }
  return b;
}

/// How near two paths' boxes must come for them to conflict, per axis.
Vec3 reach_of(const SeparationMinima& minima, double thermal_vertical_m) {
  return {minima.horizontal_m, minima.horizontal_m, std::max(minima.vertical_m, thermal_vertical_m)};
}

bool apart(const PathBox& a, const PathBox& b, const Vec3& reach) {
  return ((a.lo - b.hi).array() >= reach.array()).any() || ((b.lo - a.hi).array() >= reach.array()).any();
}

/// The first sample at which two paths (on the same time grid) lose separation.
std::optional<Conflict> first_conflict(const PredictedPath& pa, const PredictedPath& pb,
                                       const SeparationMinima& minima, double thermal_vertical_m) {
  const Trajectory& a = pa.samples;
  const Trajectory& b = pb.samples;
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t k = 0; k < n; ++k) {
    const bool same_thermal = a[k].climbing_in.valid() && a[k].climbing_in == b[k].climbing_in;
    const SeparationMinima rule =
        same_thermal ? SeparationMinima{minima.horizontal_m, thermal_vertical_m}
                     : SeparationMinima{minima.horizontal_m,
                                        minima.vertical_m + a[k].vertical_spread_m + b[k].vertical_spread_m};
    if (!separation_lost(a[k].position_m, b[k].position_m, rule)) continue;
    Conflict c;
    c.a = std::min(pa.uav, pb.uav);
    c.b = std::max(pa.uav, pb.uav);
    c.t_s = a[k].t_s;
    c.horizontal_m = horizontal(a[k].position_m - b[k].position_m).norm();
    c.vertical_m = std::abs(a[k].position_m.z() - b[k].position_m.z());
    return c;
  }
  return std::nullopt;
}

}  // namespace

// Two paths whose boxes are further apart than the minima cannot conflict (exact,
// and most pairs of a large team are): a sweep over the boxes sorted by their
// west edge compares each only with those that overlap it east-west.
std::vector<Conflict> find_conflicts(std::span<const PredictedPath> paths,
                                     const SeparationMinima& minima, double thermal_vertical_m) {
  std::vector<PathBox> boxes;
  for (const PredictedPath& p : paths) boxes.push_back(box_of(p));
  // A box with NaN in it orders nothing: such a path is compared with every other.
  std::vector<std::size_t> by_west, unboxed;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    (boxes[i].lo.hasNaN() || boxes[i].hi.hasNaN() ? unboxed : by_west).push_back(i);
  }
  std::sort(by_west.begin(), by_west.end(), [&](std::size_t a, std::size_t b) {
    return boxes[a].lo.x() != boxes[b].lo.x() ? boxes[a].lo.x() < boxes[b].lo.x() : a < b;
  });
  const Vec3 reach = reach_of(minima, thermal_vertical_m);
  std::vector<Conflict> out;
  for (std::size_t k = 0; k < by_west.size(); ++k) {
    const PathBox& west = boxes[by_west[k]];
    for (std::size_t l = k + 1; l < by_west.size(); ++l) {
      if (!(boxes[by_west[l]].lo.x() - west.hi.x() < reach.x())) break;  // and all east of it
      const std::size_t i = std::min(by_west[k], by_west[l]), j = std::max(by_west[k], by_west[l]);
      if (apart(boxes[i], boxes[j], reach)) continue;
      if (const std::optional<Conflict> c = first_conflict(paths[i], paths[j], minima, thermal_vertical_m)) {
        out.push_back(*c);
      }
    }
  }
  for (const std::size_t u : unboxed) {
    for (std::size_t j = 0; j < paths.size(); ++j) {
      const bool also_unboxed = std::find(unboxed.begin(), unboxed.end(), j) != unboxed.end();
      if (j == u || (also_unboxed && j < u)) continue;
      const std::size_t a = std::min(u, j), b = std::max(u, j);
      if (const std::optional<Conflict> c = first_conflict(paths[a], paths[b], minima, thermal_vertical_m)) {
        out.push_back(*c);
      }
    }
  }
  std::sort(out.begin(), out.end(),
            [](const Conflict& x, const Conflict& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  return out;
}

bool conflicts_with_any(const PredictedPath& path, std::span<const PredictedPath> others,
                        const SeparationMinima& minima, double thermal_vertical_m) {
  const PathBox mine = box_of(path);
  const Vec3 reach = reach_of(minima, thermal_vertical_m);
  return std::any_of(others.begin(), others.end(), [&](const PredictedPath& o) {
    return !apart(mine, box_of(o), reach) && first_conflict(path, o, minima, thermal_vertical_m).has_value();
  });
}

std::vector<std::vector<UavId>> conflict_groups(std::span<const Conflict> conflicts) {
  std::vector<std::vector<UavId>> groups;
  for (const Conflict& c : conflicts) {
    std::vector<std::size_t> touching;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const auto& members = groups[g];
      if (std::find(members.begin(), members.end(), c.a) != members.end() ||
          std::find(members.begin(), members.end(), c.b) != members.end()) {
        touching.push_back(g);
      }
    }
    std::vector<UavId> merged = {c.a, c.b};
    for (auto it = touching.rbegin(); it != touching.rend(); ++it) {
      merged.insert(merged.end(), groups[*it].begin(), groups[*it].end());
      groups.erase(groups.begin() + static_cast<std::ptrdiff_t>(*it));
    }
    std::sort(merged.begin(), merged.end());
    merged.erase(std::unique(merged.begin(), merged.end()), merged.end());
    groups.push_back(merged);
  }
  std::sort(groups.begin(), groups.end());
  return groups;
}

}  // namespace soarsim::planner
