#include "soarsim/sim/scenario_error.hpp"

namespace soarsim::sim {

std::string printable_line(std::string_view text) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 0xf];
    } else {
      out += c;
    }
  }
  return out;
}

namespace {

/// A key path as printed: an empty key (or an empty last part) shows as "".
std::string printed_key(const std::string& key) {
  if (key.empty()) return "\"\"";
  return key.back() == '.' ? key + "\"\"" : key;
}

}  // namespace

ScenarioError::ScenarioError(const std::string& file, SourceMark mark, const std::string& key,
                             const std::string& message)
    : std::runtime_error(printable_line(
          (mark.line > 0 ? file + ":" + std::to_string(mark.line) + ":" + std::to_string(mark.column) : file) +
          ": " + printed_key(key) + ": " + message)),
      file_(file),
      mark_(mark),
      key_(key),
      message_(message) {}

}  // namespace soarsim::sim
