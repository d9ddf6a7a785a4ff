#pragma once
/// @file
/// TEMPORARY (merge): replaced by the statistics module.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>
namespace soarsim {
inline double quantile(std::vector<double> v, double q) {
  if (v.empty()) throw std::invalid_argument("quantile of no values");
  std::sort(v.begin(), v.end());
  const double h = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
}
}  // namespace soarsim
