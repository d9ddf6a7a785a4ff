#pragma once
/// @file
/// The account stage's books: per UAV, distance flown, climb rate, time and
/// height gained climbing, PoIs visited; the lowest altitude reached; the last
/// visit; and losses of separation in the simulated flight (SeparationMonitor).

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "soarsim/planner/conflict.hpp"
#include "soarsim/sim/events.hpp"
#include "soarsim/sim/glider.hpp"
#include "soarsim/sim/summary.hpp"
#include "soarsim/sim/uav.hpp"

namespace soarsim::sim {

/// One UAV's running totals.
struct UavTally {
  double distance_m = 0.0;         ///< horizontal
  double time_climbing_s = 0.0;    ///< in thermal climbs (held ones included)
  double altitude_gained_m = 0.0;  ///< in thermal climbs
  double climb_rate_mps = 0.0;     ///< over the last step
  double smoothed_climb_rate_mps = 0.0;  ///< low-passed over climb_rate_window_s
  std::int64_t pois_visited = 0;
};

class MissionAccount {
 public:
  /// @param climb_rate_window_s the time constant of the smoothed climb rate.
  MissionAccount(std::span<const GliderState> start, double climb_rate_window_s);

  /// One step of a UAV from before to now under its vertical mode.
  void step(std::size_t uav, double dt_s, const GliderState& before, const GliderState& now,
            VerticalMode vertical);
  /// A PoI visited by uav at t_s.
  void poi_visited(std::size_t uav, double t_s);

  const UavTally& tally(std::size_t uav) const { return tallies_[uav]; }
  double min_altitude_m() const { return min_altitude_m_; }
  double last_visit_s() const { return last_visit_s_; }

 private:
  double climb_rate_window_s_;
  std::vector<UavTally> tallies_;
  double min_altitude_m_;
  double last_visit_s_ = 0.0;
};

/// Losses of separation in the simulated flight: both distances below the
/// minima at once; for two UAVs climbing in the same thermal the vertical
/// minimum is the Thermal Manager's d_safety. Each pair's episode counts once.
class SeparationMonitor {
 public:
  SeparationMonitor(std::size_t uavs, const planner::SeparationMinima& minima, double d_safety_m);

  /// The losses that begin at t_s.
  std::vector<SeparationLossEvent> check(double t_s, std::span<const GliderState> gliders,
                                         std::span<const Uav> uavs);
  std::int64_t losses() const { return losses_; }
  /// The closest approach: the smallest horizontal distance between two active
  /// UAVs while closer than the vertical minimum (the rule's); NaN if never.
  double closest_approach_m() const { return closest_m_; }

 private:
  std::size_t n_;
  planner::SeparationMinima minima_;
  double d_safety_m_;
  std::vector<bool> in_loss_;  ///< per pair (i * n + j), losing separation now
  std::vector<std::pair<std::size_t, std::size_t>> lost_;  ///< those pairs (i < j), ascending
  std::int64_t losses_ = 0;
  double closest_m_ = std::numeric_limits<double>::quiet_NaN();
};

/// Excursions out of the mission area: each UAV's flight outside it counts once
/// per episode, and the farthest it went.
class AreaWatch {
 public:
  AreaWatch(std::size_t uavs, double width_m, double height_m);
  /// The excursions that begin at t_s.
  std::vector<AreaExitEvent> check(double t_s, std::span<const GliderState> gliders, std::span<const Uav> uavs);
  std::int64_t excursions() const { return excursions_; }
  double farthest_m() const { return farthest_m_; }
  /// UAV uav has been out of the area at least once.
  bool has_left(std::size_t uav) const { return left_[uav]; }

 private:
  double width_m_, height_m_;
  std::vector<bool> outside_;
  std::vector<bool> left_;
  std::int64_t excursions_ = 0;
  double farthest_m_ = 0.0;
};

}  // namespace soarsim::sim
