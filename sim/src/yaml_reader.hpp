#pragma once
// Strict reading of YAML input files (private to sim/): every key must be known,
// every value of the right type, finite and in range; errors are ScenarioErrors
// naming file, line, column and the full key path.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "soarsim/sim/scenario_error.hpp"

namespace soarsim::sim::yaml {

/// Bounds on a number; each side open or closed, or absent.
struct Bounds {
  std::optional<double> min;
  std::optional<double> max;
  bool min_inclusive = true;
  bool max_inclusive = true;

  static Bounds any() { return {}; }
  static Bounds positive() { return {0.0, std::nullopt, false, true}; }
  static Bounds non_negative() { return {0.0, std::nullopt, true, true}; }
  static Bounds at_least(double lo) { return {lo, std::nullopt, true, true}; }
  static Bounds closed(double lo, double hi) { return {lo, hi, true, true}; }
  static Bounds open_closed(double lo, double hi) { return {lo, hi, false, true}; }
  /// Empty when v is within bounds, else what is wrong ("must be > 0").
  std::string violation(double v) const;
};

/// The document being read: its path (as given) and parsed root.
struct Document {
  std::string file;
  YAML::Node root;
  /// Every key read so far (full path -> mark), filled by Map.
  std::map<std::string, SourceMark>* marks = nullptr;
};

/// Parses text; a YAML syntax error becomes a ScenarioError at its mark.
Document parse(std::string file, const std::string& text);
/// Reads and parses a file; an unreadable file becomes a ScenarioError.
Document load(const std::string& file, std::string* text_out = nullptr);

SourceMark mark_of(const YAML::Node& node);

/// A mapping being read. Every key read is recorded; finish() rejects the rest.
class Map {
 public:
  /// @throws ScenarioError if node is not a mapping (a null node reads as empty).
  Map(const Document& doc, const YAML::Node& node, std::string path, SourceMark where);

  bool has(std::string_view key) const;
  SourceMark mark() const { return mark_; }
  SourceMark mark(std::string_view key) const;
  std::string key_path(std::string_view key) const;
  const std::string& path() const { return path_; }
  const Document& document() const { return *doc_; }

  /// Reads key into out if present (out keeps its default otherwise).
  bool read(std::string_view key, double& out, Bounds bounds = Bounds::any());
  bool read(std::string_view key, int& out, Bounds bounds = Bounds::any());
  bool read(std::string_view key, std::uint64_t& out);
  bool read(std::string_view key, bool& out);
  bool read(std::string_view key, std::string& out);
  /// A range: a number (min = max) or a list [min, max] with min <= max, both in bounds.
  bool read_range(std::string_view key, double& min, double& max, Bounds bounds = Bounds::any());
  /// An enumerated value: the key's text must be one of choices' names.
  template <class Enum>
  bool read_enum(std::string_view key, Enum& out,
                 std::initializer_list<std::pair<std::string_view, Enum>> choices);

  /// Like read, but a missing key is an error.
  void require(std::string_view key, double& out, Bounds bounds = Bounds::any());
  void require(std::string_view key, int& out, Bounds bounds = Bounds::any());

  /// A nested mapping (absent: an empty one).
  Map map(std::string_view key);
  /// A sequence: calls each(item_node, item_path, item_mark) for every element.
  /// Returns false when the key is absent.
  bool sequence(std::string_view key,
                const std::function<void(const YAML::Node&, const std::string&, SourceMark)>& each);

  /// Rejects unknown and duplicate keys.
  void finish() const;

  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  [[noreturn]] void fail_here(const std::string& message) const;

 private:
  const YAML::Node* find(std::string_view key) const;
  const YAML::Node* consume(std::string_view key);
  std::string scalar_text(std::string_view key, const YAML::Node& value,
                          std::string_view expected) const;
  void check_number(std::string_view key, double v, const Bounds& bounds) const;

  const Document* doc_;
  YAML::Node node_;
  std::string path_;
  SourceMark mark_;
  std::vector<std::pair<std::string, YAML::Node>> entries_;
  std::vector<std::string> known_;
};

template <class Enum>
bool Map::read_enum(std::string_view key, Enum& out,
                    std::initializer_list<std::pair<std::string_view, Enum>> choices) {
  std::string text;
  if (!read(key, text)) return false;
  std::string names;
  for (const auto& [name, value] : choices) {
    if (name == text) {
      out = value;
      return true;
    }
    names += names.empty() ? "" : ", ";
    names += name;
  }
  fail(key, "unknown value \"" + text + "\" (expected one of: " + names + ")");
}

}  // namespace soarsim::sim::yaml
