#pragma once
/// @file
/// The horizontal wind (truth): a mean wind that may vary with height, plus an
/// optional turbulent gust field. Only the engine reads it; UAVs learn about it
/// from their own drift.
///
/// Mean wind: `speed_mps` at `reference_height_m`, blowing toward `direction_rad`
/// (the frame's heading convention: from x, counter-clockwise), and at height z
///   constant      speed
///   power_law     speed (z / z_ref)^alpha                        (0 at z <= 0)
///   logarithmic   speed ln(z / z0) / ln(z_ref / z0)              (0 at z <= z0)
///
/// Gusts: each horizontal component is a stationary Gaussian field of standard
/// deviation `std_mps`, correlated over about `length_scale_m` in the plane and
/// `time_scale_s` in time, and carried with the mean wind at the reference height
/// (Taylor's frozen turbulence). It is value noise: independent normals at the
/// nodes of a lattice in (x, y, t) of those spacings, from the run's own stream
/// "atmosphere.turbulence", blended with smoothstep weights and divided by the
/// weights' norm, so every point is exactly N(0, std^2), the field is continuous
/// with a continuous gradient, and a sample depends on nothing but its (x, y, t):
/// the same seed gives the same gusts whatever the UAVs do and in whatever order
/// they ask. Gusts are the same at every height.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <tuple>
#include <vector>

#include "soarsim/common/enum_names.hpp"
#include "soarsim/common/geometry.hpp"
#include "soarsim/common/param.hpp"
#include "soarsim/common/random.hpp"

namespace soarsim::thermals::truth {

/// How the mean wind varies with height.
enum class WindProfile : std::uint8_t { constant, power_law, logarithmic };
inline constexpr std::array<std::string_view, 3> kWindProfileNames = {"constant", "power_law",
                                                                      "logarithmic"};
constexpr std::span<const std::string_view> enum_names(WindProfile) { return kWindProfileNames; }

struct TurbulenceParams {
  double std_mps = 0.0;           ///< of each horizontal component; 0: no gusts
  double length_scale_m = 300.0;  ///< correlation length in the plane
  double time_scale_s = 30.0;     ///< correlation time

  static constexpr auto params() {
    using P = TurbulenceParams;
    using R = ParamRange;
    return std::tuple{
        param("std_mps", &P::std_mps, "m/s", R::closed(0.0, 20.0),
              "standard deviation of each horizontal gust component (0: no turbulence)"),
        param("length_scale_m", &P::length_scale_m, "m", R::open_closed(0.0, 1e5),
              "gusts are correlated over about this distance (the lattice spacing)"),
        param("time_scale_s", &P::time_scale_s, "s", R::open_closed(0.0, 1e5),
              "... and this time, as they are carried with the mean wind"),
    };
  }
};

struct WindParams {
  double speed_mps = 0.0;            ///< at reference_height_m
  double direction_rad = 0.0;        ///< where it blows toward (from x, counter-clockwise)
  WindProfile profile = WindProfile::constant;
  double reference_height_m = 10.0;  ///< power_law and logarithmic
  double power_law_exponent = 1.0 / 7.0;
  double roughness_length_m = 0.1;   ///< logarithmic: z0
  bool thermals_drift = true;        ///< thermals drift with the wind over their column
  bool thermals_lean = false;        ///< ... and lean with its shear (thermal_lean_m)
  TurbulenceParams turbulence;

  static constexpr auto params() {
    using P = WindParams;
    using R = ParamRange;
    return std::tuple{
        param("speed_mps", &P::speed_mps, "m/s", R::closed(0.0, 50.0),
              "mean wind speed (at `reference_height_m` for a profile)"),
        param("direction_rad", &P::direction_rad, "rad", R::any(),
              "where the wind blows toward, as headings: from x (east), counter-clockwise"),
        param("profile", &P::profile, "", R::any(),
              "`constant`, `power_law` (speed (z / z_ref)^exponent) or `logarithmic` (speed "
              "ln(z / z0) / ln(z_ref / z0))"),
        param("reference_height_m", &P::reference_height_m, "m", R::open_closed(0.0, 1e4),
              "where `speed_mps` holds, for a profile"),
        param("power_law_exponent", &P::power_law_exponent, "", R::closed(0.0, 1.0),
              "`power_law`: 1/7 over open country"),
        param("roughness_length_m", &P::roughness_length_m, "m", R::open_closed(0.0, 10.0),
              "`logarithmic`: z0, the height where the profile reaches 0"),
        param("thermals_drift", &P::thermals_drift, "", R::any(),
              "thermals drift with the mean wind over their column (0 to `max_altitude_m`), "
              "besides their own drift"),
        param("thermals_lean", &P::thermals_lean, "", R::any(),
              "ours: drifting thermals also lean with the profile's shear: the centre at "
              "height z is carried (integral from 0 to z of (W(z') - W_column)) / w* from the "
              "column's, air rising at the core's w* through winds that differ from the "
              "column's mean W_column it drifts with (a constant wind does not lean it)"),
        group("turbulence", &P::turbulence, "a seeded gust field"),
    };
  }

  /// Do thermals lean (they drift, and thermals_lean)?
  bool thermals_leaning() const { return thermals_drift && thermals_lean; }

  /// Is there any wind at all?
  bool calm() const { return speed_mps == 0.0 && turbulence.std_mps == 0.0; }
};

/// The atmosphere beyond the thermals: the scenario's `atmosphere` section.
struct AtmosphereParams {
  WindParams wind;

  static constexpr auto params() {
    return std::tuple{group("wind", &AtmosphereParams::wind, "the horizontal wind")};
  }
};

/// @throws std::invalid_argument if a parameter is out of its range (the functions
/// below take parameters checked by it: WindField's constructor and the field's call it).
void check_wind(const WindParams& p);

/// Mean wind speed at height z_m (m/s, >= 0).
double mean_wind_speed_mps(const WindParams& p, double z_m);

/// Mean wind vector at height z_m.
Vec2 mean_wind_mps(const WindParams& p, double z_m);

/// Mean of the mean wind over the column from 0 to top_m (a thermal's drift).
Vec2 column_mean_wind_mps(const WindParams& p, double top_m);

/// How far a thermal rising at rise_mps and drifting with its column's mean wind
/// (up to top_m) leans at height z_m: (integral from 0 to z of W - z W_column) /
/// rise_mps (air leaves the ground where the column was z / rise_mps ago and is
/// carried by the wind at each height on its way up); zero in a constant wind, at
/// the ground and at the top, and zero unless thermals drift and lean.
Vec2 thermal_lean_m(const WindParams& p, double top_m, double rise_mps, double z_m);

class WindField {
 public:
  /// @param seed the run's seed (the gusts' stream derives from it).
  /// @throws std::invalid_argument if a parameter is out of range.
  WindField(const WindParams& params, std::uint64_t seed);

  /// The wind at (x, y, z) and time t_s: mean plus gusts.
  Vec2 at(double x_m, double y_m, double z_m, double t_s) const;
  /// The gusts alone (0 without turbulence).
  Vec2 gust_at(double x_m, double y_m, double t_s) const;
  /// The mean wind at z_m: a height profile is tabulated every metre up to
  /// kProfileTable_m (exact at the nodes, linear between: within 2e-3 m/s of the
  /// formula above 10 m for a 6 m/s wind and the default profiles, the worst near
  /// the ground, tested), the formula above it. A node is computed when first
  /// needed (a flight visits a few hundred of the 10,001 metres).
  Vec2 mean_at(double z_m) const {
    if (params_.profile == WindProfile::constant) return constant_mps_;
    if (z_m >= 0.0 && z_m < kProfileTable_m) {
      const auto i = static_cast<std::size_t>(z_m);
      const double f = z_m - static_cast<double>(i);
      const double below = profile_node_mps(i), above = profile_node_mps(i + 1);
      return (below + f * (above - below)) * toward_;
    }
    return mean_wind_speed_mps(params_, z_m) * toward_;
  }
  static constexpr double kProfileTable_m = 10000.0;

  const WindParams& params() const { return params_; }

 private:
  /// One lattice cell's eight corners' normals, per component.
  struct Cell {
    std::int64_t i = 0, j = 0, k = 0;
    double x[8] = {}, y[8] = {};
    bool valid = false;
  };
  static constexpr std::size_t kCacheSlots = 64;
  /// The cell's corners, from the cache when it holds them (inline: nearly every
  /// sample hits), else drawn into it.
  const Cell& cell(std::int64_t i, std::int64_t j, std::int64_t k) const {
    const auto h = static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ull ^
                   static_cast<std::uint64_t>(j) * 0xC2B2AE3D27D4EB4Full ^
                   static_cast<std::uint64_t>(k) * 0x165667B19E3779F9ull;
    Cell& c = cache_[(h >> 32) & (kCacheSlots - 1)];
    if (!c.valid || c.i != i || c.j != j || c.k != k) draw_cell(c, i, j, k);
    return c;
  }
  void draw_cell(Cell& c, std::int64_t i, std::int64_t j, std::int64_t k) const;

  WindParams params_;
  StreamKey key_x_, key_y_;
  /// Cells drawn lately (a cache: it changes no value). So a WindField is not
  /// for sharing between threads; each engine has its own.
  mutable std::array<Cell, kCacheSlots> cache_{};
  double inv_length_ = 0.0, inv_time_ = 0.0;
  Vec2 advection_mps_ = Vec2::Zero();
  Vec2 toward_ = Vec2::UnitX();        ///< the direction the wind blows toward
  Vec2 constant_mps_ = Vec2::Zero();   ///< the mean wind of a constant profile
  /// Speed at 0, 1, ..., kProfileTable_m m (a profile), NaN until first needed:
  /// a cache, like cache_.
  mutable std::vector<double> profile_mps_;
  double profile_node_mps(std::size_t i) const {
    double& v = profile_mps_[i];
    if (std::isnan(v)) v = mean_wind_speed_mps(params_, static_cast<double>(i));
    return v;
  }
};

}  // namespace soarsim::thermals::truth
