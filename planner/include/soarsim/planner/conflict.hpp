#pragma once
/// @file
/// Conflict detection (paper §V; models.md §4): each UAV is a cylinder;
/// separation is lost when two UAVs are closer than horizontal_m horizontally
/// and closer than vertical_m vertically at the same time. At each replanning
/// every UAV's path is predicted from its flight plan over a horizon, and the
/// pairs that would lose separation are conflicts. Two UAVs circling in the same
/// thermal are the Thermal Manager's: its vertical rules apply to them instead.

#include <algorithm>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "soarsim/common/geometry.hpp"
#include "soarsim/common/ids.hpp"
#include "soarsim/common/paper.hpp"
#include "soarsim/common/param.hpp"
#include "soarsim/planner/fence_guard.hpp"
#include "soarsim/planner/flight_plan.hpp"
#include "soarsim/planner/guidance.hpp"
#include "soarsim/planner/points.hpp"

namespace soarsim::planner {

struct GlidePerformance;

struct SeparationMinima {
  double horizontal_m = paper::kHorizontalSeparation_m;
  double vertical_m = paper::kVerticalSeparation_m;

  static constexpr auto params() {
    return std::tuple{
        param("horizontal_m", &SeparationMinima::horizontal_m, "m", ParamRange::closed(0.0, 1e5),
              "Table I: horizontal separation minimum"),
        param("vertical_m", &SeparationMinima::vertical_m, "m", ParamRange::closed(0.0, 1e5),
              "Table I: vertical separation minimum (lost only when both are)"),
    };
  }
};

/// Both distances below their minima at once (strictly).
bool separation_lost(const Vec3& a, const Vec3& b, const SeparationMinima& minima);

/// A UAV's state at one time.
struct TimedState {
  double t_s = 0.0;
  Vec3 position_m = Vec3::Zero();
  double heading_rad = 0.0;
  ThermalId climbing_in;  ///< circling in this thermal (predictions only)
  /// How far the altitude may be off, either way (predictions only):
  /// vertical_spread_m. Separation checks grow the vertical minimum by both
  /// states' spreads.
  double vertical_spread_m = 0.0;
};

using Trajectory = std::vector<TimedState>;

/// A UAV's expected path.
struct PredictedPath {
  UavId uav;
  Trajectory samples;  ///< every step_s, from now
};

/// The state on a trajectory at t_s (linear between samples; the last beyond it).
TimedState state_at(const Trajectory& trajectory, double t_s);

/// How far a UAV's predicted altitude may be off, either way, elapsed_s ahead,
/// when its variometer and its prediction disagree by doubt_mps now (lift or
/// sink nobody believes in): that rate, fading over doubt_s,
/// |doubt_mps| doubt_s (1 - exp(-elapsed_s / doubt_s)); 0 for doubt_s 0. Air that
/// surprised a glider now is likely to go on doing so for a while (a thermal
/// nobody has found is crossed in tens of seconds), but not for ever.
double vertical_spread_m(double doubt_mps, double doubt_s, double elapsed_s);

/// Sets every sample's vertical_spread_m, from the path's first time.
void spread_vertically(PredictedPath& path, double doubt_mps, double doubt_s);

/// The circle a UAV is flying (its autopilot's), for predictions: a circle
/// through the UAV's position would be wrong by up to a diameter, and a search
/// for lift flies a growing one.
struct Circling {
  Vec2 centre_m = Vec2::Zero();    ///< at t_s
  Vec2 drift_mps = Vec2::Zero();   ///< how the centre moves
  double t_s = 0.0;
  double radius_m = 0.0;           ///< at t_s
  double growth_mps = 0.0;         ///< radius growth (a search) ...
  double max_radius_m = 0.0;       ///< ... up to this
  double direction = 1.0;          ///< +1 anticlockwise, -1 clockwise
  /// How fast a climb on this circle is rising now, as its autopilot measures it
  /// (a UAV still searching for the core, or off it, sinks); none: the glider's
  /// climb rate. Predicted for as long as this circle lasts.
  std::optional<double> vertical_mps;

  /// The largest the circle gets: a search's grown one, or its radius.
  double largest_radius_m() const { return std::max(radius_m, max_radius_m); }
};

/// The path a UAV flies along its plan over horizon_s, every step_s, as its
/// autopilot flies it (`guidance`: the autopilot's own parameters): turns toward
/// each waypoint at up to the orbit's turn rate (airspeed / orbit_radius_m),
/// reaches a waypoint within waypoint_radius_m and a thermal's entry within
/// orbit_radius_m, glides at the glide slope, circles and climbs in thermals,
/// holds. Every step is an exact constant-turn-rate arc (arc.hpp). It starts at
/// waypoint `first` (the autopilot's active one; 1 skips the start). With
/// `circling`, the circle being flown now is followed (until the climb or hold
/// ends) instead of one through the UAV's position.
///
/// In a wind (`wind_mps`, the wind its autopilot flies with) the path is over the
/// ground: along a leg it flies each course with its wind correction angle and
/// moves at its ground velocity; in a climb or a hold near a thermal its circle
/// is flown in the air carried with the thermal's drift (the waypoint's), a
/// trochoid over the ground; at the end of the plan it circles where it is.
///
/// With `believed_lift` (the vertical air the UAV believes in at a point and
/// time), a UAV that glides or holds rises and sinks with it, as the autopilot
/// will fly it and as deconfliction maneuvers are planned; a climb's own rate is
/// the glider's.
///
/// With `fence` (the autopilot's FenceGuard, copied as it is now), every step
/// outside a climb is flown as the guard lets the autopilot fly it: near the
/// area's edge the escape turn it forces, which may be the long way round, is
/// what the UAV will really do.
using BelievedLift = std::function<double(const Vec2& position_m, double t_s)>;
PredictedPath predict_path(const UavReport& uav, const FlightPlan& plan,
                           const GlidePerformance& glider, const GuidanceParams& guidance,
                           double horizon_s, double step_s, std::size_t first = 1,
                           const std::optional<Circling>& circling = std::nullopt,
                           const Vec2& wind_mps = Vec2::Zero(), const BelievedLift& believed_lift = {},
                           const std::optional<FenceGuard>& fence = std::nullopt);

struct Conflict {
  UavId a, b;             ///< a < b
  double t_s = 0.0;       ///< first predicted loss
  double horizontal_m = 0.0;
  double vertical_m = 0.0;
};

/// Every pair that loses separation (the first time for each pair), in order of (a, b);
/// the vertical minimum grows by both samples' vertical spreads. Two UAVs
/// predicted in the same thermal follow the Thermal Manager's rule instead: its
/// d_safety (thermal_vertical_m; 0: never) is their vertical minimum, which
/// catches a climb that fell behind its slot.
std::vector<Conflict> find_conflicts(std::span<const PredictedPath> paths,
                                     const SeparationMinima& minima,
                                     double thermal_vertical_m = 0.0);

/// Whether path conflicts with any of others (the rules of find_conflicts; the
/// others' conflicts among themselves are not looked for).
bool conflicts_with_any(const PredictedPath& path, std::span<const PredictedPath> others,
                        const SeparationMinima& minima, double thermal_vertical_m = 0.0);

/// Groups of UAVs linked by conflicts (each sorted, groups by their first UAV).
std::vector<std::vector<UavId>> conflict_groups(std::span<const Conflict> conflicts);

}  // namespace soarsim::planner
