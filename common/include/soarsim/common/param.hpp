#pragma once
/// @file
/// Parameters defined once (after ArduPilot's `var_info` tables): every params
/// struct names each user-settable member once, beside the member, with its
/// input key, unit, range and meaning. The default is the member's in-class
/// initializer. The scenario reader, the conflict-case reader and `soarsim
/// schema --scenario` (scenarios/README.md's key tables) all read that list.
///
///   struct SeparationMinima {
///     double horizontal_m = paper::kHorizontalSeparation_m;
///     static constexpr auto params() {
///       return std::tuple{param("horizontal_m", &SeparationMinima::horizontal_m, "m",
///                               ParamRange::closed(0.0, 1e5), "horizontal minimum")};
///     }
///   };
///
/// Entries of a table:
///   - param(key, member, unit, range, meaning): one value. Member types: double,
///     int, bool, std::uint64_t, enums with `enum_names(E)` (common/enum_names.hpp,
///     read by name), std::optional of those (absent: none), and {min, max}
///     structs (a number or a list [min, max]).
///   - flatten(member): the members of a nested params struct, as keys of this one.
///   - group(key, member, meaning): a nested params struct as a nested mapping.
/// The range is checked on input only; what a table cannot say (a bound that is
/// another parameter, multiples of the step) the reader checks after it.

#include <optional>
#include <string_view>

namespace soarsim {

/// Where a number may lie: each side open, closed or absent.
struct ParamRange {
  std::optional<double> min;
  std::optional<double> max;
  bool min_inclusive = true;
  bool max_inclusive = true;

  static constexpr ParamRange any() { return {}; }
  static constexpr ParamRange positive() { return {0.0, std::nullopt, false, true}; }
  static constexpr ParamRange non_negative() { return {0.0, std::nullopt, true, true}; }
  static constexpr ParamRange at_least(double lo) { return {lo, std::nullopt, true, true}; }
  static constexpr ParamRange closed(double lo, double hi) { return {lo, hi, true, true}; }
  static constexpr ParamRange open_closed(double lo, double hi) { return {lo, hi, false, true}; }
};

/// What one parameter is: the facts the reader and the documentation share.
struct ParamInfo {
  std::string_view key;      ///< its name in an input file, within its section
  std::string_view unit;     ///< SI unit ("m", "s", "m/s", "rad"), "" for counts, flags, names
  ParamRange range;
  std::string_view meaning;  ///< one line (markdown), citing the paper where it comes from
};

/// One parameter of params struct S: its facts and where it lives in S.
template <class S, class M>
struct Param {
  ParamInfo info;
  M S::*member;
};

/// Describes a parameter (see the file comment for the member types).
template <class S, class M>
constexpr Param<S, M> param(std::string_view key, M S::*member, std::string_view unit,
                            ParamRange range, std::string_view meaning) {
  return Param<S, M>{ParamInfo{key, unit, range, meaning}, member};
}

/// A nested params struct whose parameters are keys of the enclosing table.
template <class S, class M>
struct Flatten {
  M S::*member;
};

template <class S, class M>
constexpr Flatten<S, M> flatten(M S::*member) {
  return Flatten<S, M>{member};
}

/// A nested params struct read as a nested mapping named key.
template <class S, class M>
struct Group {
  std::string_view key;
  M S::*member;
  std::string_view meaning;
};

template <class S, class M>
constexpr Group<S, M> group(std::string_view key, M S::*member, std::string_view meaning) {
  return Group<S, M>{key, member, meaning};
}

/// Structs with a parameter table.
template <class S>
concept HasParams = requires { S::params(); };

}  // namespace soarsim
