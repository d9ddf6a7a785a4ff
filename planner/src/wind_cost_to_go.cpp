#include "soarsim/planner/wind_cost_to_go.hpp"

#include <algorithm>
#include <array>

namespace soarsim::planner {

namespace {

// In a wind this near the airspeed upwind legs are hardly flown: no cost to go.
constexpr double kLargestWindShare = 0.9;

// The least time from a to reach both lowest and highest, at up_mps upwind
// (toward lowest) and down_mps downwind.
double least_tour_s(double a, double lowest, double highest, double up_mps, double down_mps) {
  const auto time_s = [&](double from, double to) {
    return to >= from ? (to - from) / down_mps : (from - to) / up_mps;
  };
  const double span = highest - lowest;
  return std::min(time_s(a, lowest) + span / down_mps, time_s(a, highest) + span / up_mps);
}

}  // namespace

WindCostToGo::WindCostToGo(const Vec2& wind_mps, double airspeed_mps) : airspeed_mps_(airspeed_mps) {
  const double w = wind_mps.norm();
  on_ = w > 0.0 && w < kLargestWindShare * airspeed_mps;
  if (!on_) return;
  downwind_ = wind_mps / w;
  upwind_mps_ = airspeed_mps - w;
  downwind_mps_ = airspeed_mps + w;
}

double WindCostToGo::at_along_s(double along_m) const {
  return least_tour_s(along_m, lowest_m_, highest_m_, upwind_mps_, downwind_mps_) -
         least_tour_s(along_m, lowest_m_, highest_m_, airspeed_mps_, airspeed_mps_);
}

double WindCostToGo::at_s(const Vec2& p_m) const {
  return active() ? at_along_s(downwind_.dot(p_m)) : 0.0;
}

double WindCostToGo::least_s() const {
  if (!active()) return 0.0;
  // Piecewise linear in the point's place: its least is at an end, or where
  // either tour's two orders take as long (the middle, in still air).
  const double span = highest_m_ - lowest_m_;
  const double wind_even =
      (highest_m_ / downwind_mps_ + lowest_m_ / upwind_mps_ + span / upwind_mps_ - span / downwind_mps_) /
      (1.0 / upwind_mps_ + 1.0 / downwind_mps_);
  const std::array<double, 4> candidates = {lowest_m_, highest_m_, 0.5 * (lowest_m_ + highest_m_),
                                            std::clamp(wind_even, lowest_m_, highest_m_)};
  double least = at_along_s(candidates[0]);
  for (const double a : candidates) least = std::min(least, at_along_s(a));
  return least;
}

}  // namespace soarsim::planner
