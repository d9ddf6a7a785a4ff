#pragma once
/// @file
/// The barometric altimeter: what a UAV's Thermal Detector reads instead of its
/// true altitude when the scenario's `sensors.barometer` is enabled (issue 12;
/// off by default, as in the paper, where Algorithm 1 reads the true altitude).
/// Truth goes in, a logger's altitude comes out:
///
///   lagged    y_k = y_{k-1} + (1 - exp(-dt / lag_s)) (h_k - y_{k-1})
///             (a first-order lag, exact for an altitude held over each step;
///             y_0 = h_0: the instrument has settled before the start)
///   sensed    z = quantum_m * floor((y_k + noise_sigma_m * N(0, 1)) / quantum_m + 1/2)
///             every sample_period_s (ticks k with k dt a whole number of periods)
///
/// Real flight recorders write integer metres every 1 to 4 s, from a pressure
/// sensor behind a filter; Algorithm 1 then sees plateaus and steps where the
/// simulator's own altitude is smooth. Each UAV's altimeter draws its noise from
/// its own stream, `sensors.barometer`[uav id] of the run's seed.

#include <cstdint>
#include <optional>
#include <tuple>

#include "soarsim/common/param.hpp"
#include "soarsim/common/random.hpp"
#include "soarsim/sim/schedule.hpp"

namespace soarsim::sim {

struct BarometerParams {
  bool enabled = false;
  double noise_sigma_m = 0.5;
  double quantum_m = 1.0;
  double lag_s = 1.0;
  double sample_period_s = 1.0;

  /// sample_period_s is a whole number of simulation.dt_s steps: the reader checks.
  static constexpr auto params() {
    using P = BarometerParams;
    using R = ParamRange;
    return std::tuple{
        param("enabled", &P::enabled, "", R::any(),
              "Algorithm 1 reads this altimeter instead of the true altitude (the paper's, "
              "when false)"),
        param("noise_sigma_m", &P::noise_sigma_m, "m", R::closed(0.0, 100.0),
              "white Gaussian noise on each sample (stream `sensors.barometer`, one per UAV)"),
        param("quantum_m", &P::quantum_m, "m", R::closed(0.0, 100.0),
              "samples are rounded to a multiple of this (IGC loggers write whole metres); 0: "
              "not rounded"),
        param("lag_s", &P::lag_s, "s", R::closed(0.0, 600.0),
              "time constant of a first-order lag on the true altitude; 0: none"),
        param("sample_period_s", &P::sample_period_s, "s", R::open_closed(0.0, 60.0),
              "one sample every this (loggers: 1 to 4 s); a whole number of `simulation.dt_s` "
              "steps"),
    };
  }
};

/// What a UAV senses of itself beyond the autopilot's state.
struct SensorParams {
  BarometerParams barometer;

  static constexpr auto params() {
    return std::tuple{group("barometer", &SensorParams::barometer, "the barometric altimeter")};
  }
};

/// One UAV's altimeter. Params, then state (the lagged altitude, the noise
/// stream, the tick count); step() is called once per engine tick.
class Barometer {
 public:
  /// @pre params.sample_period_s is a whole number of dt_s steps.
  /// @throws std::invalid_argument if it is not, or if dt_s <= 0.
  Barometer(const BarometerParams& params, double dt_s, RandomStream noise);

  /// The true altitude at tick k (k = 0, 1, ... in order): the sensed altitude
  /// when a sample is due at k, else none. The lag runs at every tick.
  std::optional<double> step(double true_altitude_m);

  /// The lagged altitude after the last step (before noise and rounding).
  double lagged_altitude_m() const { return lagged_m_; }

 private:
  double quantised(double altitude_m) const;

  BarometerParams params_;
  double lag_gain_ = 1.0;  ///< 1 - exp(-dt / lag_s)
  Schedule samples_;
  RandomStream noise_;
  std::int64_t tick_ = 0;
  double lagged_m_ = 0.0;
};

/// The noise stream of UAV uav_index's altimeter in a run seeded with seed.
RandomStream barometer_stream(std::uint64_t seed, std::uint64_t uav_index);

}  // namespace soarsim::sim
