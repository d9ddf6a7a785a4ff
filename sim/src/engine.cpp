#include "soarsim/sim/engine.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "cycle_clock.hpp"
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
      field_(scenario_.thermals.field, scenario_.initial_thermals, scenario_.simulation.seed),
      air_(std::make_unique<FieldAir>(field_)),
      integrator_(scenario_.glider,
                  scenario_.uav_starts.empty() ? 1 : scenario_.uav_starts.size(),
                  scenario_.simulation.dt_s) {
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
  for (std::size_t i = 0; i < scenario_.poi_positions.size(); ++i) {
    planner::MissionPoint p;
    p.id = PointId{static_cast<std::int64_t>(i)};
    p.kind = planner::PointKind::poi;
    p.position_m = scenario_.poi_positions[i];
    points_.push_back(p);
  }
  unvisited_pois_ = points_.size();
  for (std::size_t i = 0; i < points_.size(); ++i) open_points_.push_back(i);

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
  result.points = points_;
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

// 2. detect: thermal detection arrives with the thermal field.
void Engine::detect() {}

// 3. learn: nothing is learnt until there are detections.
void Engine::learn() {}

// 4. plan: the due planners plan from the same snapshot; plans commit in ascending id.
void Engine::plan() {
  std::vector<planner::UavReport> due;
  std::vector<PointId> reserved;
  for (std::size_t i = 0; i < reports_.size(); ++i) {
    if (failed_[i]) continue;
    if (planner_schedules_[i].due(tick_)) {
      due.push_back(reports_[i]);
    } else if (const planner::Waypoint* w = autopilots_[i].active_waypoint();
               w != nullptr && w->point.valid()) {
      reserved.push_back(w->point);
    }
  }
  if (due.empty()) return;
  const std::vector<planner::FlightPlan> plans =
      planner::plan_nearest_first(time_s(), due, points_, reserved);
  EventTable& plan_table = log_.table("flight_plan");
  EventTable& waypoint_table = log_.table("flight_plan_waypoints");
  for (const planner::FlightPlan& p : plans) {
    const auto i = static_cast<std::size_t>(p.uav.value());
    if (!same_targets(autopilots_[i].plan(), p)) {
      const auto plan_id = static_cast<double>(plan_table.rows());
      plan_table.append({p.created_s, static_cast<double>(i), plan_id,
                         static_cast<double>(p.kind), static_cast<double>(p.waypoints.size())});
      for (std::size_t k = 0; k < p.waypoints.size(); ++k) {
        const planner::Waypoint& w = p.waypoints[k];
        waypoint_table.append({plan_id, static_cast<double>(k), static_cast<double>(w.kind),
                               w.position_m.x(), w.position_m.y(), w.position_m.z(), w.eta_s,
                               static_cast<double>(w.point.value()),
                               static_cast<double>(w.thermal.value())});
      }
    }
    autopilots_[i].set_plan(p, gliders_[i]);
  }
}

// 5. control: each autopilot's command for this step.
void Engine::control() {
  const double t = time_s();
  for (std::size_t i = 0; i < gliders_.size(); ++i) {
    AutopilotOutput out = autopilots_[i].update(t, gliders_[i]);
    commands_[i] = out.command;
    record_autopilot_events(i, out);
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
    if (commands_[i].vertical == VerticalMode::thermal_climb) {
      climbing_s_[i] += dt;
      gained_m_[i] += std::max(0.0, now.z_m - before.z_m);
    }
    min_altitude_m_ = std::min(min_altitude_m_, now.z_m);
    if (now.z_m < scenario_.glider.min_altitude_m) fail_uav(i);
  }

  // Visits: UAVs in ascending id, so the lowest id within reach is the visitor.
  const double radius_sq = scenario_.pois.visit_radius_m * scenario_.pois.visit_radius_m;
  EventTable& visits = log_.table("poi_visited");
  for (std::size_t i = 0; i < gliders_.size() && !open_points_.empty(); ++i) {
    if (failed_[i]) continue;
    const GliderState& g = gliders_[i];
    for (std::size_t k = 0; k < open_points_.size();) {
      planner::MissionPoint& p = points_[open_points_[k]];
      const double dx = g.x_m - p.position_m.x();
      const double dy = g.y_m - p.position_m.y();
      if (dx * dx + dy * dy > radius_sq) {
        ++k;
        continue;
      }
      p.visited = true;
      p.visited_s = t;
      p.visitor = UavId{static_cast<std::int64_t>(i)};
      ++pois_visited_[i];
      --unvisited_pois_;
      last_visit_s_ = t;
      visits.append({t, static_cast<double>(i), static_cast<double>(p.id.value()), g.x_m, g.y_m,
                     g.z_m});
      open_points_.erase(open_points_.begin() + static_cast<std::ptrdiff_t>(k));
    }
  }

  if (unvisited_pois_ == 0) {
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
  for (const AutopilotEvent& e : out.events) {
    table.append({time_s(), static_cast<double>(uav), static_cast<double>(e.kind),
                  static_cast<double>(e.waypoint.kind),
                  static_cast<double>(e.waypoint.point.value()),
                  static_cast<double>(e.waypoint.thermal.value()), g.x_m, g.y_m, g.z_m});
  }
}

void Engine::fail_uav(std::size_t uav) {
  failed_[uav] = true;
  autopilots_[uav].fail();
  commands_[uav] = GliderCommand{0.0, VerticalMode::frozen};
  const GliderState& g = gliders_[uav];
  log_.table("uav_failed").append({time_s(), static_cast<double>(uav), g.x_m, g.y_m, g.z_m});
  record_track_sample(uav);
}

RunSummary Engine::summarize(double wall_s) const {
  RunSummary s;
  s.pois_total = static_cast<std::int64_t>(points_.size());
  s.pois_visited = s.pois_total - static_cast<std::int64_t>(unvisited_pois_);
  s.uavs = static_cast<std::int64_t>(gliders_.size());
  s.uavs_failed = std::count(failed_.begin(), failed_.end(), true);
  s.mission_complete = unvisited_pois_ == 0 && s.uavs_failed == 0;
  s.elapsed_s = unvisited_pois_ == 0 ? last_visit_s_ : time_s();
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
