#pragma once
/// @file
/// Names of enum values, for files, messages and scenario keys. An enum E that is
/// written to a file or read from a scenario declares, in its own namespace,
///
///   constexpr std::span<const std::string_view> enum_names(E);
///
/// returning its values' names in value order (value i is named names[i]); the
/// helpers below find it by argument-dependent lookup.

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <type_traits>

namespace soarsim {

/// The name of value ("?" if it has none).
template <class E>
  requires std::is_enum_v<E>
constexpr std::string_view name_of(E value) {
  const std::span<const std::string_view> names = enum_names(E{});
  const auto i = static_cast<std::size_t>(static_cast<std::underlying_type_t<E>>(value));
  return i < names.size() ? names[i] : std::string_view("?");
}

/// The value named name, or none.
template <class E>
  requires std::is_enum_v<E>
constexpr std::optional<E> enum_from_name(std::string_view name) {
  const std::span<const std::string_view> names = enum_names(E{});
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<E>(i);
  }
  return std::nullopt;
}

}  // namespace soarsim
