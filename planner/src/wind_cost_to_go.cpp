#include "soarsim/planner/wind_cost_to_go.hpp"

#include <algorithm>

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
  // Over the span the term only grows downwind: from the upwind end to the
  // middle at 1 / (V - W) - 1 / V a metre, then at 1 / (V - W) + 1 / V until the
  // windy tour's two orders take as long (S (V + W) / 2V from the upwind end),
  // then at 1 / V - 1 / (V + W). Its least is at the upwind end.
  return active() ? at_along_s(lowest_m_) : 0.0;
}

}  // namespace soarsim::planner
