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
#include "soarsim/sim/field_air.hpp"
#include "soarsim/sim/excursion_review.hpp"
#include "soarsim/sim/landout_review.hpp"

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
  g.max_turn_rate_radps = s.glider.max_turn_rate_radps();
  return g;
}

planner::SharedBeliefParams shared_belief_params(const Scenario& s) {
  return {s.detection.manager, s.detection.mission, s.separation.t_visit_s,
          s.planner.kind == PlannerKind::brhs};
}

planner::ClimbStackRule stack_rule(const Scenario& s) {
  const SeparationParams& sep = s.separation;
  return planner::ClimbStackRule{sep.minima.horizontal_m + sep.climb_stack_margin_m,
                                 std::max(sep.minima.vertical_m, sep.d_safety_m) + sep.climb_stack_margin_m,
                                 s.glider.climb_rate_mps, sep.climb_stack_rate_margin_mps,
                                 std::max(sep.minima.vertical_m, sep.d_safety_m)};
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

const Scenario& checked(const Scenario& s) {
  if (s.uav_starts.empty() || s.poi_positions.empty()) {
    throw std::invalid_argument("Engine: the scenario is not resolved (no UAVs or no PoIs)");
  }
  return s;
}

/// What the UAV's detector reads at this tick: its report, with the altitude of
/// its altimeter when it has one (then only when a sample is due).
std::optional<thermals::AltitudeSample> detector_sample(Uav& u) {
  const planner::UavReport& r = u.report;
  thermals::AltitudeSample sample{r.t_s, r.position_m, r.heading_rad};
  if (!u.barometer) return sample;
  const std::optional<double> sensed_m = u.barometer->step(r.position_m.z());
  if (!sensed_m) return std::nullopt;
  sample.position_m.z() = *sensed_m;
  return sample;
}

/// The reading after sample: the climb rate between the last two readings.
SensedAltitude sensed_after(const SensedAltitude& last, const thermals::AltitudeSample& sample) {
  const double dt = sample.t_s - last.t_s;
  const double rate = last.readings == 0 || dt <= 0.0 ? 0.0 : (sample.position_m.z() - last.altitude_m) / dt;
  return SensedAltitude{sample.t_s, sample.position_m.z(), rate, last.readings + 1};
}

/// Waypoints from outside are flyable: finite, and an exit only after an entry of its thermal.
void check_external_waypoints(const std::vector<planner::Waypoint>& waypoints) {
  using planner::WaypointKind;
  if (waypoints.empty()) throw std::invalid_argument("set_external_plan: no waypoints");
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    const planner::Waypoint& w = waypoints[k];
    const std::string where = "set_external_plan: waypoint " + std::to_string(k) + ": ";
    if (!w.position_m.allFinite() || !w.drift_mps.allFinite() || !std::isfinite(w.reference_time_s) ||
        !std::isfinite(w.hold_until_s)) {
      throw std::invalid_argument(where + "not finite");
    }
    if (w.kind == WaypointKind::start) throw std::invalid_argument(where + "start is the UAV's own position");
    const bool after_entry = k > 0 && waypoints[k - 1].kind == WaypointKind::thermal_entry &&
                             waypoints[k - 1].thermal == w.thermal;
    if ((w.kind == WaypointKind::thermal_exit) != after_entry) {
      throw std::invalid_argument(where + (after_entry ? "an entry must be followed by its exit"
                                                       : "an exit must follow an entry of the same thermal"));
    }
  }
  if (waypoints.back().kind == WaypointKind::thermal_entry) {
    throw std::invalid_argument("set_external_plan: an entry must be followed by its exit");
  }
}

}  // namespace

Engine::Engine(Scenario scenario)
    : scenario_(std::move(scenario)),
      clock_(std::make_unique<CycleClock>()),
      field_(checked(scenario_).thermals.field, scenario_.initial_thermals, scenario_.field_seed()),
      wind_(scenario_.atmosphere.wind, scenario_.field_seed()),
      air_(std::make_unique<FieldAir>(field_, wind_)),
      integrator_(scenario_.glider, scenario_.uav_starts.size(), scenario_.simulation.dt_s),
      gliders_(scenario_.uav_starts),
      commands_(gliders_.size()),
      overrides_(gliders_.size()),
      belief_(shared_belief_params(scenario_), scenario_.poi_positions),
      glide_(glide_performance(scenario_)),
      stack_rule_(stack_rule(scenario_)),
      account_(gliders_, kClimbRateWindow_s),
      separation_(gliders_.size(), scenario_.separation.minima,
                  scenario_.separation.d_safety_m),
      area_watch_(gliders_.size(), scenario_.environment.width_m, scenario_.environment.height_m),
      scorer_(field_),
      log_schedule_(Schedule::from_seconds(scenario_.output.log_period_s, 0.0, scenario_.simulation.dt_s)),
      recorder_(gliders_.size()),
      planning_(scenario_, glide_, uavs_, gliders_, belief_, recorder_, *clock_) {
  const Autopilot autopilot(scenario_.autopilot, scenario_.glider,
                            scenario_.environment.area());
  const thermals::ThermalDetector detector(scenario_.detection.detector);
  for (std::size_t i = 0; i < gliders_.size(); ++i) {
    Uav& u = uavs_.emplace_back(UavId{static_cast<std::int64_t>(i)}, autopilot, detector,
                                planner_schedule(scenario_, i));
    u.wind_estimator.emplace(scenario_.detection.wind, scenario_.glider.airspeed_mps);
    if (scenario_.sensors.barometer.enabled) {
      u.barometer.emplace(scenario_.sensors.barometer, scenario_.simulation.dt_s,
                          barometer_stream(scenario_.simulation.seed, i));
    }
    if (scenario_.planner.kind == PlannerKind::brhs) {
      u.planner.emplace(planner::LocalPathPlanner(scenario_.planner.local, glide_));
    }
    // Already flying at the start, its navigation knows the wind where it is
    // (ground velocity less air velocity) before the first step measures it.
    const GliderState& g = gliders_[i];
    u.autopilot.measured_wind_at_start(wind_.at(g.x_m, g.y_m, g.z_m, time_s()));
  }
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
  RunSummary summary = summarize(wall_s);  // before the log moves out
  return result_of(std::move(summary), recorder_.take());
}

// 1. sense: the autopilots' reports, from the truth at t_k.
void Engine::sense() {
  const double t = time_s();
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    const GliderState& g = gliders_[i];
    Uav& u = uavs_[i];
    u.report = planner::UavReport{u.id, t, Vec3(g.x_m, g.y_m, g.z_m), g.heading_rad, !u.failed};
    if (u.failed) continue;
    // Its own circles give it the wind (belief, shared), logged against the truth.
    const bool circling = u.autopilot.mode() == FlightMode::climb || u.autopilot.mode() == FlightMode::hold;
    if (const auto w = u.wind_estimator->add({t, Vec2(g.x_m, g.y_m), g.heading_rad}, circling)) {
      belief_.wind_estimated(u.id, t, w->wind_mps);
      wind_believed_ = true;
      const Vec2 truth = wind_.mean_at(g.z_m);
      recorder_.add(WindEstimatedEvent{t, u.id, w->wind_mps.x(), w->wind_mps.y(), w->circles,
                                       truth.x(), truth.y(), (w->wind_mps - truth).norm()});
    }
  }
  // Each UAV flies with its own estimate, or the team's before it has one.
  if (!wind_believed_) return;
  for (Uav& u : uavs_) {
    if (!u.failed) u.autopilot.set_wind_estimate(belief_.wind().for_uav(u.id));
  }
}

// 2. detect: every UAV's Algorithm 1 on its own altitude (the truth, or its
// altimeter's samples), except while it circles in a thermal (a climb there is
// exploitation, not a pass). An altimeter runs whatever the mode.
void Engine::detect() {
  const double sink = scenario_.glider.sink_rate_mps();
  for (Uav& u : uavs_) {
    if (u.failed) continue;
    const std::optional<thermals::AltitudeSample> sample = detector_sample(u);
    if (sample) u.sensed = sensed_after(u.sensed, *sample);
    if (u.autopilot.mode() == FlightMode::climb) {
      u.detector.reset();
      continue;
    }
    if (!sample) continue;
    if (std::optional<thermals::Pass> pass = u.detector.step(*sample)) {
      detections_.push_back({u.id, std::move(*pass), sink, belief_.wind().for_uav(u.id)});
    }
  }
}

// 3. learn: the tick's detections become shared belief (SharedBelief), each
// update scored against the truth and logged; beliefs merged into one are one
// thermal in every UAV's plan from now on.
void Engine::learn() {
  const double t = time_s();
  std::vector<planner::UavReport> reports;  // where the detecting UAVs are (only then needed)
  if (!detections_.empty()) {
    for (const Uav& u : uavs_) reports.push_back(u.report);
  }
  const planner::SharedBelief::Learnt learnt = belief_.learn(t, detections_, reports);
  detections_.clear();
  for (const planner::ThermalUpdate& u : learnt.updates) {
    const BeliefScorer::Scored scored = scorer_.score(u);
    recorder_.add(scored.detected);
    if (scored.identified) recorder_.add(*scored.identified);
  }
  for (const planner::ThermalMerge& m : learnt.merged) {
    for (Uav& u : uavs_) u.autopilot.rename_thermal(m.absorbed, m.thermal.id);
    const planner::BelievedThermal& b = m.thermal;
    const Vec2 c = b.centre_at(t);
    recorder_.add(ThermalMergedEvent{t, m.absorbed, b.id, b.passes, b.identified, c.x(), c.y(), b.strength_mps, b.radius_m,
                                     b.drift_mps.x(), b.drift_mps.y()});
  }
  for (const ThermalId gone : learnt.forgotten) recorder_.add(ThermalForgottenEvent{t, gone});
  for (const ThermalId id : learnt.points_expired) recorder_.add(ThermalPointsExpiredEvent{t, id});
}

// 4. plan: the planning round (planning_round.hpp).
void Engine::plan() { planning_.run(tick_, time_s()); }

// 5. control: each autopilot's command for this step, then the Thermal
// Manager's vertical rule in flight (planner::held_climbs).
void Engine::control() {
  const double t = time_s();
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    gate_thermal_entry(i);
    AutopilotOutput out = uavs_[i].autopilot.update(t, gliders_[i]);
    commands_[i] = out.command;
    on_autopilot_events(i, out);
  }
  hold_stacked_climbers();
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    if (overrides_[i] && !uavs_[i].failed) commands_[i] = *overrides_[i];
    overrides_[i].reset();
  }
}

// The Thermal Manager lets no UAV into a thermal where another circles within
// the vertical minimum of it (paper §V; d_safety counts too), or below it within
// the climb stack's vertical gap: the slots were
// planned, but a climber held by the stack, or a UAV whose maneuvers kept an old
// plan, can be where no slot put it. The gate is read as the UAV's autopilot
// steps, so a UAV that entered earlier in the tick counts.
void Engine::gate_thermal_entry(std::size_t i) {
  Uav& u = uavs_[i];
  // A hold that ends in this step goes on to the entry after it in the same step
  // (a slot's wait, on a circle that may reach the thermal's): the gate is the entry's.
  const planner::Waypoint* w = u.autopilot.entry_ahead();
  if (u.failed || w == nullptr) {
    u.autopilot.gate_entry(std::nullopt);
    return;
  }
  // Closed by the climber nearest to it (where it circles) that it would meet:
  // within the vertical minimum either way, or below it by less than the stack's
  // vertical gap (entering above, it would hold that climber level, and sinking
  // while it finds the core, come down onto it before it could make way).
  std::optional<EntryGate> gate;
  const Vec2 here(gliders_[i].x_m, gliders_[i].y_m);
  for (std::size_t k = 0; k < uavs_.size(); ++k) {
    if (k == i || uavs_[k].failed) continue;
    const std::optional<ClimbState> climb = uavs_[k].autopilot.climb_state();
    const double above_m = gliders_[i].z_m - gliders_[k].z_m;  // this UAV over the climber
    if (!climb || climb->thermal != w->thermal || !stack_rule_.bars_entry(above_m)) continue;
    const std::optional<planner::Circling> circle = uavs_[k].autopilot.circling(time_s());
    if (!circle) continue;
    if (!gate || (circle->centre_m - here).norm() < (gate->climber_centre_m - here).norm()) {
      gate = EntryGate{scenario_.separation.minima.horizontal_m, circle->centre_m, circle->largest_radius_m()};
    }
  }
  u.autopilot.gate_entry(gate);
}

void Engine::override_command(std::size_t uav, GliderCommand command) {
  if (uav >= uavs_.size()) throw std::out_of_range("override_command: no UAV " + std::to_string(uav));
  if (!std::isfinite(command.bank_rad)) throw std::invalid_argument("override_command: the bank is not finite");
  const double limit = scenario_.glider.max_bank_rad;
  command.bank_rad = std::clamp(command.bank_rad, -limit, limit);
  if (command.vertical == VerticalMode::frozen) {
    throw std::invalid_argument("override_command: frozen is the engine's, for UAVs out of the mission");
  }
  overrides_[uav] = command;
}

void Engine::set_external_plan(std::size_t uav, std::vector<planner::Waypoint> waypoints) {
  if (uav >= uavs_.size()) throw std::out_of_range("set_external_plan: no UAV " + std::to_string(uav));
  check_external_waypoints(waypoints);
  Uav& u = uavs_[uav];
  u.external = true;
  if (u.failed) return;
  const GliderState& g = gliders_[uav];
  planner::FlightPlan plan;
  plan.uav = u.id;
  plan.created_s = time_s();
  plan.kind = planner::PlanKind::multi;
  planner::Waypoint start;
  start.kind = planner::WaypointKind::start;
  start.position_m = Vec3(g.x_m, g.y_m, g.z_m);
  start.reference_time_s = time_s();
  plan.waypoints.push_back(start);
  plan.waypoints.insert(plan.waypoints.end(), waypoints.begin(), waypoints.end());
  recorder_.plan(plan, u.autopilot.plan());
  u.autopilot.set_plan(std::move(plan), g);
}

RunResult Engine::result() const {
  const StageProfile stages = profile();
  return result_of(summarize(stages.total_s()), recorder_.log());
}

RunResult Engine::result_of(RunSummary summary, RunLog log) const {
  RunResult result;
  result.summary = std::move(summary);
  result.log = std::move(log);
  result.points.assign(belief_.points().all().begin(), belief_.points().all().end());
  result.thermals = field_.ever_lived();
  result.profile = profile();
  return result;
}

void Engine::hold_stacked_climbers() {
  const bool anyone_climbing = std::any_of(commands_.begin(), commands_.end(), [](const GliderCommand& c) {
    return c.vertical == VerticalMode::thermal_climb;
  });
  if (!anyone_climbing) {  // nobody to hold (most ticks): only release those held
    for (Uav& u : uavs_) {
      u.climb_held = false;
      u.autopilot.hold_climb(false);
    }
    return;
  }
  std::vector<planner::StackedUav> stack;
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    const std::optional<ClimbState> climb = uavs_[i].autopilot.climb_state();
    const std::optional<planner::Circling> circle = uavs_[i].autopilot.circling(time_s());
    const GliderState& g = gliders_[i];
    planner::StackedUav& s = stack.emplace_back();
    s.uav = uavs_[i].id;
    s.active = !uavs_[i].failed;
    s.climbing = commands_[i].vertical == VerticalMode::thermal_climb;
    s.circling_in = climb ? climb->thermal : ThermalId::none();
    s.climb_age_s = climb ? time_s() - climb->entry_s : 0.0;
    const planner::Waypoint* entry = uavs_[i].autopilot.entry_ahead();
    s.entering = entry != nullptr ? entry->thermal : ThermalId::none();
    s.position_m = Vec3(g.x_m, g.y_m, g.z_m);
    s.climb_rate_mps = account_.tally(i).smoothed_climb_rate_mps;
    if (circle) {
      s.orbit_centre_m = circle->centre_m;
      s.orbit_radius_m = circle->radius_m;
    }
  }
  const std::vector<std::optional<planner::HeldClimb>> held = planner::held_climbs(stack, stack_rule_);
  const std::vector<bool> making_way = planner::climbs_making_way(stack, held, stack_rule_);
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    Uav& u = uavs_[i];
    if (making_way[i]) u.autopilot.make_way();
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
    } else if (e.kind == AutopilotEventKind::climb_stalled || e.kind == AutopilotEventKind::made_way ||
               (e.kind == AutopilotEventKind::waypoint_reached &&
                e.waypoint.kind == planner::WaypointKind::thermal_exit)) {
      const bool stalled = e.kind == AutopilotEventKind::climb_stalled;
      recorder_.add(ThermalExitedEvent{t, u.id, thermal, g.z_m, g.z_m - u.climb_entry_z_m, stalled});
      if (stalled) belief_.thermal_manager().climb_stalled(thermal, g.z_m, e.lost);
      if (e.centred_m) belief_.thermal_manager().centred(thermal, t, *e.centred_m, scenario_.detection.centring_sigma_m);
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
  for (const AreaExitEvent& e : area_watch_.check(time_s(), gliders_, uavs_)) recorder_.add(e);
  visit_points();
  check_end();
}

// Visits: UAVs in ascending id, so the lowest id within reach is the visitor.
void Engine::visit_points() {
  const double t = time_s();
  for (std::size_t i = 0; i < uavs_.size() && belief_.any_open(); ++i) {
    if (uavs_[i].failed) continue;
    const GliderState& g = gliders_[i];
    for (const planner::MissionPoint& p :
         belief_.visit(t, uavs_[i].id, Vec2(g.x_m, g.y_m), scenario_.pois.visit_radius_m)) {
      if (p.kind == planner::PointKind::poi) {
        account_.poi_visited(i, t);
        recorder_.add(PoiVisitedEvent{t, uavs_[i].id, p.id, g.x_m, g.y_m, g.z_m});
      } else {
        recorder_.add(ThermalPointVisitedEvent{t, uavs_[i].id, p.id, p.thermal, p.sequence, g.x_m, g.y_m, g.z_m});
      }
    }
  }
}

void Engine::check_end() {
  if (belief_.points().unvisited_pois() == 0) {
    end_reason_ = EndReason::all_pois_visited;
  } else if (active_count(uavs_) == 0) {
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
  belief_.release(u.id);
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

// Which land-outs and excursions nothing could have avoided, judged from each
// UAV's start on the truth (landout_review.hpp, excursion_review.hpp).
void Engine::review_unavoidable(RunSummary& s) const {
  const planner::PlanarBounds area = scenario_.environment.area();
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    const GliderState& start = scenario_.uav_starts[i];
    s.landouts_unavoidable +=
        uavs_[i].failed && !lift_in_reach(start, 0.0, field_.ever_lived(), scenario_.glider, wind_);
    s.excursions_unavoidable +=
        area_watch_.has_left(i) && excursion_forced(start, area, wind_.mean_at(start.z_m), scenario_.glider);
  }
}

RunSummary Engine::summarize(double wall_s) const {
  RunSummary s;
  s.pois_total = static_cast<std::int64_t>(scenario_.poi_positions.size());
  s.pois_visited = s.pois_total - static_cast<std::int64_t>(belief_.points().unvisited_pois());
  s.uavs = static_cast<std::int64_t>(uavs_.size());
  s.uavs_failed = s.uavs - static_cast<std::int64_t>(active_count(uavs_));
  review_unavoidable(s);
  s.mission_complete = belief_.points().unvisited_pois() == 0 && s.uavs_failed == 0;
  s.elapsed_s = belief_.points().unvisited_pois() == 0 ? account_.last_visit_s() : time_s();
  s.detections = scorer_.detections();
  s.thermals_detected = scorer_.thermals_detected();
  s.thermals_identified = scorer_.thermals_identified();
  s.false_detections = scorer_.false_detections();
  s.thermal_climbs = thermal_climbs_;
  const PlanningStats& planning = planning_.stats();
  s.conflicts_detected = planning.conflicts_detected;
  s.rrt_calls = planning.rrt_calls;
  s.rrt_failures = planning.rrt_failures;
  s.rrt_fallbacks = planning.rrt_fallbacks;
  s.separation_losses = separation_.losses();
  s.closest_approach_m = separation_.closest_approach_m();
  s.area_excursions = area_watch_.excursions();
  s.max_excursion_m = area_watch_.farthest_m();
  const auto& winds = recorder_.log().events.of<WindEstimatedEvent>();
  s.wind_estimates = static_cast<std::int64_t>(winds.size());
  double error_sum = 0.0;
  for (const WindEstimatedEvent& w : winds) error_sum += w.error_mps;
  s.wind_estimate_error_mps =
      winds.empty() ? std::numeric_limits<double>::quiet_NaN() : error_sum / static_cast<double>(winds.size());
  s.planner_calls = static_cast<std::int64_t>(planning.planner_us.size());
  if (!planning.planner_us.empty()) {
    s.planner_median_us = median(planning.planner_us);
    s.planner_p99_us = quantile(planning.planner_us, 0.99);
  }
  const auto& assignments = recorder_.log().events.of<AssignmentEvent>();
  s.reassignments = std::count_if(assignments.begin(), assignments.end(), [](const AssignmentEvent& a) {
    return a.decision == planner::AssignmentDecision::Kind::reassigned;
  });
  s.thermal_beliefs = belief_.thermal_manager().created();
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
