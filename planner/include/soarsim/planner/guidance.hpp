#pragma once
/// @file
/// The autopilot's guidance parameters (paper §III, Fig. 2; models.md §3), in
/// planner/ so that the autopilot that flies a plan (sim::Autopilot) and the
/// prediction of how it will fly it (planner::predict_path) read one struct:
/// where a waypoint counts as reached, the circle flown in thermals and holds.

#include <algorithm>
#include <tuple>

#include "soarsim/common/param.hpp"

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

  /// orbit_radius_m is at least the glider's turn radius, search_radius_m at least
  /// orbit_radius_m: the scenario reader checks both.
  static constexpr auto params() {
    using P = GuidanceParams;
    using R = ParamRange;
    return std::tuple{
        param("waypoint_radius_m", &P::waypoint_radius_m, "m", R::open_closed(0.0, 10000.0),
              "a waypoint is reached this close, horizontally (the authors' value)"),
        param("orbit_radius_m", &P::orbit_radius_m, "m", R::closed(0.0, 10000.0),
              "circling radius in thermals and holds; at least the turn radius at `max_bank_rad`"),
        param("exit_altitude_tolerance_m", &P::exit_altitude_tolerance_m, "m", R::closed(0.0, 1000.0),
              "a thermal exit is reached this far below its altitude (the authors' value)"),
        param("heading_gain_per_s", &P::heading_gain_per_s, "1/s", R::open_closed(0.0, 100.0),
              "turn-rate command per radian of heading error"),
        param("orbit_gain", &P::orbit_gain, "", R::open_closed(0.0, 100.0),
              "convergence gain of the orbit vector field"),
        param("line_gain_per_m", &P::line_gain_per_m, "1/m", R::open_closed(0.0, 10.0),
              "straight-line vector field for legs between waypoints: convergence gain"),
        param("line_approach_rad", &P::line_approach_rad, "rad", R::open_closed(0.0, 1.5707963),
              "... and the course flown far from the line (60 degrees)"),
        param("stall_window_s", &P::stall_window_s, "s", R::open_closed(0.0, 1e5),
              "a climb that gains less than `stall_min_gain_m` in this long is abandoned"),
        param("stall_min_gain_m", &P::stall_min_gain_m, "m", R::closed(0.0, 1e4),
              "... the gain it must reach"),
        param("centring_gain", &P::centring_gain, "", R::closed(0.0, 1.0),
              "each orbit in a thermal moves this part of the way toward the lift-weighted "
              "centroid (0: off)"),
        param("centring_drift_gain", &P::centring_drift_gain, "", R::closed(0.0, 1.0),
              "... and adds this part of that shift per second of orbit to a drift the circle "
              "follows, so an error in the believed drift does not keep it off the core (0: off)"),
        param("search_growth_mps", &P::search_growth_mps, "m/s", R::closed(0.0, 100.0),
              "no lift on the first orbit: the circle grows outward this fast ..."),
        param("search_radius_m", &P::search_radius_m, "m", R::closed(0.0, 1e4),
              "... up to this radius (at least `orbit_radius_m`) ..."),
        param("search_timeout_s", &P::search_timeout_s, "s", R::closed(0.0, 1e4),
              "... for at most this long"),
        param("search_lift_s", &P::search_lift_s, "s", R::closed(0.0, 600.0),
              "climbing this long in the search is lift found"),
    };
  }
};

/// The circle a hold is flown on, for the autopilot and for the prediction of
/// its path: the orbit in still air; in a wind the orbit or, if wider, the
/// circle whose downwind side (ground speed airspeed + wind) needs 1/1.2 of the
/// tightest turn's lateral acceleration (g tan(max bank)).
inline double hold_radius_m(double orbit_radius_m, double airspeed_mps, double wind_speed_mps,
                            double max_lateral_acceleration_mps2) {
  if (wind_speed_mps == 0.0) return orbit_radius_m;
  const double fastest = airspeed_mps + wind_speed_mps;
  return std::max(orbit_radius_m, 1.2 * fastest * fastest / max_lateral_acceleration_mps2);
}

}  // namespace soarsim::planner
