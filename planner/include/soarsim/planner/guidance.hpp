#pragma once
/// @file
/// The autopilot's guidance parameters (paper §III, Fig. 2; models.md §3), in
/// planner/ so that the autopilot that flies a plan (sim::Autopilot) and the
/// prediction of how it will fly it (planner::predict_path) read one struct:
/// where a waypoint counts as reached, the circle flown in thermals and holds.

namespace soarsim::planner {

/// How the autopilot flies a flight plan. Defaults: Table I and our tuning.
struct GuidanceParams {
  double waypoint_radius_m = 30.0;          ///< a waypoint is reached this close (horizontal)
  double orbit_radius_m = 40.0;             ///< circling radius in thermals and holds
  double exit_altitude_tolerance_m = 10.0;  ///< a thermal exit is reached this far below its altitude
  double heading_gain_per_s = 1.0;          ///< turn-rate command per radian of heading error
  double line_gain_per_m = 0.05;            ///< straight-line vector field: convergence gain
  double line_approach_rad = 1.0472;        ///< ... and the course far from the line (60 deg)
  double orbit_gain = 2.0;                  ///< vector-field convergence gain
  double stall_window_s = 40.0;             ///< a climb that gains less than stall_min_gain_m ...
  double stall_min_gain_m = 5.0;            ///< ... in stall_window_s is abandoned
  double centring_gain = 0.5;               ///< part of the way moved each orbit (0: none)
  /// Each orbit's shift, divided by the orbit's duration, also adds this part to a
  /// drift the circle follows: an error in the believed drift would otherwise
  /// keep the circle off the core (0: none).
  double centring_drift_gain = 0.25;
  double search_growth_mps = 1.5;           ///< search circle radius growth
  double search_radius_m = 300.0;           ///< largest search circle
  double search_lift_s = 1.0;               ///< climbing this long is lift found
  double search_timeout_s = 150.0;          ///< give up a search after this
};

}  // namespace soarsim::planner
