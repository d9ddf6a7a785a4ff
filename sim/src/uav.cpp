#include "soarsim/sim/uav.hpp"

#include <algorithm>
#include <cmath>

namespace soarsim::sim {

planner::TrafficActivity Uav::activity(double t_s) const {
  if (autopilot.mode() == FlightMode::climb) return planner::TrafficActivity::climbing;
  if (autopilot.maneuvering(t_s)) return planner::TrafficActivity::maneuvering;
  if (autopilot.mode() == FlightMode::glide) return planner::TrafficActivity::transit;
  return planner::TrafficActivity::holding;
}

std::size_t active_count(std::span<const Uav> uavs) {
  return static_cast<std::size_t>(std::count_if(uavs.begin(), uavs.end(), [](const Uav& u) { return !u.failed; }));
}

planner::PredictedPath predicted_path(const Uav& uav, const planner::GlidePerformance& glide,
                                      double horizon_s, const planner::BelievedLift& believed_lift) {
  const double t = uav.report.t_s;
  const Autopilot& ap = uav.autopilot;
  const planner::Trajectory& m = uav.maneuver_path;
  if (!ap.maneuvering(t) || m.empty()) {
    return planner::predict_path(uav.report, ap.plan(), glide, ap.params(), horizon_s, 1.0, ap.active_index(),
                                 ap.circling(t), ap.wind_estimate(), believed_lift, ap.fence_guard());
  }
  // The rest of the maneuver, then the plan from where it ends, on the same 1 s
  // grid as every other prediction (conflicts compare paths sample by sample).
  // The maneuver was planned with the lift believed then: where the UAV has met
  // other air (or another wind), it flies the same turns from where it really is.
  const Vec3 offset = uav.report.position_m - planner::state_at(m, t).position_m;
  planner::TimedState end = m.back();
  end.position_m += offset;
  planner::Trajectory rest;
  if (t + horizon_s > end.t_s) {
    const planner::UavReport from{uav.report.id, end.t_s, end.position_m, end.heading_rad, true};
    rest = planner::predict_path(from, ap.plan(), glide, ap.params(), t + horizon_s - end.t_s, 1.0,
                                 ap.active_index(), std::nullopt, ap.wind_estimate(), believed_lift, ap.fence_guard())
               .samples;
  }
  planner::PredictedPath p;
  p.uav = uav.report.id;
  const auto steps = static_cast<std::int64_t>(std::ceil(horizon_s - 1e-9));
  for (std::int64_t k = 0; k <= steps; ++k) {
    const double tk = std::min(t + static_cast<double>(k), t + horizon_s);
    if (tk <= end.t_s || rest.empty()) {
      planner::TimedState on = planner::state_at(m, tk);
      on.position_m += offset;
      p.samples.push_back(on);
    } else {
      p.samples.push_back(planner::state_at(rest, tk));
    }
  }
  return p;
}

}  // namespace soarsim::sim
