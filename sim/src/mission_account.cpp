#include "soarsim/sim/mission_account.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

namespace soarsim::sim {

MissionAccount::MissionAccount(std::span<const GliderState> start, double climb_rate_window_s)
    : climb_rate_window_s_(climb_rate_window_s),
      tallies_(start.size()),
      min_altitude_m_(std::numeric_limits<double>::infinity()) {
  for (const GliderState& g : start) min_altitude_m_ = std::min(min_altitude_m_, g.z_m);
}

void MissionAccount::step(std::size_t uav, double dt_s, const GliderState& before,
                          const GliderState& now, VerticalMode vertical) {
  UavTally& u = tallies_[uav];
  u.distance_m += std::hypot(now.x_m - before.x_m, now.y_m - before.y_m);
  u.climb_rate_mps = (now.z_m - before.z_m) / dt_s;
  u.smoothed_climb_rate_mps +=
      std::min(1.0, dt_s / climb_rate_window_s_) * (u.climb_rate_mps - u.smoothed_climb_rate_mps);
  if (vertical == VerticalMode::thermal_climb || vertical == VerticalMode::held_climb) {
    u.time_climbing_s += dt_s;
    u.altitude_gained_m += std::max(0.0, now.z_m - before.z_m);
  }
  min_altitude_m_ = std::min(min_altitude_m_, now.z_m);
}

void MissionAccount::poi_visited(std::size_t uav, double t_s) {
  ++tallies_[uav].pois_visited;
  last_visit_s_ = t_s;
}

SeparationMonitor::SeparationMonitor(std::size_t uavs, const planner::SeparationMinima& minima,
                                     double d_safety_m)
    : n_(uavs), minima_(minima), d_safety_m_(d_safety_m), in_loss_(uavs * uavs, false) {}

// A sweep along x over the UAVs sorted by it: a pair further apart in x than both
// the horizontal minimum and the closest approach so far can neither lose
// separation nor come closer, so only neighbours in x are compared (exact; close
// to linear in the team's size at a fixed density).
std::vector<SeparationLossEvent> SeparationMonitor::check(double t_s,
                                                          std::span<const GliderState> gliders,
                                                          std::span<const Uav> uavs) {
  std::vector<std::size_t> by_x;
  std::vector<std::optional<ThermalId>> climbing(n_);
  for (std::size_t i = 0; i < n_; ++i) {
    if (uavs[i].failed) continue;
    by_x.push_back(i);
    if (const std::optional<ClimbState> c = uavs[i].autopilot.climb_state()) climbing[i] = c->thermal;
  }
  std::sort(by_x.begin(), by_x.end(), [&](std::size_t a, std::size_t b) {
    return gliders[a].x_m != gliders[b].x_m ? gliders[a].x_m < gliders[b].x_m : a < b;
  });
  std::vector<std::pair<std::size_t, std::size_t>> lost_now;
  for (std::size_t k = 0; k < by_x.size(); ++k) {
    for (std::size_t l = k + 1; l < by_x.size(); ++l) {
      const GliderState& a = gliders[by_x[k]];
      const GliderState& b = gliders[by_x[l]];
      const double reach_m = std::isnan(closest_m_) ? std::numeric_limits<double>::infinity()
                                                    : std::max(minima_.horizontal_m, closest_m_);
      if (b.x_m - a.x_m >= reach_m) break;
      const std::size_t i = std::min(by_x[k], by_x[l]), j = std::max(by_x[k], by_x[l]);
      const bool same_thermal = climbing[i] && climbing[i] == climbing[j];
      const planner::SeparationMinima rule =
          same_thermal ? planner::SeparationMinima{minima_.horizontal_m, d_safety_m_} : minima_;
      if (planner::separation_lost(Vec3(a.x_m, a.y_m, a.z_m), Vec3(b.x_m, b.y_m, b.z_m), rule)) {
        lost_now.emplace_back(i, j);
      }
      if (std::abs(a.z_m - b.z_m) < rule.vertical_m) {
        const double d = std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
        if (!(d >= closest_m_)) closest_m_ = d;  // NaN until the first
      }
    }
  }
  // In pair order, as a loop over every pair would report them.
  std::sort(lost_now.begin(), lost_now.end());
  std::vector<SeparationLossEvent> begun;
  for (const auto& [i, j] : lost_now) {
    if (in_loss_[i * n_ + j]) continue;
    ++losses_;
    const GliderState& a = gliders[i];
    const GliderState& b = gliders[j];
    begun.push_back(SeparationLossEvent{t_s, uavs[i].id, uavs[j].id, std::hypot(a.x_m - b.x_m, a.y_m - b.y_m),
                                        std::abs(a.z_m - b.z_m)});
  }
  for (const auto& [i, j] : lost_) in_loss_[i * n_ + j] = false;
  for (const auto& [i, j] : lost_now) in_loss_[i * n_ + j] = true;
  lost_ = std::move(lost_now);
  return begun;
}

AreaWatch::AreaWatch(std::size_t uavs, double width_m, double height_m)
    : width_m_(width_m), height_m_(height_m), outside_(uavs, false), left_(uavs, false) {}

std::vector<AreaExitEvent> AreaWatch::check(double t_s, std::span<const GliderState> gliders,
                                            std::span<const Uav> uavs) {
  std::vector<AreaExitEvent> begun;
  for (std::size_t i = 0; i < gliders.size(); ++i) {
    const GliderState& g = gliders[i];
    const double dx = std::max({0.0, -g.x_m, g.x_m - width_m_});
    const double dy = std::max({0.0, -g.y_m, g.y_m - height_m_});
    const bool out = !uavs[i].failed && (dx > 0.0 || dy > 0.0);
    if (out && !outside_[i]) {
      ++excursions_;
      const Autopilot& a = uavs[i].autopilot;
      begun.push_back(AreaExitEvent{t_s, uavs[i].id, g.x_m, g.y_m, g.z_m, g.heading_rad, a.mode(), a.maneuvering(t_s)});
    }
    if (out) farthest_m_ = std::max(farthest_m_, std::hypot(dx, dy));
    outside_[i] = out;
    left_[i] = left_[i] || out;
  }
  return begun;
}

}  // namespace soarsim::sim
