#pragma once
/// @file
/// Numbers as the experiments write them into scenario text: ten significant
/// digits. An experiment that decides something from a value (a start's
/// recoverability, a pass's geometry) decides it on the value read back, so the
/// scenario file it writes gives the same decision.

#include <charconv>
#include <string>

#include "soarsim/common/geometry.hpp"

namespace soarsim::sim::experiments {

inline constexpr int kWrittenDigits = 10;

/// v as scenario text: kWrittenDigits significant digits (printf's %.10g).
inline std::string written_text(double v) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v, std::chars_format::general, kWrittenDigits).ptr;
  return std::string(text, end);
}

/// v after writing it as written_text and reading it back.
inline double as_written(double v) {
  const std::string text = written_text(v);
  double parsed = 0.0;
  std::from_chars(text.data(), text.data() + text.size(), parsed);
  return parsed;
}

inline Vec2 as_written(const Vec2& v) { return Vec2(as_written(v.x()), as_written(v.y())); }

}  // namespace soarsim::sim::experiments
