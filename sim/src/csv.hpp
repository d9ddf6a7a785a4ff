#pragma once
// summary.csv's cells, written by sweep.cpp and read back by sweep_table.cpp
// (private to sim/): a cell holding a comma or a quote is quoted, "" inside.

#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

namespace soarsim::sim::csv {

/// A cell as written.
inline std::string quoted(const std::string& v) {
  if (v.find_first_of(",\"") == std::string::npos) return v;
  std::string q = "\"";
  for (const char c : v) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

/// One line's cells, as read.
inline std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out{""};
  bool in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      out.back() += '"';
      ++i;
    } else if (c == '"') {
      in_quotes = !in_quotes;
    } else if (c == ',' && !in_quotes) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

/// A cell's number, if the whole cell is one.
inline std::optional<double> number(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) return std::nullopt;
  return v;
}

}  // namespace soarsim::sim::csv
