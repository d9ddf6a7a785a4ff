#pragma once
/// @file
/// The true thermal field (paper §IV-A; models.md §1): every living thermal, the
/// nearest one's updraft where several are near, an optional environmental sink,
/// and zero-mean Gaussian noise per cell of the 2-D wind-map grid. Thermals drift,
/// decay over their lifetime, die, and are born during the mission.
///
/// Time: advance_to(t) processes births and deaths up to t; sample() answers for
/// any time from then on (the RK stages of the step after t), using the thermals
/// alive at the last advance.
///
/// Randomness, all from the field's own streams: births from "thermals.births";
/// the noise of cell (i, j) in noise epoch e = floor(t / noise_period_s) is a
/// counter-based normal of (i, j, e) from "thermals.noise". So the same seed gives
/// the same field whatever the UAVs do, and samples are independent of the order
/// in which they are asked.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <tuple>
#include <vector>

#include "soarsim/common/enum_names.hpp"
#include "soarsim/common/ids.hpp"
#include "soarsim/common/paper.hpp"
#include "soarsim/common/param.hpp"
#include "soarsim/common/random.hpp"
#include "soarsim/thermals/truth/thermal.hpp"
#include "soarsim/thermals/truth/wind.hpp"
#include "soarsim/thermals/updraft.hpp"

namespace soarsim::thermals::truth {

/// How a thermal's vertical velocity depends on position (models.md §1).
enum class UpdraftModel : std::uint8_t {
  paper,     ///< peak x Allen's radial shape with r2 = radius; 0 at and above max altitude
  allen,     ///< Allen's full height-dependent model: zi = max altitude, w* = peak
  gaussian,  ///< peak exp(-(r/R)^2), R = radius (ArduPilot SITL's); 0 at and above max altitude
  lenschow,  ///< Lenschow's Gaussian that widens with height: zi = max altitude, w* = peak
  bubble,    ///< a bubble of radius R rising from the ground (Lawrance and Sukkarieh's toroid)
};
inline constexpr std::array<std::string_view, 5> kUpdraftModelNames = {"paper", "allen", "gaussian",
                                                                       "lenschow", "bubble"};
constexpr std::span<const std::string_view> enum_names(UpdraftModel) { return kUpdraftModelNames; }

/// The sink of the air between thermals.
enum class EnvironmentalSink : std::uint8_t {
  none,          ///< still air between thermals
  mass_balance,  ///< Allen's: what the thermals lift sinks over the rest of the area
  constant,      ///< a fixed sink_mps
};
inline constexpr std::array<std::string_view, 3> kEnvironmentalSinkNames = {"none", "mass_balance",
                                                                            "constant"};
constexpr std::span<const std::string_view> enum_names(EnvironmentalSink) {
  return kEnvironmentalSinkNames;
}

std::string_view to_string(UpdraftModel model);
std::string_view to_string(EnvironmentalSink sink);

/// A closed interval that random values are drawn uniformly from.
struct Range {
  double min = 0.0;
  double max = 0.0;
};

/// What happens to a thermal that drifts out of the area.
enum class FieldBoundary : std::uint8_t {
  open,      ///< it drifts on and is gone: the area's thermals thin out downwind
  periodic,  ///< once its reach has left the area, it re-enters at the opposite edge
};
inline constexpr std::array<std::string_view, 2> kFieldBoundaryNames = {"open", "periodic"};
constexpr std::span<const std::string_view> enum_names(FieldBoundary) { return kFieldBoundaryNames; }

/// How a random thermal is drawn (at the start or when born).
struct ThermalDraw {
  Range radius_m{80.0, 80.0};
  Range peak_mps{paper::kThermalPeak_mps, paper::kThermalPeak_mps};
  Range max_altitude_m{1000.0, 1500.0};
  double lifetime_s = paper::kThermalLifetime_s;
  double drift_speed_mps = paper::kDriftSpeed_mps;
  std::optional<double> drift_heading_rad;  ///< none: a uniform direction per thermal

  static constexpr auto params() {
    using P = ThermalDraw;
    using R = ParamRange;
    return std::tuple{
        param("lifetime_s", &P::lifetime_s, "s", R::open_closed(0.0, 1e7),
              "Table I: 25 min; a thermal dies at the end of it"),
        param("radius_m", &P::radius_m, "m", R::open_closed(0.0, 1e4),
              "drawn uniformly (the authors used 80 m)"),
        param("peak_mps", &P::peak_mps, "m/s", R::closed(0.0, 50.0), "Table I"),
        param("max_altitude_m", &P::max_altitude_m, "m", R::open_closed(0.0, 2e4), "not in the paper"),
        param("drift_speed_mps", &P::drift_speed_mps, "m/s", R::closed(0.0, 50.0), "Table I"),
        param("drift_heading_rad", &P::drift_heading_rad, "rad", R::any(),
              "a direction for every thermal; absent, each draws its own"),
    };
  }
};

/// The area thermals live in: [0, width] x [0, height], cells of cell_size.
struct FieldArea {
  double width_m = 2000.0;
  double height_m = 2000.0;
  double cell_size_m = paper::kCellSize_m;
  double margin_m = 100.0;  ///< random thermals are placed this far from the edges

  /// Only the margin: the area is the scenario's environment.
  static constexpr auto params() {
    return std::tuple{param("margin_m", &FieldArea::margin_m, "m", ParamRange::closed(0.0, 1e6),
                            "random thermals are placed this far from the edges")};
  }
};

struct FieldParams {
  FieldArea area;
  UpdraftModel model = UpdraftModel::paper;
  DecayProfile decay = DecayProfile::linear;
  EnvironmentalSink sink = EnvironmentalSink::none;
  FieldBoundary boundary = FieldBoundary::periodic;
  double sink_mps = 0.0;          ///< for EnvironmentalSink::constant (<= 0)
  double noise_std_mps = paper::kNoiseStd_mps;
  double noise_period_s = 10.0;   ///< 0: the noise never changes
  double birth_probability = 0.0035;  ///< per birth period
  double birth_period_s = 1.0;
  double min_separation_m = 300.0;    ///< between a new thermal's centre and every living one
  ThermalDraw draw;
  /// The mean wind: with `thermals_drift`, every thermal (given, generated or born)
  /// drifts with its column's mean wind besides its own drift (not a scenario key
  /// of this section: the scenario's atmosphere.wind).
  WindParams wind;
  double bubble_elongation = 3.0;     ///< bubble: half-height over radius (k)
  double bubble_rise_fraction = 0.5;  ///< bubble: rises at this part of its core velocity at birth

  static constexpr auto params() {
    using P = FieldParams;
    using R = ParamRange;
    return std::tuple{
        param("model", &P::model, "", R::any(),
              "`paper`: peak x Allen's radial shape with r2 = `radius_m`, 0 at and above "
              "`max_altitude_m`; `allen`: Allen's full height-dependent model with zi = "
              "`max_altitude_m` and w* = `peak_mps` (radius from the model); `gaussian`: "
              "peak x exp(-(r/`radius_m`)^2), as ArduPilot's SITL, 0 at and above "
              "`max_altitude_m`; `lenschow`: Lenschow's Gaussian of diameter 0.16 (z/zi)^(1/3) "
              "(1 - 0.25 z/zi) zi around w* (z/zi)^(1/3) (1 - 1.1 z/zi), zi = `max_altitude_m`, "
              "w* = `peak_mps` (it widens with height); `bubble`: a bubble of radius "
              "`radius_m` and core `peak_mps` that forms on the ground at birth and rises "
              "(Lawrance and Sukkarieh's toroid, with a sinking ring out to 2 `radius_m`), "
              "lifting nothing once it has risen through `max_altitude_m`"),
        param("bubble_elongation", &P::bubble_elongation, "", R::closed(0.1, 100.0),
              "ours, for `bubble`: the bubble's half-height over its radius (Lawrance and "
              "Sukkarieh's k)"),
        param("bubble_rise_fraction", &P::bubble_rise_fraction, "", R::closed(0.0, 10.0),
              "ours, for `bubble`: it rises at this part of its core velocity at birth"),
        param("boundary", &P::boundary, "", R::any(),
              "ours: `periodic` (a thermal whose reach has drifted out of the area re-enters "
              "at the opposite edge as a new thermal, with the same strength, age and "
              "lifetime: the area keeps its density of thermals in a wind, as the periodic "
              "domain of a large-eddy simulation does) or `open` (it drifts on and is gone)"),
        param("decay", &P::decay, "", R::any(),
              "strength over the lifetime: `linear` (the authors'), `constant`, `half_sine`"),
        flatten(&P::draw),
        param("noise_std_mps", &P::noise_std_mps, "m/s", R::closed(0.0, 50.0),
              "Table I: zero-mean Gaussian noise per wind-map cell (`environment.cell_size_m`)"),
        param("noise_period_s", &P::noise_period_s, "s", R::closed(0.0, 1e7),
              "the noise is redrawn every period (0: never)"),
        param("birth_probability", &P::birth_probability, "", R::closed(0.0, 1.0),
              "probability of a birth in each `birth_period_s` (about 5 in 24 min)"),
        param("birth_period_s", &P::birth_period_s, "s", R::open_closed(0.0, 1e5),
              "see `birth_probability`"),
        param("min_separation_m", &P::min_separation_m, "m", R::closed(0.0, 1e6),
              "a new thermal's centre keeps this far from every living one"),
        flatten(&P::area),
        param("environmental_sink", &P::sink, "", R::any(),
              "`none`, `mass_balance` (Allen's: what the thermals lift sinks over the rest of the "
              "area) or `constant`"),
        param("environmental_sink_mps", &P::sink_mps, "m/s", R::closed(-20.0, 0.0),
              "for `constant`"),
    };
  }
};

/// The air at one point: everything, and the thermal's own updraft.
struct AirSample {
  double w_mps = 0.0;        ///< updraft, sink and noise
  double updraft_mps = 0.0;  ///< the thermal alone (no sink, no noise); 0 outside thermals
  ThermalId thermal;         ///< the thermal whose updraft applies, or none
};

/// What happened to the field in advance_to().
struct FieldEvent {
  enum class Kind : std::uint8_t { born, died, birth_skipped, left };
  Kind kind = Kind::born;
  double t_s = 0.0;
  Thermal thermal;  ///< the thermal born, dead or gone (empty for birth_skipped)
  /// For `left` with a periodic boundary: the thermal that re-enters in its place
  /// (its own `born` event follows); none with an open boundary.
  ThermalId reentered_as;
};

/// The wind map at one time and altitude: w at every cell centre.
struct WindMap {
  std::size_t nx = 0, ny = 0;
  std::vector<double> x_m, y_m;  ///< cell centres
  std::vector<double> w_mps;     ///< ny x nx, row-major (row = y)
};

class ThermalField {
 public:
  /// @param thermals the field at t = 0 (and explicit thermals born later), ids set,
  ///        with their own drift: the field adds the wind's (params.wind) from
  ///        max(birth, 0) on, so a thermal keeps its position at that time.
  /// @param seed the run's seed (births and noise streams derive from it).
  /// @throws std::invalid_argument on a parameter out of range or a repeated id.
  ThermalField(FieldParams params, std::vector<Thermal> thermals, std::uint64_t seed);

  /// Births and deaths up to t_s, in time order. @pre t_s >= time_s()
  std::vector<FieldEvent> advance_to(double t_s);

  /// The true vertical velocity of the air at (x, y, z) and time t_s >= time_s().
  AirSample sample(double x_m, double y_m, double z_m, double t_s) const;

  /// The noise of the cell holding (x, y) at t_s.
  double noise_mps(double x_m, double y_m, double t_s) const;

  /// A thermal's peak after decay at t_s (w* in Allen mode).
  double peak_at(const Thermal& thermal, double t_s) const;

  WindMap wind_map(double t_s, double z_m) const;

  double time_s() const { return now_s_; }
  const std::vector<Thermal>& living() const { return living_; }
  /// Every thermal that has lived so far, dead or alive, in order of id.
  const std::vector<Thermal>& ever_lived() const { return ever_; }
  const FieldParams& params() const { return params_; }

  /// A thermal's centre at height z_m and time t_s: centre_at(t_s), and with
  /// atmosphere.wind.thermals_lean its lean at that height (thermal_lean_m).
  Vec2 centre_m(const Thermal& thermal, double t_s, double z_m) const;

  /// The same sample without the spatial index: for tests of the index.
  AirSample sample_brute_force(double x_m, double y_m, double z_m, double t_s) const;

 private:
  /// What sampling needs of one living thermal, precomputed.
  struct Live {
    double x0_m, y0_m;        ///< centre at birth
    double vx_mps, vy_mps;    ///< drift
    double birth_s, death_s, lifetime_s, peak_mps;
    double max_altitude_m;
    double inv_radius;        ///< 1 / R
    double inv_radius2;       ///< 1 / R^2
    double reach2_m2;         ///< squared influence radius (grown for the index window)
    double radius_m, r1_m;
    const ShapeTable* shape;
    ThermalId id;
    double inv_rise_mps;      ///< leaning: 1 / its core's rise (0: it does not lean)
    Vec2 column_wind_mps;     ///< leaning: the column's mean wind it drifts with
  };

  template <class Indices>
  AirSample sample_over(const Indices& candidates, double x_m, double y_m, double z_m,
                        double t_s) const;
  /// The chosen thermal's air at squared distance r2_m2 from its centre, by the model.
  AirSample updraft_of(const Live& t, double r2_m2, double z_m, double t_s) const;
  double decayed_peak(const Live& t, double t_s) const;
  double noise_at(double x_m, double y_m, double t_s) const;
  double influence_radius_m(const Thermal& thermal) const;
  /// An axis-aligned box in the world frame (m).
  struct Extent {
    double x0, x1, y0, y1;
  };
  void rebuild_index();
  /// live_ from living_; returns each thermal's reach (m) over the index window.
  std::vector<double> index_live_thermals();
  /// The grid over `all` (every thermal's swept reach), in buckets about as wide
  /// as the widest reach.
  void lay_out_grid(const Extent& all, double widest_m);
  /// Each thermal (its swept reach: extents, parallel to living_) in every bucket
  /// its extent touches.
  void fill_buckets(const std::vector<Extent>& extents);
  void update_sink();
  std::optional<Thermal> draw_birth(double t_s);
  /// When the thermal's reach leaves the area, per axis (x, y), from from_s on:
  /// its centre crosses the area's edge grown by its influence radius while
  /// drifting outward (infinity if never; from_s if already beyond).
  std::array<double, 2> exit_times_s(const Thermal& t, double from_s) const;
  double exit_s(const Thermal& t, double from_s) const;
  /// Replaces every thermal leaving at t_s (exits walked from from_s) by its image.
  void reenter_leaving(double t_s, double from_s, std::vector<FieldEvent>& events);
  /// The thermal that re-enters for `t` at t_s at the opposite edge(s).
  Thermal reentry(const Thermal& t, double t_s);
  /// With thermals_drift: the column's mean wind added to the thermal's drift.
  void add_wind_drift(Thermal& t) const;
  bool reaches(const Live& t, double z_m, double t_s) const;
  double bubble_centre_m(const Live& t, double t_s) const;
  double inv_radius2_at(const Live& t, double z_m) const;

  FieldParams params_;
  RandomStream birth_rng_;
  StreamKey noise_key_;
  IdSource<ThermalId> ids_;
  double now_s_ = 0.0;
  std::int64_t birth_epochs_done_ = 0;
  std::vector<Thermal> living_;
  std::vector<Thermal> pending_;  ///< explicit thermals not born yet, by birth time
  std::vector<Thermal> ever_;
  double environmental_sink_mps_ = 0.0;

  // Spatial index: for each bucket, the living thermals whose influence may reach
  // it during [index_built_s_, index_valid_until_s_].
  double bucket_m_ = 100.0;
  double inv_bucket_m_ = 0.01;
  double inv_cell_size_ = 0.1;
  double inv_noise_period_ = 0.0;
  double grid_x0_ = 0.0, grid_y0_ = 0.0;
  std::int64_t grid_nx_ = 0, grid_ny_ = 0;
  std::vector<std::uint32_t> bucket_start_;
  std::vector<std::uint32_t> bucket_items_;
  std::vector<Live> live_;  ///< per living thermal, same order as living_
  double index_built_s_ = 0.0;
  double index_valid_until_s_ = -1.0;
};

}  // namespace soarsim::thermals::truth
