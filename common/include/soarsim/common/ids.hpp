#pragma once
/// @file
/// Stable handles for things that are born and die (UAVs, thermals, points).
/// An id is never reused within a run, so a stale id can never silently name
/// a newer object; ids of different kinds are different types.

#include <compare>
#include <cstdint>
#include <functional>

namespace soarsim {

template <class Tag>
class Id {
 public:
  using value_type = std::int64_t;

  constexpr Id() = default;
  constexpr explicit Id(value_type value) : value_(value) {}

  /// The id that names nothing (a default-constructed Id).
  static constexpr Id none() { return Id{}; }

  constexpr value_type value() const { return value_; }
  constexpr bool valid() const { return value_ >= 0; }

  friend constexpr auto operator<=>(Id, Id) = default;

 private:
  value_type value_ = -1;
};

using UavId = Id<struct UavTag>;
using ThermalId = Id<struct ThermalTag>;
using PointId = Id<struct PointTag>;

/// Hands out ids in increasing order, never the same twice.
template <class IdType>
class IdSource {
 public:
  constexpr IdType next() { return IdType{next_++}; }
  constexpr typename IdType::value_type issued() const { return next_; }

 private:
  typename IdType::value_type next_ = 0;
};

}  // namespace soarsim

template <class Tag>
struct std::hash<soarsim::Id<Tag>> {
  std::size_t operator()(soarsim::Id<Tag> id) const noexcept {
    return std::hash<std::int64_t>{}(id.value());
  }
};
