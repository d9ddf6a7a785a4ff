#pragma once
/// @file
/// The run's log as it is written: typed records from the blocks' messages
/// (plans, commitments, the true field's births and deaths, track samples).

#include <cstdint>
#include <vector>

#include "soarsim/planner/cooperative_planner.hpp"
#include "soarsim/planner/flight_plan.hpp"
#include "soarsim/sim/run_log.hpp"
#include "soarsim/thermals/truth/field.hpp"

namespace soarsim::sim {

class RunRecorder {
 public:
  explicit RunRecorder(std::size_t uavs);

  template <class R>
  void add(const R& event) {
    log_.events.add(event);
  }
  /// A track sample of uav at tick (at most one per tick).
  void track(std::size_t uav, std::int64_t tick, const TrackSample& sample);
  /// The living thermals' centres at t_s (truth).
  void thermal_tracks(const thermals::truth::ThermalField& field, double t_s);
  /// Births, deaths and skipped births of the true field.
  void field_events(const std::vector<thermals::truth::FieldEvent>& events);
  /// A new plan and its waypoints, unless it flies the same targets as `flown`.
  void plan(const planner::FlightPlan& plan, const planner::FlightPlan& flown);
  /// A commitment at t_s: its plan, the assigner's decisions (kept ones left out)
  /// and the Thermal Manager's waits, unless the plan has the targets of `flown`.
  void commitment(double t_s, UavId uav, const planner::Commitment& c, const planner::FlightPlan& flown);

  const RunLog& log() const { return log_; }
  RunLog take() { return std::move(log_); }

 private:
  RunLog log_;
  std::vector<std::int64_t> last_tick_;  ///< per UAV, the tick of its last track sample
};

}  // namespace soarsim::sim
