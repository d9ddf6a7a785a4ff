#pragma once
// Record lists compared value by value, bit for bit (NaN equals NaN), by their
// field lists (record.hpp): what "the same run" means in tests.

#include <cstring>
#include <type_traits>
#include <vector>

#include "soarsim/sim/run_log.hpp"

namespace soarsim::test {

/// Two record lists hold the same values, bit for bit.
template <class R>
bool same_records(const std::vector<R>& a, const std::vector<R>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    bool same = true;
    sim::for_each_field<R>([&](const auto& f) {
      const double x = sim::cell_value(f.of(a[i])), y = sim::cell_value(f.of(b[i]));
      same = same && std::memcmp(&x, &y, sizeof x) == 0;
    });
    if (!same) return false;
  }
  return true;
}

inline bool same_tracks(const sim::RunLog& a, const sim::RunLog& b) {
  if (a.tracks.size() != b.tracks.size()) return false;
  for (std::size_t i = 0; i < a.tracks.size(); ++i) {
    if (!same_records(a.tracks[i], b.tracks[i])) return false;
  }
  return true;
}

inline bool same_events(const sim::RunLog& a, const sim::RunLog& b) {
  bool same = true;
  a.events.for_each([&](const auto& mine) {
    using R = typename std::decay_t<decltype(mine)>::value_type;
    same = same && same_records(mine, b.events.of<R>());
  });
  return same;
}

}  // namespace soarsim::test
