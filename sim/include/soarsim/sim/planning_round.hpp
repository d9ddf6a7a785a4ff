#pragma once
/// @file
/// The plan stage's work (paper §III, Fig. 2, and §V). Every UAV whose planner
/// is due (and that is not flying a maneuver) plans from one snapshot of the
/// shared belief; then, in ascending id, the Point Assigner and the Thermal
/// Manager arbitrate and the plans go to the autopilots, except a plan that
/// would turn its UAV into traffic too close to resolve, which waits; then every
/// UAV's path is predicted and each group in conflict gets flyable maneuvers
/// (planner::ConflictResolver) that its autopilots fly first. With the
/// nearest-first baseline each due UAV flies to its nearest unreserved PoI.

#include <cstdint>
#include <optional>
#include <vector>

#include "soarsim/planner/conflict_resolver.hpp"
#include "soarsim/planner/local_path_planner.hpp"
#include "soarsim/planner/shared_belief.hpp"
#include "soarsim/sim/glider.hpp"
#include "soarsim/sim/run_recorder.hpp"
#include "soarsim/sim/scenario.hpp"
#include "soarsim/sim/uav.hpp"

namespace soarsim::sim {

class CycleClock;

/// What the rounds did, for the summary.
struct PlanningStats {
  std::vector<double> planner_us;      ///< wall time of every Local Path Planner call (wall clock)
  std::int64_t conflicts_detected = 0;  ///< predicted conflicts in the groups resolved
  std::int64_t rrt_calls = 0;           ///< deconfliction planner calls
  std::int64_t rrt_failures = 0;        ///< groups not solved (fallbacks included)
  std::int64_t rrt_fallbacks = 0;       ///< ... of which flew the safe fallback
};

class PlanningRound {
 public:
  /// Works on the engine's UAVs, gliders (truth at the round's time: the UAVs'
  /// own states), shared belief and log; clock measures wall time only.
  PlanningRound(const Scenario& scenario, const planner::GlidePerformance& glide, std::vector<Uav>& uavs,
                const std::vector<GliderState>& gliders, planner::SharedBelief& belief,
                RunRecorder& recorder, const CycleClock& clock);

  /// The round at tick (time t_s), if any UAV's planner is due.
  void run(std::int64_t tick, double t_s);
  const PlanningStats& stats() const { return stats_; }

 private:
  void plan_nearest_first(double t_s, const std::vector<std::size_t>& due);
  void plan_cooperatively(double t_s, const std::vector<std::size_t>& due);
  planner::PlannerView view_of(double t_s, std::size_t uav) const;
  /// Where every climb in progress circles at t_s, as its UAV reports it.
  void report_climb_circles(double t_s);
  void note_feasibility(double t_s, std::size_t uav, bool feasible);
  bool defer(double t_s, std::size_t uav, const planner::FlightPlan& plan);
  /// UAV i's path over plan_check_s, predicted once per round until its plan changes.
  const planner::PredictedPath& check_path(std::size_t i);
  /// The vertical air the team believes in (its thermals), for predicted paths.
  planner::BelievedLift believed_lift() const;
  /// Sets u's predicted path's vertical spreads from its doubt (vertical_doubt_mps), and returns that.
  double spread_by_doubt(planner::PredictedPath& path, const Uav& u) const;
  void resolve_conflicts(std::int64_t tick, double t_s);
  void apply(double t_s, const planner::GroupResolution& r, double wall_us);
  std::vector<Uav>& uavs() { return *uavs_; }
  const std::vector<Uav>& uavs() const { return *uavs_; }

  const Scenario* scenario_;
  planner::GlidePerformance glide_;
  planner::ConflictResolver resolver_;
  std::vector<Uav>* uavs_;
  const std::vector<GliderState>* gliders_;
  planner::SharedBelief* belief_;
  RunRecorder* recorder_;
  const CycleClock* clock_;
  PlanningStats stats_;
  std::vector<std::optional<planner::PredictedPath>> check_paths_;  ///< this round's, per UAV
  std::vector<planner::ClimbCircle> climb_circles_;                 ///< this round's (report_climb_circles)
};

}  // namespace soarsim::sim
