#pragma once
/// @file
/// Typed records with one field list each (after ArduPilot's @LoggerMessage and
/// @Field): every event kind, the run summary and the track samples are plain
/// structs whose static `fields()` names each member once, with its unit, its
/// meaning and whether it is a wall-clock measurement. The HDF5 writer, the
/// summary reader, the digest's exclusion of wall-clock values, JSON and CSV
/// output and `soarsim schema` (README's run-file table) all read that list, so
/// they cannot drift apart.
///
///   struct PoiVisited {
///     double t_s = 0.0;
///     UavId uav;
///     static constexpr RecordInfo info{"poi_visited", "a PoI visited"};
///     static constexpr auto fields() {
///       return std::tuple{field("t_s", &PoiVisited::t_s, "s", "time of the visit"),
///                         field("uav", &PoiVisited::uav, "", "the visitor")};
///     }
///   };
///
/// Member types: double, integers, bool, the strong ids of common/ids.hpp, enums
/// with an `enum_names(E)` overload (found by argument-dependent lookup), and
/// std::string. Enums are written by name where a value stands alone (an
/// attribute, JSON, CSV) and as integers in tables, with the names in a
/// `<field>_values` attribute ("0=glide,1=climb,...").

#include <concepts>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace soarsim::sim {

/// How a field is stored in a file.
enum class Storage : std::uint8_t {
  f64,   ///< a double
  i64,   ///< a signed 64-bit integer: ids (-1: none), counts, flags, enum values
  u64,   ///< an unsigned 64-bit integer (seeds: all 64 bits)
  i8,    ///< a small integer (track modes)
  text,  ///< a string
};

std::string_view to_string(Storage storage);

/// What one field is: the facts every writer and the documentation share.
struct FieldInfo {
  std::string_view name;
  std::string_view unit;     ///< SI unit ("m", "s", "m/s", "rad", "us"), "" for ids, counts, flags
  std::string_view meaning;
  Storage storage = Storage::f64;
  bool wall_clock = false;   ///< a wall-clock measurement: differs between runs of one seed
  bool provenance = false;   ///< where or by which build a run was made, not what it did
  std::span<const std::string_view> enum_names{};  ///< value i is enum_names[i]; empty if not an enum
};

/// A record kind's name (its dataset's name) and what one record means.
struct RecordInfo {
  std::string_view name;
  std::string_view meaning;
};

/// Marks a field as a wall-clock measurement (see FieldInfo::wall_clock).
struct WallClock {};
inline constexpr WallClock wall_clock{};

template <class T>
concept StrongId = requires(const T& t) {
  { t.value() } -> std::convertible_to<std::int64_t>;
  T::none();
};

/// The storage a member type is written with.
template <class M>
constexpr Storage storage_of() {
  if constexpr (std::is_same_v<M, double> || std::is_same_v<M, float>) {
    return Storage::f64;
  } else if constexpr (std::is_same_v<M, std::string>) {
    return Storage::text;
  } else if constexpr (std::is_same_v<M, std::uint64_t>) {
    return Storage::u64;
  } else if constexpr (std::is_same_v<M, std::int8_t>) {
    return Storage::i8;
  } else {
    static_assert(std::is_integral_v<M> || std::is_enum_v<M> || StrongId<M>,
                  "a record field must be a number, a bool, an id, an enum or a string");
    return Storage::i64;
  }
}

/// One field of record R: its facts and where it lives in R.
template <class R, class M>
struct Field {
  FieldInfo info;
  M R::*member;

  const M& of(const R& record) const { return record.*member; }
  M& of(R& record) const { return record.*member; }
  /// The same field stored otherwise (a FlightMode as int8, say).
  constexpr Field stored_as(Storage storage) const {
    Field f = *this;
    f.info.storage = storage;
    return f;
  }
  /// The same field, marked as provenance (left out of digests).
  constexpr Field as_provenance() const {
    Field f = *this;
    f.info.provenance = true;
    return f;
  }
};

/// Describes a field. Enum members need `enum_names(E)` returning a span of names.
template <class R, class M>
constexpr Field<R, M> field(std::string_view name, M R::*member, std::string_view unit,
                            std::string_view meaning) {
  FieldInfo info{name, unit, meaning, storage_of<M>(), false, {}};
  if constexpr (std::is_enum_v<M>) info.enum_names = enum_names(M{});
  return Field<R, M>{info, member};
}

/// Describes a wall-clock field.
template <class R, class M>
constexpr Field<R, M> field(std::string_view name, M R::*member, std::string_view unit,
                            std::string_view meaning, WallClock) {
  Field<R, M> f = field(name, member, unit, meaning);
  f.info.wall_clock = true;
  return f;
}

/// Calls f(field) for each field of R, in order.
template <class R, class F>
constexpr void for_each_field(F&& f) {
  std::apply([&](const auto&... fields) { (f(fields), ...); }, R::fields());
}

/// Calls f(field, value) for each field of a record, in order.
template <class R, class F>
void for_each_value(const R& record, F&& f) {
  for_each_field<R>([&](const auto& fd) { f(fd.info, fd.of(record)); });
}

/// The facts of every field of R, in order.
template <class R>
std::vector<FieldInfo> field_infos() {
  std::vector<FieldInfo> out;
  for_each_field<R>([&](const auto& f) { out.push_back(f.info); });
  return out;
}

/// A numeric member as the double a table cell holds (ids and counts are exact up to 2^53).
template <class M>
double cell_value(const M& value) {
  if constexpr (StrongId<M>) {
    return static_cast<double>(value.value());
  } else if constexpr (std::is_enum_v<M>) {
    return static_cast<double>(static_cast<std::underlying_type_t<M>>(value));
  } else {
    static_assert(std::is_arithmetic_v<M>, "a table cell must be numeric");
    return static_cast<double>(value);
  }
}

/// The name of enum value `value` in names ("?" if out of range).
std::string_view enum_name(std::span<const std::string_view> names, std::int64_t value);

/// "0=glide,1=climb,...": the `<field>_values` attribute of an enum column.
std::string enum_values_text(std::span<const std::string_view> names);

}  // namespace soarsim::sim
