#pragma once
/// @file
/// The gliding UAV: parameters, state and the kinematic model (paper §V, after
/// its ref. [22]; models.md §2). Constant airspeed, constant descent angle,
/// bank-limited turns, plus the motion of the air: the glider flies in the air
/// mass, so the wind (wx, wy) carries it over the ground.
///
///   xdot = V cos(heading) + wx   ydot = V sin(heading) + wy
///   zdot = -V sin(gamma) + w     headingdot = (g / V) tan(bank),  |bank| <= bank_max
///
/// V is the horizontal speed (models.md §2), so the still-air glide loses
/// sin(gamma) metres of height per metre flown.

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <string_view>
#include <tuple>

#include "soarsim/common/angles.hpp"
#include "soarsim/common/enum_names.hpp"
#include "soarsim/common/paper.hpp"
#include "soarsim/common/param.hpp"

namespace soarsim::sim {

/// How a UAV circling in a thermal gains height (models.md §2).
enum class ClimbModel : std::uint8_t {
  fixed_rate,  ///< the paper's simulation: climb_rate_mps while inside a living thermal's lift
  physical,    ///< w - sink everywhere, thermal or not
};
inline constexpr std::array<std::string_view, 2> kClimbModelNames = {"fixed_rate", "physical"};
constexpr std::span<const std::string_view> enum_names(ClimbModel) { return kClimbModelNames; }

/// Airframe and performance, with the paper's Table I defaults.
struct GliderParams {
  double airspeed_mps = paper::kAirspeed_mps;
  double descent_angle_rad = paper::kDescentAngle_rad;
  double climb_rate_mps = paper::kClimbRate_mps;
  double min_altitude_m = paper::kMinAltitude_m;
  double max_bank_rad = paper::kMaxBank_rad;
  ClimbModel climb_model = ClimbModel::fixed_rate;

  static constexpr auto params() {
    using P = GliderParams;
    return std::tuple{
        param("airspeed_mps", &P::airspeed_mps, "m/s", ParamRange::open_closed(0.0, 100.0),
              "Table I: horizontal airspeed, constant"),
        param("descent_angle_rad", &P::descent_angle_rad, "rad", ParamRange::open_closed(0.0, 0.5),
              "Table I; own sink `airspeed * sin(angle)` = 1.11 m/s"),
        param("climb_rate_mps", &P::climb_rate_mps, "m/s", ParamRange::open_closed(0.0, 20.0),
              "Table I: climb in a thermal with `climb_model: fixed_rate`"),
        param("min_altitude_m", &P::min_altitude_m, "m", ParamRange::closed(0.0, 20000.0),
              "Table I: below it a UAV has failed"),
        param("max_bank_rad", &P::max_bank_rad, "rad", ParamRange::open_closed(0.0, deg_to_rad(80.0)),
              "bank limit (30 degrees): turn radius 34 m at 13.89 m/s"),
        param("climb_model", &P::climb_model, "", ParamRange::any(),
              "`fixed_rate`: circling inside a living thermal's lift climbs at `climb_rate_mps` "
              "(the paper's simulation); `physical`: always `w - sink`"),
    };
  }

  /// Own sink rate in still air, V sin(gamma) (1.11 m/s with Table I).
  double sink_rate_mps() const { return airspeed_mps * std::sin(descent_angle_rad); }
  /// Horizontal metres flown per metre of height lost in still air.
  double glide_ratio() const { return 1.0 / std::sin(descent_angle_rad); }
  /// Turn rate at full bank (0.41 rad/s with Table I).
  double max_turn_rate_radps() const {
    return kGravity_mps2 * std::tan(max_bank_rad) / airspeed_mps;
  }
  /// Turn radius at full bank, V^2 / (g tan(bank_max)) (34 m with Table I).
  double min_turn_radius_m() const {
    return airspeed_mps * airspeed_mps / (kGravity_mps2 * std::tan(max_bank_rad));
  }
};

/// Position (m, world frame) and heading (rad, from x, counter-clockwise) of one glider.
struct GliderState {
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;
  double heading_rad = 0.0;
};

/// Time derivative of a GliderState.
struct GliderRates {
  double x_mps = 0.0;
  double y_mps = 0.0;
  double z_mps = 0.0;
  double heading_radps = 0.0;
};

/// What the vertical channel does during a step.
enum class VerticalMode : std::uint8_t {
  glide,          ///< sink plus the air's vertical velocity
  thermal_climb,  ///< circling in a thermal: see ClimbModel
  held_climb,     ///< circling in a thermal below another UAV: as thermal_climb, but
                  ///< no higher (the pilot widens the circle out of the core)
  frozen,         ///< out of the mission (failed or finished): the glider does not move
};

/// The autopilot's command, held for one engine step.
struct GliderCommand {
  double bank_rad = 0.0;
  VerticalMode vertical = VerticalMode::glide;
};

/// The motion of the air at one point and time.
struct LocalAir {
  double total_mps = 0.0;         ///< vertical, everything: thermals, sink, noise
  double thermal_lift_mps = 0.0;  ///< the thermal updraft alone (no noise), 0 outside thermals
  double wind_x_mps = 0.0;        ///< the horizontal wind, mean and gusts
  double wind_y_mps = 0.0;
};

/// Where the glider model reads the air from. The engine gives it the true field
/// and wind; tests give it analytic air.
class AirSource {
 public:
  virtual ~AirSource() = default;
  virtual LocalAir at(double x_m, double y_m, double z_m, double t_s) const = 0;
};

/// Still air everywhere.
class StillAir final : public AirSource {
 public:
  LocalAir at(double, double, double, double) const override { return {}; }
};

/// Bank angle limited to +-max_bank_rad.
double clamp_bank(const GliderParams& params, double bank_rad);

/// Turn rate (g / V) tan(bank), the bank clamped to its limit.
double turn_rate_radps(const GliderParams& params, double bank_rad);

/// The model's time derivative for one glider, its turn rate already known
/// (constant over a step: the integrator computes it once, not at every stage).
GliderRates glider_rates(const GliderParams& params, const GliderState& state,
                         double turn_rate_radps, VerticalMode vertical, const LocalAir& air);

/// The model's time derivative for one glider. A bank beyond the limit is clamped.
GliderRates glider_rates(const GliderParams& params, const GliderState& state,
                         const GliderCommand& command, const LocalAir& air);

}  // namespace soarsim::sim
