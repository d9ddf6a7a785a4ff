#pragma once
/// @file
/// When a scheduled agent runs: every period_ticks engine steps, starting at
/// offset_ticks. Integer ticks, so no rounding drifts over a long run.

#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace soarsim::sim {

struct Schedule {
  std::int64_t period_ticks = 1;
  std::int64_t offset_ticks = 0;

  bool due(std::int64_t tick) const {
    return tick >= offset_ticks && (tick - offset_ticks) % period_ticks == 0;
  }

  /// Every tick.
  static Schedule every_tick() { return {1, 0}; }

  /// From seconds. @throws std::invalid_argument unless both are whole numbers of dt_s.
  static Schedule from_seconds(double period_s, double offset_s, double dt_s) {
    const double period = std::round(period_s / dt_s);
    const double offset = std::round(offset_s / dt_s);
    if (period < 1.0 || std::abs(period * dt_s - period_s) > 1e-9 * std::fmax(1.0, period_s) ||
        std::abs(offset * dt_s - offset_s) > 1e-9 * std::fmax(1.0, offset_s)) {
      throw std::invalid_argument("schedule is not a whole number of steps");
    }
    return {static_cast<std::int64_t>(period), static_cast<std::int64_t>(offset)};
  }
};

}  // namespace soarsim::sim
