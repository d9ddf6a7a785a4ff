#include "soarsim/sim/uav.hpp"

#include <algorithm>
#include <cmath>

#include "soarsim/planner/deconfliction.hpp"

namespace soarsim::sim {

namespace {

/// The rest of the UAV's maneuver from now, every second and at its end: its
/// planned turns moved to where the UAV is, and its altitudes re-flown through
/// the lift believed now (the plan's own include what was believed when it was
/// made, Uav::maneuver_thermals; without believed_lift, as planned).
planner::Trajectory maneuver_flown_now(const Uav& uav, const planner::BelievedLift& believed_lift) {
  const planner::Trajectory& m = uav.maneuver_path;
  const double t = uav.report.t_s;
  const Vec3 offset = uav.report.position_m - planner::state_at(m, t).position_m;
  const double end_s = std::max(t, m.back().t_s);
  planner::Trajectory flown;
  double lift_change_m = 0.0;  // what the lift believed now adds to the planned altitudes
  for (double tk = t;; tk = std::min(tk + 1.0, end_s)) {
    planner::TimedState on = planner::state_at(m, tk);
    on.t_s = tk;
    on.position_m += offset;
    on.position_m.z() += lift_change_m;
    flown.push_back(on);
    if (tk >= end_s) break;
    if (believed_lift) {
      // Over the next step, at its middle: the vertical air believed now where the
      // UAV will be, less that believed then where the plan put it.
      const double h = std::min(1.0, end_s - tk);
      const planner::TimedState mid = planner::state_at(m, tk + 0.5 * h);
      const Vec2 planned = horizontal(mid.position_m);
      lift_change_m += h * (believed_lift(planned + horizontal(offset), tk + 0.5 * h) -
                            planner::believed_vertical_wind(uav.maneuver_thermals, planned, tk + 0.5 * h));
    }
  }
  return flown;
}

}  // namespace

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
  if (!ap.maneuvering(t) || uav.maneuver_path.empty()) {
    return planner::predict_path(uav.report, ap.plan(), glide, ap.params(), horizon_s, 1.0, ap.active_index(),
                                 ap.circling(t), ap.wind_estimate(), believed_lift, ap.fence_guard());
  }
  // The rest of the maneuver, then the plan from where it ends, on the same 1 s
  // grid as every other prediction (conflicts compare paths sample by sample).
  // The maneuver was planned with the lift believed then: where the UAV has met
  // other air (or another wind), it flies the same turns from where it really is,
  // and glides through the lift believed now instead of that believed then.
  const planner::Trajectory flown = maneuver_flown_now(uav, believed_lift);
  const planner::TimedState end = flown.back();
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
      p.samples.push_back(planner::state_at(flown, tk));
    } else {
      p.samples.push_back(planner::state_at(rest, tk));
    }
  }
  return p;
}

double vertical_doubt_mps(const Uav& uav, const planner::PredictedPath& path, double floor_mps) {
  if (path.samples.size() < 2) return 0.0;
  const planner::TimedState& a = path.samples[0];
  const planner::TimedState& b = path.samples[1];
  if (!(b.t_s > a.t_s)) return 0.0;
  const double off_mps = uav.autopilot.vertical_rate_mps() - (b.position_m.z() - a.position_m.z()) / (b.t_s - a.t_s);
  return std::copysign(std::max(0.0, std::abs(off_mps) - floor_mps), off_mps);
}

}  // namespace soarsim::sim
