#pragma once
/// @file
/// Wall time spent in each stage of the engine's tick, summed over a run.
/// Measured, never used by the model: results do not depend on it.

#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <tuple>

#include "soarsim/sim/record.hpp"

namespace soarsim::sim {

/// The stages of one tick, in the order they run (see Engine).
enum class Stage : std::uint8_t { sense, detect, learn, plan, control, integrate, account, log };
inline constexpr std::size_t kStageCount = 8;
inline constexpr std::array<Stage, kStageCount> kStages = {
    Stage::sense,   Stage::detect,    Stage::learn,   Stage::plan,
    Stage::control, Stage::integrate, Stage::account, Stage::log};
inline constexpr std::array<std::string_view, kStageCount> kStageNames = {
    "sense", "detect", "learn", "plan", "control", "integrate", "account", "log"};
constexpr std::span<const std::string_view> enum_names(Stage) { return kStageNames; }
constexpr std::string_view to_string(Stage stage) { return kStageNames[static_cast<std::size_t>(stage)]; }

/// /profile: wall seconds per stage, summed over the run (all wall-clock).
struct StageProfile {
  std::int64_t ticks = 0;
  std::array<double, kStageCount> seconds{};  ///< by Stage

  double total_s() const {
    double t = 0.0;
    for (double s : seconds) t += s;
    return t;
  }

  static constexpr RecordInfo info{"profile", "wall seconds per stage of the tick (wall clock)"};
  /// ticks, then "<stage>_s" per stage, in stage order.
  static constexpr std::array<std::string_view, kStageCount> kSecondsNames = {
      "sense_s", "detect_s", "learn_s", "plan_s", "control_s", "integrate_s", "account_s", "log_s"};
  static constexpr auto fields() {
    using R = StageProfile;
    return std::tuple{field("ticks", &R::ticks, "", "ticks run")};
  }
};

}  // namespace soarsim::sim
