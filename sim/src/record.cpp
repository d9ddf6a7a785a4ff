#include "soarsim/sim/record.hpp"

namespace soarsim::sim {

std::string_view to_string(Storage storage) {
  switch (storage) {
    case Storage::f64: return "f64";
    case Storage::i64: return "i64";
    case Storage::u64: return "u64";
    case Storage::i8: return "i8";
    case Storage::text: return "text";
  }
  return "?";
}

std::string_view enum_name(std::span<const std::string_view> names, std::int64_t value) {
  if (value < 0 || static_cast<std::size_t>(value) >= names.size()) return "?";
  return names[static_cast<std::size_t>(value)];
}

std::string enum_values_text(std::span<const std::string_view> names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += ',';
    text += std::to_string(i) + "=" + std::string(names[i]);
  }
  return text;
}

}  // namespace soarsim::sim
