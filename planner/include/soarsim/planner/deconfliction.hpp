#pragma once
/// @file
/// Collision-free, flyable trajectories for UAVs in conflict (paper §V;
/// models.md §4): validity in space-time (separation against the traffic's and
/// the UAVs planned before's predicted paths, with a margin for the distance
/// flown between checks; the minimum altitude; the area), two planners, and a
/// safe fallback.
///
/// rrt_star (rrt_star.hpp): RRT* for one UAV at a time whose edges
/// are Dubins-with-glide paths (dubins_glide.hpp: the shortest Dubins path at the
/// bank limit's turn radius, altitude from the glide slope and the believed
/// vertical wind, time from length at the airspeed), so every edge is flyable and
/// runs forward in time. Choose-parent and rewiring among the k nearest; a rewire
/// changes the arrival time of the node's whole subtree, so every descendant is
/// re-flown and re-checked against the moving traffic at its new times, and the
/// rewire is refused if any would become invalid. The paper's heuristics: local
/// bias toward believed thermals near the start-goal segment, node rejection
/// (cost-to-come plus the straight line to the goal cannot beat the best). The
/// direct Dubins path first; restarts while nothing is found; after the first
/// solution, rrt_star_improve_iterations (fewer if rrt_star_stall_iterations
/// pass without a shorter one) with informed sampling (Gammell et al. 2014:
/// samples only where a shorter path can pass; anytime). Where no lift is
/// believed, the glide from the start bounds the samples and a node too low to
/// glide on to the goal is dropped. The solution is then shortcut and its
/// waypoints relaxed toward straighter lines, every change re-flown at its new
/// times and kept only if valid and shorter. Planned one after another, a plan
/// more than 5 % longer than the direct paths is also tried in the reverse
/// order, and the shorter kept.
///
/// rrt_shortcut (the default; FlyableRrt): an RRT whose extension holds a turn rate within the
/// bank limit for 2 to 5 s (exact arcs), with a steering sampler, restarts and,
/// after improve_iterations, separation-preserving shortcuts; it alone plans
/// several UAVs jointly (in a compound OMPL space of (x, y, z, heading) per UAV
/// plus time).
///
/// Strategies: the UAVs in conflict planned one after another in space-time
/// against those already planned (another order, then a joint plan, when one
/// fails), or jointly, as the paper does. When nothing is found within the
/// budget, a safe fallback: one UAV holds or escapes while the others fly on, if
/// that is checked free of conflict; otherwise failure, and never a plan known
/// to collide. Everything is bounded by iteration counts and draws from our own
/// seeded streams: the same case and seed give the same trajectories.

#include <array>
#include <optional>
#include <span>
#include <string_view>
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

#include "soarsim/common/enum_names.hpp"
#include "soarsim/common/paper.hpp"
#include "soarsim/common/param.hpp"
#include "soarsim/planner/conflict.hpp"
#include "soarsim/planner/local_path_planner.hpp"
#include "soarsim/planner/planar_bounds.hpp"
#include "soarsim/planner/thermal_manager.hpp"

namespace soarsim::planner {

/// One UAV of a conflict: where it is and where it is going.
struct DeconflictionUav {
  UavId id;
  TimedState start;
  Vec2 goal_m = Vec2::Zero();
  /// Its variometer's disagreement with its predicted vertical rate at the
  /// start, and how long that is held to last: its planned altitudes are
  /// vertical_spread_m(vertical_doubt_mps, vertical_doubt_s, t - start) off at
  /// most, either way, and separation is checked so (conflict.hpp).
  double vertical_doubt_mps = 0.0;
  double vertical_doubt_s = 0.0;
};

/// A flyable piece of trajectory: a turn rate held for a duration.
struct ManeuverSegment {
  double duration_s = 0.0;
  double turn_rate_radps = 0.0;
};

struct DeconflictionProblem {
  std::vector<DeconflictionUav> uavs;
  std::vector<PredictedPath> others;      ///< UAVs not replanned, in space-time
  std::vector<BelievedThermal> thermals;  ///< believed vertical wind, thermal bias
  GlidePerformance glider;
  /// g tan(max bank) / V: Table I airspeed, 30 degrees.
  double max_turn_rate_radps = paper::kMaxTurnRate_radps;
  SeparationMinima separation;
  double goal_radius_m = 30.0;
  std::optional<PlanarBounds> area;       ///< absent: no boundary constraint
  /// The horizontal wind believed: maneuvers are turn rates flown in the air mass,
  /// carried by it over the ground (arcs become trochoids), and steering to a goal
  /// flies the course with its wind correction angle.
  Vec2 wind_mps = Vec2::Zero();
};

enum class DeconflictionStrategy : std::uint8_t { sequential, joint };
inline constexpr std::array<std::string_view, 2> kDeconflictionStrategyNames = {"sequential", "joint"};
constexpr std::span<const std::string_view> enum_names(DeconflictionStrategy) {
  return kDeconflictionStrategyNames;
}

/// Which tree grows each plan (deconfliction.hpp's file comment).
enum class DeconflictionAlgorithm : std::uint8_t {
  rrt_star,      ///< RRT* with Dubins-with-glide steering and timing-consistent rewiring
  rrt_shortcut,  ///< RRT with exact arcs, restarts and separation-preserving shortcuts
};
inline constexpr std::array<std::string_view, 2> kDeconflictionAlgorithmNames = {"rrt_star",
                                                                                  "rrt_shortcut"};
constexpr std::span<const std::string_view> enum_names(DeconflictionAlgorithm) {
  return kDeconflictionAlgorithmNames;
}

struct DeconflictionParams {
  DeconflictionStrategy strategy = DeconflictionStrategy::sequential;
  DeconflictionAlgorithm algorithm = DeconflictionAlgorithm::rrt_shortcut;
  double check_step_s = 0.25;   ///< validity is checked this often along every edge
  double margin_m = 4.0;        ///< added to the minima: two UAVs close 3.5 m in half a check step
  /// Two UAVs that start within the minima (plus the margin) may be no closer
  /// horizontally than at the start, and are held to the full minimum again after
  /// this long (0: such a start has no plan).
  double recovery_s = 10.0;
  double min_control_s = 2.0;
  double max_control_s = 5.0;
  int max_iterations = 20000;   ///< per tree, all restarts included
  int restart_iterations = 300; ///< first budget before a restart; grows 1.5x
  int improve_iterations = 400; ///< rrt_shortcut: after the first solution, before shortcuts
  /// rrt_star: after the first solution, its samples drawn where a shorter path
  /// can pass (informed sampling): half the RRT's budget measures shorter and
  /// sooner (results/bench_rrt.md).
  int rrt_star_improve_iterations = 200;
  /// rrt_star: ... but stops sooner, after this many without a shorter one; 0: never.
  int rrt_star_stall_iterations = 25;
  /// rrt_star, sequential, two UAVs or more: the roundabout is tried first
  /// (every UAV keeps the conflict's centre on its left; planner/src/roundabout.hpp).
  bool roundabout = true;
  double goal_bias = 0.1;
  double thermal_bias = 0.05;
  bool node_rejection = true;
  double connect_horizon_s = 150.0;  ///< a steered connection to the goal lasts at most this
  double sample_margin_m = 400.0;    ///< samples in the start-goal box grown by this
  double extend_m = 150.0;           ///< rrt_star: an extension is at most this long
  double fallback_hold_s = 60.0;
  /// Control durations are whole multiples of this (the engine's step), so that an
  /// autopilot replaying them tick by tick flies exactly the plan; 0: any.
  double time_quantum_s = 0.0;

  /// Read by scenarios (section deconfliction) and conflict cases (section
  /// planner) alike; time_quantum_s is the engine's step, not an input. The
  /// readers also check goal_bias + thermal_bias <= 1 and max_control_s >= min_control_s.
  static constexpr auto params() {
    using P = DeconflictionParams;
    using R = ParamRange;
    return std::tuple{
        param("strategy", &P::strategy, "", R::any(),
              "`sequential` (one UAV after another in space-time; another order, then joint, "
              "when one fails) or `joint` (the paper's); `soarsim bench-rrt` measures both "
              "(results/bench_rrt.md)"),
        param("algorithm", &P::algorithm, "", R::any(),
              "`rrt_star` (RRT* with Dubins-with-glide steering and rewiring that re-checks "
              "every retimed descendant) or `rrt_shortcut` (RRT with exact arcs, restarts and "
              "shortcuts); a joint plan, or a UAV rrt_star finds nothing for, uses rrt_shortcut"),
        param("max_iterations", &P::max_iterations, "", R::closed(1, 10000000),
              "RRT iterations per tree, all restarts included"),
        param("restart_iterations", &P::restart_iterations, "", R::closed(1, 10000000),
              "first budget before a restart; grows 1.5x"),
        param("improve_iterations", &P::improve_iterations, "", R::closed(0, 10000000),
              "rrt_shortcut: iterations spent improving after the first solution, before the "
              "shortcuts"),
        param("rrt_star_improve_iterations", &P::rrt_star_improve_iterations, "", R::closed(0, 10000000),
              "rrt_star: iterations spent improving after the first solution, sampled where a "
              "shorter path can pass (informed sampling) and rewiring"),
        param("rrt_star_stall_iterations", &P::rrt_star_stall_iterations, "", R::closed(0, 10000000),
              "rrt_star: improving stops sooner, after this many iterations without a shorter "
              "solution (0: never); the solution is then shortcut and relaxed"),
        param("roundabout", &P::roundabout, "", R::any(),
              "rrt_star, sequential: first try the roundabout, every UAV keeping the conflict's "
              "centre on its left at the smallest radius that separates them, taken if within 2 % "
              "of the direct paths, else kept if shorter than planning the UAVs in turn"),
        param("check_step_s", &P::check_step_s, "s", R::closed(0.01, 5.0),
              "validity is checked this often along every edge (at least 0.01 s: a finer step "
              "only multiplies the checks)"),
        param("margin_m", &P::margin_m, "m", R::closed(0.0, 1000.0),
              "added to the minima: two UAVs close 3.5 m in half a 0.25 s check step"),
        param("recovery_s", &P::recovery_s, "s", R::closed(0.0, 600.0),
              "ours: two UAVs that start within the minima (plus the margin) may be no closer "
              "horizontally than at the start, and are held to the full minimum again after this "
              "long, linearly (0: such a start has no plan)"),
        param("min_control_s", &P::min_control_s, "s", R::open_closed(0.0, 600.0),
              "a maneuver's turn rate is held at least this long ..."),
        param("max_control_s", &P::max_control_s, "s", R::open_closed(0.0, 600.0),
              "... and at most this long"),
        param("goal_bias", &P::goal_bias, "", R::closed(0.0, 1.0),
              "part of the samples drawn at the goal"),
        param("thermal_bias", &P::thermal_bias, "", R::closed(0.0, 1.0),
              "part drawn at believed thermals near the start-goal segment (the paper's local "
              "bias; `goal_bias + thermal_bias <= 1`)"),
        param("node_rejection", &P::node_rejection, "", R::any(),
              "the paper's: drop a node whose cost-to-come plus cost-to-go cannot beat the best "
              "solution"),
        param("connect_horizon_s", &P::connect_horizon_s, "s", R::open_closed(0.0, 3600.0),
              "a steered connection to the goal lasts at most this"),
        param("sample_margin_m", &P::sample_margin_m, "m", R::closed(0.0, 1e5),
              "samples lie in the start-goal box grown by this"),
        param("extend_m", &P::extend_m, "m", R::open_closed(0.0, 1e5),
              "rrt_star: an extension (a Dubins path) is at most this long"),
        param("fallback_hold_s", &P::fallback_hold_s, "s", R::open_closed(0.0, 3600.0),
              "a fallback hold lasts this long"),
    };
  }
};

enum class DeconflictionStatus : std::uint8_t { solved, fallback_hold, failed };
inline constexpr std::array<std::string_view, 3> kDeconflictionStatusNames = {
    "solved", "fallback_hold", "failed"};
constexpr std::span<const std::string_view> enum_names(DeconflictionStatus) {
  return kDeconflictionStatusNames;
}

/// How a conflict was resolved.
enum class DeconflictionMethod : std::uint8_t {
  sequential,           ///< one UAV after another in space-time, in ascending id
  sequential_reversed,  ///< ... in descending id
  joint,                ///< all UAVs of the group in one joint space
  hold,                 ///< the fallback: one UAV holds (a circle, or straight on)
  none,                 ///< nothing found: the UAVs fly on
  escape,               ///< the fallback: a full-bank turn onto another heading, then straight
  roundabout,           ///< every UAV keeps the conflict's centre on its left (rrt_star, sequential)
};
inline constexpr std::array<std::string_view, 7> kDeconflictionMethodNames = {
    "sequential", "sequential_reversed", "joint", "hold", "none", "escape", "roundabout"};
constexpr std::span<const std::string_view> enum_names(DeconflictionMethod) {
  return kDeconflictionMethodNames;
}

/// One point of a planner's anytime curve.
struct AnytimePoint {
  std::int64_t iterations = 0;
  double length_m = 0.0;
};

struct DeconflictionResult {
  DeconflictionStatus status = DeconflictionStatus::failed;
  DeconflictionMethod method = DeconflictionMethod::none;  ///< which attempt, or fallback, gave it
  std::vector<Trajectory> trajectories;     ///< per problem UAV, every check step
  std::vector<std::vector<ManeuverSegment>> maneuvers;
  std::vector<double> path_length_m;
  std::vector<double> direct_length_m;      ///< the steered direct path, ignoring the others
  double min_separation_m = 0.0;            ///< smallest horizontal distance while vertically within the minimum
  std::int64_t iterations = 0;
  UavId holding;                            ///< the UAV holding, for fallback_hold
  /// The anytime curve: after how many iterations (all trees of the call counted)
  /// the plan's total length (m, all UAVs) improved to what. Empty if not solved.
  std::vector<AnytimePoint> progress;
  std::int64_t rewires = 0;          ///< rrt_star: nodes moved under a shorter parent ...
  std::int64_t rewires_refused = 0;  ///< ... and rewires refused: a retimed descendant would be invalid
};

/// Resolves a conflict. The problem's UAV states are at one common time.
DeconflictionResult deconflict(const DeconflictionProblem& problem,
                               const DeconflictionParams& params, std::uint64_t seed);

/// Can the glider fly it? Resampled every resample_s (states joined by straight
/// lines, headings by the shorter arc): speed within 2 % of the airspeed, turn
/// rate within 5 % of the limit, sink within 0.25 m/s of the glide slope plus the
/// believed wind, time running forward, and the track (the direction of the
/// horizontal motion over each interval) within one interval's turn at the limit
/// (max_turn_rate_radps * resample_s) of the heading at the interval's middle.
/// The last is what a path of straight lines fails at its corners, whatever
/// headings its states carry: the track turns at once there. (Exact arcs at the
/// limit, sampled every 0.25 s and resampled off their samples, show at most half
/// that.)
struct Flyability {
  bool flyable = false;
  double worst_speed_error = 0.0;   ///< relative
  double worst_turn_rate_radps = 0.0;
  double worst_sink_error_mps = 0.0;
  double worst_track_error_rad = 0.0;  ///< track against heading
};
Flyability check_flyable(const Trajectory& trajectory, const DeconflictionProblem& problem,
                         double resample_s = 0.25);

/// The smallest horizontal distance between any two trajectories while
/// vertically within the minimum (infinity if never).
double min_separation(const std::vector<Trajectory>& trajectories,
                      const std::vector<PredictedPath>& others, const SeparationMinima& minima,
                      double step_s = 0.25);

/// The believed vertical air at p and t (the thermals' paper-mode updrafts).
double believed_vertical_wind(const std::vector<BelievedThermal>& thermals, const Vec2& p,
                              double t_s);

}  // namespace soarsim::planner
