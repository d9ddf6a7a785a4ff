#pragma once
/// @file
/// Wall time spent in each stage of the engine's tick, summed over a run.
/// Measured, never used by the model: results do not depend on it.

#include <array>
#include <cstdint>
#include <string_view>

namespace soarsim::sim {

/// The stages of one tick, in the order they run (see Engine).
enum class Stage : std::uint8_t { sense, detect, learn, plan, control, integrate, account, log };
inline constexpr std::size_t kStageCount = 8;
inline constexpr std::array<Stage, kStageCount> kStages = {
    Stage::sense,   Stage::detect,    Stage::learn,   Stage::plan,
    Stage::control, Stage::integrate, Stage::account, Stage::log};

std::string_view to_string(Stage stage);

struct StageProfile {
  std::array<double, kStageCount> seconds{};
  std::int64_t ticks = 0;

  double total_s() const {
    double t = 0.0;
    for (double s : seconds) t += s;
    return t;
  }
};

}  // namespace soarsim::sim
