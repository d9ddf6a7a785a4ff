#pragma once
// A cheap clock for the engine's stage profile (private to sim/). On x86-64 it
// reads the time-stamp counter (a few ns a read, against about 30 ns for
// steady_clock here; nine reads a tick are a measurable part of a 1.5 us tick)
// and converts counts to seconds with a rate calibrated against steady_clock over
// the span measured. Elsewhere it is steady_clock in nanoseconds.
// Only ever used to measure: never read by the model.

#include <chrono>
#include <cstdint>

#if defined(__x86_64__) || defined(__i386__)
#include <x86intrin.h>
#endif

namespace soarsim::sim {

class CycleClock {
 public:
  CycleClock() : start_counts_(now()), start_time_(std::chrono::steady_clock::now()) {}

  static std::uint64_t now() {
#if defined(__x86_64__) || defined(__i386__)
    return __rdtsc();
#else
    return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                          std::chrono::steady_clock::now().time_since_epoch())
                                          .count());
#endif
  }

  /// Seconds per count, from the counts and the wall time elapsed since construction.
  double seconds_per_count() const {
    const std::uint64_t counts = now() - start_counts_;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time_).count();
    return counts == 0 ? 0.0 : seconds / static_cast<double>(counts);
  }

 private:
  std::uint64_t start_counts_;
  std::chrono::steady_clock::time_point start_time_;
};

}  // namespace soarsim::sim
