#pragma once
/// @file
/// The Autopilot block (paper §III, Fig. 2): flies a FlightPlan, circles a given
/// centre while climbing in a thermal, holds, and reports its mode.
///
/// Guidance, all horizontal (the vertical channel is the glider model's):
///  - to a fixed point: follow the leg from the previous waypoint to it with the
///    straight-line vector field of Nelson et al. (2007), so that consecutive
///    waypoints (a thermal's TP1, TPc, TP2) are flown as one line; to a moving
///    point (a drifting thermal), or once past the leg's end, pursue it. Turns
///    are bank-limited, at a rate proportional to the course error; when the
///    point lies inside the circle the UAV would fly at full bank (it could never
///    reach it by turning), it flies wings level first.
///  - orbit: the vector field of Nelson et al. (2007) around a centre that may
///    move (a drifting thermal), with the circle's turn rate as feed-forward.
///  - centring, while climbing: after each full orbit the circle moves a part of
///    the way toward the lift-weighted centroid of the orbit (weights: climb rate
///    above the orbit's lowest), as soaring pilots centre a thermal; where the
///    circle ended up is reported when the climb ends.
///  - search: a thermal believed minutes ago can be far from where it is
///    believed. Until it feels lift (a climb for search_lift_s), a climbing UAV
///    circles at a radius growing by search_growth_mps, up to search_radius_m;
///    where it feels lift becomes the circle's centre. A search that finds
///    nothing in search_timeout_s ends the climb (stalled, lost).

#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "soarsim/planner/deconfliction.hpp"
#include "soarsim/planner/flight_plan.hpp"
#include "soarsim/planner/guidance.hpp"
#include "soarsim/sim/glider.hpp"

namespace soarsim::sim {

/// The autopilot's parameters: planner::GuidanceParams, which the prediction of
/// its flight (planner::predict_path) reads too.
using AutopilotParams = planner::GuidanceParams;

/// The autopilot's mode, as logged in /uavs/<id>/mode.
enum class FlightMode : std::uint8_t {
  glide = 0,   ///< flying to the active waypoint
  climb = 1,   ///< circling in a thermal toward the exit altitude
  hold = 2,    ///< circling a point without climbing (hold waypoint or no plan left)
  failed = 3,  ///< below minimum altitude: out of the mission
};

inline constexpr int kFlightModeCount = 4;
std::string_view to_string(FlightMode mode);

/// Something the autopilot reports while flying a plan.
enum class AutopilotEventKind : std::uint8_t {
  waypoint_reached,  ///< the active waypoint was reached
  climb_started,     ///< reached a thermal entry: circling and climbing
  climb_stalled,     ///< left a thermal early: no height gained over the stall window
};

struct AutopilotEvent {
  AutopilotEventKind kind = AutopilotEventKind::waypoint_reached;
  std::size_t waypoint_index = 0;
  planner::Waypoint waypoint;
  /// When a climb ends: the centre of the circle it had centred on, if it centred.
  std::optional<Vec2> centred_m = std::nullopt;
  /// A stalled climb whose last orbit felt lift on one side only: off the thermal,
  /// not at its top (at the top the little lift left is all round the circle).
  bool lost = false;
};

/// A climb in progress, as the autopilot reports it.
struct ClimbState {
  ThermalId thermal;
  double entry_s = 0.0;
  double entry_z_m = 0.0;
  double exit_z_m = 0.0;
};

/// The command for one step and what happened while computing it.
struct AutopilotOutput {
  GliderCommand command;
  std::vector<AutopilotEvent> events;
};

class Autopilot {
 public:
  Autopilot(const AutopilotParams& params, const GliderParams& glider);

  /// Replaces the plan. When the new plan's first target is the one being flown
  /// (same kind, same point or thermal) the current mode carries on, so a
  /// replanning every second does not interrupt a climb or an orbit.
  void set_plan(planner::FlightPlan plan, const GliderState& state);

  /// This step's command from the current state; advances past reached waypoints.
  AutopilotOutput update(double t_s, const GliderState& state);

  /// Flies a deconfliction maneuver (turn rates held for their durations) from
  /// start_s, then goes back to its plan; a new plan does not interrupt it.
  void set_maneuver(double start_s, std::vector<planner::ManeuverSegment> segments);
  /// A maneuver is being flown at t_s.
  bool maneuvering(double t_s) const;

  /// The engine holds this climb level (a UAV close above: Engine::stack_climbers)
  /// or releases it. While held the autopilot circles on and learns nothing from
  /// its altitude: the stall window and any search for lift wait.
  void hold_climb(bool held) { held_ = held && climb_state().has_value(); }

  /// The UAV is out of the mission: the command is frozen from now on.
  void fail() { mode_ = FlightMode::failed; }

  FlightMode mode() const { return mode_; }
  const planner::FlightPlan& plan() const { return plan_; }
  /// Index of the waypoint being flown to (plan().waypoints.size() once all are done).
  std::size_t active_index() const { return active_; }
  /// The waypoint being flown to, or nullptr once the plan is finished.
  const planner::Waypoint* active_waypoint() const;
  /// The climb in progress, if circling in a thermal.
  std::optional<ClimbState> climb_state() const;
  /// The circle being flown at t_s (in a climb, a search or a hold), for predictions.
  std::optional<planner::Circling> circling(double t_s) const;

 private:
  double turn_rate_to(const GliderState& state, const Vec2& target) const;
  double course_along_leg(const GliderState& state, const Vec2& target) const;
  void start_leg(const Vec2& from);
  double orbit_turn_rate(const GliderState& state, const Vec2& centre,
                         double radius_m) const;
  double orbit_turn_rate(const GliderState& state, const Vec2& centre) const {
    return orbit_turn_rate(state, centre, params_.orbit_radius_m);
  }
  double bank_for_turn_rate(double turn_rate_radps) const;
  void begin_orbit(const GliderState& state, const Vec2& centre, double t_s);
  void start_climb(const GliderState& state, double t_s);
  void centre_on_lift(const GliderState& state, double t_s);
  std::optional<Vec2> centred_at(const planner::Waypoint& exit, double t_s) const;

  AutopilotParams params_;
  GliderParams glider_;
  planner::FlightPlan plan_;
  std::size_t active_ = 0;
  FlightMode mode_ = FlightMode::hold;
  Vec2 hold_centre_ = Vec2::Zero();
  Vec2 leg_start_ = Vec2::Zero();  ///< where the leg to the active waypoint begins
  std::vector<planner::ManeuverSegment> maneuver_;
  double maneuver_start_s_ = 0.0;
  double maneuver_end_s_ = -1.0;
  double orbit_direction_ = 1.0;  ///< +1 counter-clockwise, -1 clockwise
  // Centring: the circle's offset from the believed centre, and this orbit's samples.
  Vec2 centring_offset_ = Vec2::Zero();
  Vec2 centring_drift_mps_ = Vec2::Zero();  ///< what centring adds to the believed drift
  bool centred_ = false;
  bool searching_ = false;
  double search_start_s_ = 0.0;
  double lift_since_s_ = -1.0;  ///< when the current run of climbing began
  double last_lift_offset_ = 0.0;  ///< last orbit: lift centroid's offset, in orbit radii
  double orbit_start_s_ = 0.0;
  std::vector<std::pair<Vec2, double>> orbit_samples_;  ///< position, climb rate
  double last_z_m_ = 0.0;
  double last_t_s_ = -1.0;
  double climb_rate_mps_ = 0.0;
  double climb_entry_s_ = 0.0;
  double climb_entry_z_m_ = 0.0;
  double stall_window_start_s_ = 0.0;
  bool held_ = false;  ///< hold_climb(true): see there
  double stall_window_start_z_m_ = 0.0;
};

}  // namespace soarsim::sim
