#pragma once
/// @file
/// A scenario: everything one run needs, loaded strictly from YAML (schema in
/// scenarios/README.md; defaults are the paper's Table I). This is the only part
/// of soarsim that knows YAML; the engine sees plain structs.
///
/// Loading has two steps: parse (the file, with every key checked) and resolve
/// (apply command-line overrides and draw the random placements from the seed).
/// Both throw ScenarioError naming file, line, column and key.

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <tuple>
#include <vector>

#include "soarsim/common/enum_names.hpp"
#include "soarsim/common/geometry.hpp"
#include "soarsim/common/paper.hpp"
#include "soarsim/common/param.hpp"
#include "soarsim/planner/conflict_resolver.hpp"
#include "soarsim/planner/deconfliction.hpp"
#include "soarsim/planner/local_path_planner.hpp"
#include "soarsim/planner/mission_planner.hpp"
#include "soarsim/planner/planar_bounds.hpp"
#include "soarsim/planner/thermal_manager.hpp"
#include "soarsim/sim/altimeter.hpp"
#include "soarsim/sim/autopilot.hpp"
#include "soarsim/thermals/detector.hpp"
#include "soarsim/sim/glider.hpp"
#include "soarsim/sim/scenario_error.hpp"
#include "soarsim/thermals/truth/field.hpp"
#include "soarsim/thermals/wind_estimator.hpp"
#include "soarsim/thermals/truth/generator.hpp"
#include "soarsim/thermals/truth/thermal.hpp"

namespace soarsim::sim {

struct SimulationParams {
  double dt_s = 0.1;
  double duration_limit_s = 7200.0;
  std::uint64_t seed = 1;

  static constexpr auto params() {
    using P = SimulationParams;
    return std::tuple{
        param("dt_s", &P::dt_s, "s", ParamRange::open_closed(0.0, 1.0), "fixed engine step"),
        param("duration_limit_s", &P::duration_limit_s, "s", ParamRange::open_closed(0.0, 1e7),
              "the run stops here if the mission is not over"),
        param("seed", &P::seed, "", ParamRange::non_negative(), "seeds every random stream of the run"),
    };
  }
};

/// A WGS-84 point that the local frame's origin (0, 0) sits at (for KML export).
struct GeodeticOrigin {
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;
  double altitude_m = 0.0;
};

/// The mission area is [0, width_m] x [0, height_m], divided in square cells.
struct EnvironmentParams {
  double width_m = 2000.0;
  double height_m = 2000.0;
  double cell_size_m = paper::kCellSize_m;
  std::optional<GeodeticOrigin> origin;  ///< read by hand: a nested mapping with required keys

  static constexpr auto params() {
    using P = EnvironmentParams;
    return std::tuple{
        param("width_m", &P::width_m, "m", ParamRange::open_closed(0.0, 1e6),
              "the mission area's extent along x (the paper does not give it; 2 km x 2 km fits "
              "its mission times, models.md §5)"),
        param("height_m", &P::height_m, "m", ParamRange::open_closed(0.0, 1e6),
              "... and along y"),
        param("cell_size_m", &P::cell_size_m, "m", ParamRange::open_closed(0.0, 1e6),
              "Table I: wind-map cell (at most `width_m` and `height_m`)"),
    };
  }
  /// The mission area, from the origin: what planners keep to and the fence.
  planner::PlanarBounds area() const { return {Vec2::Zero(), Vec2(width_m, height_m)}; }
};

/// UAVs: an explicit list, or a count placed at random (uniform in the area,
/// away from its edges and from each other).
struct UavSpec {
  std::vector<GliderState> list;  ///< each UAV's start (the glider's state at t = 0)
  int count = 1;
  double z_m = 500.0;
  double min_spacing_m = 200.0;
  double margin_m = 100.0;

  static constexpr auto params() {
    using P = UavSpec;
    using R = ParamRange;
    return std::tuple{
        param("z_m", &P::z_m, "m", R::open_closed(0.0, 20000.0),
              "starting altitude (above `min_altitude_m`)"),
        param("min_spacing_m", &P::min_spacing_m, "m", R::closed(0.0, 1e6),
              "for `count`: UAVs start at least this far apart"),
        param("margin_m", &P::margin_m, "m", R::closed(0.0, 1e6),
              "for `count`: UAVs start at least this far from the edges"),
        param("count", &P::count, "", R::closed(1, 1000),
              "number of UAVs, placed uniformly in the area, headings uniform; drawn from the "
              "stream `uavs.placement`"),
    };
  }
};

/// PoIs: an explicit list, or a count drawn uniformly in the area (away from its edges).
struct PoiSpec {
  std::optional<std::uint64_t> seed;  ///< draws the PoIs on its own (none: the run's seed)
  std::vector<Vec2> list;
  int count = 10;
  double margin_m = 100.0;
  double visit_radius_m = 30.0;

  static constexpr auto params() {
    using P = PoiSpec;
    using R = ParamRange;
    return std::tuple{
        param("seed", &P::seed, "", R::non_negative(),
              "draw the PoIs from their own seed instead of `simulation.seed`, so a sweep that "
              "varies the run seed keeps one PoI layout"),
        param("margin_m", &P::margin_m, "m", R::closed(0.0, 1e6),
              "for `count`: PoIs lie at least this far from the edges"),
        param("visit_radius_m", &P::visit_radius_m, "m", R::open_closed(0.0, 10000.0),
              "a PoI is visited by the first UAV (lowest id first) this close, horizontally"),
        param("count", &P::count, "", R::closed(1, 100000), "number of PoIs drawn (stream `pois`)"),
    };
  }
};

/// Separation (paper §III, §V; Table I).
struct SeparationParams {
  planner::SeparationMinima minima;  ///< horizontal_m, vertical_m (Table I)
  double d_safety_m = paper::kDSafety_m;
  double t_visit_s = paper::kTVisit_s;
  /// Ours: a climber is held level (VerticalMode::held_climb) while a UAV above
  /// it within horizontal_m + this is less than max(vertical_m, d_safety_m) +
  /// this higher and not climbing as fast as it would: the Thermal Manager's
  /// slots assume every climber reaches its exit altitude, and one that stops
  /// short (a lower top than believed, weaker lift) would be caught from below.
  double climb_stack_margin_m = 15.0;
  /// ... and the UAV above keeps ahead (holds nobody) while its recent climb
  /// rate is within this of the nominal climb rate.
  double climb_stack_rate_margin_mps = 0.3;
  /// Ours: the Thermal Manager times a slot behind another climber this much
  /// more than d_safety_m below it (planner::ClimbRequest::margin_m). 0 (off) by
  /// default: measured before the thermal's queue (planner::keeps_clear_of), 10 m
  /// ended the swaps of two waiting UAVs, and over 30,000 stress missions lost
  /// separation as often, elsewhere (README, "Conflicts and deconfliction").
  double slot_margin_m = 0.0;

  static constexpr auto params() {
    using P = SeparationParams;
    using R = ParamRange;
    return std::tuple{
        flatten(&P::minima),
        param("d_safety_m", &P::d_safety_m, "m", R::closed(0.0, 1e5),
              "Table I: vertical gap between climbers in a thermal"),
        param("t_visit_s", &P::t_visit_s, "s", R::closed(0.0, 1e5),
              "Table I: Point Assigner hysteresis"),
        param("climb_stack_margin_m", &P::climb_stack_margin_m, "m", R::closed(0.0, 1e4),
              "ours: a climber is held level (circling, no higher) while a UAV above it within "
              "`horizontal_m` + this horizontally is less than max(`vertical_m`, `d_safety_m`) + "
              "this higher and not climbing nearly as fast. The Thermal Manager's slots assume "
              "every climber reaches its exit altitude; one that stops short (a lower top than "
              "believed, weaker lift) would otherwise be caught from below"),
        param("climb_stack_rate_margin_mps", &P::climb_stack_rate_margin_mps, "m/s",
              R::closed(0.0, 20.0),
              "... and the UAV above holds nobody while its recent climb rate is within this of "
              "the nominal climb rate"),
        param("slot_margin_m", &P::slot_margin_m, "m", R::closed(0.0, 1e4),
              "ours: the Thermal Manager times a slot behind another climber this much more than "
              "`d_safety_m` below it, and a UAV new to a thermal keeps it from every slot there; "
              "one whose plan already held a slot there is checked at `d_safety_m` alone. 0: off, "
              "the paper's"),
    };
  }
};

enum class PlannerKind : std::uint8_t {
  brhs,           ///< the paper's: BRHS local planners, Point Assigner, Thermal Manager
  nearest_first,  ///< fly to the nearest unvisited PoI (the baseline)
};
inline constexpr std::array<std::string_view, 2> kPlannerKindNames = {"brhs", "nearest_first"};
constexpr std::span<const std::string_view> enum_names(PlannerKind) { return kPlannerKindNames; }

struct PlannerConfig {
  PlannerKind kind = PlannerKind::brhs;
  planner::LocalPlannerParams local;
  double period_s = 1.0;
  double offset_s = 0.0;
  bool stagger = false;  ///< spread the UAVs' planning over the period

  /// period_s and offset_s are whole numbers of simulation.dt_s steps: the reader checks.
  static constexpr auto params() {
    using P = PlannerConfig;
    using R = ParamRange;
    return std::tuple{
        param("kind", &P::kind, "", R::any(),
              "`brhs`: BRHS Local Path Planners, Point Assigner and Thermal Manager (the paper's); "
              "`nearest_first`: each UAV flies to the nearest PoI no lower id has taken (the "
              "baseline)"),
        flatten(&P::local),
        param("period_s", &P::period_s, "s", R::open_closed(0.0, 3600.0),
              "the paper's replanning period"),
        param("offset_s", &P::offset_s, "s", R::closed(0.0, 3600.0), "first planning time"),
        param("stagger", &P::stagger, "", R::any(),
              "spread the UAVs' planning over the period (UAV i at `offset + i * period / n`)"),
    };
  }
};

/// The thermal field: its parameters, the generator's inputs and explicit thermals.
/// The field's area is the environment's (with this section's placement margin).
struct ThermalsSpec {
  /// Seeds the wind map (generator, births, noise) on its own: the same wind map
  /// whatever the run's seed. None: the run's seed.
  std::optional<std::uint64_t> seed;
  thermals::truth::FieldParams field;
  thermals::truth::GeneratorParams generator;
  std::vector<thermals::truth::Thermal> list;  ///< explicit thermals (ids 0, 1, ...)

  static constexpr auto params() {
    using P = ThermalsSpec;
    return std::tuple{
        param("seed", &P::seed, "", ParamRange::non_negative(),
              "generate the field (thermals, noise, births) from its own seed instead of "
              "`simulation.seed`: the same wind map for every run of a sweep (paper §VI-B)"),
        flatten(&P::generator),
        flatten(&P::field),
    };
  }
};

/// Thermal detection (paper §IV-B, C): the detectors, the Thermal Manager's
/// estimation and the Mission Planner's thermal points.
struct DetectionConfig {
  /// How far off a centred circle's centre is taken to be from the thermal's.
  double centring_sigma_m = 15.0;
  thermals::DetectorParams detector;
  planner::ThermalManagerParams manager;
  planner::MissionPlannerParams mission;
  thermals::WindEstimatorParams wind;  ///< each UAV's wind estimate from its circles

  static constexpr auto params() {
    using P = DetectionConfig;
    return std::tuple{
        flatten(&P::detector),
        flatten(&P::manager),
        flatten(&P::mission),
        group("wind", &P::wind, "each UAV's estimate of the wind from its circles' drift"),
        param("centring_sigma_m", &P::centring_sigma_m, "m", ParamRange::open_closed(0.0, 1e4),
              "a circle centred on a thermal's lift is a measurement of its centre with this "
              "error"),
    };
  }
};

/// Conflict detection and resolution (paper §V).
using DeconflictionConfig = planner::ConflictResolutionParams;

struct OutputParams {
  double log_period_s = 1.0;

  static constexpr auto params() {
    return std::tuple{param("log_period_s", &OutputParams::log_period_s, "s",
                            ParamRange::open_closed(0.0, 3600.0),
                            "UAV tracks are sampled at this period (and at a failure and at the "
                            "end); a whole number of `simulation.dt_s` steps")};
  }
};

/// A sweep's plan (soarsim sweep): the UAV counts and runs per count it makes.
/// One scenario key set from outside the file (`soarsim sweep --set`, a `sweep.set`
/// grid): key a dotted path (thermals.radius_m), value YAML text (150, [100, 200],
/// paper), read by the same strict reader as the file's own values.
struct ScenarioSetting {
  std::string key;
  std::string value;
  bool operator==(const ScenarioSetting&) const = default;
};

/// "key=value;key=value" (the /meta attribute and the sweep identity).
std::string settings_text(const std::vector<ScenarioSetting>& settings);

/// settings_text's inverse: "key=value;key=value" split at the ';' outside
/// brackets and at each part's first '='. @throws std::invalid_argument on a part with no '='
std::vector<ScenarioSetting> parse_settings_text(const std::string& text);

/// One swept key and its values (a `sweep.set` entry or a `--set`).
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;  ///< YAML text each
};

struct SweepSpec {
  std::vector<int> uav_counts;  ///< empty: the scenario's own count
  int runs = 1;
  std::vector<SweepAxis> grid;  ///< sweep.set: the Cartesian product is swept

  static constexpr auto params() {
    return std::tuple{param("runs", &SweepSpec::runs, "", ParamRange::closed(1, 100000),
                            "runs per UAV count")};
  }
};

/// Values the command line may override.
struct ScenarioOverrides {
  std::optional<std::uint64_t> seed = std::nullopt;
  std::optional<int> uav_count = std::nullopt;
};

struct Scenario {
  std::string file;         ///< path as given
  std::string source_text;  ///< the YAML text, stored in every run's /meta
  std::vector<ScenarioSetting> settings;  ///< applied over the text (its /meta settings)
  SimulationParams simulation;
  EnvironmentParams environment;
  UavSpec uavs;
  GliderParams glider;
  AutopilotParams autopilot;
  PoiSpec pois;
  SeparationParams separation;
  PlannerConfig planner;
  ThermalsSpec thermals;
  thermals::truth::AtmosphereParams atmosphere;  ///< the wind (thermals.field.wind is a copy)
  DetectionConfig detection;
  SensorParams sensors;  ///< what the detectors read (sim/altimeter.hpp)
  DeconflictionConfig deconfliction;
  OutputParams output;
  SweepSpec sweep;

  /// Where each key read from the file was (key path -> mark), for errors found later.
  std::map<std::string, SourceMark> marks;

  /// The mark of key (or of its nearest enclosing section that the file has).
  SourceMark mark_of(const std::string& key) const;
  /// A ScenarioError about key, at its mark in this scenario's file.
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

  // Resolved: the actual starts and PoIs of this run (after overrides and draws).
  std::vector<GliderState> uav_starts;
  std::vector<Vec2> poi_positions;
  std::vector<thermals::truth::Thermal> initial_thermals;  ///< explicit and generated

  std::uint64_t field_seed() const { return thermals.seed.value_or(simulation.seed); }
  std::uint64_t poi_seed() const { return pois.seed.value_or(simulation.seed); }
};


/// Parses a scenario file without resolving it. @throws ScenarioError
Scenario parse_scenario_file(const std::string& path, const std::vector<ScenarioSetting>& settings = {});
/// Parses scenario text (file names it in errors), with settings applied over the
/// file's values first; an error about a set key names the setting
/// ("--set KEY=VALUE: KEY: what is wrong"). @throws ScenarioError
Scenario parse_scenario_text(const std::string& file, const std::string& text,
                             const std::vector<ScenarioSetting>& settings = {});
/// Applies overrides and draws random placements. @throws ScenarioError
Scenario resolve_scenario(Scenario parsed, const ScenarioOverrides& overrides);
/// parse_scenario_file, then resolve_scenario. @throws ScenarioError
Scenario load_scenario(const std::string& path, const ScenarioOverrides& overrides = {});

}  // namespace soarsim::sim
