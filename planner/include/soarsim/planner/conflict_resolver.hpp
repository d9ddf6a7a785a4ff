#pragma once
/// @file
/// Conflict resolution in a planning round (paper §V): from every UAV's
/// predicted path, the groups of UAVs in conflict, and for each group who is
/// replanned, toward which goals, and the sequence of attempts on the
/// deconfliction planner (deconfliction.hpp). Also the check that keeps a new
/// plan from turning a UAV into traffic it could no longer avoid.
///
/// Conflicts are predicted, and resolved, with the separation minima grown by
/// buffers: predicted and flown paths differ by metres (turns begun late,
/// wind-up at waypoints), and a resolution that clears the minima by a few
/// metres would be lost in flight. Losses are counted at the minima.

#include <cstdint>
#include <optional>
#include <span>
#include <tuple>
#include <vector>

#include "soarsim/common/ids.hpp"
#include "soarsim/common/param.hpp"
#include "soarsim/planner/conflict.hpp"
#include "soarsim/planner/deconfliction.hpp"
#include "soarsim/planner/planar_bounds.hpp"
#include "soarsim/planner/thermal_manager.hpp"

namespace soarsim::planner {

/// Conflict detection and resolution (scenario section `deconfliction`).
struct ConflictResolutionParams {
  bool enabled = true;
  double horizon_s = 60.0;  ///< paths are predicted this far ahead
  /// ... and conflicts resolved once this close: a UAV flying a maneuver does not
  /// replan, so a conflict a minute ahead, which the plans would likely change,
  /// is left to them until then.
  double act_horizon_s = 30.0;
  double min_goal_distance_m = 400.0;  ///< a resolution's goal is at least this far along
  double horizontal_buffer_m = 15.0;   ///< added to the horizontal minimum for prediction
  double vertical_buffer_m = 10.0;     ///< added to the vertical minimum for prediction
  /// A UAV's variometer disagreeing with its predicted vertical rate (air nobody
  /// believes in) is held to last about this long: its predicted altitude may be
  /// off by vertical_spread_m (conflict.hpp) either way. 0: off.
  double vertical_doubt_s = 10.0;
  /// ... beyond this (what predictions miss by anyway, the vertical buffer's).
  double vertical_doubt_floor_mps = 1.0;
  /// A new plan that would lose the (buffered) separation within this many
  /// seconds, where the plan being flown would not, waits: the UAV keeps its plan
  /// until the turn is clear, for at most max_plan_deferral_s (0: off).
  double plan_check_s = 10.0;
  double max_plan_deferral_s = 20.0;
  DeconflictionParams planner;  ///< its time_quantum_s is the engine's step

  static constexpr auto params() {
    using P = ConflictResolutionParams;
    using R = ParamRange;
    return std::tuple{
        param("enabled", &P::enabled, "", R::any(),
              "predict paths and resolve conflicts at every planning round"),
        param("horizon_s", &P::horizon_s, "s", R::open_closed(0.0, 3600.0),
              "paths are predicted this far ahead from the flight plans"),
        param("act_horizon_s", &P::act_horizon_s, "s", R::open_closed(0.0, 3600.0),
              "ours: conflicts are resolved once they are this close; those further ahead are "
              "watched (a UAV flying a maneuver does not replan, and the plans would likely "
              "change a conflict a minute ahead)"),
        param("min_goal_distance_m", &P::min_goal_distance_m, "m", R::open_closed(0.0, 1e5),
              "a resolution's goal is the predicted position this far along (or ahead), kept a "
              "turn's diameter inside the area; where that would be next to the UAV (its path "
              "heads out near an edge or a corner), this far toward the area's middle"),
        param("horizontal_buffer_m", &P::horizontal_buffer_m, "m", R::closed(0.0, 1e4),
              "ours: conflicts are predicted and resolved with the horizontal minimum grown by "
              "this, since flown paths differ from predicted ones by metres; losses are still "
              "counted at the minimum"),
        param("vertical_buffer_m", &P::vertical_buffer_m, "m", R::closed(0.0, 1e4),
              "... and the vertical minimum by this (predictions know only the lift the UAVs "
              "believe in, and none of the air's noise: two UAVs kept apart by height alone "
              "drift several metres together in ten seconds)"),
        param("vertical_doubt_s", &P::vertical_doubt_s, "s", R::closed(0.0, 600.0),
              "ours: where a UAV's variometer disagrees with the vertical rate its prediction "
              "has now (lift or sink nobody believes in), the disagreement is taken to fade over "
              "this long: its predicted altitude may be off, either way, by up to that rate times "
              "this, and the vertical minimum against it grows so. 0: off"),
        param("vertical_doubt_floor_mps", &P::vertical_doubt_floor_mps, "m/s", R::closed(0.0, 100.0),
              "... counting only what the disagreement exceeds this by (predictions of turns, "
              "of a climb's rate round its circle and of the believed lift's shape miss by a few "
              "tenths of a metre per second, which the vertical buffer covers)"),
        param("plan_check_s", &P::plan_check_s, "s", R::closed(0.0, 3600.0),
              "ours: a new plan that would lose the buffered separation within this many "
              "seconds, where the plan being flown would not, waits (the UAV keeps its plan until "
              "the turn is clear); such a conflict is too close for any maneuver. 0: off"),
        param("max_plan_deferral_s", &P::max_plan_deferral_s, "s", R::closed(0.0, 1e5),
              "... for at most this long, then the new plan is flown and the RRT resolves what "
              "remains"),
        flatten(&P::planner),
    };
  }
};

/// What a UAV is doing, as far as conflict resolution cares.
enum class TrafficActivity : std::uint8_t {
  transit,      ///< gliding along its plan: replanned first
  maneuvering,  ///< flying a deconfliction maneuver: replanned only if transit UAVs cannot be
  holding,      ///< circling without climbing: likewise
  climbing,     ///< circling in a thermal: the Thermal Manager's, never replanned here
};

/// One UAV in flight: where it is and where it is predicted to go.
struct TrafficUav {
  UavId id;
  TimedState now;
  PredictedPath path;  ///< over the horizon, on a 1 s grid from now
  TrafficActivity activity = TrafficActivity::transit;
  Vec2 wind_mps = Vec2::Zero();  ///< the wind its autopilot flies with
  /// Its variometer less the vertical rate its path predicts now: path's
  /// vertical spreads come from it (spread_vertically), and so do its maneuvers'.
  double vertical_doubt_mps = 0.0;
};

/// UAVs linked by conflicts, and the conflicts among them.
struct ConflictGroup {
  std::vector<UavId> uavs;  ///< ascending
  std::int64_t conflicts = 0;
};

/// The outcome for one group.
struct GroupResolution {
  ConflictGroup group;
  std::vector<UavId> replanned;   ///< the UAVs of the last attempt (empty: none could be)
  DeconflictionResult result;     ///< per replanned UAV, in that order
  int planner_calls = 0;          ///< deconfliction planner calls (attempts made)
  /// The maneuver of replanned[k] is to be flown: solved, or the one that holds.
  bool flies(std::size_t k) const;
};

class ConflictResolver {
 public:
  /// @param minima the separation minima (unbuffered); d_safety_m the Thermal
  /// Manager's vertical minimum in a shared thermal; goal_radius_m how close to
  /// its goal a maneuver ends (the autopilot's waypoint radius); area the
  /// mission area, a constraint on every maneuver and fallback (a UAV that
  /// starts outside it goes no farther out than a turn back in takes it; absent:
  /// none).
  ConflictResolver(const ConflictResolutionParams& params, const SeparationMinima& minima,
                   double d_safety_m, const GlidePerformance& glider, double max_turn_rate_radps,
                   double goal_radius_m, std::optional<PlanarBounds> area);

  const ConflictResolutionParams& params() const { return params_; }
  /// The minima grown by the buffers: what prediction and resolution use.
  SeparationMinima buffered_minima() const;

  /// The groups in conflict within the act horizon, by their first UAV.
  std::vector<ConflictGroup> groups(double now_s, std::span<const TrafficUav> traffic) const;

  /// Resolves one group. Attempts, in order until one is not a failure: the
  /// UAVs in transit; those holding or maneuvering too; then both again with the
  /// bare minima (when UAVs are already inside the buffer no start is valid).
  /// round_seed: the planning round's seed; each attempt's is mixed with its first UAV.
  GroupResolution resolve(double now_s, const ConflictGroup& group,
                          std::span<const TrafficUav> traffic,
                          std::span<const BelievedThermal> thermals,
                          std::uint64_t round_seed) const;

  /// A new plan (next, over plan_check_s) loses the buffered separation against
  /// others where the plan flown (current) would not.
  bool turns_into_traffic(const PredictedPath& next, const PredictedPath& current,
                          std::span<const PredictedPath> others) const;

  /// Where uav's maneuver leads: its predicted path's point min_goal_distance_m
  /// along (or half the horizon ahead), kept a turn's diameter inside the area's
  /// edges; when that is next to the UAV (its path heads out near an edge or a
  /// corner), min_goal_distance_m toward the area's middle instead.
  Vec2 goal_along(const TrafficUav& uav, double now_s) const;

 private:
  DeconflictionProblem problem_for(double now_s, std::span<const UavId> members,
                                   std::span<const TrafficUav> traffic,
                                   std::span<const BelievedThermal> thermals,
                                   const SeparationMinima& separation) const;

  ConflictResolutionParams params_;
  SeparationMinima minima_;
  double d_safety_m_;
  GlidePerformance glider_;
  double max_turn_rate_radps_;
  double goal_radius_m_;
  std::optional<PlanarBounds> area_;
};

}  // namespace soarsim::planner
