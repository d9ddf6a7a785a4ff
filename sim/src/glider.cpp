#include "soarsim/sim/glider.hpp"

#include <algorithm>

namespace soarsim::sim {

double clamp_bank(const GliderParams& params, double bank_rad) {
  return std::clamp(bank_rad, -params.max_bank_rad, params.max_bank_rad);
}

double turn_rate_radps(const GliderParams& params, double bank_rad) {
  return kGravity_mps2 * std::tan(clamp_bank(params, bank_rad)) / params.airspeed_mps;
}

GliderRates glider_rates(const GliderParams& params, const GliderState& state,
                         double turn_rate, VerticalMode vertical, const LocalAir& air) {
  if (vertical == VerticalMode::frozen) return {};
  const double v = params.airspeed_mps;
  GliderRates rates;
  rates.x_mps = v * std::cos(state.heading_rad) + air.wind_x_mps;
  rates.y_mps = v * std::sin(state.heading_rad) + air.wind_y_mps;
  rates.heading_radps = turn_rate;
  const bool climbing = vertical == VerticalMode::thermal_climb || vertical == VerticalMode::held_climb;
  const bool fixed_climb =
      climbing && params.climb_model == ClimbModel::fixed_rate && air.thermal_lift_mps > 0.0;
  rates.z_mps = fixed_climb ? params.climb_rate_mps : air.total_mps - params.sink_rate_mps();
  if (vertical == VerticalMode::held_climb) rates.z_mps = std::min(rates.z_mps, 0.0);
  return rates;
}

GliderRates glider_rates(const GliderParams& params, const GliderState& state,
                         const GliderCommand& command, const LocalAir& air) {
  return glider_rates(params, state, turn_rate_radps(params, command.bank_rad), command.vertical,
                      air);
}

}  // namespace soarsim::sim
