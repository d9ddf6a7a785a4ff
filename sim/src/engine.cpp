#include "soarsim/sim/engine.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "cycle_clock.hpp"
#include "soarsim/common/random.hpp"
#include "soarsim/common/statistics.hpp"
#include "soarsim/planner/mission_planner.hpp"
#include "soarsim/planner/nearest_first.hpp"
#include "soarsim/sim/field_air.hpp"

namespace soarsim::sim {
namespace {

using Clock = std::chrono::steady_clock;

/// A smoothed climb rate follows the step's over this time constant.
constexpr double kClimbRateWindow_s = 5.0;

planner::GlidePerformance glide_performance(const Scenario& s) {
  planner::GlidePerformance g;
  g.airspeed_mps = s.glider.airspeed_mps;
  g.sink_rate_mps = s.glider.sink_rate_mps();
  g.climb_rate_mps = s.glider.climb_rate_mps;
  g.min_altitude_m = s.glider.min_altitude_m;
  g.physical_climb = s.glider.climb_model == ClimbModel::physical;
  g.orbit_radius_m = s.autopilot.orbit_radius_m;
  return g;
}

planner::ClimbStackRule stack_rule(const Scenario& s) {
  const SeparationParams& sep = s.separation;
  return planner::ClimbStackRule{sep.horizontal_m + sep.climb_stack_margin_m,
                                 std::max(sep.vertical_m, sep.d_safety_m) + sep.climb_stack_margin_m,
                                 s.glider.climb_rate_mps, sep.climb_stack_rate_margin_mps};
}

/// Planners every planner.period_s, spread over the period per UAV when staggered.
Schedule planner_schedule(const Scenario& s, std::size_t uav) {
  Schedule schedule = Schedule::from_seconds(s.planner.period_s, s.planner.offset_s, s.simulation.dt_s);
  if (s.planner.stagger) {
    schedule.offset_ticks += static_cast<std::int64_t>(uav) * schedule.period_ticks /
                             static_cast<std::int64_t>(s.uav_starts.size());
  }
  return schedule;
}

// TODO(merge): DeconflictionResult::method becomes the enum itself.
planner::DeconflictionMethod resolution_method(const planner::DeconflictionResult& r) {
  using M = planner::DeconflictionMethod;
  if (r.method == "sequential") return M::sequential;
  if (r.method == "sequential-reversed") return M::sequential_reversed;
  if (r.method == "joint") return M::joint;
  if (r.method == "hold") return M::hold;
  if (r.method == "escape") return M::escape;
  return M::none;
}

const Scenario& checked(const Scenario& s) {
  if (s.uav_starts.empty() || s.poi_positions.empty()) {
    throw std::invalid_argument("Engine: the scenario is not resolved (no UAVs or no PoIs)");
  }
  return s;
}

}  // namespace

Engine::Engine(Scenario scenario)
    : scenario_(std::move(scenario)),
      clock_(std::make_unique<CycleClock>()),
      field_(checked(scenario_).thermals.field, scenario_.initial_thermals, scenario_.field_seed()),
      air_(std::make_unique<FieldAir>(field_)),
      integrator_(scenario_.glider, scenario_.uav_starts.size(), scenario_.simulation.dt_s),
      gliders_(scenario_.uav_starts),
      commands_(gliders_.size()),
      thermal_manager_(scenario_.detection.manager),
      assigner_(scenario_.separation.t_visit_s),
      next_tp_expiry_s_(std::numeric_limits<double>::infinity()),
      glide_(glide_performance(scenario_)),
      resolver_(scenario_.deconfliction,
                {scenario_.separation.horizontal_m, scenario_.separation.vertical_m},
                scenario_.separation.d_safety_m, glide_, scenario_.glider.max_turn_rate_radps(),
                scenario_.autopilot.waypoint_radius_m),
      stack_rule_(stack_rule(scenario_)),
      account_(gliders_, kClimbRateWindow_s),
      separation_(gliders_.size(), {scenario_.separation.horizontal_m, scenario_.separation.vertical_m},
                  scenario_.separation.d_safety_m),
      scorer_(field_),
      log_schedule_(Schedule::from_seconds(scenario_.output.log_period_s, 0.0, scenario_.simulation.dt_s)),
      recorder_(gliders_.size()) {
  const Autopilot autopilot(scenario_.autopilot, scenario_.glider);
  const thermals::ThermalDetector detector(scenario_.detection.detector);
  for (std::size_t i = 0; i < gliders_.size(); ++i) {
    Uav& u = uavs_.emplace_back(UavId{static_cast<std::int64_t>(i)}, autopilot, detector,
                                planner_schedule(scenario_, i));
    if (scenario_.planner.kind == PlannerKind::brhs) {
      u.planner.emplace(planner::LocalPathPlanner(scenario_.planner.local, glide_));
    }
  }
  for (const Vec2& p : scenario_.poi_positions) points_.add_poi(p);
  for (std::size_t i = 0; i < uavs_.size(); ++i) record_track_sample(i);
  recorder_.thermal_tracks(field_, time_s());
}

Engine::~Engine() = default;

void Engine::step() {
  if (finished_) throw std::logic_error("Engine::step: the run has finished");
  // Each stage is timed into the profile; the clock never feeds the model.
  std::uint64_t mark = CycleClock::now();
  const auto timed = [&](Stage stage, void (Engine::*run_stage)()) {
    (this->*run_stage)();
    const std::uint64_t now = CycleClock::now();
    stage_counts_[static_cast<std::size_t>(stage)] += now - mark;
    mark = now;
  };
  timed(Stage::sense, &Engine::sense);
  timed(Stage::detect, &Engine::detect);
  timed(Stage::learn, &Engine::learn);
  timed(Stage::plan, &Engine::plan);
  timed(Stage::control, &Engine::control);
  timed(Stage::integrate, &Engine::integrate);
  timed(Stage::account, &Engine::account);
  timed(Stage::log, &Engine::log_tracks);
  ++ticks_;
}

StageProfile Engine::profile() const {
  StageProfile p;
  p.ticks = ticks_;
  const double seconds_per_count = clock_->seconds_per_count();
  for (std::size_t i = 0; i < kStageCount; ++i) {
    p.seconds[i] = static_cast<double>(stage_counts_[i]) * seconds_per_count;
  }
  return p;
}

RunResult Engine::run() {
  const Clock::time_point start = Clock::now();
  while (!finished_) step();
  const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  RunResult result;
  result.summary = summarize(wall_s);
  result.log = recorder_.take();
  result.points.assign(points_.all().begin(), points_.all().end());
  result.thermals = field_.ever_lived();
  result.profile = profile();
  return result;
}

// 1. sense: the autopilots' reports, from the truth at t_k.
void Engine::sense() {
  const double t = time_s();
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    const GliderState& g = gliders_[i];
    uavs_[i].report = planner::UavReport{uavs_[i].id, t, Vec3(g.x_m, g.y_m, g.z_m), g.heading_rad,
                                         !uavs_[i].failed};
  }
}

// 2. detect: every UAV's Algorithm 1 on its own altitude, except while it circles
// in a thermal (a climb there is exploitation, not a pass).
void Engine::detect() {
  const double sink = scenario_.glider.sink_rate_mps();
  for (Uav& u : uavs_) {
    if (u.failed) continue;
    if (u.autopilot.mode() == FlightMode::climb) {
      u.detector.reset();
      continue;
    }
    const planner::UavReport& r = u.report;
    if (std::optional<thermals::Pass> pass =
            u.detector.step(thermals::AltitudeSample{r.t_s, r.position_m, r.heading_rad})) {
      detections_.push_back({r.id, std::move(*pass), sink});
    }
  }
}

// 3. learn: the tick's detections become shared belief, in ascending UAV id; first
// detections get thermal points, identified and forgotten thermals lose theirs.
void Engine::learn() {
  const double t = time_s();
  if (!detections_.empty()) {
    for (const planner::ThermalUpdate& u : thermal_manager_.learn(detections_)) share(u);
    detections_.clear();
  }
  for (const ThermalId gone : thermal_manager_.expire(t)) {
    recorder_.add(ThermalForgottenEvent{t, gone});
    forget_points(points_.drop_thermal_points(gone));
    points_changed_ = true;
  }
  if (t >= next_tp_expiry_s_) expire_thermal_points(t);
  if (points_changed_) {
    open_points_.clear();
    for (std::size_t i = 0; i < points_.size(); ++i) {
      if (points_[i].open()) open_points_.push_back(i);
    }
    points_changed_ = false;
  }
}

// A belief update: scored against the truth and logged; a first detection gets
// thermal points (shared through the assigner, or the detecting UAV's with the
// nearest-first baseline); an identification drops them.
void Engine::share(const planner::ThermalUpdate& u) {
  const BeliefScorer::Scored scored = scorer_.score(u);
  recorder_.add(scored.detected);
  if (scored.identified) recorder_.add(*scored.identified);
  if (u.kind == planner::ThermalUpdate::Kind::first_detection) {
    const double t = time_s();
    const Vec2 here = uavs_[static_cast<std::size_t>(u.uav.value())].report.position_m.head<2>();
    const planner::MissionPlannerParams& mission = scenario_.detection.mission;
    points_.add_thermal_points(u.thermal.id,
                               planner::thermal_points(u.pass.centre_m, u.pass.heading_rad,
                                                       mission.tp_distance_m, here),
                               uavs_.front().planner ? UavId::none() : u.uav, t);
    next_tp_expiry_s_ = std::min(next_tp_expiry_s_, t + mission.tp_max_age_s);
  } else {
    forget_points(points_.drop_thermal_points(u.thermal.id));
  }
  points_changed_ = true;
}

void Engine::forget_points(const std::vector<PointId>& ids) {
  for (const PointId id : ids) assigner_.remove(id);
}

// Thermal points not flown within tp_max_age_s of the detection are dropped; the
// belief stays, unidentified, for a later pass to identify.
void Engine::expire_thermal_points(double t_s) {
  const double max_age_s = scenario_.detection.mission.tp_max_age_s;
  const planner::MissionPoints::Expired expired = points_.expire_thermal_points(t_s, max_age_s);
  for (const ThermalId id : expired.thermals) recorder_.add(ThermalPointsExpiredEvent{t_s, id});
  forget_points(expired.points);
  points_changed_ = points_changed_ || !expired.points.empty();
  next_tp_expiry_s_ = points_.next_thermal_point_expiry_s(max_age_s);
}

// 4. plan: the due planners plan from the same snapshot; plans commit in ascending id.
// Conflicts are looked for whenever a planner is due, maneuvering or not: UAVs
// flying maneuvers can still meet.
void Engine::plan() {
  std::vector<std::size_t> due;
  bool scheduled = false;
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    if (uavs_[i].failed || !uavs_[i].planner_schedule.due(tick_)) continue;
    scheduled = true;
    // A UAV flying a deconfliction maneuver keeps it (and its points and slots).
    if (!uavs_[i].autopilot.maneuvering(time_s())) due.push_back(i);
  }
  if (!scheduled) return;
  if (!uavs_.front().planner) {
    if (!due.empty()) plan_nearest_first(due);
    return;
  }
  if (!due.empty()) plan_cooperatively(due);
  resolve_conflicts();
}

void Engine::plan_nearest_first(const std::vector<std::size_t>& due) {
  std::vector<planner::UavReport> reports;
  std::vector<PointId> reserved;
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    if (uavs_[i].failed) continue;
    if (std::find(due.begin(), due.end(), i) != due.end()) {
      reports.push_back(uavs_[i].report);
    } else if (const planner::Waypoint* w = uavs_[i].autopilot.active_waypoint();
               w != nullptr && w->point.valid()) {
      reserved.push_back(w->point);
    }
  }
  for (const planner::FlightPlan& p : planner::plan_nearest_first(time_s(), reports, points_.all(), reserved)) {
    Uav& u = uavs_[static_cast<std::size_t>(p.uav.value())];
    recorder_.plan(p, u.autopilot.plan());
    u.autopilot.set_plan(p, gliders_[static_cast<std::size_t>(p.uav.value())]);
  }
}

planner::PlannerView Engine::view_of(std::size_t uav) const {
  planner::PlannerView v;
  v.now_s = time_s();
  v.self = uavs_[uav].report;
  if (const std::optional<ClimbState> climb = uavs_[uav].autopilot.climb_state()) {
    v.climbing_in = climb->thermal;
    v.climbing_exit_m = climb->exit_z_m;
    v.climbing_entry_s = climb->entry_s;
    v.climbing_entry_z_m = climb->entry_z_m;
  }
  v.points = points_.all();
  v.thermals = thermal_manager_.thermals();
  v.assigner = &assigner_;
  v.access = &thermal_manager_.access();
  v.d_safety_m = scenario_.separation.d_safety_m;
  v.team_size = static_cast<int>(active_uavs());
  return v;
}

void Engine::plan_cooperatively(const std::vector<std::size_t>& due) {
  // Propose: every due UAV plans from the same snapshot of belief.
  std::vector<planner::LocalPlan> proposals;
  std::vector<std::uint64_t> counts;
  for (const std::size_t i : due) {
    const std::uint64_t start = CycleClock::now();
    proposals.push_back(uavs_[i].planner->propose(view_of(i)));
    counts.push_back(CycleClock::now() - start);
  }
  // Commit in ascending id: the assigner and the Thermal Manager arbitrate.
  for (std::size_t k = 0; k < due.size(); ++k) {
    Uav& u = uavs_[due[k]];
    const std::uint64_t start = CycleClock::now();
    const planner::Commitment c = u.planner->commit(view_of(due[k]), std::move(proposals[k]), assigner_,
                                                    thermal_manager_.access());
    counts[k] += CycleClock::now() - start;
    planner_us_.push_back(static_cast<double>(counts[k]) * clock_->seconds_per_count() * 1e6);
    recorder_.commitment(time_s(), u.id, c, u.autopilot.plan());
    note_feasibility(due[k], c.plan.feasible);
    if (defer(due[k], c.plan.plan)) continue;
    u.autopilot.set_plan(c.plan.plan, gliders_[due[k]]);
  }
}

// A UAV that can reach nothing is logged once per episode.
void Engine::note_feasibility(std::size_t uav, bool feasible) {
  Uav& u = uavs_[uav];
  if (!feasible && !u.infeasible) {
    const GliderState& g = gliders_[uav];
    recorder_.add(NoFeasiblePlanEvent{time_s(), u.id, g.x_m, g.y_m, g.z_m});
  }
  u.infeasible = !feasible;
}

// Would this new plan lose separation within plan_check_s where the one flown
// would not? Then it waits (up to max_plan_deferral_s): no maneuver could
// resolve a conflict that close.
bool Engine::defer(std::size_t uav, const planner::FlightPlan& plan) {
  const planner::ConflictResolutionParams& cfg = scenario_.deconfliction;
  const double t = time_s();
  Uav& u = uavs_[uav];
  const bool expired = u.deferred_since_s >= 0.0 && t - u.deferred_since_s >= cfg.max_plan_deferral_s;
  if (!cfg.enabled || cfg.plan_check_s <= 0.0 || uavs_.size() < 2 || u.autopilot.maneuvering(t) ||
      planner::same_targets(u.autopilot.plan(), plan) || expired) {
    u.deferred_since_s = -1.0;
    return false;
  }
  std::vector<planner::PredictedPath> others;
  for (const Uav& o : uavs_) {
    if (o.id != u.id && !o.failed) others.push_back(predicted_path(o, glide_, cfg.plan_check_s));
  }
  const planner::PredictedPath next = planner::predict_path(u.report, plan, glide_, u.autopilot.params(),
                                                                  cfg.plan_check_s, 1.0);
  if (!resolver_.turns_into_traffic(next, predicted_path(u, glide_, cfg.plan_check_s), std::move(others))) {
    u.deferred_since_s = -1.0;
    return false;
  }
  if (u.deferred_since_s < 0.0) u.deferred_since_s = t;
  recorder_.add(PlanDeferredEvent{t, u.id});
  return true;
}

// Conflicts ahead: groups of UAVs in conflict get maneuvers (paper §V).
void Engine::resolve_conflicts() {
  if (!scenario_.deconfliction.enabled || active_uavs() < 2) return;  // nobody to meet
  const double t = time_s();
  std::vector<planner::TrafficUav> traffic;
  for (const Uav& u : uavs_) {
    if (u.failed) continue;
    const planner::TimedState now{t, u.report.position_m, u.report.heading_rad, ThermalId::none()};
    traffic.push_back({u.id, now, predicted_path(u, glide_, scenario_.deconfliction.horizon_s), u.activity(t)});
  }
  const std::uint64_t round_seed = scenario_.simulation.seed ^ mix64(static_cast<std::uint64_t>(tick_));
  for (const planner::ConflictGroup& group : resolver_.groups(t, traffic)) {
    const std::uint64_t start = CycleClock::now();
    const planner::GroupResolution r = resolver_.resolve(t, group, traffic, thermal_manager_.thermals(), round_seed);
    apply(r, static_cast<double>(CycleClock::now() - start) * clock_->seconds_per_count() * 1e6);
  }
}

// The maneuvers of a resolution go to the autopilots, which fly them first.
void Engine::apply(const planner::GroupResolution& r, double wall_us) {
  if (r.replanned.empty()) return;  // nobody could be replanned
  const double t = time_s();
  rrt_calls_ += r.planner_calls;
  conflicts_detected_ += r.group.conflicts;
  if (r.result.status != planner::DeconflictionStatus::solved) ++rrt_failures_;
  for (std::size_t k = 0; k < r.replanned.size(); ++k) {
    if (!r.flies(k)) continue;
    Uav& u = uavs_[static_cast<std::size_t>(r.replanned[k].value())];
    u.autopilot.set_maneuver(t, r.result.maneuvers[k]);
    u.maneuver_path = r.result.trajectories[k];
  }
  const double min_separation = std::isfinite(r.result.min_separation_m) ? r.result.min_separation_m : -1.0;
  recorder_.add(RrtResolutionEvent{t, r.replanned.front(), static_cast<std::int64_t>(r.replanned.size()),
                                   r.group.conflicts, r.result.status, resolution_method(r.result),
                                   r.result.iterations, wall_us, min_separation});
}

// 5. control: each autopilot's command for this step, then the Thermal
// Manager's vertical rule in flight (planner::held_climbs).
void Engine::control() {
  const double t = time_s();
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    AutopilotOutput out = uavs_[i].autopilot.update(t, gliders_[i]);
    commands_[i] = out.command;
    on_autopilot_events(i, out);
  }
  hold_stacked_climbers();
}

void Engine::hold_stacked_climbers() {
  std::vector<planner::StackedUav> stack;
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    const std::optional<ClimbState> climb = uavs_[i].autopilot.climb_state();
    const GliderState& g = gliders_[i];
    stack.push_back({uavs_[i].id, !uavs_[i].failed, commands_[i].vertical == VerticalMode::thermal_climb,
                     climb ? climb->thermal : ThermalId::none(), Vec3(g.x_m, g.y_m, g.z_m),
                     account_.tally(i).smoothed_climb_rate_mps});
  }
  const std::vector<std::optional<planner::HeldClimb>> held = planner::held_climbs(stack, stack_rule_);
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    Uav& u = uavs_[i];
    if (held[i]) {
      commands_[i].vertical = VerticalMode::held_climb;
      if (!u.climb_held) recorder_.add(ClimbHeldEvent{time_s(), u.id, held[i]->above, gliders_[i].z_m, held[i]->gap_m});
    }
    u.climb_held = held[i].has_value();
    u.autopilot.hold_climb(u.climb_held);
  }
}

// Climbs started and ended: logged, and what the climb taught (a stall, where
// the circle centred) goes to the Thermal Manager.
void Engine::on_autopilot_events(std::size_t uav, const AutopilotOutput& out) {
  Uav& u = uavs_[uav];
  const GliderState& g = gliders_[uav];
  const double t = time_s();
  for (const AutopilotEvent& e : out.events) {
    const ThermalId thermal = e.waypoint.thermal;
    if (e.kind == AutopilotEventKind::climb_started) {
      ++thermal_climbs_;
      u.climb_entry_z_m = g.z_m;
      recorder_.add(ThermalEnteredEvent{t, u.id, thermal, g.z_m});
    } else if (e.kind == AutopilotEventKind::climb_stalled ||
               (e.kind == AutopilotEventKind::waypoint_reached &&
                e.waypoint.kind == planner::WaypointKind::thermal_exit)) {
      const bool stalled = e.kind == AutopilotEventKind::climb_stalled;
      recorder_.add(ThermalExitedEvent{t, u.id, thermal, g.z_m, g.z_m - u.climb_entry_z_m, stalled});
      if (stalled) thermal_manager_.climb_stalled(thermal, g.z_m, e.lost);
      if (e.centred_m) thermal_manager_.centred(thermal, t, *e.centred_m, scenario_.detection.centring_sigma_m);
    }
    recorder_.add(WaypointReachedEvent{t, u.id, e.kind, e.waypoint.kind, e.waypoint.point, thermal,
                                       g.x_m, g.y_m, g.z_m});
  }
}

// 6. integrate: the true field comes to t_k, then every glider takes one step in it.
void Engine::integrate() {
  recorder_.field_events(field_.advance_to(time_s()));
  previous_ = gliders_;
  integrator_.step(time_s(), gliders_, commands_, *air_);
  ++tick_;
}

// 7. account: distance, visits, failures and the end of the mission, at t_{k+1}.
void Engine::account() {
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    if (uavs_[i].failed) continue;
    account_.step(i, scenario_.simulation.dt_s, previous_[i], gliders_[i], commands_[i].vertical);
    if (gliders_[i].z_m < scenario_.glider.min_altitude_m) fail_uav(i);
  }
  for (const SeparationLossEvent& e : separation_.check(time_s(), gliders_, uavs_)) recorder_.add(e);
  visit_points();
  check_end();
}

// Visits: UAVs in ascending id, so the lowest id within reach is the visitor.
void Engine::visit_points() {
  const double t = time_s();
  const double radius_sq = scenario_.pois.visit_radius_m * scenario_.pois.visit_radius_m;
  for (std::size_t i = 0; i < uavs_.size() && !open_points_.empty(); ++i) {
    if (uavs_[i].failed) continue;
    const GliderState& g = gliders_[i];
    for (std::size_t k = 0; k < open_points_.size();) {
      const planner::MissionPoint& p = points_[open_points_[k]];
      const double dx = g.x_m - p.position_m.x();
      const double dy = g.y_m - p.position_m.y();
      if (dx * dx + dy * dy > radius_sq) {
        ++k;
        continue;
      }
      if (p.kind == planner::PointKind::poi) {
        account_.poi_visited(i, t);
        recorder_.add(PoiVisitedEvent{t, uavs_[i].id, p.id, g.x_m, g.y_m, g.z_m});
      } else {
        recorder_.add(ThermalPointVisitedEvent{t, uavs_[i].id, p.id, p.thermal, p.sequence, g.x_m, g.y_m, g.z_m});
      }
      assigner_.remove(p.id);
      points_.visit(open_points_[k], t, uavs_[i].id);
      open_points_.erase(open_points_.begin() + static_cast<std::ptrdiff_t>(k));
    }
  }
}

void Engine::check_end() {
  if (points_.unvisited_pois() == 0) {
    end_reason_ = EndReason::all_pois_visited;
  } else if (active_uavs() == 0) {
    end_reason_ = EndReason::all_uavs_failed;
  } else if (time_s() >= scenario_.simulation.duration_limit_s - 1e-9) {
    end_reason_ = EndReason::duration_limit;
  }
  finished_ = end_reason_ != EndReason::running;
}

void Engine::fail_uav(std::size_t uav) {
  Uav& u = uavs_[uav];
  u.failed = true;
  u.autopilot.fail();
  // Out of the mission: its points and climb slots are free for the others.
  assigner_.release(u.id);
  thermal_manager_.access().clear(u.id);
  commands_[uav] = GliderCommand{0.0, VerticalMode::frozen};
  const GliderState& g = gliders_[uav];
  recorder_.add(UavFailedEvent{time_s(), u.id, g.x_m, g.y_m, g.z_m});
  record_track_sample(uav);
}

// 8. log: UAV tracks and true thermal centres at the log period, and at the end.
void Engine::log_tracks() {
  if (!log_schedule_.due(tick_) && !finished_) return;
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    if (!uavs_[i].failed) record_track_sample(i);
  }
  recorder_.thermal_tracks(field_, time_s());
}

void Engine::record_track_sample(std::size_t uav) {
  const GliderState& g = gliders_[uav];
  recorder_.track(uav, tick_,
                  TrackSample{time_s(), g.x_m, g.y_m, g.z_m, g.heading_rad,
                              clamp_bank(scenario_.glider, commands_[uav].bank_rad),
                              account_.tally(uav).climb_rate_mps, uavs_[uav].autopilot.mode()});
}

std::size_t Engine::active_uavs() const {
  return static_cast<std::size_t>(std::count_if(uavs_.begin(), uavs_.end(), [](const Uav& u) { return !u.failed; }));
}

RunSummary Engine::summarize(double wall_s) const {
  RunSummary s;
  s.pois_total = static_cast<std::int64_t>(scenario_.poi_positions.size());
  s.pois_visited = s.pois_total - static_cast<std::int64_t>(points_.unvisited_pois());
  s.uavs = static_cast<std::int64_t>(uavs_.size());
  s.uavs_failed = s.uavs - static_cast<std::int64_t>(active_uavs());
  s.mission_complete = points_.unvisited_pois() == 0 && s.uavs_failed == 0;
  s.elapsed_s = points_.unvisited_pois() == 0 ? account_.last_visit_s() : time_s();
  s.detections = scorer_.detections();
  s.thermals_detected = scorer_.thermals_detected();
  s.thermals_identified = scorer_.thermals_identified();
  s.false_detections = scorer_.false_detections();
  s.thermal_climbs = thermal_climbs_;
  s.conflicts_detected = conflicts_detected_;
  s.rrt_calls = rrt_calls_;
  s.rrt_failures = rrt_failures_;
  s.separation_losses = separation_.losses();
  s.planner_calls = static_cast<std::int64_t>(planner_us_.size());
  if (!planner_us_.empty()) {
    s.planner_median_us = quantile(planner_us_, 0.5);
    s.planner_p99_us = quantile(planner_us_, 0.99);
  }
  const auto& assignments = recorder_.log().events.of<AssignmentEvent>();
  s.reassignments = std::count_if(assignments.begin(), assignments.end(), [](const AssignmentEvent& a) {
    return a.decision == planner::AssignmentDecision::Kind::reassigned;
  });
  s.thermal_beliefs = thermal_manager_.created();
  s.min_altitude_m = account_.min_altitude_m();
  s.wall_s = wall_s;
  s.seed = scenario_.simulation.seed;
  s.sim_time_s = time_s();
  s.steps = tick_;
  s.end_reason = end_reason_;
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    const UavTally& a = account_.tally(i);
    s.per_uav.push_back(UavSummary{uavs_[i].id.value(), a.distance_m, a.time_climbing_s, a.altitude_gained_m,
                                   a.pois_visited, uavs_[i].failed, gliders_[i].z_m});
  }
  return s;
}

}  // namespace soarsim::sim
