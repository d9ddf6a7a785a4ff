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
///                 sample (not while circling in a thermal): the true altitude,
///                 or with sensors.barometer its altimeter's, when one is due
///                 (altimeter.hpp);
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
/// detectors every tick (or every altimeter sample), the logger every output.log_period_s.
///
/// The mission ends when every PoI is visited (elapsed time = the last visit),
/// when every UAV has failed, or at simulation.duration_limit_s.

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "soarsim/planner/shared_belief.hpp"
#include "soarsim/planner/flight_plan.hpp"
#include "soarsim/planner/point_assigner.hpp"
#include "soarsim/planner/points.hpp"
#include "soarsim/planner/thermal_access.hpp"
#include "soarsim/planner/thermal_manager.hpp"
#include "soarsim/sim/autopilot.hpp"
#include "soarsim/sim/belief_scoring.hpp"
#include "soarsim/sim/glider.hpp"
#include "soarsim/sim/glider_integrator.hpp"
#include "soarsim/sim/mission_account.hpp"
#include "soarsim/sim/planning_round.hpp"
#include "soarsim/sim/profile.hpp"
#include "soarsim/sim/run_log.hpp"
#include "soarsim/sim/run_recorder.hpp"
#include "soarsim/sim/scenario.hpp"
#include "soarsim/sim/schedule.hpp"
#include "soarsim/sim/summary.hpp"
#include "soarsim/sim/uav.hpp"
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

/// The tick and its stages; each stage hands its work to one owner: the UAVs'
/// own blocks (Uav), the shared belief (ThermalManager, MissionPoints,
/// PointAssigner), conflict resolution (planner::ConflictResolver), the books
/// (MissionAccount, SeparationMonitor, BeliefScorer) and the log (RunRecorder).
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
  /// The commands flown over the last step (each UAV's bank and vertical mode).
  const std::vector<GliderCommand>& commands() const { return commands_; }
  const planner::MissionPoints& points() const { return belief_.points(); }
  const planner::ThermalManager& thermal_manager() const { return belief_.thermal_manager(); }
  const Autopilot& autopilot(std::size_t uav) const { return uavs_[uav].autopilot; }
  // Control from outside (the Python module's Simulation, tests). These calls
  // are inputs, like the scenario: the same inputs at the same ticks give the
  // same run, byte for byte.

  /// The UAV flies command for the next step only, instead of its autopilot's
  /// (the bank limited to glider.max_bank_rad; a failed UAV stays frozen).
  /// @throws std::out_of_range for no such UAV, std::invalid_argument for a non-finite bank
  void override_command(std::size_t uav, GliderCommand command);
  /// The UAV flies these waypoints from now on (after any deconfliction
  /// maneuver it is flying: conflict resolution still protects it), and its own
  /// planner no longer plans for it. waypoints[0] need not be its position: the
  /// plan starts where it is. @throws std::out_of_range, std::invalid_argument
  /// (none, a non-finite position, an exit not after an entry of the same thermal)
  void set_external_plan(std::size_t uav, std::vector<planner::Waypoint> waypoints);
  bool externally_planned(std::size_t uav) const { return uavs_.at(uav).external; }
  bool uav_failed(std::size_t uav) const { return uavs_.at(uav).failed; }

  /// What a UAV's detector last read (SensedAltitude).
  SensedAltitude sensed(std::size_t uav) const { return uavs_.at(uav).sensed; }

  /// The run so far (the log copied, the summary as if it ended now); after
  /// finished(), what run() would have returned.
  RunResult result() const;

  /// Wall time per stage so far.
  StageProfile profile() const;
  const RunLog& log() const { return recorder_.log(); }
  /// The true field (for tests and tools; nothing UAV-side reads it).
  const thermals::truth::ThermalField& field() const { return field_; }
  const thermals::truth::WindField& wind() const { return wind_; }

 private:
  void sense();
  void detect();
  void learn();
  void plan();
  void control();
  void integrate();
  void account();
  void log_tracks();

  void hold_stacked_climbers();
  void gate_thermal_entry(std::size_t uav);
  void on_autopilot_events(std::size_t uav, const AutopilotOutput& out);
  void visit_points();
  void check_end();
  void fail_uav(std::size_t uav);
  void record_track_sample(std::size_t uav);
  RunSummary summarize(double wall_s) const;
  void review_unavoidable(RunSummary& s) const;
  /// The result with this summary and log: the points and thermals as they are now.
  RunResult result_of(RunSummary summary, RunLog log) const;

  Scenario scenario_;
  std::unique_ptr<CycleClock> clock_;  ///< profiling only
  thermals::truth::ThermalField field_;  ///< truth: the thermals
  thermals::truth::WindField wind_;      ///< truth: the horizontal wind
  std::unique_ptr<AirSource> air_;       ///< the glider model's view of field_ and wind_
  GliderIntegrator integrator_;

  std::int64_t tick_ = 0;
  bool finished_ = false;
  bool wind_believed_ = false;  ///< some UAV has estimated the wind
  EndReason end_reason_ = EndReason::running;

  // Truth, hot: every glider's state and this step's command, integrated together.
  std::vector<GliderState> gliders_;
  std::vector<GliderState> previous_;  ///< the gliders at t_k, during account
  std::vector<GliderCommand> commands_;
  std::vector<std::optional<GliderCommand>> overrides_;  ///< from outside, for the next step

  // The UAVs' side, one record each (ascending id).
  std::vector<Uav> uavs_;
  std::vector<planner::DetectionReport> detections_;  ///< this tick's, until learnt

  planner::SharedBelief belief_;       ///< thermals, points to visit and who visits them
  planner::GlidePerformance glide_;    ///< the planners' view of the airframe
  planner::ClimbStackRule stack_rule_;  ///< the Thermal Manager's vertical rule in flight

  // The books.
  MissionAccount account_;
  SeparationMonitor separation_;
  AreaWatch area_watch_;
  BeliefScorer scorer_;
  std::int64_t thermal_climbs_ = 0;

  Schedule log_schedule_;
  RunRecorder recorder_;
  PlanningRound planning_;  ///< the plan stage's work
  std::array<std::uint64_t, kStageCount> stage_counts_{};
  std::int64_t ticks_ = 0;
};

}  // namespace soarsim::sim
