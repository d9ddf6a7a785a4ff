#pragma once
/// @file
/// The deterministic fixed-step engine. Simulated time only: the tick counter k
/// gives t = k dt; nothing in the model reads a clock.
///
/// One tick, from t_k to t_{k+1} = t_k + dt, runs these stages in order, each
/// timed into the StageProfile:
///
///   1. sense      every UAV reports its state (UavReport) from the truth at t_k;
///   2. detect     each UAV's Thermal Detector (Algorithm 1) takes its altitude
///                 sample (not while circling in a thermal);
///   3. learn      the Thermal Manager turns the tick's detections into shared
///                 belief (first detections, identifications, refinements), the
///                 Mission Planner adds thermal points for first detections,
///                 and expired belief is forgotten;
///   4. plan       the Local Path Planners due at tick k plan from the same
///                 snapshot of belief; then, in ascending UAV id, the Point
///                 Assigner and the Thermal Manager arbitrate (a UAV refused
///                 its point or its climb plans again against what is
///                 committed) and the plans go to the autopilots; then every
///                 UAV's path is predicted from its plan over the horizon and
///                 each group of UAVs in conflict gets flyable, collision-free
///                 maneuvers (RRT on OMPL) that their autopilots fly first;
///   5. control    each autopilot turns its plan and state into a command;
///   6. integrate  the true thermal field advances to t_k (births, deaths), then
///                 one fixed step of all gliders against it (ARKODE);
///   7. account    at t_{k+1}: distance flown, PoI visits (lowest id first),
///                 losses of separation in the simulated flight, failures below
///                 the minimum altitude, the end of the mission;
///   8. log        UAV tracks and true thermal centres when the log schedule is
///                 due at k+1.
///
/// Agents are scheduled (Schedule): planners every planner.period_s with an
/// offset (spread over the period per UAV when planner.stagger is set),
/// detectors every tick, the logger every output.log_period_s.
///
/// The mission ends when every PoI is visited (elapsed time = the last visit),
/// when every UAV has failed, or at simulation.duration_limit_s.

#include <array>
#include <memory>
#include <vector>

#include "soarsim/planner/cooperative_planner.hpp"
#include "soarsim/planner/flight_plan.hpp"
#include "soarsim/planner/point_assigner.hpp"
#include "soarsim/planner/points.hpp"
#include "soarsim/planner/thermal_manager.hpp"
#include "soarsim/thermals/detector.hpp"
#include "soarsim/sim/autopilot.hpp"
#include "soarsim/sim/glider.hpp"
#include "soarsim/sim/glider_integrator.hpp"
#include "soarsim/sim/profile.hpp"
#include "soarsim/sim/run_log.hpp"
#include "soarsim/sim/scenario.hpp"
#include "soarsim/sim/schedule.hpp"
#include "soarsim/sim/summary.hpp"
#include "soarsim/thermals/truth/field.hpp"

namespace soarsim::sim {

class CycleClock;

/// Everything a finished run produced.
struct RunResult {
  RunSummary summary;
  RunLog log;
  std::vector<planner::MissionPoint> points;  ///< every point at the end, visited or not
  std::vector<thermals::truth::Thermal> thermals;  ///< every thermal that lived (truth)
  StageProfile profile;
};

class Engine {
 public:
  /// @pre scenario is resolved (resolve_scenario).
  /// @throws std::invalid_argument if it is not.
  explicit Engine(Scenario scenario);
  ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  /// Runs one tick. @pre !finished()
  void step();
  bool finished() const { return finished_; }

  /// Steps until finished; the log and summary move out of the engine.
  RunResult run();

  std::int64_t tick() const { return tick_; }
  double time_s() const { return static_cast<double>(tick_) * scenario_.simulation.dt_s; }
  const Scenario& scenario() const { return scenario_; }
  const std::vector<GliderState>& gliders() const { return gliders_; }
  const planner::MissionPoints& points() const { return points_; }
  const planner::ThermalManager& thermal_manager() const { return thermal_manager_; }
  const Autopilot& autopilot(std::size_t uav) const { return autopilots_[uav]; }
  /// Wall time per stage so far.
  StageProfile profile() const;
  const RunLog& log() const { return log_; }
  /// The true field (for tests and tools; nothing UAV-side reads it).
  const thermals::truth::ThermalField& field() const { return field_; }

 private:
  void sense();
  void detect();
  void learn();
  void plan();
  void control();
  void stack_climbers();
  void integrate();
  void account();
  void log_tracks();

  void record_track_sample(std::size_t uav);
  void record_thermal_tracks();
  void record_field_events(const std::vector<thermals::truth::FieldEvent>& events);
  void record_thermal_update(const planner::ThermalUpdate& update);
  /// The true thermal nearest a believed centre at t_s (within 1.5 R + 20 m), or none.
  const thermals::truth::Thermal* truth_near(const Vec2& centre_m, double t_s) const;
  void record_autopilot_events(std::size_t uav, const AutopilotOutput& out);
  void plan_nearest_first(const std::vector<std::size_t>& due);
  void plan_cooperatively(const std::vector<std::size_t>& due);
  planner::PlannerView view_of(std::size_t uav) const;
  void record_plan(const planner::FlightPlan& plan);
  void record_commitment(std::size_t uav, const planner::Commitment& c);
  void forget_points(const std::vector<PointId>& ids);
  void expire_thermal_points(double t_s);
  void resolve_conflicts();
  /// Its path over horizon_s (0: the deconfliction horizon).
  planner::PredictedPath predicted_path(std::size_t uav, double horizon_s = 0.0) const;
  bool plan_turns_into_traffic(std::size_t uav, const planner::FlightPlan& plan);
  void count_separation_losses();
  void fail_uav(std::size_t uav);
  RunSummary summarize(double wall_s) const;

  Scenario scenario_;
  std::unique_ptr<CycleClock> clock_;  ///< profiling only
  thermals::truth::ThermalField field_;  ///< truth: the atmosphere
  std::unique_ptr<AirSource> air_;       ///< the glider model's view of field_
  GliderIntegrator integrator_;

  std::int64_t tick_ = 0;
  bool finished_ = false;
  std::string end_reason_;

  // Truth: the gliders as they are.
  std::vector<GliderState> gliders_;
  std::vector<GliderState> previous_;  ///< the gliders at t_k, during account
  std::vector<GliderCommand> commands_;
  std::vector<bool> failed_;

  // The UAVs' side: reports, autopilots, shared points.
  std::vector<planner::UavReport> reports_;
  std::vector<Autopilot> autopilots_;
  std::vector<thermals::ThermalDetector> detectors_;
  std::vector<planner::DetectionReport> detections_;  ///< this tick's, until learnt
  planner::ThermalManager thermal_manager_;
  planner::MissionPoints points_;
  planner::PointAssigner assigner_;
  std::vector<planner::CooperativePlanner> planners_;  ///< one per UAV (BRHS)
  std::vector<double> planner_us_;                     ///< wall time of every planner call
  std::vector<bool> infeasible_;                       ///< the UAV's last plan was infeasible
  planner::GlidePerformance glide_;                    ///< the planners' view of the airframe
  std::vector<planner::Trajectory> maneuver_paths_;    ///< per UAV, the maneuver it flies
  std::vector<bool> held_;  ///< per UAV, its climb is held level below another (stack_climbers)
  std::vector<bool> in_loss_;                          ///< per pair (i * n + j), losing separation
  std::int64_t conflicts_detected_ = 0;
  std::int64_t rrt_calls_ = 0;
  std::int64_t rrt_failures_ = 0;
  std::int64_t separation_losses_ = 0;

  std::vector<Schedule> planner_schedules_;  ///< one per UAV
  Schedule log_schedule_;

  // Accounting.
  std::vector<double> distance_m_;
  std::vector<double> climbing_s_;
  std::vector<double> gained_m_;
  std::vector<double> climb_rate_mps_;
  std::vector<double> smoothed_climb_rate_mps_;  ///< climb rate low-passed over about 5 s
  std::vector<std::int64_t> pois_visited_;
  std::vector<std::int64_t> last_logged_tick_;
  double min_altitude_m_ = 0.0;
  double last_visit_s_ = 0.0;
  std::vector<std::size_t> open_points_;  ///< indices of open points, ascending
  bool points_changed_ = true;
  std::vector<double> deferred_since_s_;  ///< per UAV: a new plan waiting since, or < 0
  double next_tp_expiry_s_ = std::numeric_limits<double>::infinity();  ///< of the open thermal points
  std::vector<std::int64_t> detected_truth_;    ///< true thermals detected (distinct)
  std::vector<std::int64_t> identified_truth_;  ///< true thermals identified (distinct)
  std::int64_t detection_count_ = 0;
  std::int64_t thermal_climbs_ = 0;
  std::vector<double> climb_entry_z_m_;  ///< per UAV, at its last climb start
  std::int64_t false_detections_ = 0;

  RunLog log_;
  std::array<std::uint64_t, kStageCount> stage_counts_{};
  std::int64_t ticks_ = 0;
};

}  // namespace soarsim::sim
