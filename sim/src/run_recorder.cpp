#include "soarsim/sim/run_recorder.hpp"

namespace soarsim::sim {

RunRecorder::RunRecorder(std::size_t uavs) : last_tick_(uavs, -1) { log_.tracks.resize(uavs); }

void RunRecorder::track(std::size_t uav, std::int64_t tick, const TrackSample& sample) {
  if (last_tick_[uav] == tick) return;
  last_tick_[uav] = tick;
  log_.tracks[uav].push_back(sample);
}

void RunRecorder::thermal_tracks(const thermals::truth::ThermalField& field, double t_s) {
  for (const thermals::truth::Thermal& th : field.living()) {
    if (!th.alive_at(t_s)) continue;
    const Vec2 c = th.centre_at(t_s);
    log_.thermal_track.push_back({t_s, th.id, c.x(), c.y(), field.peak_at(th, t_s)});
  }
}

void RunRecorder::field_events(const std::vector<thermals::truth::FieldEvent>& events) {
  using Kind = thermals::truth::FieldEvent::Kind;
  for (const thermals::truth::FieldEvent& e : events) {
    const thermals::truth::Thermal& th = e.thermal;
    const Vec2 c = th.centre_at(e.t_s);
    switch (e.kind) {
      case Kind::born:
        add(ThermalBornEvent{e.t_s, th.id, c.x(), c.y(), th.peak_mps, th.radius_m, th.max_altitude_m,
                             th.drift_mps.x(), th.drift_mps.y(), th.lifetime_s});
        break;
      case Kind::died: add(ThermalDiedEvent{e.t_s, th.id, c.x(), c.y()}); break;
      case Kind::left: add(ThermalLeftEvent{e.t_s, th.id, c.x(), c.y(), e.reentered_as}); break;
      case Kind::birth_skipped: add(ThermalBirthSkippedEvent{e.t_s}); break;
    }
  }
}

void RunRecorder::plan(const planner::FlightPlan& p, const planner::FlightPlan& flown) {
  if (planner::same_targets(flown, p)) return;
  const auto plan_id = static_cast<std::int64_t>(log_.events.of<FlightPlanEvent>().size());
  add(FlightPlanEvent{p.created_s, p.uav, plan_id, p.kind, static_cast<std::int64_t>(p.waypoints.size())});
  for (std::size_t k = 0; k < p.waypoints.size(); ++k) {
    const planner::Waypoint& w = p.waypoints[k];
    add(FlightPlanWaypointEvent{plan_id, static_cast<std::int64_t>(k), w.kind, w.position_m.x(),
                                w.position_m.y(), w.position_m.z(), w.eta_s, w.point, w.thermal});
  }
}

void RunRecorder::commitment(double t_s, UavId uav, const planner::Commitment& c,
                             const planner::FlightPlan& flown) {
  plan(c.plan.plan, flown);
  for (const planner::AssignmentDecision& d : c.decisions) {
    if (d.kind == planner::AssignmentDecision::Kind::kept) continue;
    add(AssignmentEvent{t_s, uav, d.proposal.point, d.proposal.eta_s, d.kind, d.previous_holder,
                        d.previous_eta_s});
  }
  // Thermal Manager constraints: a climb that must wait for a safe entry.
  if (planner::same_targets(flown, c.plan.plan)) return;
  const std::vector<planner::Waypoint>& w = c.plan.plan.waypoints;
  for (std::size_t k = 0; k + 1 < w.size(); ++k) {
    if (w[k].kind != planner::WaypointKind::hold || w[k + 1].kind != planner::WaypointKind::thermal_entry) {
      continue;
    }
    add(ThermalWaitEvent{t_s, uav, w[k + 1].thermal, w[k].eta_s, w[k].hold_until_s, w[k + 1].position_m.z()});
  }
}

}  // namespace soarsim::sim
