#include "soarsim/sim/altimeter.hpp"

#include <cmath>
#include <stdexcept>

namespace soarsim::sim {
namespace {

Schedule sample_schedule(const BarometerParams& params, double dt_s) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("Barometer: dt_s must be > 0");
  return Schedule::from_seconds(params.sample_period_s, 0.0, dt_s);
}

}  // namespace

Barometer::Barometer(const BarometerParams& params, double dt_s, RandomStream noise)
    : params_(params),
      lag_gain_(params.lag_s > 0.0 ? -std::expm1(-dt_s / params.lag_s) : 1.0),
      samples_(sample_schedule(params, dt_s)),
      noise_(noise) {}

double Barometer::quantised(double altitude_m) const {
  const double q = params_.quantum_m;
  return q > 0.0 ? q * std::floor(altitude_m / q + 0.5) : altitude_m;
}

std::optional<double> Barometer::step(double true_altitude_m) {
  // The lag: settled on the first altitude, then one exact first-order step per tick.
  lagged_m_ = tick_ == 0 ? true_altitude_m : lagged_m_ + lag_gain_ * (true_altitude_m - lagged_m_);
  const bool due = samples_.due(tick_);
  ++tick_;
  if (!due) return std::nullopt;
  // Noise is drawn only for a sample, so the stream does not depend on dt_s.
  const double noisy = params_.noise_sigma_m > 0.0 ? noise_.normal(lagged_m_, params_.noise_sigma_m) : lagged_m_;
  return quantised(noisy);
}

RandomStream barometer_stream(std::uint64_t seed, std::uint64_t uav_index) {
  return RandomStream(seed, "sensors.barometer", uav_index);
}

}  // namespace soarsim::sim
