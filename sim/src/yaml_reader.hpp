#pragma once
// Strict reading of YAML input files (private to sim/): every key must be known,
// every value of the right type, finite and in range; errors are ScenarioErrors
// naming file, line, column and the full key path. read_params reads a params
// struct's table (common/param.hpp) in one call.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <map>
#include <optional>
#include <tuple>
#include <type_traits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "soarsim/common/enum_names.hpp"
#include "soarsim/common/param.hpp"
#include "soarsim/sim/scenario_error.hpp"

namespace soarsim::sim::yaml {

/// Bounds on a number; each side open or closed, or absent.
using Bounds = ParamRange;
/// Empty when v is within bounds, else what is wrong ("must be > 0").
std::string violation(const Bounds& bounds, double v);
/// A number as messages and the schema print it (12 significant digits).
std::string format_number(double v);

/// The document being read: its path (as given) and parsed root.
struct Document {
  std::string file;
  YAML::Node root;
  /// Every key read so far (full path -> mark), filled by Map.
  std::map<std::string, SourceMark>* marks = nullptr;
};

/// Files are read up to this size (a scenario with 100,000 PoIs is about 4 MiB).
inline constexpr std::size_t kMaxFileBytes = std::size_t{16} << 20;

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
  /// An enumerated value: the key's text must be one of enum_names(Enum).
  template <class Enum>
    requires std::is_enum_v<Enum>
  bool read_enum(std::string_view key, Enum& out);
  /// Checks a value already read against bounds known only now (another
  /// parameter): the same message as read's.
  void check(std::string_view key, double v, const Bounds& bounds) const;

  /// Like read, but a missing key is an error.
  void require(std::string_view key, double& out, Bounds bounds = Bounds::any());
  void require(std::string_view key, int& out, Bounds bounds = Bounds::any());

  /// A nested mapping (absent: an empty one).
  Map map(std::string_view key);
  /// A sequence: calls each(item_node, item_path, item_mark) for every element.
  /// Returns false when the key is absent.
  bool sequence(std::string_view key,
                const std::function<void(const YAML::Node&, const std::string&, SourceMark)>& each);

  /// A mapping whose keys are data, not names this reader knows (sweep.set):
  /// each(key, value_node, value_mark) for every entry; all are taken as known.
  void each_entry(const std::function<void(const std::string&, const YAML::Node&, SourceMark)>& each);

  /// Rejects unknown and duplicate keys.
  void finish() const;

  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  [[noreturn]] void fail_here(const std::string& message) const;

 private:
  const YAML::Node* find(std::string_view key) const;
  const YAML::Node* consume(std::string_view key);
  std::string scalar_text(std::string_view key, const YAML::Node& value,
                          std::string_view expected) const;
  const Document* doc_;
  YAML::Node node_;
  std::string path_;
  SourceMark mark_;
  std::vector<std::pair<std::string, YAML::Node>> entries_;
  std::vector<std::string> known_;
};

template <class Enum>
  requires std::is_enum_v<Enum>
bool Map::read_enum(std::string_view key, Enum& out) {
  std::string text;
  if (!read(key, text)) return false;
  if (const std::optional<Enum> value = enum_from_name<Enum>(text)) {
    out = *value;
    return true;
  }
  std::string names;
  for (const std::string_view name : enum_names(Enum{})) {
    names += names.empty() ? "" : ", ";
    names += name;
  }
  fail(key, "unknown value \"" + text + "\" (expected one of: " + names + ")");
}

// ---- Reading a params table (common/param.hpp) ----

/// A {min, max} member: read as a number or a list [min, max].
template <class M>
concept MinMax = requires(M m) {
  { m.min } -> std::convertible_to<double>;
  { m.max } -> std::convertible_to<double>;
};

template <class M>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};

/// Reads one value of any table member type; false when the key is absent.
template <class M>
bool read_value(Map& m, std::string_view key, M& out, const Bounds& bounds) {
  if constexpr (std::is_same_v<M, double> || std::is_same_v<M, int>) {
    return m.read(key, out, bounds);
  } else if constexpr (std::is_same_v<M, bool> || std::is_same_v<M, std::uint64_t>) {
    return m.read(key, out);
  } else if constexpr (std::is_enum_v<M>) {
    return m.read_enum(key, out);
  } else if constexpr (IsOptional<M>::value) {
    typename M::value_type value{};
    if (!read_value(m, key, value, bounds)) return false;
    out = value;
    return true;
  } else {
    static_assert(MinMax<M>, "a parameter is a number, a bool, an enum, an optional or a range");
    return m.read_range(key, out.min, out.max, bounds);
  }
}

template <class S>
  requires HasParams<S>
void read_params(Map& m, S& params);

template <class S, class M>
void read_entry(Map& m, S& params, const Param<S, M>& p) {
  read_value(m, p.info.key, params.*p.member, p.info.range);
}
template <class S, class M>
void read_entry(Map& m, S& params, const Flatten<S, M>& f) {
  read_params(m, params.*f.member);
}
template <class S, class M>
void read_entry(Map& m, S& params, const Group<S, M>& g) {
  Map nested = m.map(g.key);
  read_params(nested, params.*g.member);
  nested.finish();
}

/// Reads every key of S's table present in m (in table order); absent keys keep
/// their values. Does not call m.finish(): the caller reads what the table cannot.
template <class S>
  requires HasParams<S>
void read_params(Map& m, S& params) {
  std::apply([&](const auto&... entry) { (read_entry(m, params, entry), ...); }, S::params());
}

}  // namespace soarsim::sim::yaml
