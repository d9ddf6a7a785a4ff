#pragma once
/// @file
/// floor() as an inline integer operation, for the truth's grids and lattices (the
/// field's buckets and noise cells, the gusts' lattice): on baseline x86-64
/// std::floor is a library call, and a sample needs several. Exact for |v| < 2^62.

#include <cstdint>

namespace soarsim::thermals::truth {

inline std::int64_t floor_to_int(double v) {
  const auto i = static_cast<std::int64_t>(v);
  return i - (v < static_cast<double>(i));
}

}  // namespace soarsim::thermals::truth
