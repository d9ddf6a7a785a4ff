#pragma once
/// @file
/// Every kind of event a run records, each a typed record (record.hpp) written
/// as one compound dataset /events/<name>, one row per event. Ids are -1 for
/// none. The field lists below are the run file's documentation: `soarsim
/// schema` prints them, and README's run-file table is checked against it.

#include <cstdint>
#include <tuple>
#include <vector>

#include "soarsim/common/ids.hpp"
#include "soarsim/planner/deconfliction.hpp"
#include "soarsim/planner/flight_plan.hpp"
#include "soarsim/planner/point_assigner.hpp"
#include "soarsim/planner/thermal_manager.hpp"
#include "soarsim/sim/autopilot.hpp"
#include "soarsim/sim/record.hpp"

namespace soarsim::sim {

/// The field every event but a plan's waypoints has first.
template <class R>
constexpr auto time_field() {
  return field("t_s", &R::t_s, "s", "simulated time of the event");
}

struct PoiVisitedEvent {
  double t_s = 0.0;
  UavId uav;
  PointId point;
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  static constexpr RecordInfo info{"poi_visited", "a PoI visited (by the lowest UAV id within its radius)"};
  static constexpr auto fields() {
    using R = PoiVisitedEvent;
    return std::tuple{time_field<R>(), field("uav", &R::uav, "", "the visitor"),
                      field("point", &R::point, "", "the PoI"),
                      field("x_m", &R::x_m, "m", "the visitor's position"),
                      field("y_m", &R::y_m, "m", ""), field("z_m", &R::z_m, "m", "")};
  }
};

struct UavFailedEvent {
  double t_s = 0.0;
  UavId uav;
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  static constexpr RecordInfo info{"uav_failed", "a UAV below the minimum altitude: out of the mission"};
  static constexpr auto fields() {
    using R = UavFailedEvent;
    return std::tuple{time_field<R>(), field("uav", &R::uav, "", ""),
                      field("x_m", &R::x_m, "m", "where it failed"), field("y_m", &R::y_m, "m", ""),
                      field("z_m", &R::z_m, "m", "")};
  }
};

struct WaypointReachedEvent {
  double t_s = 0.0;
  UavId uav;
  AutopilotEventKind event = AutopilotEventKind::waypoint_reached;
  planner::WaypointKind kind = planner::WaypointKind::poi;
  PointId point;
  ThermalId thermal;
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  static constexpr RecordInfo info{"waypoint_reached", "what the autopilot reports while flying a plan"};
  static constexpr auto fields() {
    using R = WaypointReachedEvent;
    return std::tuple{time_field<R>(), field("uav", &R::uav, "", ""),
                      field("event", &R::event, "",
                            "reached, climb started, climb stalled, entry refused (the Thermal Manager "
                            "closed it: waiting outside) or made way (left a climb early, sinking onto a "
                            "climber it held below)"),
                      field("kind", &R::kind, "", "the waypoint's kind"),
                      field("point", &R::point, "", "its PoI or thermal point"),
                      field("thermal", &R::thermal, "", "its believed thermal"),
                      field("x_m", &R::x_m, "m", "the UAV's position"), field("y_m", &R::y_m, "m", ""),
                      field("z_m", &R::z_m, "m", "")};
  }
};

struct ThermalPointVisitedEvent {
  double t_s = 0.0;
  UavId uav;
  PointId point;
  ThermalId thermal;
  std::int64_t sequence = 0;
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  static constexpr RecordInfo info{"thermal_point_visited", "a thermal point flown over"};
  static constexpr auto fields() {
    using R = ThermalPointVisitedEvent;
    return std::tuple{time_field<R>(), field("uav", &R::uav, "", "the visitor"),
                      field("point", &R::point, "", ""),
                      field("thermal", &R::thermal, "", "the believed thermal it explores"),
                      field("sequence", &R::sequence, "", "0 TP1, 1 TPc, 2 TP2"),
                      field("x_m", &R::x_m, "m", "the visitor's position"),
                      field("y_m", &R::y_m, "m", ""), field("z_m", &R::z_m, "m", "")};
  }
};

struct ThermalDetectedEvent {
  double t_s = 0.0;
  UavId uav;
  ThermalId thermal;
  planner::ThermalUpdate::Kind kind = planner::ThermalUpdate::Kind::first_detection;
  double x_m = 0.0, y_m = 0.0, w_mps = 0.0, radius_m = 0.0, pass_heading_rad = 0.0;
  ThermalId truth_id;
  double centre_error_m = 0.0, strength_error_mps = 0.0, radius_error_m = 0.0;
  static constexpr RecordInfo info{"thermal_detected", "a pass detected by Algorithm 1, with its own estimate"};
  static constexpr auto fields() {
    using R = ThermalDetectedEvent;
    return std::tuple{
        time_field<R>(), field("uav", &R::uav, "", "the detecting UAV"),
        field("thermal", &R::thermal, "", "the believed thermal (belief id)"),
        field("kind", &R::kind, "", "first detection, identification or refinement"),
        field("x_m", &R::x_m, "m", "the pass's centre estimate"), field("y_m", &R::y_m, "m", ""),
        field("w_mps", &R::w_mps, "m/s", "the pass's strength estimate"),
        field("radius_m", &R::radius_m, "m", "the pass's radius estimate"),
        field("pass_heading_rad", &R::pass_heading_rad, "rad", "the pass's heading"),
        field("truth_id", &R::truth_id, "",
              "the true thermal within 1.5 R + 20 m of the estimate, or -1: a false detection"),
        field("centre_error_m", &R::centre_error_m, "m", "against that thermal (NaN if none)"),
        field("strength_error_mps", &R::strength_error_mps, "m/s", ""),
        field("radius_error_m", &R::radius_error_m, "m", "")};
  }
};

struct ThermalIdentifiedEvent {
  double t_s = 0.0;
  UavId uav;
  ThermalId thermal;
  std::int64_t passes = 0;
  double x_m = 0.0, y_m = 0.0, w_mps = 0.0, radius_m = 0.0, drift_x_mps = 0.0, drift_y_mps = 0.0;
  ThermalId truth_id;
  double centre_error_m = 0.0, strength_error_mps = 0.0, radius_error_m = 0.0, drift_error_mps = 0.0;
  static constexpr RecordInfo info{"thermal_identified",
                                   "the belief after an identification or refinement, against the truth"};
  static constexpr auto fields() {
    using R = ThermalIdentifiedEvent;
    return std::tuple{
        time_field<R>(), field("uav", &R::uav, "", "whose pass"),
        field("thermal", &R::thermal, "", "belief id"), field("passes", &R::passes, "", "passes so far"),
        field("x_m", &R::x_m, "m", "believed centre now"), field("y_m", &R::y_m, "m", ""),
        field("w_mps", &R::w_mps, "m/s", "believed strength"),
        field("radius_m", &R::radius_m, "m", "believed radius"),
        field("drift_x_mps", &R::drift_x_mps, "m/s", "believed drift"),
        field("drift_y_mps", &R::drift_y_mps, "m/s", ""),
        field("truth_id", &R::truth_id, "", "the true thermal near the belief, or -1"),
        field("centre_error_m", &R::centre_error_m, "m", "against it (NaN if none)"),
        field("strength_error_mps", &R::strength_error_mps, "m/s", ""),
        field("radius_error_m", &R::radius_error_m, "m", ""),
        field("drift_error_mps", &R::drift_error_mps, "m/s", "")};
  }
};

struct AssignmentEvent {
  double t_s = 0.0;
  UavId uav;
  PointId point;
  double eta_s = 0.0;
  planner::AssignmentDecision::Kind decision = planner::AssignmentDecision::Kind::assigned;
  UavId previous_uav;
  double previous_eta_s = 0.0;
  static constexpr RecordInfo info{"assignment", "a Point Assigner decision (kept points are not logged)"};
  static constexpr auto fields() {
    using R = AssignmentEvent;
    return std::tuple{time_field<R>(), field("uav", &R::uav, "", "the proposer"),
                      field("point", &R::point, "", ""),
                      field("eta_s", &R::eta_s, "s", "its proposed time of arrival"),
                      field("decision", &R::decision, "", ""),
                      field("previous_uav", &R::previous_uav, "", "who held the point"),
                      field("previous_eta_s", &R::previous_eta_s, "s", "the holder's time of arrival")};
  }
};

struct ThermalWaitEvent {
  double t_s = 0.0;
  UavId uav;
  ThermalId thermal;
  double arrival_s = 0.0, entry_s = 0.0, entry_z_m = 0.0;
  static constexpr RecordInfo info{"thermal_wait",
                                   "a Thermal Manager constraint the plan honours by holding outside"};
  static constexpr auto fields() {
    using R = ThermalWaitEvent;
    return std::tuple{time_field<R>(), field("uav", &R::uav, "", ""),
                      field("thermal", &R::thermal, "", ""),
                      field("arrival_s", &R::arrival_s, "s", "when it would arrive"),
                      field("entry_s", &R::entry_s, "s", "the earliest safe entry"),
                      field("entry_z_m", &R::entry_z_m, "m", "its altitude at the entry")};
  }
};

struct ClimbHeldEvent {
  double t_s = 0.0;
  UavId uav;
  UavId above_uav;
  double z_m = 0.0, gap_m = 0.0;
  static constexpr RecordInfo info{
      "climb_held", "a climb held level below a UAV that stopped gaining, once per episode"};
  static constexpr auto fields() {
    using R = ClimbHeldEvent;
    return std::tuple{time_field<R>(), field("uav", &R::uav, "", "the held climber"),
                      field("above_uav", &R::above_uav, "", "the UAV above it"),
                      field("z_m", &R::z_m, "m", "the held climber's altitude"),
                      field("gap_m", &R::gap_m, "m", "the vertical gap")};
  }
};

struct WindEstimatedEvent {
  double t_s = 0.0;
  UavId uav;
  double wind_x_mps = 0.0, wind_y_mps = 0.0;
  std::int64_t circles = 0;
  double true_x_mps = 0.0, true_y_mps = 0.0;
  double error_mps = 0.0;
  static constexpr RecordInfo info{
      "wind_estimated", "a UAV's wind estimate after each whole circle (thermals/wind_estimator.hpp), "
                        "against the true mean wind at its altitude"};
  static constexpr auto fields() {
    using R = WindEstimatedEvent;
    return std::tuple{time_field<R>(), field("uav", &R::uav, "", "the circling UAV"),
                      field("wind_x_mps", &R::wind_x_mps, "m/s", "its estimate: the mean drift of its last circles"),
                      field("wind_y_mps", &R::wind_y_mps, "m/s", ""),
                      field("circles", &R::circles, "", "circles averaged"),
                      field("true_x_mps", &R::true_x_mps, "m/s", "the true mean wind at its altitude (no gusts)"),
                      field("true_y_mps", &R::true_y_mps, "m/s", ""),
                      field("error_mps", &R::error_mps, "m/s", "the estimate's distance from the truth")};
  }
};

struct ThermalEnteredEvent {
  double t_s = 0.0;
  UavId uav;
  ThermalId thermal;
  double z_m = 0.0;
  static constexpr RecordInfo info{"thermal_entered", "a climb started in a believed thermal"};
  static constexpr auto fields() {
    using R = ThermalEnteredEvent;
    return std::tuple{time_field<R>(), field("uav", &R::uav, "", ""),
                      field("thermal", &R::thermal, "", ""),
                      field("z_m", &R::z_m, "m", "altitude at the entry")};
  }
};

struct ThermalExitedEvent {
  double t_s = 0.0;
  UavId uav;
  ThermalId thermal;
  double z_m = 0.0, gained_m = 0.0;
  bool stalled = false;
  static constexpr RecordInfo info{"thermal_exited", "a climb ended"};
  static constexpr auto fields() {
    using R = ThermalExitedEvent;
    return std::tuple{time_field<R>(), field("uav", &R::uav, "", ""),
                      field("thermal", &R::thermal, "", ""),
                      field("z_m", &R::z_m, "m", "altitude at the exit"),
                      field("gained_m", &R::gained_m, "m", "since the entry"),
                      field("stalled", &R::stalled, "", "1: left early, no height gained")};
  }
};

struct NoFeasiblePlanEvent {
  double t_s = 0.0;
  UavId uav;
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  static constexpr RecordInfo info{"no_feasible_plan",
                                   "nothing reachable within the margins (once per episode)"};
  static constexpr auto fields() {
    using R = NoFeasiblePlanEvent;
    return std::tuple{time_field<R>(), field("uav", &R::uav, "", ""), field("x_m", &R::x_m, "m", ""),
                      field("y_m", &R::y_m, "m", ""), field("z_m", &R::z_m, "m", "")};
  }
};

struct RrtResolutionEvent {
  double t_s = 0.0;
  UavId uav;
  std::int64_t uavs = 0;
  std::int64_t conflicts = 0;
  planner::DeconflictionStatus status = planner::DeconflictionStatus::failed;
  planner::DeconflictionMethod method = planner::DeconflictionMethod::none;
  std::int64_t iterations = 0;
  double wall_us = 0.0;
  double min_separation_m = 0.0;
  static constexpr RecordInfo info{"rrt_resolution", "a group in conflict, resolved or not"};
  static constexpr auto fields() {
    using R = RrtResolutionEvent;
    return std::tuple{time_field<R>(), field("uav", &R::uav, "", "the first UAV replanned"),
                      field("uavs", &R::uavs, "", "UAVs replanned"),
                      field("conflicts", &R::conflicts, "", "predicted conflicts in the group"),
                      field("status", &R::status, "", ""), field("method", &R::method, "", ""),
                      field("iterations", &R::iterations, "", "planner iterations"),
                      field("wall_us", &R::wall_us, "us", "the planner's wall time", wall_clock),
                      field("min_separation_m", &R::min_separation_m, "m",
                            "smallest separation of the plan (-1: none)")};
  }
};

struct ManeuverEvent {
  double t_s = 0.0;
  UavId uav;
  double duration_s = 0.0;
  std::int64_t segments = 0;
  static constexpr RecordInfo info{"maneuver", "a UAV given a deconfliction maneuver, which it flies first"};
  static constexpr auto fields() {
    using R = ManeuverEvent;
    return std::tuple{time_field<R>(), field("uav", &R::uav, "", "the UAV that flies it"),
                      field("duration_s", &R::duration_s, "s", "how long it lasts (unless another replaces it)"),
                      field("segments", &R::segments, "", "turn-rate segments")};
  }
};

struct SeparationLossEvent {
  double t_s = 0.0;
  UavId uav_a;
  UavId uav_b;
  double horizontal_m = 0.0, vertical_m = 0.0;
  static constexpr RecordInfo info{"separation_loss",
                                   "a loss of separation in the simulated flight, once per episode"};
  static constexpr auto fields() {
    using R = SeparationLossEvent;
    return std::tuple{time_field<R>(), field("uav_a", &R::uav_a, "", "the lower id"),
                      field("uav_b", &R::uav_b, "", "the higher id"),
                      field("horizontal_m", &R::horizontal_m, "m", "horizontal distance"),
                      field("vertical_m", &R::vertical_m, "m", "vertical distance")};
  }
};

struct AreaExitEvent {
  double t_s = 0.0;
  UavId uav;
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  double heading_rad = 0.0;
  FlightMode mode = FlightMode::glide;
  bool maneuvering = false;
  static constexpr RecordInfo info{"area_exit",
                                   "a UAV left the mission area (once per excursion), and what it was flying"};
  static constexpr auto fields() {
    using R = AreaExitEvent;
    return std::tuple{time_field<R>(), field("uav", &R::uav, "", ""),
                      field("x_m", &R::x_m, "m", "where it crossed the edge"), field("y_m", &R::y_m, "m", ""),
                      field("z_m", &R::z_m, "m", ""), field("heading_rad", &R::heading_rad, "rad", ""),
                      field("mode", &R::mode, "", "the autopilot's mode"),
                      field("maneuvering", &R::maneuvering, "", "flying a deconfliction maneuver")};
  }
};

struct ThermalForgottenEvent {
  double t_s = 0.0;
  ThermalId thermal;
  static constexpr RecordInfo info{"thermal_forgotten", "belief expired"};
  static constexpr auto fields() {
    using R = ThermalForgottenEvent;
    return std::tuple{time_field<R>(), field("thermal", &R::thermal, "", "belief id")};
  }
};

struct ThermalMergedEvent {
  double t_s = 0.0;
  ThermalId thermal;
  ThermalId into;
  std::int64_t passes = 0;
  bool identified = false;
  double x_m = 0.0, y_m = 0.0, w_mps = 0.0, radius_m = 0.0, drift_x_mps = 0.0, drift_y_mps = 0.0;
  static constexpr RecordInfo info{
      "thermal_merged",
      "two beliefs whose centres came within the association distance: one thermal, the older id kept"};
  static constexpr auto fields() {
    using R = ThermalMergedEvent;
    return std::tuple{time_field<R>(), field("thermal", &R::thermal, "", "belief id merged away"),
                      field("into", &R::into, "", "belief id it became part of"),
                      field("passes", &R::passes, "", "the merged belief's passes"),
                      field("identified", &R::identified, "", "either belief was identified"),
                      field("x_m", &R::x_m, "m", "merged centre now"), field("y_m", &R::y_m, "m", ""),
                      field("w_mps", &R::w_mps, "m/s", "merged strength"),
                      field("radius_m", &R::radius_m, "m", "merged radius"),
                      field("drift_x_mps", &R::drift_x_mps, "m/s", "merged drift"),
                      field("drift_y_mps", &R::drift_y_mps, "m/s", "")};
  }
};

struct ThermalPointsExpiredEvent {
  double t_s = 0.0;
  ThermalId thermal;
  static constexpr RecordInfo info{"thermal_points_expired",
                                   "thermal points not flown in time, dropped (the belief stays)"};
  static constexpr auto fields() {
    using R = ThermalPointsExpiredEvent;
    return std::tuple{time_field<R>(), field("thermal", &R::thermal, "", "belief id")};
  }
};

struct PlanDeferredEvent {
  double t_s = 0.0;
  UavId uav;
  static constexpr RecordInfo info{"plan_deferred",
                                   "a new plan that would turn into traffic waits, the old one flown"};
  static constexpr auto fields() {
    using R = PlanDeferredEvent;
    return std::tuple{time_field<R>(), field("uav", &R::uav, "", "")};
  }
};

struct ThermalBornEvent {
  double t_s = 0.0;
  ThermalId thermal;
  double x_m = 0.0, y_m = 0.0, peak_mps = 0.0, radius_m = 0.0, max_altitude_m = 0.0;
  double drift_x_mps = 0.0, drift_y_mps = 0.0, lifetime_s = 0.0;
  static constexpr RecordInfo info{"thermal_born", "a thermal born during the run (truth)"};
  static constexpr auto fields() {
    using R = ThermalBornEvent;
    return std::tuple{time_field<R>(), field("thermal", &R::thermal, "", "true thermal id"),
                      field("x_m", &R::x_m, "m", "centre"), field("y_m", &R::y_m, "m", ""),
                      field("peak_mps", &R::peak_mps, "m/s", "peak vertical velocity"),
                      field("radius_m", &R::radius_m, "m", ""),
                      field("max_altitude_m", &R::max_altitude_m, "m", ""),
                      field("drift_x_mps", &R::drift_x_mps, "m/s", ""),
                      field("drift_y_mps", &R::drift_y_mps, "m/s", ""),
                      field("lifetime_s", &R::lifetime_s, "s", "")};
  }
};

struct ThermalDiedEvent {
  double t_s = 0.0;
  ThermalId thermal;
  double x_m = 0.0, y_m = 0.0;
  static constexpr RecordInfo info{"thermal_died", "a thermal at the end of its life (truth)"};
  static constexpr auto fields() {
    using R = ThermalDiedEvent;
    return std::tuple{time_field<R>(), field("thermal", &R::thermal, "", "true thermal id"),
                      field("x_m", &R::x_m, "m", "its last centre"), field("y_m", &R::y_m, "m", "")};
  }
};

struct ThermalLeftEvent {
  double t_s = 0.0;
  ThermalId thermal;
  double x_m = 0.0, y_m = 0.0;
  ThermalId reentered_as;
  static constexpr RecordInfo info{
      "thermal_left",
      "a thermal whose reach has drifted out of the area; with a periodic boundary a new "
      "thermal re-enters in its place at the opposite edge (truth)"};
  static constexpr auto fields() {
    using R = ThermalLeftEvent;
    return std::tuple{time_field<R>(), field("thermal", &R::thermal, "", "true thermal id"),
                      field("x_m", &R::x_m, "m", "its centre as it left"),
                      field("y_m", &R::y_m, "m", ""),
                      field("reentered_as", &R::reentered_as, "",
                            "the thermal born in its place at the opposite edge (-1: none)")};
  }
};

struct ThermalBirthSkippedEvent {
  double t_s = 0.0;
  static constexpr RecordInfo info{"thermal_birth_skipped",
                                   "a birth drawn with no room at the separation (truth)"};
  static constexpr auto fields() {
    using R = ThermalBirthSkippedEvent;
    return std::tuple{time_field<R>()};
  }
};

struct FlightPlanEvent {
  double t_s = 0.0;
  UavId uav;
  std::int64_t plan = 0;
  planner::PlanKind kind = planner::PlanKind::hold;
  std::int64_t waypoints = 0;
  static constexpr RecordInfo info{
      "flight_plan", "each new plan (a plan with the same targets as the one flown is not repeated)"};
  static constexpr auto fields() {
    using R = FlightPlanEvent;
    return std::tuple{time_field<R>(), field("uav", &R::uav, "", ""),
                      field("plan", &R::plan, "", "row number, the key of flight_plan_waypoints"),
                      field("kind", &R::kind, "", "the plan's shape"),
                      field("waypoints", &R::waypoints, "", "how many, the start included")};
  }
};

struct FlightPlanWaypointEvent {
  std::int64_t plan = 0;
  std::int64_t index = 0;
  planner::WaypointKind kind = planner::WaypointKind::poi;
  double x_m = 0.0, y_m = 0.0, z_m = 0.0, eta_s = 0.0;
  PointId point;
  ThermalId thermal;
  static constexpr RecordInfo info{"flight_plan_waypoints", "the waypoints of each logged plan"};
  static constexpr auto fields() {
    using R = FlightPlanWaypointEvent;
    return std::tuple{field("plan", &R::plan, "", "its flight_plan row"),
                      field("index", &R::index, "", "0: the start"),
                      field("kind", &R::kind, "", ""), field("x_m", &R::x_m, "m", ""),
                      field("y_m", &R::y_m, "m", ""),
                      field("z_m", &R::z_m, "m", "expected altitude; the exit altitude of a climb"),
                      field("eta_s", &R::eta_s, "s", "the planner's time of arrival"),
                      field("point", &R::point, "", ""), field("thermal", &R::thermal, "", "")};
  }
};

/// A table per record kind, in memory until the run file is written.
template <class... Records>
class RecordTables {
 public:
  template <class R>
  void add(const R& record) {
    std::get<std::vector<R>>(tables_).push_back(record);
  }
  template <class R>
  const std::vector<R>& of() const {
    return std::get<std::vector<R>>(tables_);
  }
  template <class R>
  std::vector<R>& of() {
    return std::get<std::vector<R>>(tables_);
  }
  /// Calls f(records) for each kind's vector, in declaration order.
  template <class F>
  void for_each(F&& f) const {
    std::apply([&](const auto&... tables) { (f(tables), ...); }, tables_);
  }
  template <class F>
  void for_each(F&& f) {
    std::apply([&](auto&... tables) { (f(tables), ...); }, tables_);
  }

 private:
  std::tuple<std::vector<Records>...> tables_;
};

/// Every event kind of a run (/events/<name>).
using EventLog = RecordTables<
    PoiVisitedEvent, UavFailedEvent, WaypointReachedEvent, ThermalPointVisitedEvent,
    ThermalDetectedEvent, ThermalIdentifiedEvent, AssignmentEvent, ThermalWaitEvent,
    ClimbHeldEvent, WindEstimatedEvent, ThermalEnteredEvent, ThermalExitedEvent, NoFeasiblePlanEvent,
    RrtResolutionEvent, ManeuverEvent, SeparationLossEvent, AreaExitEvent, ThermalForgottenEvent, ThermalMergedEvent,
    ThermalPointsExpiredEvent,
    PlanDeferredEvent, ThermalBornEvent, ThermalDiedEvent, ThermalLeftEvent, ThermalBirthSkippedEvent,
    FlightPlanEvent, FlightPlanWaypointEvent>;

}  // namespace soarsim::sim
