#include "soarsim/sim/engine.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "cycle_clock.hpp"
#include "soarsim/planner/conflict.hpp"
#include "soarsim/planner/deconfliction.hpp"
#include "soarsim/planner/mission_planner.hpp"
#include "soarsim/planner/nearest_first.hpp"
#include "soarsim/sim/field_air.hpp"

namespace soarsim::sim {
namespace {

using Clock = std::chrono::steady_clock;
using Type = EventTable::Type;

double seconds_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

std::vector<EventTable> make_event_tables() {
  std::vector<EventTable> t;
  t.emplace_back("poi_visited", std::vector<EventTable::Column>{
                                    {"t_s", Type::f64}, {"uav", Type::i64}, {"point", Type::i64},
                                    {"x_m", Type::f64}, {"y_m", Type::f64}, {"z_m", Type::f64}});
  t.emplace_back("uav_failed", std::vector<EventTable::Column>{{"t_s", Type::f64},
                                                               {"uav", Type::i64},
                                                               {"x_m", Type::f64},
                                                               {"y_m", Type::f64},
                                                               {"z_m", Type::f64}});
  t.emplace_back("waypoint_reached",
                 std::vector<EventTable::Column>{{"t_s", Type::f64},
                                                 {"uav", Type::i64},
                                                 {"event", Type::i64},
                                                 {"kind", Type::i64},
                                                 {"point", Type::i64},
                                                 {"thermal", Type::i64},
                                                 {"x_m", Type::f64},
                                                 {"y_m", Type::f64},
                                                 {"z_m", Type::f64}});
  t.emplace_back("thermal_point_visited",
                 std::vector<EventTable::Column>{{"t_s", Type::f64},
                                                 {"uav", Type::i64},
                                                 {"point", Type::i64},
                                                 {"thermal", Type::i64},
                                                 {"sequence", Type::i64},
                                                 {"x_m", Type::f64},
                                                 {"y_m", Type::f64},
                                                 {"z_m", Type::f64}});
  t.emplace_back("thermal_detected",
                 std::vector<EventTable::Column>{{"t_s", Type::f64},
                                                 {"uav", Type::i64},
                                                 {"thermal", Type::i64},
                                                 {"kind", Type::i64},
                                                 {"x_m", Type::f64},
                                                 {"y_m", Type::f64},
                                                 {"w_mps", Type::f64},
                                                 {"radius_m", Type::f64},
                                                 {"pass_heading_rad", Type::f64},
                                                 {"truth_id", Type::i64},
                                                 {"centre_error_m", Type::f64},
                                                 {"strength_error_mps", Type::f64},
                                                 {"radius_error_m", Type::f64}});
  t.emplace_back("thermal_identified",
                 std::vector<EventTable::Column>{{"t_s", Type::f64},
                                                 {"uav", Type::i64},
                                                 {"thermal", Type::i64},
                                                 {"passes", Type::i64},
                                                 {"x_m", Type::f64},
                                                 {"y_m", Type::f64},
                                                 {"w_mps", Type::f64},
                                                 {"radius_m", Type::f64},
                                                 {"drift_x_mps", Type::f64},
                                                 {"drift_y_mps", Type::f64},
                                                 {"truth_id", Type::i64},
                                                 {"centre_error_m", Type::f64},
                                                 {"strength_error_mps", Type::f64},
                                                 {"radius_error_m", Type::f64},
                                                 {"drift_error_mps", Type::f64}});
  t.emplace_back("assignment", std::vector<EventTable::Column>{{"t_s", Type::f64},
                                                               {"uav", Type::i64},
                                                               {"point", Type::i64},
                                                               {"eta_s", Type::f64},
                                                               {"decision", Type::i64},
                                                               {"previous_uav", Type::i64},
                                                               {"previous_eta_s", Type::f64}});
  t.emplace_back("thermal_wait", std::vector<EventTable::Column>{{"t_s", Type::f64},
                                                                 {"uav", Type::i64},
                                                                 {"thermal", Type::i64},
                                                                 {"arrival_s", Type::f64},
                                                                 {"entry_s", Type::f64},
                                                                 {"entry_z_m", Type::f64}});
  t.emplace_back("climb_held", std::vector<EventTable::Column>{{"t_s", Type::f64},
                                                               {"uav", Type::i64},
                                                               {"above_uav", Type::i64},
                                                               {"z_m", Type::f64},
                                                               {"gap_m", Type::f64}});
  t.emplace_back("thermal_entered", std::vector<EventTable::Column>{{"t_s", Type::f64},
                                                                    {"uav", Type::i64},
                                                                    {"thermal", Type::i64},
                                                                    {"z_m", Type::f64}});
  t.emplace_back("thermal_exited", std::vector<EventTable::Column>{{"t_s", Type::f64},
                                                                   {"uav", Type::i64},
                                                                   {"thermal", Type::i64},
                                                                   {"z_m", Type::f64},
                                                                   {"gained_m", Type::f64},
                                                                   {"stalled", Type::i64}});
  t.emplace_back("no_feasible_plan", std::vector<EventTable::Column>{{"t_s", Type::f64},
                                                                     {"uav", Type::i64},
                                                                     {"x_m", Type::f64},
                                                                     {"y_m", Type::f64},
                                                                     {"z_m", Type::f64}});
  t.emplace_back("rrt_resolution", std::vector<EventTable::Column>{{"t_s", Type::f64},
                                                                   {"uav", Type::i64},
                                                                   {"uavs", Type::i64},
                                                                   {"conflicts", Type::i64},
                                                                   {"status", Type::i64},
                                                                   {"method", Type::i64},
                                                                   {"iterations", Type::i64},
                                                                   {"wall_us", Type::f64},
                                                                   {"min_separation_m", Type::f64}});
  t.emplace_back("separation_loss", std::vector<EventTable::Column>{{"t_s", Type::f64},
                                                                    {"uav_a", Type::i64},
                                                                    {"uav_b", Type::i64},
                                                                    {"horizontal_m", Type::f64},
                                                                    {"vertical_m", Type::f64}});
  t.emplace_back("thermal_forgotten", std::vector<EventTable::Column>{{"t_s", Type::f64},
                                                                      {"thermal", Type::i64}});
  t.emplace_back("thermal_points_expired", std::vector<EventTable::Column>{{"t_s", Type::f64},
                                                                           {"thermal", Type::i64}});
  t.emplace_back("plan_deferred", std::vector<EventTable::Column>{{"t_s", Type::f64},
                                                                  {"uav", Type::i64}});
  t.emplace_back("thermal_born", std::vector<EventTable::Column>{{"t_s", Type::f64},
                                                                 {"thermal", Type::i64},
                                                                 {"x_m", Type::f64},
                                                                 {"y_m", Type::f64},
                                                                 {"peak_mps", Type::f64},
                                                                 {"radius_m", Type::f64},
                                                                 {"max_altitude_m", Type::f64},
                                                                 {"drift_x_mps", Type::f64},
                                                                 {"drift_y_mps", Type::f64},
                                                                 {"lifetime_s", Type::f64}});
  t.emplace_back("thermal_died", std::vector<EventTable::Column>{{"t_s", Type::f64},
                                                                 {"thermal", Type::i64},
                                                                 {"x_m", Type::f64},
                                                                 {"y_m", Type::f64}});
  t.emplace_back("thermal_birth_skipped", std::vector<EventTable::Column>{{"t_s", Type::f64}});
  t.emplace_back("flight_plan", std::vector<EventTable::Column>{{"t_s", Type::f64},
                                                                {"uav", Type::i64},
                                                                {"plan", Type::i64},
                                                                {"kind", Type::i64},
                                                                {"waypoints", Type::i64}});
  t.emplace_back("flight_plan_waypoints",
                 std::vector<EventTable::Column>{{"plan", Type::i64},
                                                 {"index", Type::i64},
                                                 {"kind", Type::i64},
                                                 {"x_m", Type::f64},
                                                 {"y_m", Type::f64},
                                                 {"z_m", Type::f64},
                                                 {"eta_s", Type::f64},
                                                 {"point", Type::i64},
                                                 {"thermal", Type::i64}});
  return t;
}

/// Two plans fly to the same targets in the same order.
bool same_targets(const planner::FlightPlan& a, const planner::FlightPlan& b) {
  if (a.kind != b.kind || a.waypoints.size() != b.waypoints.size()) return false;
  for (std::size_t i = 1; i < a.waypoints.size(); ++i) {
    const planner::Waypoint& x = a.waypoints[i];
    const planner::Waypoint& y = b.waypoints[i];
    if (x.kind != y.kind || x.point != y.point || x.thermal != y.thermal) return false;
  }
  return true;
}

}  // namespace

std::string_view to_string(Stage stage) {
  switch (stage) {
    case Stage::sense: return "sense";
    case Stage::detect: return "detect";
    case Stage::learn: return "learn";
    case Stage::plan: return "plan";
    case Stage::control: return "control";
    case Stage::integrate: return "integrate";
    case Stage::account: return "account";
    case Stage::log: return "log";
  }
  return "?";
}

Engine::Engine(Scenario scenario)
    : scenario_(std::move(scenario)),
      clock_(std::make_unique<CycleClock>()),
      field_(scenario_.thermals.field, scenario_.initial_thermals, scenario_.field_seed()),
      air_(std::make_unique<FieldAir>(field_)),
      integrator_(scenario_.glider,
                  scenario_.uav_starts.empty() ? 1 : scenario_.uav_starts.size(),
                  scenario_.simulation.dt_s),
      thermal_manager_(scenario_.detection.manager),
      assigner_(scenario_.separation.t_visit_s) {
  if (scenario_.uav_starts.empty() || scenario_.poi_positions.empty()) {
    throw std::invalid_argument("Engine: the scenario is not resolved (no UAVs or no PoIs)");
  }
  const std::size_t n = scenario_.uav_starts.size();
  const double dt = scenario_.simulation.dt_s;
  for (const UavStart& s : scenario_.uav_starts) {
    gliders_.push_back(GliderState{s.x_m, s.y_m, s.z_m, s.heading_rad});
  }
  commands_.assign(n, GliderCommand{});
  failed_.assign(n, false);
  reports_.resize(n);
  autopilots_.assign(n, Autopilot(scenario_.autopilot, scenario_.glider));
  detectors_.assign(n, thermals::ThermalDetector(scenario_.detection.detector));
  infeasible_.assign(n, false);
  climb_entry_z_m_.assign(n, 0.0);
  maneuver_paths_.resize(n);
  in_loss_.assign(n * n, false);
  deferred_since_s_.assign(n, -1.0);
  glide_.airspeed_mps = scenario_.glider.airspeed_mps;
  glide_.sink_rate_mps = scenario_.glider.sink_rate_mps();
  glide_.climb_rate_mps = scenario_.glider.climb_rate_mps;
  glide_.min_altitude_m = scenario_.glider.min_altitude_m;
  glide_.physical_climb = scenario_.glider.climb_model == ClimbModel::physical;
  glide_.orbit_radius_m = scenario_.autopilot.orbit_radius_m;
  if (scenario_.planner.kind == PlannerKind::brhs) {
    planner::GlidePerformance g;
    g.airspeed_mps = scenario_.glider.airspeed_mps;
    g.sink_rate_mps = scenario_.glider.sink_rate_mps();
    g.climb_rate_mps = scenario_.glider.climb_rate_mps;
    g.min_altitude_m = scenario_.glider.min_altitude_m;
    g.physical_climb = scenario_.glider.climb_model == ClimbModel::physical;
    g.orbit_radius_m = scenario_.autopilot.orbit_radius_m;
    planners_.assign(n, planner::CooperativePlanner(
                            planner::LocalPathPlanner(scenario_.planner.local, g)));
  }
  for (const Vec2& p : scenario_.poi_positions) points_.add_poi(p);

  const Schedule planner = Schedule::from_seconds(scenario_.planner.period_s,
                                                  scenario_.planner.offset_s, dt);
  for (std::size_t i = 0; i < n; ++i) {
    Schedule s = planner;
    if (scenario_.planner.stagger) {
      s.offset_ticks += static_cast<std::int64_t>(i) * planner.period_ticks /
                        static_cast<std::int64_t>(n);
    }
    planner_schedules_.push_back(s);
  }
  log_schedule_ = Schedule::from_seconds(scenario_.output.log_period_s, 0.0, dt);

  distance_m_.assign(n, 0.0);
  climbing_s_.assign(n, 0.0);
  gained_m_.assign(n, 0.0);
  climb_rate_mps_.assign(n, 0.0);
  smoothed_climb_rate_mps_.assign(n, 0.0);
  held_.assign(n, false);
  pois_visited_.assign(n, 0);
  last_logged_tick_.assign(n, -1);
  min_altitude_m_ = std::numeric_limits<double>::infinity();
  for (const GliderState& g : gliders_) min_altitude_m_ = std::min(min_altitude_m_, g.z_m);

  log_.tracks.resize(n);
  log_.events = make_event_tables();
  for (std::size_t i = 0; i < n; ++i) record_track_sample(i);
  record_thermal_tracks();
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
  const double wall_s = seconds_between(start, Clock::now());
  RunResult result;
  result.summary = summarize(wall_s);
  result.log = std::move(log_);
  result.points.assign(points_.all().begin(), points_.all().end());
  result.thermals = field_.ever_lived();
  result.profile = profile();
  return result;
}

// 1. sense: the autopilots' reports, from the truth at t_k.
void Engine::sense() {
  const double t = time_s();
  for (std::size_t i = 0; i < gliders_.size(); ++i) {
    const GliderState& g = gliders_[i];
    reports_[i] = planner::UavReport{UavId{static_cast<std::int64_t>(i)}, t,
                                     Vec3(g.x_m, g.y_m, g.z_m), g.heading_rad, !failed_[i]};
  }
}

// 2. detect: every UAV's Algorithm 1 on its own altitude, except while it circles
// in a thermal (a climb there is exploitation, not a pass).
void Engine::detect() {
  const double sink = scenario_.glider.sink_rate_mps();
  for (std::size_t i = 0; i < gliders_.size(); ++i) {
    if (failed_[i]) continue;
    if (autopilots_[i].mode() == FlightMode::climb) {
      detectors_[i].reset();
      continue;
    }
    const planner::UavReport& r = reports_[i];
    if (std::optional<thermals::Pass> pass =
            detectors_[i].step(thermals::AltitudeSample{r.t_s, r.position_m, r.heading_rad})) {
      detections_.push_back({r.id, std::move(*pass), sink});
    }
  }
}

// 3. learn: the tick's detections become shared belief, in ascending UAV id; first
// detections get thermal points, identified and forgotten thermals lose theirs.
void Engine::learn() {
  const double t = time_s();
  if (!detections_.empty()) {
    for (const planner::ThermalUpdate& u : thermal_manager_.learn(detections_)) {
      record_thermal_update(u);
      if (u.kind == planner::ThermalUpdate::Kind::first_detection) {
        const Vec2 here = reports_[static_cast<std::size_t>(u.uav.value())].position_m.head<2>();
        // The cooperative planners share thermal points through the assigner; the
        // nearest-first baseline gives them to the detecting UAV.
        points_.add_thermal_points(
            u.thermal.id,
            planner::thermal_points(u.pass.centre_m, u.pass.heading_rad,
                                    scenario_.detection.mission.tp_distance_m, here),
            planners_.empty() ? u.uav : UavId::none(), t);
        next_tp_expiry_s_ = std::min(next_tp_expiry_s_, t + scenario_.detection.mission.tp_max_age_s);
      } else {
        forget_points(points_.drop_thermal_points(u.thermal.id));
      }
      points_changed_ = true;
    }
    detections_.clear();
  }
  for (const ThermalId gone : thermal_manager_.expire(t)) {
    log_.table("thermal_forgotten").append({t, static_cast<double>(gone.value())});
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

// 4. plan: the due planners plan from the same snapshot; plans commit in ascending id.
// Conflicts are looked for whenever a planner is due, maneuvering or not: UAVs
// flying maneuvers can still meet.
void Engine::plan() {
  std::vector<std::size_t> due;
  bool scheduled = false;
  for (std::size_t i = 0; i < reports_.size(); ++i) {
    if (failed_[i] || !planner_schedules_[i].due(tick_)) continue;
    scheduled = true;
    // A UAV flying a deconfliction maneuver keeps it (and its points and slots).
    if (!autopilots_[i].maneuvering(time_s())) due.push_back(i);
  }
  if (!scheduled) return;
  if (planners_.empty()) {
    if (!due.empty()) plan_nearest_first(due);
    return;
  }
  if (!due.empty()) plan_cooperatively(due);
  resolve_conflicts();
}

planner::PredictedPath Engine::predicted_path(std::size_t uav, double horizon_s) const {
  const double t = time_s();
  const double horizon = horizon_s > 0.0 ? horizon_s : scenario_.deconfliction.horizon_s;
  const planner::Trajectory& m = maneuver_paths_[uav];
  if (!autopilots_[uav].maneuvering(t) || m.empty()) {
    return planner::predict_path(reports_[uav], autopilots_[uav].plan(), glide_, scenario_.autopilot,
                                 horizon, 1.0, autopilots_[uav].active_index(),
                                 autopilots_[uav].circling(t));
  }
  // The rest of the maneuver, then the plan from where it ends, on the same 1 s
  // grid as every other prediction (conflicts compare paths sample by sample).
  const planner::TimedState& end = m.back();
  planner::Trajectory rest;
  if (t + horizon > end.t_s) {
    const planner::UavReport from{reports_[uav].id, end.t_s, end.position_m, end.heading_rad, true};
    rest = planner::predict_path(from, autopilots_[uav].plan(), glide_, scenario_.autopilot,
                                 t + horizon - end.t_s, 1.0,
                                 autopilots_[uav].active_index())
               .samples;
  }
  planner::PredictedPath p;
  p.uav = reports_[uav].id;
  const auto steps = static_cast<std::int64_t>(std::ceil(horizon - 1e-9));
  for (std::int64_t k = 0; k <= steps; ++k) {
    const double tk = std::min(t + static_cast<double>(k), t + horizon);
    p.samples.push_back(tk <= end.t_s || rest.empty() ? planner::state_at(m, tk) : planner::state_at(rest, tk));
  }
  return p;
}

// Conflicts ahead: groups of UAVs in conflict get maneuvers (paper §V).
void Engine::resolve_conflicts() {
  const DeconflictionConfig& cfg = scenario_.deconfliction;
  if (!cfg.enabled || std::count(failed_.begin(), failed_.end(), false) < 2) return;  // nobody to meet
  const double t = time_s();
  std::vector<planner::PredictedPath> paths;
  std::vector<std::size_t> index;  // paths[k] is UAV index[k]
  for (std::size_t i = 0; i < gliders_.size(); ++i) {
    if (failed_[i]) continue;
    paths.push_back(predicted_path(i));
    index.push_back(i);
  }
  // Predicted and resolved with a buffer; losses are counted at the minima.
  const planner::SeparationMinima minima{scenario_.separation.horizontal_m + cfg.horizontal_buffer_m,
                                         scenario_.separation.vertical_m + cfg.vertical_buffer_m};
  std::vector<planner::Conflict> conflicts =
      planner::find_conflicts(paths, minima, scenario_.separation.d_safety_m);
  // Conflicts further ahead than act_horizon_s are watched, not yet resolved:
  // plans change every second, and a maneuver would freeze them.
  std::erase_if(conflicts, [&](const planner::Conflict& c) { return c.t_s - t > cfg.act_horizon_s; });
  if (conflicts.empty()) return;
  for (const std::vector<UavId>& group : planner::conflict_groups(conflicts)) {
    // UAVs flying a maneuver, circling in a thermal (the Thermal Manager's) or
    // holding are not replanned: they are obstacles for those in transit.
    // First the UAVs in transit; if that fails, those holding or flying a maneuver
    // too (those circling in a thermal stay the Thermal Manager's). Each with the
    // buffered minima, then, if UAVs are already inside the buffer (no start is
    // valid then), with the minima themselves.
    planner::DeconflictionProblem problem;
    std::vector<std::size_t> members;
    planner::DeconflictionResult r;
    double wall_us = 0.0;
    const planner::SeparationMinima bare{scenario_.separation.horizontal_m,
                                         scenario_.separation.vertical_m};
    struct Attempt {
      bool everyone;
      planner::SeparationMinima separation;
    };
    const Attempt attempts[] = {{false, minima}, {true, minima}, {false, bare}, {true, bare}};
    std::vector<std::size_t> tried;  // the members of the last attempt with these minima
    for (std::size_t a = 0; a < std::size(attempts); ++a) {
      const bool everyone = attempts[a].everyone;
      if (a == 2) tried.clear();
      problem = planner::DeconflictionProblem{};
      problem.glider = glide_;
      problem.max_turn_rate_radps = scenario_.glider.max_turn_rate_radps();
      problem.separation = attempts[a].separation;
      problem.goal_radius_m = scenario_.autopilot.waypoint_radius_m;
      problem.thermals = thermal_manager_.thermals();
      std::vector<std::size_t> chosen;
      for (const UavId id : group) {
        const auto i = static_cast<std::size_t>(id.value());
        const bool transit = !autopilots_[i].maneuvering(t) && autopilots_[i].mode() == FlightMode::glide;
        if (transit || (everyone && autopilots_[i].mode() != FlightMode::climb)) chosen.push_back(i);
      }
      if (chosen.empty() || chosen == tried) continue;  // nobody new to replan
      members = tried = chosen;
      for (std::size_t k = 0; k < paths.size(); ++k) {
        const std::size_t i = index[k];
        if (std::find(members.begin(), members.end(), i) == members.end()) {
          problem.others.push_back(paths[k]);
          continue;
        }
        const GliderState& g = gliders_[i];
        planner::DeconflictionUav u;
        u.id = UavId{static_cast<std::int64_t>(i)};
        u.start = planner::TimedState{t, Vec3(g.x_m, g.y_m, g.z_m), g.heading_rad, ThermalId::none()};
        u.goal_m = horizontal(paths[k].samples.back().position_m);
        // A goal at least min_goal_distance_m along the predicted path, or ahead.
        for (const planner::TimedState& p : paths[k].samples) {
          if (horizontal(p.position_m - u.start.position_m).norm() >= cfg.min_goal_distance_m) {
            u.goal_m = horizontal(p.position_m);
            if (p.t_s >= t + 0.5 * cfg.horizon_s) break;
          }
        }
        if ((u.goal_m - horizontal(u.start.position_m)).norm() < cfg.min_goal_distance_m) {
          u.goal_m = horizontal(u.start.position_m) +
                     cfg.min_goal_distance_m * Vec2(std::cos(g.heading_rad), std::sin(g.heading_rad));
        }
        problem.uavs.push_back(u);
      }
      const std::uint64_t seed = mix64(scenario_.simulation.seed ^ mix64(static_cast<std::uint64_t>(tick_)) ^
                                       static_cast<std::uint64_t>(members.front()));
      const std::uint64_t start = CycleClock::now();
      r = planner::deconflict(problem, cfg.planner, seed);
      wall_us += static_cast<double>(CycleClock::now() - start) * clock_->seconds_per_count() * 1e6;
      ++rrt_calls_;
      if (r.status != planner::DeconflictionStatus::failed) break;
    }
    if (members.empty()) continue;
    std::int64_t in_group = 0;
    for (const planner::Conflict& c : conflicts) {
      in_group += std::find(group.begin(), group.end(), c.a) != group.end();
    }
    conflicts_detected_ += in_group;
    if (r.status != planner::DeconflictionStatus::solved) ++rrt_failures_;
    for (std::size_t k = 0; k < members.size(); ++k) {
      const std::size_t i = members[k];
      const bool holds = r.status == planner::DeconflictionStatus::fallback_hold &&
                         problem.uavs[k].id == r.holding;
      if (r.status == planner::DeconflictionStatus::solved || holds) {
        autopilots_[i].set_maneuver(t, r.maneuvers[k]);
        maneuver_paths_[i] = r.trajectories[k];
      }
    }
    const int method = r.method == "sequential" ? 0 : r.method == "sequential-reversed" ? 1
                       : r.method == "joint"    ? 2 : r.method == "hold" ? 3
                       : r.method == "escape" ? 5 : 4;
    log_.table("rrt_resolution")
        .append({t, static_cast<double>(members.front()), static_cast<double>(members.size()),
                 static_cast<double>(in_group), static_cast<double>(r.status),
                 static_cast<double>(method), static_cast<double>(r.iterations), wall_us,
                 std::isfinite(r.min_separation_m) ? r.min_separation_m : -1.0});
  }
}

void Engine::plan_nearest_first(const std::vector<std::size_t>& due) {
  std::vector<planner::UavReport> reports;
  std::vector<PointId> reserved;
  for (std::size_t i = 0; i < reports_.size(); ++i) {
    if (failed_[i]) continue;
    if (std::find(due.begin(), due.end(), i) != due.end()) {
      reports.push_back(reports_[i]);
    } else if (const planner::Waypoint* w = autopilots_[i].active_waypoint();
               w != nullptr && w->point.valid()) {
      reserved.push_back(w->point);
    }
  }
  for (const planner::FlightPlan& p :
       planner::plan_nearest_first(time_s(), reports, points_.all(), reserved)) {
    const auto i = static_cast<std::size_t>(p.uav.value());
    record_plan(p);
    autopilots_[i].set_plan(p, gliders_[i]);
  }
}

planner::PlannerView Engine::view_of(std::size_t uav) const {
  planner::PlannerView v;
  v.now_s = time_s();
  v.self = reports_[uav];
  if (const std::optional<ClimbState> climb = autopilots_[uav].climb_state()) {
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
  v.team_size = static_cast<int>(std::count(failed_.begin(), failed_.end(), false));
  return v;
}

void Engine::plan_cooperatively(const std::vector<std::size_t>& due) {
  // Propose: every due UAV plans from the same snapshot of belief.
  std::vector<planner::LocalPlan> proposals;
  std::vector<std::uint64_t> counts;
  for (const std::size_t i : due) {
    const std::uint64_t start = CycleClock::now();
    proposals.push_back(planners_[i].propose(view_of(i)));
    counts.push_back(CycleClock::now() - start);
  }
  // Commit in ascending id: the assigner and the Thermal Manager arbitrate.
  const double seconds_per_count = clock_->seconds_per_count();
  for (std::size_t k = 0; k < due.size(); ++k) {
    const std::size_t i = due[k];
    const std::uint64_t start = CycleClock::now();
    planner::Commitment c = planners_[i].commit(view_of(i), std::move(proposals[k]), assigner_,
                                                thermal_manager_.access());
    counts[k] += CycleClock::now() - start;
    planner_us_.push_back(static_cast<double>(counts[k]) * seconds_per_count * 1e6);
    record_commitment(i, c);
    if (plan_turns_into_traffic(i, c.plan.plan)) continue;
    autopilots_[i].set_plan(c.plan.plan, gliders_[i]);
  }
}

// Would this new plan lose separation within plan_check_s where the one flown
// would not? Then it waits (up to max_plan_deferral_s): no maneuver could
// resolve a conflict that close.
bool Engine::plan_turns_into_traffic(std::size_t uav, const planner::FlightPlan& plan) {
  const DeconflictionConfig& cfg = scenario_.deconfliction;
  const double t = time_s();
  if (!cfg.enabled || cfg.plan_check_s <= 0.0 || gliders_.size() < 2 ||
      autopilots_[uav].maneuvering(t) || same_targets(autopilots_[uav].plan(), plan)) {
    deferred_since_s_[uav] = -1.0;
    return false;
  }
  if (deferred_since_s_[uav] >= 0.0 && t - deferred_since_s_[uav] >= cfg.max_plan_deferral_s) {
    deferred_since_s_[uav] = -1.0;
    return false;
  }
  const planner::SeparationMinima minima{scenario_.separation.horizontal_m + cfg.horizontal_buffer_m,
                                         scenario_.separation.vertical_m + cfg.vertical_buffer_m};
  std::vector<planner::PredictedPath> paths;
  for (std::size_t j = 0; j < gliders_.size(); ++j) {
    if (j != uav && !failed_[j]) paths.push_back(predicted_path(j, cfg.plan_check_s));
  }
  // Only conflicts this UAV is part of count: the others' among themselves are in both.
  const auto own = [&](const planner::PredictedPath& mine) {
    paths.push_back(mine);
    bool any = false;
    for (const planner::Conflict& c : planner::find_conflicts(paths, minima, scenario_.separation.d_safety_m)) {
      any = any || c.a == mine.uav || c.b == mine.uav;
    }
    paths.pop_back();
    return any;
  };
  const planner::PredictedPath next =
      planner::predict_path(reports_[uav], plan, glide_, scenario_.autopilot, cfg.plan_check_s, 1.0);
  if (!own(next) || own(predicted_path(uav, cfg.plan_check_s))) {
    deferred_since_s_[uav] = -1.0;
    return false;
  }
  if (deferred_since_s_[uav] < 0.0) deferred_since_s_[uav] = t;
  log_.table("plan_deferred").append({t, static_cast<double>(uav)});
  return true;
}

void Engine::record_plan(const planner::FlightPlan& p) {
  const auto i = static_cast<std::size_t>(p.uav.value());
  if (same_targets(autopilots_[i].plan(), p)) return;
  EventTable& plan_table = log_.table("flight_plan");
  EventTable& waypoint_table = log_.table("flight_plan_waypoints");
  const auto plan_id = static_cast<double>(plan_table.rows());
  plan_table.append({p.created_s, static_cast<double>(i), plan_id, static_cast<double>(p.kind),
                     static_cast<double>(p.waypoints.size())});
  for (std::size_t k = 0; k < p.waypoints.size(); ++k) {
    const planner::Waypoint& w = p.waypoints[k];
    waypoint_table.append({plan_id, static_cast<double>(k), static_cast<double>(w.kind),
                           w.position_m.x(), w.position_m.y(), w.position_m.z(), w.eta_s,
                           static_cast<double>(w.point.value()),
                           static_cast<double>(w.thermal.value())});
  }
}

void Engine::record_commitment(std::size_t uav, const planner::Commitment& c) {
  const double t = time_s();
  record_plan(c.plan.plan);
  EventTable& assignments = log_.table("assignment");
  for (const planner::AssignmentDecision& d : c.decisions) {
    if (d.kind == planner::AssignmentDecision::Kind::kept) continue;
    assignments.append({t, static_cast<double>(uav), static_cast<double>(d.proposal.point.value()),
                        d.proposal.eta_s, static_cast<double>(d.kind),
                        static_cast<double>(d.previous_holder.value()), d.previous_eta_s});
  }
  // Thermal Manager constraints: a climb that must wait for a safe entry.
  for (std::size_t k = 0; k + 1 < c.plan.plan.waypoints.size(); ++k) {
    const planner::Waypoint& w = c.plan.plan.waypoints[k];
    const planner::Waypoint& next = c.plan.plan.waypoints[k + 1];
    if (w.kind != planner::WaypointKind::hold || next.kind != planner::WaypointKind::thermal_entry) {
      continue;
    }
    if (same_targets(autopilots_[uav].plan(), c.plan.plan)) continue;
    log_.table("thermal_wait")
        .append({t, static_cast<double>(uav), static_cast<double>(next.thermal.value()), w.eta_s,
                 w.hold_until_s, next.position_m.z()});
  }
  if (!c.plan.feasible && !infeasible_[uav]) {
    const GliderState& g = gliders_[uav];
    log_.table("no_feasible_plan").append({t, static_cast<double>(uav), g.x_m, g.y_m, g.z_m});
  }
  infeasible_[uav] = !c.plan.feasible;
}

void Engine::forget_points(const std::vector<PointId>& ids) {
  for (const PointId id : ids) assigner_.remove(id);
}

// Thermal points not flown within tp_max_age_s of the detection are dropped; the
// belief stays, unidentified, for a later pass to identify.
void Engine::expire_thermal_points(double t_s) {
  const double max_age_s = scenario_.detection.mission.tp_max_age_s;
  const planner::MissionPoints::Expired expired = points_.expire_thermal_points(t_s, max_age_s);
  for (const ThermalId id : expired.thermals) {
    log_.table("thermal_points_expired").append({t_s, static_cast<double>(id.value())});
  }
  forget_points(expired.points);
  points_changed_ = points_changed_ || !expired.points.empty();
  next_tp_expiry_s_ = points_.next_thermal_point_expiry_s(max_age_s);
}

// 5. control: each autopilot's command for this step.
void Engine::control() {
  const double t = time_s();
  for (std::size_t i = 0; i < gliders_.size(); ++i) {
    AutopilotOutput out = autopilots_[i].update(t, gliders_[i]);
    commands_[i] = out.command;
    record_autopilot_events(i, out);
  }
  stack_climbers();
}

// The Thermal Manager's vertical rule in flight. Its slots assume every climber
// reaches its exit altitude; one that stops short of it (the thermal's top is
// lower than believed, or the lift weaker) would be caught by the climber below.
// So a climber is held level while a UAV above it (circling in the same thermal,
// or within horizontal_m + climb_stack_margin_m horizontally) is less than
// max(vertical_m, d_safety_m) + climb_stack_margin_m higher, and not climbing
// nearly as fast (its climb rate over about 5 s); it climbs on once that UAV has
// gone or climbs again.
void Engine::stack_climbers() {
  const SeparationParams& sep = scenario_.separation;
  const double reach_m = sep.horizontal_m + sep.climb_stack_margin_m;
  const double gap_m = std::max(sep.vertical_m, sep.d_safety_m) + sep.climb_stack_margin_m;
  const double nominal_mps = scenario_.glider.climb_rate_mps;
  for (std::size_t lower = 0; lower < gliders_.size(); ++lower) {
    if (failed_[lower] || commands_[lower].vertical != VerticalMode::thermal_climb) {
      held_[lower] = false;
      autopilots_[lower].hold_climb(false);
      continue;
    }
    const GliderState& me = gliders_[lower];
    for (std::size_t upper = 0; upper < gliders_.size(); ++upper) {
      if (upper == lower || failed_[upper]) continue;
      const GliderState& other = gliders_[upper];
      const double above_m = other.z_m - me.z_m;
      // At one altitude exactly, the higher index counts as above (one of two is held).
      if (above_m < 0.0 || (above_m == 0.0 && upper < lower) || above_m >= gap_m) continue;
      // Two circling in one thermal come close every orbit: no horizontal test.
      const std::optional<ClimbState> mine = autopilots_[lower].climb_state();
      const std::optional<ClimbState> theirs = autopilots_[upper].climb_state();
      const bool same_thermal = mine && theirs && mine->thermal == theirs->thermal;
      if (!same_thermal && std::hypot(other.x_m - me.x_m, other.y_m - me.y_m) >= reach_m) continue;
      if (smoothed_climb_rate_mps_[upper] >= nominal_mps - 0.3) continue;  // it keeps ahead
      commands_[lower].vertical = VerticalMode::held_climb;
      if (!held_[lower]) {
        log_.table("climb_held").append({time_s(), static_cast<double>(lower),
                                         static_cast<double>(upper), me.z_m, above_m});
      }
      break;
    }
    held_[lower] = commands_[lower].vertical == VerticalMode::held_climb;
    autopilots_[lower].hold_climb(held_[lower]);
  }
}

// 6. integrate: the true field comes to t_k, then every glider takes one step in it.
void Engine::integrate() {
  record_field_events(field_.advance_to(time_s()));
  previous_ = gliders_;
  integrator_.step(time_s(), gliders_, commands_, *air_);
  ++tick_;
}

// 7. account: distance, visits, failures and the end of the mission, at t_{k+1}.
void Engine::account() {
  const double t = time_s();
  const double dt = scenario_.simulation.dt_s;
  for (std::size_t i = 0; i < gliders_.size(); ++i) {
    if (failed_[i]) continue;
    const GliderState& now = gliders_[i];
    const GliderState& before = previous_[i];
    distance_m_[i] += std::hypot(now.x_m - before.x_m, now.y_m - before.y_m);
    climb_rate_mps_[i] = (now.z_m - before.z_m) / dt;
    smoothed_climb_rate_mps_[i] += std::min(1.0, dt / 5.0) * (climb_rate_mps_[i] - smoothed_climb_rate_mps_[i]);
    if (commands_[i].vertical == VerticalMode::thermal_climb ||
        commands_[i].vertical == VerticalMode::held_climb) {
      climbing_s_[i] += dt;
      gained_m_[i] += std::max(0.0, now.z_m - before.z_m);
    }
    min_altitude_m_ = std::min(min_altitude_m_, now.z_m);
    if (now.z_m < scenario_.glider.min_altitude_m) fail_uav(i);
  }

  count_separation_losses();

  // Visits: UAVs in ascending id, so the lowest id within reach is the visitor.
  const double radius_sq = scenario_.pois.visit_radius_m * scenario_.pois.visit_radius_m;
  for (std::size_t i = 0; i < gliders_.size() && !open_points_.empty(); ++i) {
    if (failed_[i]) continue;
    const GliderState& g = gliders_[i];
    for (std::size_t k = 0; k < open_points_.size();) {
      const planner::MissionPoint& p = points_[open_points_[k]];
      const double dx = g.x_m - p.position_m.x();
      const double dy = g.y_m - p.position_m.y();
      if (dx * dx + dy * dy > radius_sq) {
        ++k;
        continue;
      }
      const UavId uav{static_cast<std::int64_t>(i)};
      if (p.kind == planner::PointKind::poi) {
        ++pois_visited_[i];
        last_visit_s_ = t;
        log_.table("poi_visited")
            .append({t, static_cast<double>(i), static_cast<double>(p.id.value()), g.x_m, g.y_m,
                     g.z_m});
      } else {
        log_.table("thermal_point_visited")
            .append({t, static_cast<double>(i), static_cast<double>(p.id.value()),
                     static_cast<double>(p.thermal.value()), static_cast<double>(p.sequence),
                     g.x_m, g.y_m, g.z_m});
      }
      assigner_.remove(p.id);
      points_.visit(open_points_[k], t, uav);
      open_points_.erase(open_points_.begin() + static_cast<std::ptrdiff_t>(k));
    }
  }

  if (points_.unvisited_pois() == 0) {
    finished_ = true;
    end_reason_ = "all_pois_visited";
  } else if (std::all_of(failed_.begin(), failed_.end(), [](bool f) { return f; })) {
    finished_ = true;
    end_reason_ = "all_uavs_failed";
  } else if (t >= scenario_.simulation.duration_limit_s - 1e-9) {
    finished_ = true;
    end_reason_ = "duration_limit";
  }
}

// 8. log: UAV tracks and true thermal centres at the log period, and at the end.
// Losses of separation in the simulated flight: both distances below the minima;
// for two UAVs climbing in the same thermal the vertical minimum is the Thermal
// Manager's d_safety.
void Engine::count_separation_losses() {
  const std::size_t n = gliders_.size();
  const planner::SeparationMinima minima{scenario_.separation.horizontal_m,
                                         scenario_.separation.vertical_m};
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const GliderState& a = gliders_[i];
      const GliderState& b = gliders_[j];
      bool lost = false;
      if (!failed_[i] && !failed_[j]) {
        const std::optional<ClimbState> ca = autopilots_[i].climb_state();
        const std::optional<ClimbState> cb = autopilots_[j].climb_state();
        const bool same_thermal = ca && cb && ca->thermal == cb->thermal;
        const planner::SeparationMinima rule =
            same_thermal ? planner::SeparationMinima{minima.horizontal_m, scenario_.separation.d_safety_m}
                         : minima;
        lost = planner::separation_lost(Vec3(a.x_m, a.y_m, a.z_m), Vec3(b.x_m, b.y_m, b.z_m), rule);
      }
      if (lost && !in_loss_[i * n + j]) {
        ++separation_losses_;
        log_.table("separation_loss")
            .append({time_s(), static_cast<double>(i), static_cast<double>(j),
                     std::hypot(a.x_m - b.x_m, a.y_m - b.y_m), std::abs(a.z_m - b.z_m)});
      }
      in_loss_[i * n + j] = lost;
    }
  }
}

void Engine::log_tracks() {
  const bool due = log_schedule_.due(tick_);
  for (std::size_t i = 0; i < gliders_.size(); ++i) {
    if (failed_[i]) continue;
    if (due || finished_) record_track_sample(i);
  }
  if (due || finished_) record_thermal_tracks();
}

void Engine::record_thermal_tracks() {
  const double t = time_s();
  for (const thermals::truth::Thermal& th : field_.living()) {
    if (!th.alive_at(t)) continue;
    const Vec2 c = th.centre_at(t);
    log_.thermal_track.append(
        {t, static_cast<double>(th.id.value()), c.x(), c.y(), field_.peak_at(th, t)});
  }
}

void Engine::record_field_events(const std::vector<thermals::truth::FieldEvent>& events) {
  using Kind = thermals::truth::FieldEvent::Kind;
  for (const thermals::truth::FieldEvent& e : events) {
    const thermals::truth::Thermal& th = e.thermal;
    const Vec2 c = th.centre_at(e.t_s);
    switch (e.kind) {
      case Kind::born:
        log_.table("thermal_born")
            .append({e.t_s, static_cast<double>(th.id.value()), c.x(), c.y(), th.peak_mps,
                     th.radius_m, th.max_altitude_m, th.drift_mps.x(), th.drift_mps.y(),
                     th.lifetime_s});
        break;
      case Kind::died:
        log_.table("thermal_died").append({e.t_s, static_cast<double>(th.id.value()), c.x(), c.y()});
        break;
      case Kind::birth_skipped:
        log_.table("thermal_birth_skipped").append({e.t_s});
        break;
    }
  }
}

void Engine::record_track_sample(std::size_t uav) {
  if (last_logged_tick_[uav] == tick_) return;
  last_logged_tick_[uav] = tick_;
  const GliderState& g = gliders_[uav];
  UavTrack& track = log_.tracks[uav];
  track.t_s.push_back(time_s());
  track.x_m.push_back(g.x_m);
  track.y_m.push_back(g.y_m);
  track.z_m.push_back(g.z_m);
  track.heading_rad.push_back(g.heading_rad);
  track.bank_rad.push_back(clamp_bank(scenario_.glider, commands_[uav].bank_rad));
  track.climb_rate_mps.push_back(climb_rate_mps_[uav]);
  track.mode.push_back(static_cast<std::int8_t>(autopilots_[uav].mode()));
}

void Engine::record_autopilot_events(std::size_t uav, const AutopilotOutput& out) {
  if (out.events.empty()) return;
  EventTable& table = log_.table("waypoint_reached");
  const GliderState& g = gliders_[uav];
  const double t = time_s();
  for (const AutopilotEvent& e : out.events) {
    const auto thermal = static_cast<double>(e.waypoint.thermal.value());
    if (e.kind == AutopilotEventKind::climb_started) {
      ++thermal_climbs_;
      climb_entry_z_m_[uav] = g.z_m;
      log_.table("thermal_entered").append({t, static_cast<double>(uav), thermal, g.z_m});
    } else if (e.kind == AutopilotEventKind::climb_stalled ||
               (e.kind == AutopilotEventKind::waypoint_reached &&
                e.waypoint.kind == planner::WaypointKind::thermal_exit)) {
      const bool stalled = e.kind == AutopilotEventKind::climb_stalled;
      log_.table("thermal_exited")
          .append({t, static_cast<double>(uav), thermal, g.z_m, g.z_m - climb_entry_z_m_[uav],
                   stalled ? 1.0 : 0.0});
      if (stalled) thermal_manager_.climb_stalled(e.waypoint.thermal, g.z_m, e.lost);

      if (e.centred_m) {
        thermal_manager_.centred(e.waypoint.thermal, t, *e.centred_m,
                                 scenario_.detection.centring_sigma_m);
      }
    }
    table.append({time_s(), static_cast<double>(uav), static_cast<double>(e.kind),
                  static_cast<double>(e.waypoint.kind),
                  static_cast<double>(e.waypoint.point.value()),
                  static_cast<double>(e.waypoint.thermal.value()), g.x_m, g.y_m, g.z_m});
  }
}

void Engine::fail_uav(std::size_t uav) {
  failed_[uav] = true;
  autopilots_[uav].fail();
  // Out of the mission: its points and climb slots are free for the others.
  assigner_.release(UavId{static_cast<std::int64_t>(uav)});
  thermal_manager_.access().clear(UavId{static_cast<std::int64_t>(uav)});
  commands_[uav] = GliderCommand{0.0, VerticalMode::frozen};
  const GliderState& g = gliders_[uav];
  log_.table("uav_failed").append({time_s(), static_cast<double>(uav), g.x_m, g.y_m, g.z_m});
  record_track_sample(uav);
}

const thermals::truth::Thermal* Engine::truth_near(const Vec2& centre_m, double t_s) const {
  const thermals::truth::Thermal* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  for (const thermals::truth::Thermal& th : field_.living()) {
    if (!th.alive_at(t_s)) continue;
    const double d = (th.centre_at(t_s) - centre_m).norm();
    if (d <= 1.5 * th.radius_m + 20.0 && d < best_d) {
      best_d = d;
      best = &th;
    }
  }
  return best;
}

// Logs a belief update with its errors against the truth (which only the engine sees).
void Engine::record_thermal_update(const planner::ThermalUpdate& u) {
  const auto note_once = [](std::vector<std::int64_t>& seen, std::int64_t id) {
    if (std::find(seen.begin(), seen.end(), id) == seen.end()) seen.push_back(id);
  };
  const double t = u.t_s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const thermals::truth::Thermal* truth = truth_near(u.pass.centre_m, u.pass.t_s);
  ++detection_count_;
  if (truth == nullptr) {
    ++false_detections_;
  } else {
    note_once(detected_truth_, truth->id.value());
  }
  const auto truth_id = truth != nullptr ? static_cast<double>(truth->id.value()) : -1.0;
  log_.table("thermal_detected")
      .append({t, static_cast<double>(u.uav.value()), static_cast<double>(u.thermal.id.value()),
               static_cast<double>(u.kind), u.pass.centre_m.x(), u.pass.centre_m.y(),
               u.pass.strength_mps, u.pass.radius_m, u.pass.heading_rad, truth_id,
               truth != nullptr ? (truth->centre_at(u.pass.t_s) - u.pass.centre_m).norm() : nan,
               truth != nullptr ? u.pass.strength_mps - field_.peak_at(*truth, u.pass.t_s) : nan,
               truth != nullptr ? u.pass.radius_m - truth->radius_m : nan});
  if (u.kind == planner::ThermalUpdate::Kind::first_detection) return;
  const planner::BelievedThermal& b = u.thermal;
  const Vec2 centre = b.centre_at(t);
  const thermals::truth::Thermal* matched = truth_near(centre, t);
  if (matched != nullptr) note_once(identified_truth_, matched->id.value());
  log_.table("thermal_identified")
      .append({t, static_cast<double>(u.uav.value()), static_cast<double>(b.id.value()),
               static_cast<double>(b.passes), centre.x(), centre.y(), b.strength_mps, b.radius_m,
               b.drift_mps.x(), b.drift_mps.y(),
               matched != nullptr ? static_cast<double>(matched->id.value()) : -1.0,
               matched != nullptr ? (matched->centre_at(t) - centre).norm() : nan,
               matched != nullptr ? b.strength_mps - field_.peak_at(*matched, t) : nan,
               matched != nullptr ? b.radius_m - matched->radius_m : nan,
               matched != nullptr ? (b.drift_mps - matched->drift_mps).norm() : nan});
}

RunSummary Engine::summarize(double wall_s) const {
  RunSummary s;
  s.pois_total = static_cast<std::int64_t>(scenario_.poi_positions.size());
  s.pois_visited = s.pois_total - static_cast<std::int64_t>(points_.unvisited_pois());
  s.uavs = static_cast<std::int64_t>(gliders_.size());
  s.uavs_failed = std::count(failed_.begin(), failed_.end(), true);
  s.mission_complete = points_.unvisited_pois() == 0 && s.uavs_failed == 0;
  s.elapsed_s = points_.unvisited_pois() == 0 ? last_visit_s_ : time_s();
  s.detections = detection_count_;
  s.thermals_detected = static_cast<std::int64_t>(detected_truth_.size());
  s.thermals_identified = static_cast<std::int64_t>(identified_truth_.size());
  s.false_detections = false_detections_;
  s.thermal_climbs = thermal_climbs_;
  s.conflicts_detected = conflicts_detected_;
  s.rrt_calls = rrt_calls_;
  s.rrt_failures = rrt_failures_;
  s.separation_losses = separation_losses_;
  s.planner_calls = static_cast<std::int64_t>(planner_us_.size());
  if (!planner_us_.empty()) {
    std::vector<double> us = planner_us_;
    std::sort(us.begin(), us.end());
    s.planner_median_us = us[us.size() / 2];
    s.planner_p99_us = us[std::min(us.size() - 1, (us.size() * 99) / 100)];
  }
  s.reassignments = 0;
  const EventTable& assignments = log_.table("assignment");
  for (std::size_t r = 0; r < assignments.rows(); ++r) {
    s.reassignments += assignments.at(r, assignments.column("decision")) ==
                       static_cast<double>(planner::AssignmentDecision::Kind::reassigned);
  }
  s.thermal_beliefs = thermal_manager_.created();
  s.min_altitude_m = min_altitude_m_;
  s.wall_s = wall_s;
  s.seed = scenario_.simulation.seed;
  s.sim_time_s = time_s();
  s.steps = tick_;
  s.end_reason = end_reason_;
  for (std::size_t i = 0; i < gliders_.size(); ++i) {
    s.per_uav.push_back(UavSummary{static_cast<std::int64_t>(i), distance_m_[i], climbing_s_[i],
                                   gained_m_[i], pois_visited_[i], failed_[i], gliders_[i].z_m});
  }
  return s;
}

}  // namespace soarsim::sim
