#include "soarsim/planner/shared_belief.hpp"

#include <algorithm>

namespace soarsim::planner {

SharedBelief::SharedBelief(const SharedBeliefParams& params, std::span<const Vec2> pois)
    : params_(params), thermal_manager_(params.manager), assigner_(params.t_visit_s) {
  for (const Vec2& p : pois) points_.add_poi(p);
}

SharedBelief::Learnt SharedBelief::learn(double t_s, std::span<const DetectionReport> detections,
                                         std::span<const UavReport> reports) {
  Learnt learnt;
  if (!detections.empty()) {
    learnt.updates = thermal_manager_.learn(detections);
    for (const ThermalUpdate& u : learnt.updates) share(t_s, u, reports);
  }
  // Centres move with every pass, centring and drift: two beliefs may meet.
  learnt.merged = thermal_manager_.merge_coincident(t_s);
  for (const ThermalMerge& m : learnt.merged) {
    forget_points(points_.drop_thermal_points(m.absorbed));
    if (m.thermal.identified) forget_points(points_.drop_thermal_points(m.thermal.id));
    points_changed_ = true;
  }
  learnt.forgotten = thermal_manager_.expire(t_s);
  for (const ThermalId gone : learnt.forgotten) {
    forget_points(points_.drop_thermal_points(gone));
    points_changed_ = true;
  }
  if (t_s >= next_tp_expiry_s_) expire_thermal_points(t_s, learnt);
  if (points_changed_) {
    open_.clear();
    for (std::size_t i = 0; i < points_.size(); ++i) {
      if (points_[i].open()) open_.push_back(i);
    }
    points_changed_ = false;
  }
  return learnt;
}

// A first detection gets thermal points on the perpendicular through its centre
// (where the belief has it now), moving with it; any later pass (an
// identification) drops them.
void SharedBelief::share(double t_s, const ThermalUpdate& u, std::span<const UavReport> reports) {
  if (u.kind == ThermalUpdate::Kind::first_detection) {
    const Vec2 here = reports[static_cast<std::size_t>(u.uav.value())].position_m.head<2>();
    points_.add_thermal_points(
        u.thermal.id,
        thermal_points(u.thermal.centre_at(t_s), u.pass.heading_rad, params_.mission.tp_distance_m, here),
        u.thermal.drift_mps, params_.assign_thermal_points ? UavId::none() : u.uav, t_s);
    next_tp_expiry_s_ = std::min(next_tp_expiry_s_, t_s + params_.mission.tp_max_age_s);
  } else {
    forget_points(points_.drop_thermal_points(u.thermal.id));
  }
  points_changed_ = true;
}

void SharedBelief::forget_points(const std::vector<PointId>& ids) {
  for (const PointId id : ids) assigner_.remove(id);
}

// Thermal points not flown within tp_max_age_s of the detection are dropped; the
// belief stays, unidentified, for a later pass to identify.
void SharedBelief::expire_thermal_points(double t_s, Learnt& learnt) {
  const double max_age_s = params_.mission.tp_max_age_s;
  const MissionPoints::Expired expired = points_.expire_thermal_points(t_s, max_age_s);
  learnt.points_expired = expired.thermals;
  forget_points(expired.points);
  points_changed_ = points_changed_ || !expired.points.empty();
  next_tp_expiry_s_ = points_.next_thermal_point_expiry_s(max_age_s);
}

std::vector<MissionPoint> SharedBelief::visit(double t_s, UavId uav, const Vec2& position_m,
                                              double radius_m) {
  std::vector<MissionPoint> visited;
  const double radius_sq = radius_m * radius_m;
  for (std::size_t k = 0; k < open_.size();) {
    const MissionPoint& p = points_[open_[k]];
    const Vec2 at = p.position_at(t_s);
    const double dx = position_m.x() - at.x();
    const double dy = position_m.y() - at.y();
    if (dx * dx + dy * dy > radius_sq) {
      ++k;
      continue;
    }
    visited.push_back(p);
    assigner_.remove(p.id);
    points_.visit(open_[k], t_s, uav);
    open_.erase(open_.begin() + static_cast<std::ptrdiff_t>(k));
  }
  return visited;
}

void SharedBelief::wind_estimated(UavId uav, double t_s, const Vec2& wind_mps) {
  wind_.report(uav, t_s, wind_mps);
  thermal_manager_.set_drift_prior(wind_.team_mps().value_or(Vec2::Zero()));
}

void SharedBelief::release(UavId uav) {
  assigner_.release(uav);
  thermal_manager_.access().clear(uav);
}

}  // namespace soarsim::planner
