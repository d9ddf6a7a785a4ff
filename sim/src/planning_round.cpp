#include "soarsim/sim/planning_round.hpp"

#include <algorithm>
#include <cmath>

#include "cycle_clock.hpp"
#include "soarsim/common/random.hpp"
#include "soarsim/planner/nearest_first.hpp"

namespace soarsim::sim {

PlanningRound::PlanningRound(const Scenario& scenario, const planner::GlidePerformance& glide,
                             std::vector<Uav>& uavs, const std::vector<GliderState>& gliders,
                             planner::SharedBelief& belief, RunRecorder& recorder, const CycleClock& clock)
    : scenario_(&scenario),
      glide_(glide),
      resolver_(scenario.deconfliction, scenario.separation.minima,
                scenario.separation.d_safety_m, glide, scenario.glider.max_turn_rate_radps(),
                scenario.autopilot.waypoint_radius_m,
                scenario.environment.area()),
      uavs_(&uavs),
      gliders_(&gliders),
      belief_(&belief),
      recorder_(&recorder),
      clock_(&clock) {}

// Conflicts are looked for whenever a planner is due, maneuvering or not: UAVs
// flying maneuvers can still meet.
void PlanningRound::run(std::int64_t tick, double t_s) {
  std::vector<std::size_t> due;
  bool scheduled = false;
  for (std::size_t i = 0; i < uavs().size(); ++i) {
    if (uavs()[i].failed || !uavs()[i].planner_schedule.due(tick)) continue;
    scheduled = true;
    if (uavs()[i].external) continue;  // its plans come from outside
    // A UAV flying a deconfliction maneuver keeps it (and its points and slots).
    if (!uavs()[i].autopilot.maneuvering(t_s)) due.push_back(i);
  }
  if (!scheduled) return;
  if (!uavs().front().planner) {
    if (!due.empty()) plan_nearest_first(t_s, due);
    return;
  }
  if (!due.empty()) plan_cooperatively(t_s, due);
  resolve_conflicts(tick, t_s);
}

void PlanningRound::plan_nearest_first(double t_s, const std::vector<std::size_t>& due) {
  std::vector<planner::UavReport> reports;
  std::vector<PointId> reserved;
  for (std::size_t i = 0; i < uavs().size(); ++i) {
    if (uavs()[i].failed) continue;
    if (std::find(due.begin(), due.end(), i) != due.end()) {
      reports.push_back(uavs()[i].report);
    } else if (const planner::Waypoint* w = uavs()[i].autopilot.active_waypoint();
               w != nullptr && w->point.valid()) {
      reserved.push_back(w->point);
    }
  }
  for (const planner::FlightPlan& p : planner::plan_nearest_first(t_s, reports, belief_->points().all(), reserved)) {
    Uav& u = uavs()[static_cast<std::size_t>(p.uav.value())];
    recorder_->plan(p, u.autopilot.plan());
    u.autopilot.set_plan(p, (*gliders_)[static_cast<std::size_t>(p.uav.value())]);
  }
}

planner::PlannerView PlanningRound::view_of(double t_s, std::size_t uav) const {
  planner::PlannerView v;
  v.now_s = t_s;
  v.self = uavs()[uav].report;
  if (const std::optional<ClimbState> climb = uavs()[uav].autopilot.climb_state()) {
    v.climbing_in = climb->thermal;
    v.climbing_exit_m = climb->exit_z_m;
    v.climbing_entry_s = climb->entry_s;
    v.climbing_entry_z_m = climb->entry_z_m;
  }
  v.points = belief_->points().all();
  v.thermals = belief_->thermal_manager().thermals();
  v.assigner = &belief_->assigner();
  v.access = &belief_->thermal_manager().access();
  v.d_safety_m = scenario_->separation.d_safety_m;
  v.slot_margin_m = scenario_->separation.slot_margin_m;
  v.horizontal_separation_m = scenario_->separation.minima.horizontal_m;
  v.hold_clearance_m = scenario_->separation.minima.horizontal_m + scenario_->separation.climb_stack_margin_m;
  v.climb_circles = climb_circles_;
  v.team_size = static_cast<int>(active_count(uavs()));
  v.wind_mps = belief_->wind().for_uav(v.self.id);
  v.area = scenario_->environment.area();
  return v;
}

void PlanningRound::report_climb_circles(double t_s) {
  climb_circles_.clear();
  for (const Uav& u : uavs()) {
    if (u.failed) continue;
    const std::optional<ClimbState> climb = u.autopilot.climb_state();
    const std::optional<planner::Circling> circle = u.autopilot.circling(t_s);
    if (!climb || !circle) continue;
    climb_circles_.push_back(planner::ClimbCircle{u.id, climb->thermal, t_s, circle->centre_m, circle->drift_mps,
                                                  circle->largest_radius_m(),
                                                  u.report.position_m.z()});
  }
}

void PlanningRound::plan_cooperatively(double t_s, const std::vector<std::size_t>& due) {
  report_climb_circles(t_s);
  // Propose: every due UAV plans from the same snapshot of belief.
  std::vector<planner::LocalPlan> proposals;
  std::vector<std::uint64_t> counts;
  for (const std::size_t i : due) {
    const std::uint64_t start = CycleClock::now();
    proposals.push_back(uavs()[i].planner->propose(view_of(t_s, i)));
    counts.push_back(CycleClock::now() - start);
  }
  // Commit in ascending id: the assigner and the Thermal Manager arbitrate.
  check_paths_.assign(uavs().size(), std::nullopt);
  for (std::size_t k = 0; k < due.size(); ++k) {
    Uav& u = uavs()[due[k]];
    const std::uint64_t start = CycleClock::now();
    const planner::Commitment c = u.planner->commit(view_of(t_s, due[k]), std::move(proposals[k]), belief_->assigner(),
                                                    belief_->thermal_manager().access());
    counts[k] += CycleClock::now() - start;
    stats_.planner_us.push_back(static_cast<double>(counts[k]) * clock_->seconds_per_count() * 1e6);
    recorder_->commitment(t_s, u.id, c, u.autopilot.plan());
    note_feasibility(t_s, due[k], c.plan.feasible);
    if (defer(t_s, due[k], c.plan.plan)) continue;
    u.autopilot.set_plan(c.plan.plan, (*gliders_)[due[k]]);
    check_paths_[due[k]].reset();  // a new plan, a new path
  }
}

const planner::PredictedPath& PlanningRound::check_path(std::size_t i) {
  if (!check_paths_[i]) {
    check_paths_[i] = predicted_path(uavs()[i], glide_, scenario_->deconfliction.plan_check_s, believed_lift());
    spread_by_doubt(*check_paths_[i], uavs()[i]);
  }
  return *check_paths_[i];
}

planner::BelievedLift PlanningRound::believed_lift() const {
  return [&believed = belief_->thermal_manager().thermals()](const Vec2& p, double t_s) {
    return planner::believed_vertical_wind(believed, p, t_s);
  };
}

// Lift or sink nobody believes in, where its variometer shows it now, puts the
// path's altitudes in doubt (conflict.hpp's vertical spread).
double PlanningRound::spread_by_doubt(planner::PredictedPath& path, const Uav& u) const {
  const planner::ConflictResolutionParams& cfg = scenario_->deconfliction;
  const double doubt_mps = vertical_doubt_mps(u, path, cfg.vertical_doubt_floor_mps);
  planner::spread_vertically(path, doubt_mps, cfg.vertical_doubt_s);
  return doubt_mps;
}

// A UAV that can reach nothing is logged once per episode.
void PlanningRound::note_feasibility(double t_s, std::size_t uav, bool feasible) {
  Uav& u = uavs()[uav];
  if (!feasible && !u.infeasible) {
    const GliderState& g = (*gliders_)[uav];
    recorder_->add(NoFeasiblePlanEvent{t_s, u.id, g.x_m, g.y_m, g.z_m});
  }
  u.infeasible = !feasible;
}

// Would this new plan lose separation within plan_check_s where the one flown
// would not? Then it waits (up to max_plan_deferral_s): no maneuver could
// resolve a conflict that close.
bool PlanningRound::defer(double t_s, std::size_t uav, const planner::FlightPlan& plan) {
  const planner::ConflictResolutionParams& cfg = scenario_->deconfliction;
  const double t = t_s;
  Uav& u = uavs()[uav];
  const bool expired = u.deferred_since_s >= 0.0 && t - u.deferred_since_s >= cfg.max_plan_deferral_s;
  if (!cfg.enabled || cfg.plan_check_s <= 0.0 || uavs().size() < 2 || u.autopilot.maneuvering(t) ||
      planner::same_targets(u.autopilot.plan(), plan) || expired) {
    u.deferred_since_s = -1.0;
    return false;
  }
  std::vector<planner::PredictedPath> others;
  for (std::size_t o = 0; o < uavs().size(); ++o) {
    if (o != uav && !uavs()[o].failed) others.push_back(check_path(o));
  }
  planner::PredictedPath next =
      planner::predict_path(u.report, plan, glide_, u.autopilot.params(), cfg.plan_check_s, 1.0, 1,
                            std::nullopt, u.autopilot.wind_estimate(), believed_lift());
  spread_by_doubt(next, u);
  if (!resolver_.turns_into_traffic(next, check_path(uav), others)) {
    u.deferred_since_s = -1.0;
    return false;
  }
  if (u.deferred_since_s < 0.0) u.deferred_since_s = t;
  recorder_->add(PlanDeferredEvent{t, u.id});
  return true;
}

// Conflicts ahead: groups of UAVs in conflict get maneuvers (paper §V).
void PlanningRound::resolve_conflicts(std::int64_t tick, double t_s) {
  if (!scenario_->deconfliction.enabled || active_count(uavs()) < 2) return;  // nobody to meet
  const double t = t_s;
  std::vector<planner::TrafficUav> traffic;
  const planner::BelievedLift lift = believed_lift();
  for (const Uav& u : uavs()) {
    if (u.failed) continue;
    const planner::TimedState now{t, u.report.position_m, u.report.heading_rad, ThermalId::none()};
    planner::PredictedPath path = predicted_path(u, glide_, scenario_->deconfliction.horizon_s, lift);
    const double doubt_mps = spread_by_doubt(path, u);
    traffic.push_back({u.id, now, std::move(path), u.activity(t), u.autopilot.wind_estimate(), doubt_mps});
  }
  const std::uint64_t round_seed = scenario_->simulation.seed ^ mix64(static_cast<std::uint64_t>(tick));
  for (const planner::ConflictGroup& group : resolver_.groups(t, traffic)) {
    const std::uint64_t start = CycleClock::now();
    const planner::GroupResolution r = resolver_.resolve(t, group, traffic, belief_->thermal_manager().thermals(), round_seed);
    apply(t_s, r, static_cast<double>(CycleClock::now() - start) * clock_->seconds_per_count() * 1e6);
  }
}

// The maneuvers of a resolution go to the autopilots, which fly them first.
void PlanningRound::apply(double t_s, const planner::GroupResolution& r, double wall_us) {
  if (r.replanned.empty()) return;  // nobody could be replanned
  const double t = t_s;
  stats_.rrt_calls += r.planner_calls;
  stats_.conflicts_detected += r.group.conflicts;
  if (r.result.status != planner::DeconflictionStatus::solved) ++stats_.rrt_failures;
  if (r.result.status == planner::DeconflictionStatus::fallback_hold) ++stats_.rrt_fallbacks;
  for (std::size_t k = 0; k < r.replanned.size(); ++k) {
    if (!r.flies(k)) continue;
    Uav& u = uavs()[static_cast<std::size_t>(r.replanned[k].value())];
    u.autopilot.set_maneuver(t, r.result.maneuvers[k]);
    u.maneuver_path = r.result.trajectories[k];
    u.maneuver_thermals = belief_->thermal_manager().thermals();
    double duration_s = 0.0;
    for (const planner::ManeuverSegment& segment : r.result.maneuvers[k]) duration_s += segment.duration_s;
    recorder_->add(ManeuverEvent{t, u.id, duration_s, static_cast<std::int64_t>(r.result.maneuvers[k].size())});
  }
  const double min_separation = std::isfinite(r.result.min_separation_m) ? r.result.min_separation_m : -1.0;
  recorder_->add(RrtResolutionEvent{t, r.replanned.front(), static_cast<std::int64_t>(r.replanned.size()),
                                   r.group.conflicts, r.result.status, r.result.method,
                                   r.result.iterations, wall_us, min_separation});
}

}  // namespace soarsim::sim
