#include "soarsim/planner/conflict.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "soarsim/common/angles.hpp"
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
  return s;
}

PredictedPath predict_path(const UavReport& uav, const FlightPlan& plan,
                           const GlidePerformance& g, double horizon_s, double step_s,
                           std::size_t first, const std::optional<Circling>& circling) {
  PredictedPath path;
  path.uav = uav.id;
  TimedState s{uav.t_s, uav.position_m, uav.heading_rad, ThermalId::none()};
  path.samples.push_back(s);
  const double v = g.airspeed_mps;
  const double max_rate = v / std::max(g.orbit_radius_m, 1.0);  // no tighter than the orbit
  std::size_t active = std::max<std::size_t>(first, 1);
  double hold_until = 0.0;
  const double end = uav.t_s + horizon_s;
  // The circle flown now, while the first circling phase lasts.
  bool on_circle = circling.has_value();
  double angle = 0.0;
  if (circling) {
    const Vec2 off = horizontal(s.position_m) - circling->centre_m;
    angle = std::atan2(off.y(), off.x());
  }
  while (s.t_s < end - 1e-9) {
    const double dt = std::min(step_s, end - s.t_s);
    const Waypoint* w = active < plan.waypoints.size() ? &plan.waypoints[active] : nullptr;
    const bool circling_now =
        w == nullptr || w->kind == WaypointKind::hold || w->kind == WaypointKind::thermal_exit;
    if (on_circle && !circling_now) on_circle = false;
    double rate = 0.0;
    double vertical = -g.sink_rate_mps;
    s.climbing_in = ThermalId::none();
    if (w == nullptr || w->kind == WaypointKind::hold || w->kind == WaypointKind::thermal_exit) {
      // Circling: a hold, the end of the plan, or a climb.
      rate = max_rate;
      if (w != nullptr && w->kind == WaypointKind::thermal_exit) {
        s.climbing_in = w->thermal;
        vertical = g.climb_rate_mps;
        if (s.position_m.z() >= w->position_m.z()) ++active;
      } else if (w != nullptr && w->kind == WaypointKind::hold) {
        hold_until = w->hold_until_s;
        if (s.t_s >= hold_until) ++active;
      }
    } else {
      const Vec2 target = w->horizontal_at(s.t_s);
      const Vec2 to = target - horizontal(s.position_m);
      const double reach = w->kind == WaypointKind::thermal_entry ? g.orbit_radius_m : 30.0;
      if (to.norm() <= reach || w->kind == WaypointKind::start) {
        ++active;
        continue;
      }
      const double error = wrap_pi(std::atan2(to.y(), to.x()) - s.heading_rad);
      rate = std::clamp(error / dt, -max_rate, max_rate);
    }
    if (on_circle) {
      // Along the autopilot's circle: its centre drifts and a search's radius grows.
      const Circling& c = *circling;
      const double t1 = s.t_s + dt;
      const double r = std::min(c.max_radius_m > 0.0 ? c.max_radius_m : std::numeric_limits<double>::infinity(),
                                c.radius_m + c.growth_mps * (t1 - c.t_s));
      angle += c.direction * v * dt / std::max(r, 1.0);
      const Vec2 centre = c.centre_m + c.drift_mps * (t1 - c.t_s);
      s.position_m.x() = centre.x() + r * std::cos(angle);
      s.position_m.y() = centre.y() + r * std::sin(angle);
      s.heading_rad = wrap_pi(angle + c.direction * 0.5 * kPi);
      s.position_m.z() += vertical * dt;
      s.t_s = t1;
      path.samples.push_back(s);
      continue;
    }
    // Exact constant-turn-rate arc over dt.
    const double h0 = s.heading_rad, h1 = h0 + rate * dt;
    if (std::abs(rate) < 1e-9) {
      s.position_m.x() += v * dt * std::cos(h0);
      s.position_m.y() += v * dt * std::sin(h0);
    } else {
      s.position_m.x() += v / rate * (std::sin(h1) - std::sin(h0));
      s.position_m.y() -= v / rate * (std::cos(h1) - std::cos(h0));
    }
    s.heading_rad = wrap_pi(h1);
    s.position_m.z() += vertical * dt;
    s.t_s += dt;
    path.samples.push_back(s);
  }
  return path;
}

std::vector<Conflict> find_conflicts(std::span<const PredictedPath> paths,
                                     const SeparationMinima& minima, double thermal_vertical_m) {
  std::vector<Conflict> out;
  // Each path's bounding box: two paths whose boxes are further apart than the
  // minima cannot conflict (exact, and most pairs of a large team are).
  struct Box {
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
    Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());
  };
  std::vector<Box> boxes(paths.size());
  for (std::size_t i = 0; i < paths.size(); ++i) {
    for (const TimedState& s : paths[i].samples) {
      boxes[i].lo = boxes[i].lo.cwiseMin(s.position_m);
      boxes[i].hi = boxes[i].hi.cwiseMax(s.position_m);
    }
  }
  const Vec3 reach(minima.horizontal_m, minima.horizontal_m, std::max(minima.vertical_m, thermal_vertical_m));
  const auto apart = [&](const Box& a, const Box& b) {
    return ((a.lo - b.hi).array() >= reach.array()).any() || ((b.lo - a.hi).array() >= reach.array()).any();
  };
  for (std::size_t i = 0; i < paths.size(); ++i) {
    for (std::size_t j = i + 1; j < paths.size(); ++j) {
      if (apart(boxes[i], boxes[j])) continue;
      const Trajectory& a = paths[i].samples;
      const Trajectory& b = paths[j].samples;
      const std::size_t n = std::min(a.size(), b.size());
      for (std::size_t k = 0; k < n; ++k) {
        const bool same_thermal = a[k].climbing_in.valid() && a[k].climbing_in == b[k].climbing_in;
        const SeparationMinima rule =
            same_thermal ? SeparationMinima{minima.horizontal_m, thermal_vertical_m} : minima;
        const bool lost = separation_lost(a[k].position_m, b[k].position_m, rule);
        if (!lost) continue;
        Conflict c;
        c.a = std::min(paths[i].uav, paths[j].uav);
        c.b = std::max(paths[i].uav, paths[j].uav);
        c.t_s = a[k].t_s;
        c.horizontal_m = horizontal(a[k].position_m - b[k].position_m).norm();
        c.vertical_m = std::abs(a[k].position_m.z() - b[k].position_m.z());
        out.push_back(c);
        break;
      }
    }
  }
  std::sort(out.begin(), out.end(),
            [](const Conflict& x, const Conflict& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  return out;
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
