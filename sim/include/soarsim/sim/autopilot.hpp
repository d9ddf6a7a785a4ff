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
///  - centring and search, while climbing: ThermalCentring (thermal_centring.hpp)
///    moves the circle toward the lift after each orbit, or searches for lift
///    on a growing circle; where the circle ended up is reported when the climb
///    ends. A climb that gains less than stall_min_gain_m in stall_window_s
///    (while still centring, the window restarts) ends (stalled).
///  - the fence (the mission area), outside climbs: FenceGuard
///    (fence_guard.hpp) keeps each step's command only while a full-bank escape
///    back into the area is left after it, and turns at once otherwise.

#include <array>
#include <span>
#include <cstdint>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "soarsim/common/enum_names.hpp"
#include "soarsim/planner/deconfliction.hpp"
#include "soarsim/planner/flight_plan.hpp"
#include "soarsim/planner/guidance.hpp"
#include "soarsim/planner/planar_bounds.hpp"
#include "soarsim/planner/wind_belief.hpp"
#include "soarsim/planner/fence_guard.hpp"
#include "soarsim/sim/glider.hpp"
#include "soarsim/sim/thermal_centring.hpp"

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
inline constexpr std::array<std::string_view, kFlightModeCount> kFlightModeNames = {
    "glide", "climb", "hold", "failed"};
constexpr std::span<const std::string_view> enum_names(FlightMode) { return kFlightModeNames; }
constexpr std::string_view to_string(FlightMode mode) { return name_of(mode); }

/// Something the autopilot reports while flying a plan.
enum class AutopilotEventKind : std::uint8_t {
  waypoint_reached,  ///< the active waypoint was reached
  climb_started,     ///< reached a thermal entry: circling and climbing
  climb_stalled,     ///< left a thermal early: no height gained over the stall window
  entry_refused,     ///< reached a thermal entry the Thermal Manager closed: waits outside
  made_way,          ///< left a climb early, sinking onto a climber it held below (make_way)
};
inline constexpr std::array<std::string_view, 5> kAutopilotEventKindNames = {
    "waypoint_reached", "climb_started", "climb_stalled", "entry_refused", "made_way"};
constexpr std::span<const std::string_view> enum_names(AutopilotEventKind) {
  return kAutopilotEventKindNames;
}

struct AutopilotEvent {
  AutopilotEventKind kind = AutopilotEventKind::waypoint_reached;
  std::size_t waypoint_index = 0;
  planner::Waypoint waypoint;
  /// When a climb ends: the centre of the circle it had centred on, if it centred
  /// and did not lose the lift.
  std::optional<Vec2> centred_m = std::nullopt;
  /// A stalled climb whose last orbit felt lift on one side only (off the thermal),
  /// or that sank by more than stall_min_gain_m, and 5 m, over its window (the thermal
  /// died): not at its top, where the circle holds its height with the little
  /// lift left all round it.
  bool lost = false;
};

/// A climb in progress, as the autopilot reports it.
struct ClimbState {
  ThermalId thermal;
  double entry_s = 0.0;
  double entry_z_m = 0.0;
  double exit_z_m = 0.0;
};

/// A closed thermal entry (Autopilot::gate_entry): the circle of the climber
/// it would meet, and how far clear of it to wait.
struct EntryGate {
  double clearance_m = 0.0;
  Vec2 climber_centre_m = Vec2::Zero();
  double climber_radius_m = 0.0;
};

/// The command for one step and what happened while computing it.
struct AutopilotOutput {
  GliderCommand command;
  std::vector<AutopilotEvent> events;
};

class Autopilot {
 public:
  /// fence: the mission area (absent: none). A hold's circle is kept inside it,
  /// a climb ends once its circle and the tightest turn away from it would no
  /// longer fit inside, and a target too close to turn onto is reached by turning
  /// away from the fence rather than by flying on through it.
  Autopilot(const AutopilotParams& params, const GliderParams& glider,
            std::optional<planner::PlanarBounds> fence = std::nullopt);

  /// Replaces the plan. When the new plan's first target is the one being flown
  /// (same kind, same point or thermal) the current mode carries on, so a
  /// replanning every second does not interrupt a climb or an orbit.
  void set_plan(planner::FlightPlan plan, const GliderState& state);

  /// Thermal from is now thermal to (two beliefs merged): its plan's waypoints,
  /// and so a climb in progress, say so. A climb in either that has centred on
  /// its lift keeps its circle there when the next plan puts the thermal's centre
  /// where the merged belief has it (the merge moved the belief, not the lift).
  void rename_thermal(ThermalId from, ThermalId to);

  /// This step's command from the current state; advances past reached waypoints.
  AutopilotOutput update(double t_s, const GliderState& state);

  /// Flies a deconfliction maneuver (turn rates held for their durations) from
  /// start_s, then goes back to its plan; a new plan does not interrupt it.
  void set_maneuver(double start_s, std::vector<planner::ManeuverSegment> segments);
  /// A maneuver is being flown at t_s.
  bool maneuvering(double t_s) const;

  /// The engine holds this climb level (a UAV close above: planner::held_climbs)
  /// or releases it. While held the autopilot circles on and learns nothing from
  /// its altitude: the stall window and any search for lift wait.
  void hold_climb(bool held) { held_ = held && climb_state().has_value(); }
  /// The engine ends the climb in progress at the next step, where the UAV is
  /// (planner::climbs_making_way): it glides on along its plan, and what it
  /// believes of the thermal is unchanged. No climb: nothing.
  void make_way() { make_way_ = climb_state().has_value(); }

  /// The Thermal Manager's gate on the thermal entry ahead (paper §V: no UAV
  /// enters a thermal where the vertical separation would be violated). Closed
  /// (a gate set), a UAV does not fly on to its entry: it circles outside, on
  /// the side it came from, its circle the gate's clearance_m clear of the
  /// circle of the climber it would meet (where that climber circles: centring
  /// moves a circle off the believed centre), from where its own circle begins
  /// (or at once, if it is nearer), until the gate opens (then it flies back in)
  /// or a new plan takes it elsewhere. Open: nullopt.
  void gate_entry(std::optional<EntryGate> gate) { entry_gate_ = gate; }

  /// The UAV is out of the mission: the command is frozen from now on.
  void fail() { mode_ = FlightMode::failed; }

  /// The wind it believes (planner::WindBelief::for_uav): from then on every
  /// desired ground course along a leg is flown with its wind correction angle,
  /// and every orbit with that of the wind relative to the orbit's centre (a
  /// circle round a thermal drifting with the wind is flown in the air mass).
  /// Below planner::WindBelief::kStillAir_mps it is still air (so still air stays
  /// exactly the paper's guidance).
  ///
  /// Until the first estimate it flies with the wind it measures itself, the wind
  /// triangle (ground velocity less air velocity) smoothed over
  /// kMeasuredWindTime_s: an autopilot with an airspeed sensor knows the wind
  /// within seconds, while circles and straight windows take half a minute.
  void set_wind_estimate(const Vec2& wind_mps) {
    wind_believed_ = true;
    wind_mps_ = wind_mps.norm() >= planner::WindBelief::kStillAir_mps ? wind_mps : Vec2::Zero();
  }
  static constexpr double kMeasuredWindTime_s = 5.0;
  /// The wind triangle's value before the first step (a UAV already in flight at
  /// the start): the smoothed wind starts from it.
  void measured_wind_at_start(const Vec2& wind_mps) {
    if (wind_believed_) return;
    smoothed_wind_ = wind_mps;
    wind_mps_ = wind_mps.norm() >= planner::WindBelief::kStillAir_mps ? wind_mps : Vec2::Zero();
  }

  /// The wind it flies with (zero in still air): predictions of its path read it.
  const Vec2& wind_estimate() const { return wind_mps_; }
  /// The fence guard as it is now (none without a fence): predictions fly with a copy.
  const std::optional<planner::FenceGuard>& fence_guard() const { return guard_; }

  /// Its variometer: the rate it rises (negative: sinks) over the last steps,
  /// smoothed with time constant kVarioTime_s. Predictions of its path compare it
  /// with the rate they predict now (lift nobody believes in shows there first).
  double vertical_rate_mps() const { return vertical_rate_mps_; }
  static constexpr double kVarioTime_s = 0.5;

  /// The guidance it flies with (what predictions of its path read).
  const AutopilotParams& params() const { return params_; }
  FlightMode mode() const { return mode_; }
  const planner::FlightPlan& plan() const { return plan_; }
  /// Index of the waypoint being flown to (plan().waypoints.size() once all are done).
  std::size_t active_index() const { return active_; }
  /// The waypoint being flown to, or nullptr once the plan is finished.
  const planner::Waypoint* active_waypoint() const;
  /// The thermal entry flown to next: the active waypoint, or the one after a
  /// hold that waits for it (a hold ending in this step goes on to it in the
  /// same step); nullptr if neither is an entry.
  const planner::Waypoint* entry_ahead() const;
  /// The climb in progress, if circling in a thermal.
  std::optional<ClimbState> climb_state() const;
  /// The circle being flown at t_s (in a climb, a search or a hold), for predictions.
  std::optional<planner::Circling> circling(double t_s) const;

 private:
  /// The heading whose air velocity plus wind_mps points along course_rad.
  double heading_for_course(double course_rad, const Vec2& wind_mps) const;
  /// A hold's circle, fixed over the ground: the orbit radius, or in a believed
  /// wind the smallest circle the bank limit can fly over the ground downwind,
  /// (V + W)^2 / (g tan(max bank)), with 20 % to spare for the guidance.
  double hold_radius_m() const;
  /// centre moved inside the fence so that a circle of radius_m round it stays in
  /// (the fence's middle, along an axis too narrow for it). Holds ask for their
  /// radius plus a turn's: a UAV joins its circle from wherever it is.
  Vec2 inside_fence(const Vec2& centre, double radius_m) const;
  /// How far centre is from the fence's nearest edge (infinite without one).
  double fence_room_m(const Vec2& centre) const;
  /// A climb's circle round centre at t_s: the orbit, or a search's growing
  /// circle, which grows no further than the fence (a search does not leave the area).
  double climbing_radius_m(double t_s, const Vec2& centre) const;
  /// A circle lies inside the fence (or there is none).
  bool circle_in_fence(const Vec2& centre, double radius_m) const;
  Vec2 wind_mps_ = Vec2::Zero();
  std::optional<planner::PlanarBounds> fence_;
  std::optional<planner::FenceGuard> guard_;  ///< with a fence
  Vec2 last_here_m_ = Vec2::Zero();
  double last_heading_rad_ = 0.0;
  bool wind_believed_ = false;         ///< set_wind_estimate was called
  std::optional<Vec2> smoothed_wind_;  ///< the measured wind, smoothed, before that
  /// This step's time, state and climb rate, as the handlers read them.
  struct Tick {
    double t_s = 0.0;
    double step_s = 0.0;  ///< since the previous update (0 at the first)
    const GliderState& state;
    Vec2 here_m;
  };

  // One handler per flight-plan item: each sets out.command and returns true, or
  // returns false when its waypoint is done and the next one decides.
  void follow_plan(const Tick& tick, AutopilotOutput& out);
  /// The wind over the last step from the wind triangle (what the guard flies
  /// with: the believed wind lags minutes behind a start or a gust).
  Vec2 measured_wind(const Tick& tick) const;
  void fly_maneuver(const Tick& tick, AutopilotOutput& out);
  void circle_at_end_of_plan(const Tick& tick, AutopilotOutput& out);
  bool fly_to_point(const Tick& tick, const planner::Waypoint& wp, AutopilotOutput& out);
  bool fly_to_entry(const Tick& tick, const planner::Waypoint& wp, AutopilotOutput& out);
  /// The entry's gate is closed: circle outside it (gate_entry).
  void wait_outside(const Tick& tick, const planner::Waypoint& wp, AutopilotOutput& out);
  bool climb_to_exit(const Tick& tick, const planner::Waypoint& wp, AutopilotOutput& out);
  bool hold_at(const Tick& tick, const planner::Waypoint& wp, AutopilotOutput& out);

  void glide_toward(const Tick& tick, const Vec2& target, AutopilotOutput& out);

  // The climb's parts.
  void circle_held(const Tick& tick, const planner::Waypoint& wp, AutopilotOutput& out);
  bool stalled(const Tick& tick);
  /// The stall of a climb that stalled now: lost, or at the top with its centre.
  AutopilotEvent stall_event(const Tick& tick, const planner::Waypoint& wp, const Vec2& believed) const;
  void end_climb(AutopilotEvent event, const Tick& tick, AutopilotOutput& out);
  void restart_stall_window(const Tick& tick);
  void command_climbing_circle(const Tick& tick, const planner::Waypoint& wp, double radius_m,
                               AutopilotOutput& out) const;

  double measure_climb_rate(double t_s, const GliderState& state);
  /// How fast the climb in progress rises now (for its prediction, circling()).
  double measured_climb_mps() const;
  static constexpr double kClimbMeasure_s = 2.0;  ///< shortest window measured over
  double turn_rate_to(const GliderState& state, const Vec2& target) const;
  double course_along_leg(const GliderState& state, const Vec2& target) const;
  void start_leg(const Vec2& from);
  /// Round a centre moving at centre_drift_mps: the vector field in the centre's
  /// frame, so the wind it corrects for is the wind relative to the centre.
  double orbit_turn_rate(const GliderState& state, const Vec2& centre, double radius_m,
                         const Vec2& centre_drift_mps) const;
  double bank_for_turn_rate(double turn_rate_radps) const;
  void begin_orbit(const GliderState& state, const Vec2& centre, double t_s);
  void start_climb(const GliderState& state, double t_s);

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
  ThermalCentring centring_;      ///< the climbing circle's offset, and the search
  double last_z_m_ = 0.0;
  double last_t_s_ = -1.0;
  double climb_rate_mps_ = 0.0;
  bool climb_renamed_ = false;  ///< the climb's thermal was merged into another (rename_thermal)
  double vertical_rate_mps_ = 0.0;  ///< vertical_rate_mps()
  bool vario_started_ = false;       ///< a rate has been measured
  double climb_entry_s_ = 0.0;
  double climb_entry_z_m_ = 0.0;
  double stall_window_start_s_ = 0.0;
  bool held_ = false;  ///< hold_climb(true): see there
  bool make_way_ = false;  ///< make_way(): see there
  std::optional<EntryGate> entry_gate_;  ///< gate_entry: closed, wait clear of its climber
  bool waiting_outside_ = false;        ///< circling outside a closed entry
  double stall_window_start_z_m_ = 0.0;
};

}  // namespace soarsim::sim
