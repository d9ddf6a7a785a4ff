#pragma once
/// @file
/// The Local Path Planner (paper §III, after its ref. [4]): Bounded Recursive
/// Heuristic Search, a depth-bounded depth-first search, one per UAV, every
/// second, on belief only. Successors of a state (position, altitude, time):
///
///  - go to a task: a PoI, or the thermal points of a believed thermal flown as
///    one line from its nearer end (TP1, TPc, TP2 or the reverse);
///  - climb in a believed thermal: glide to its centre (moved by its drift),
///    wait outside if the Thermal Manager says so, climb to its usable top.
///
/// A plan ends at a task; its cost is the time it reaches it (the ETA), climbs
/// and waits included, and the plan with the lowest cost wins (ties: fewer
/// climbs, then lower ids). In a wind, ours, the cost adds what the wind adds to
/// the tour left after that task (wind_cost_to_go.hpp): without it a UAV works
/// downwind first and leaves the PoIs upwind for last. When altitude is scarce (the glide the remaining PoIs
/// need, estimated from their count and spread and shared among the team, or the
/// glide to the nearest of them with the safety coefficient, is more than the
/// height above the minimum), the altitude a plan arrives with counts
/// too (ours: without it a lone UAV saves thermals for the last moment, when its
/// belief of them is stale). A glide is feasible when the altitude above the
/// minimum covers the glide's loss times the safety coefficient, and, when a
/// thermal is believed, the loss onward to the nearest one too, arriving there
/// with thermal_reserve_m to spare. Searched
/// depth-first with the nearest candidates first and branch-and-bound on the best
/// ETA so far. When no task can be reached, the plan climbs in the reachable
/// thermal with the highest exit (the paper's 3-waypoint plan); when nothing at
/// all can be reached, it says so (infeasible) and heads for the nearest task.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <tuple>
#include <vector>

#include "soarsim/common/angles.hpp"
#include "soarsim/common/paper.hpp"
#include "soarsim/common/param.hpp"

#include "soarsim/planner/flight_plan.hpp"
#include "soarsim/planner/planar_bounds.hpp"
#include "soarsim/planner/point_assigner.hpp"
#include "soarsim/planner/points.hpp"
#include "soarsim/planner/thermal_access.hpp"
#include "soarsim/planner/thermal_manager.hpp"

namespace soarsim::planner {

/// Which thermals seen on one pass only (detected, not yet identified by a second
/// pass) a UAV may climb in.
enum class UnidentifiedClimbs : std::uint8_t {
  never,        ///< the paper: a thermal is exploited once identified
  when_scarce,  ///< ours: when the rest of the mission, or its nearest task, needs more height
                ///< than the UAV has
  always,
};
inline constexpr std::array<std::string_view, 3> kUnidentifiedClimbsNames = {"never", "when_scarce", "always"};
constexpr std::span<const std::string_view> enum_names(UnidentifiedClimbs) { return kUnidentifiedClimbsNames; }

/// What the planner knows of its own airframe (the glider model's parameters).
struct GlidePerformance {
  double airspeed_mps = paper::kAirspeed_mps;
  double sink_rate_mps = paper::kSinkRate_mps;
  double climb_rate_mps = paper::kClimbRate_mps;
  double min_altitude_m = paper::kMinAltitude_m;
  bool physical_climb = false;  ///< climb at believed w minus sink instead of climb_rate_mps
  double orbit_radius_m = 40.0;
  /// g tan(max bank) / V: the tightest turn (Table I: 30 degrees at 13.89 m/s).
  double max_turn_rate_radps = paper::kMaxTurnRate_radps;
  /// How far inside the area a climb's centre stays: its circle, and the tightest
  /// turn away from it when the climb ends, over which a wind of wind_mps carries
  /// the UAV on (a half turn, pi r / V; the planner plans climbs in the area inset
  /// by it, in the believed wind, and the autopilot ends them there).
  static double climb_margin_m(double orbit_radius_m, double tightest_turn_radius_m, double wind_mps,
                               double airspeed_mps) {
    return orbit_radius_m + tightest_turn_radius_m + wind_mps * kPi * tightest_turn_radius_m / airspeed_mps;
  }
  double climb_margin_m(double wind_mps) const {
    return climb_margin_m(orbit_radius_m, tightest_turn_radius_m(), wind_mps, airspeed_mps);
  }
  /// The radius of a full-bank turn: V / max turn rate (34 m for Table I).
  double tightest_turn_radius_m() const { return airspeed_mps / max_turn_rate_radps; }

  double glide_slope() const { return sink_rate_mps / airspeed_mps; }
};

struct LocalPlannerParams {
  int depth = 3;                      ///< actions in a plan, at most
  double safety_coefficient = 1.1;    ///< on every glide's altitude loss
  /// Climbs end at this ceiling (and below a thermal's believed top) ...
  double climb_ceiling_m = 1000.0;
  /// ... or, when this is above 0, at what the remaining PoIs need: this times the
  /// estimated glide of the remaining tour, plus the reserve. Off by default:
  /// measured, it shortens missions but strands more of them (the estimate
  /// ignores detours; 1 gave repeated short climbs that ran out).
  double climb_need_factor = 0.0;
  double top_margin_m = 20.0;         ///< exit this far below a believed top
  double exit_tolerance_m = 10.0;     ///< the autopilot's: a climb smaller than this is no climb
  /// A climb gains at least this (ours): without it, a UAV just out of a thermal
  /// below the ceiling would circle back for a few metres, again and again.
  double min_climb_gain_m = 30.0;
  /// Climb in thermals seen once only: in a wind a second pass through a drifting
  /// thermal costs a flight back upwind, so a UAV short of height takes the lift it
  /// has found (as a pilot turns in lift he flies into).
  UnidentifiedClimbs climb_in_unidentified = UnidentifiedClimbs::when_scarce;
  double hold_offset_m = 60.0;        ///< wait this far outside a thermal's believed radius
  double min_climb_rate_mps = 0.2;    ///< slower climbs are not worth it
  /// Height above the minimum to keep for reaching the nearest believed thermal
  /// (ours, not the paper's: a belief seen minutes ago can be tens of metres off,
  /// and the UAV needs time to find the lift).
  double thermal_reserve_m = 100.0;
  /// How far a belief may have drifted off since it was last observed (drift
  /// prior times its age) and still be planned on: about the search's reach.
  double max_centre_uncertainty_m = 150.0;
  double drift_sigma_mps = 0.5;  ///< the Thermal Manager's drift prior
  /// When altitude is scarce (below what the rest of the mission, or its nearest
  /// task, needs), a metre gained is worth this many times what a net metre of
  /// climb costs: 1 / climb rate in still air; in a wind also the way back
  /// upwind over the drift the climb gave, which takes back part of the metre
  /// (3.17 times as much at 6 m/s).
  /// Above 1, climbing in a good thermal on the way wins.
  double scarce_altitude_weight = 1.2;
  /// ... and a thermal's points are worth this many seconds of ETA: their second
  /// pass identifies a thermal the UAV may then climb in (ours: the paper gives
  /// thermal points no priority).
  double scarce_thermal_point_bonus_s = 60.0;
  /// In a wind, a plan's cost adds what the wind adds to the least time of the
  /// tour left after its task (ours; wind_cost_to_go.hpp). Without it, measured
  /// on Table III's lone UAV in 6 m/s, 27 of 100 missions land out.
  bool wind_cost_to_go = true;

  /// The scenario's planner keys (exit_tolerance_m and drift_sigma_mps are copied
  /// from the autopilot and the detection sections).
  static constexpr auto params() {
    using P = LocalPlannerParams;
    using R = ParamRange;
    return std::tuple{
        param("depth", &P::depth, "", R::closed(1, 8), "BRHS actions per plan (the authors' depth)"),
        param("safety_coefficient", &P::safety_coefficient, "", R::closed(1.0, 10.0),
              "on every glide's altitude loss (the authors' value)"),
        param("climb_ceiling_m", &P::climb_ceiling_m, "m", R::open_closed(0.0, 20000.0),
              "where a climb ends while a thermal's top is not known"),
        param("climb_need_factor", &P::climb_need_factor, "", R::closed(0.0, 100.0),
              "ours: when above 0, a climb ends once the UAV has this times what the rest of the "
              "mission needs (plus `thermal_reserve_m`), if that is below the ceiling. Off: "
              "measured, it shortens missions but strands more of them"),
        param("top_margin_m", &P::top_margin_m, "m", R::closed(0.0, 1000.0),
              "exit this far below a believed top (a climb that stalled at the top)"),
        param("climb_in_unidentified", &P::climb_in_unidentified, "", R::any(),
              "climb in thermals seen once only (detected, not yet identified): `never` (the "
              "paper's reading), `when_scarce` (ours: when the rest of the mission, or the nearest "
              "task, needs more height than the UAV has; in a wind a second pass costs a flight "
              "back upwind) or `always`"),
        param("hold_offset_m", &P::hold_offset_m, "m", R::closed(0.0, 5000.0),
              "wait for a safe entry this far outside a thermal's believed radius"),
        param("min_climb_rate_mps", &P::min_climb_rate_mps, "m/s", R::closed(0.0, 20.0),
              "slower climbs are not planned"),
        param("thermal_reserve_m", &P::thermal_reserve_m, "m", R::closed(0.0, 10000.0),
              "ours: arrive at the nearest believed thermal with this much above the minimum, to "
              "have time to find its lift (not after the last task: the mission is over then)"),
        param("max_centre_uncertainty_m", &P::max_centre_uncertainty_m, "m", R::positive(),
              "ours: a thermal whose centre may have drifted further than this since last "
              "observed (drift prior x age) is not planned on"),
        param("scarce_altitude_weight", &P::scarce_altitude_weight, "", R::closed(0.0, 10.0),
              "ours: when the remaining PoIs need more height than the UAV has (the glide of a "
              "nearest-first tour through them, shared among the team, in the believed wind, "
              "times `safety_coefficient`; or the glide to the nearest of them), a metre gained is "
              "worth this many times what a net metre of climb costs (1 / climb rate in still air; "
              "in a wind also flying back upwind the drift it gave)"),
        param("min_climb_gain_m", &P::min_climb_gain_m, "m", R::closed(0.0, 1e4),
              "ours: a climb must gain at least this; otherwise a UAV just out of a thermal below "
              "the ceiling circles back for a few metres, again and again"),
        param("scarce_thermal_point_bonus_s", &P::scarce_thermal_point_bonus_s, "s",
              R::closed(0.0, 1e5),
              "ours: ... and a thermal's points count this many seconds nearer, since their "
              "second pass identifies a thermal to climb in"),
        param("wind_cost_to_go", &P::wind_cost_to_go, "", R::any(),
              "ours: in a wind, a plan's cost adds what the wind adds to the least time of the "
              "tour left after its task (reaching both ends of the remaining tasks, PoIs and thermal "
              "points, along the wind), "
              "so a UAV does not work downwind first and leave the PoIs upwind for last"),
    };
  }
};

/// Everything one UAV's planner reads (a snapshot of belief).
struct PlannerView {
  double now_s = 0.0;
  UavReport self;
  ThermalId climbing_in;            ///< the thermal it is circling in now, or none
  double climbing_exit_m = 0.0;     ///< ... and the altitude it climbs to
  double climbing_entry_s = 0.0;    ///< ... and when and where it entered
  double climbing_entry_z_m = 0.0;
  std::span<const MissionPoint> points;
  std::span<const BelievedThermal> thermals;
  const PointAssigner* assigner = nullptr;
  const ThermalAccess* access = nullptr;
  double d_safety_m = 25.0;
  /// A slot behind another climber keeps this more than d_safety from it (ClimbRequest::margin_m).
  double slot_margin_m = 0.0;
  /// The horizontal separation minimum: two UAVs waiting at one thermal at once
  /// hold on circles at least this far apart.
  double horizontal_separation_m = 50.0;
  /// A hold circle keeps this clear of every climber's circle it could meet in
  /// altitude while it waits (the climb stack rule's horizontal reach: the
  /// minimum plus its margin), so a UAV waiting there never holds a climber.
  double hold_clearance_m = 65.0;
  /// Where the climbs in progress circle, as their climbers report them: the
  /// other UAVs' circles that holds keep clear of (a climber's centring moves its
  /// circle off the believed centre, toward where the lift is). In ascending UAV id.
  std::span<const ClimbCircle> climb_circles;
  int team_size = 1;  ///< active UAVs sharing the remaining PoIs
  /// The wind the UAV believes (WindBelief::for_uav): legs are costed by their air
  /// distance (ground_glide.hpp), so headwind legs take longer and lose more height.
  Vec2 wind_mps = Vec2::Zero();
  /// The mission area: a climb is planned only in a thermal whose centre is inside
  /// it from the UAV's arrival to its exit (in a wind, thermals drift out of it, and
  /// a climb there would carry the UAV out), and thermal points are flown only
  /// while their drift keeps them inside. Absent: no boundary.
  std::optional<PlanarBounds> area;
};

struct LocalPlan {
  bool feasible = false;             ///< a plan within the safety margins exists
  FlightPlan plan;
  std::vector<Proposal> proposals;   ///< the plan's points with their ETAs
  std::vector<ClimbSlot> slots;      ///< the plan's climbs
  std::int64_t nodes = 0;            ///< search nodes expanded
};

class LocalPathPlanner {
 public:
  LocalPathPlanner(const LocalPlannerParams& params, const GlidePerformance& glider);

  /// @param excluded points not to plan for (the assigner refused them this round)
  LocalPlan plan(const PlannerView& view, std::span<const PointId> excluded = {}) const;

  const LocalPlannerParams& params() const { return params_; }
  const GlidePerformance& glider() const { return glider_; }

 private:
  LocalPlannerParams params_;
  GlidePerformance glider_;
};

}  // namespace soarsim::planner
