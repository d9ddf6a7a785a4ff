#include "soarsim/sim/mission_account.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

std::vector<SeparationLossEvent> SeparationMonitor::check(double t_s,
                                                          std::span<const GliderState> gliders,
                                                          std::span<const Uav> uavs) {
  std::vector<SeparationLossEvent> begun;
  for (std::size_t i = 0; i < n_; ++i) {
    for (std::size_t j = i + 1; j < n_; ++j) {
      const GliderState& a = gliders[i];
      const GliderState& b = gliders[j];
      bool lost = false;
      if (!uavs[i].failed && !uavs[j].failed) {
        const std::optional<ClimbState> ca = uavs[i].autopilot.climb_state();
        const std::optional<ClimbState> cb = uavs[j].autopilot.climb_state();
        const bool same_thermal = ca && cb && ca->thermal == cb->thermal;
        const planner::SeparationMinima rule =
            same_thermal ? planner::SeparationMinima{minima_.horizontal_m, d_safety_m_} : minima_;
        lost = planner::separation_lost(Vec3(a.x_m, a.y_m, a.z_m), Vec3(b.x_m, b.y_m, b.z_m), rule);
        if (std::abs(a.z_m - b.z_m) < rule.vertical_m) {
          const double d = std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
          if (!(d >= closest_m_)) closest_m_ = d;  // NaN until the first
        }
      }
      if (lost && !in_loss_[i * n_ + j]) {
        ++losses_;
        begun.push_back(SeparationLossEvent{t_s, uavs[i].id, uavs[j].id,
                                            std::hypot(a.x_m - b.x_m, a.y_m - b.y_m),
                                            std::abs(a.z_m - b.z_m)});
      }
      in_loss_[i * n_ + j] = lost;
    }
  }
  return begun;
}

AreaWatch::AreaWatch(std::size_t uavs, double width_m, double height_m)
    : width_m_(width_m), height_m_(height_m), outside_(uavs, false) {}

void AreaWatch::check(std::span<const GliderState> gliders, std::span<const Uav> uavs) {
  for (std::size_t i = 0; i < gliders.size(); ++i) {
    const GliderState& g = gliders[i];
    const double dx = std::max({0.0, -g.x_m, g.x_m - width_m_});
    const double dy = std::max({0.0, -g.y_m, g.y_m - height_m_});
    const bool out = !uavs[i].failed && (dx > 0.0 || dy > 0.0);
    if (out && !outside_[i]) ++excursions_;
    if (out) farthest_m_ = std::max(farthest_m_, std::hypot(dx, dy));
    outside_[i] = out;
  }
}

}  // namespace soarsim::sim
