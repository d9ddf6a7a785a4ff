#pragma once
/// @file
/// One UAV's side of the simulation, in one record: what it reports, detects
/// and flies, and the bookkeeping its blocks keep between ticks. Its true state
/// (GliderState) and this step's command are not here: the engine keeps every
/// UAV's in two arrays (hot state), which the integrator steps together.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "soarsim/common/ids.hpp"
#include "soarsim/planner/conflict.hpp"
#include "soarsim/planner/conflict_resolver.hpp"
#include "soarsim/planner/cooperative_planner.hpp"
#include "soarsim/planner/local_path_planner.hpp"
#include "soarsim/planner/points.hpp"
#include "soarsim/sim/altimeter.hpp"
#include "soarsim/sim/autopilot.hpp"
#include "soarsim/sim/schedule.hpp"
#include "soarsim/thermals/detector.hpp"
#include "soarsim/thermals/wind_estimator.hpp"

namespace soarsim::sim {

/// What a UAV's detector last read: its altimeter's altitude (the truth without
/// one) and the climb rate between its last two readings.
struct SensedAltitude {
  double t_s = 0.0;
  double altitude_m = 0.0;
  double climb_rate_mps = 0.0;
  std::int64_t readings = 0;  ///< how many so far (the rate is 0 until two)
};

struct Uav {
  Uav(UavId uav_id, const Autopilot& uav_autopilot, const thermals::ThermalDetector& uav_detector,
      const Schedule& uav_planner_schedule)
      : id(uav_id), autopilot(uav_autopilot), detector(uav_detector), planner_schedule(uav_planner_schedule) {}

  UavId id;
  bool failed = false;            ///< below its minimum altitude: out of the mission
  planner::UavReport report;      ///< its state as sensed this tick
  Autopilot autopilot;
  thermals::ThermalDetector detector;
  std::optional<Barometer> barometer;  ///< what the detector reads, if enabled (else the truth)
  std::optional<thermals::WindEstimator> wind_estimator;  ///< the wind from its own circles
  std::optional<planner::CooperativePlanner> planner;  ///< BRHS; none with the nearest-first baseline
  Schedule planner_schedule;
  bool infeasible = false;        ///< its last plan was infeasible (logged once per episode)
  planner::Trajectory maneuver_path;  ///< the deconfliction maneuver it flies, if any
  /// The thermals believed when that maneuver was planned: the lift its altitudes include.
  std::vector<planner::BelievedThermal> maneuver_thermals;
  bool climb_held = false;        ///< its climb is held level below another UAV
  double deferred_since_s = -1.0; ///< a new plan waiting since (turns_into_traffic), or < 0
  double climb_entry_z_m = 0.0;   ///< altitude at its last climb start
  std::int64_t last_logged_tick = -1;
  bool external = false;          ///< flies plans from outside (Engine::set_external_plan)
  SensedAltitude sensed;          ///< its detector's last altitude reading

  /// What conflict resolution needs to know of it.
  planner::TrafficActivity activity(double t_s) const;
};

/// How many UAVs are still in the mission.
std::size_t active_count(std::span<const Uav> uavs);

/// The UAV's path over horizon_s on a 1 s grid from its report: the rest of its
/// maneuver (if it flies one), then its plan from where the maneuver ends,
/// gliding through the lift believed_lift says (none if empty).
planner::PredictedPath predicted_path(const Uav& uav, const planner::GlidePerformance& glide,
                                      double horizon_s, const planner::BelievedLift& believed_lift = {});

/// How far its variometer (Autopilot::vertical_rate_mps) is from the vertical
/// rate path predicts over its first step, less floor_mps (what predictions miss
/// by anyway), signed; 0 within the floor or for a path of one sample. Gliding,
/// that is air nobody believes in; climbing, a climb whose lift is failing now
/// (a climb is predicted at its rate over the last stall window).
double vertical_doubt_mps(const Uav& uav, const planner::PredictedPath& path, double floor_mps);

}  // namespace soarsim::sim
