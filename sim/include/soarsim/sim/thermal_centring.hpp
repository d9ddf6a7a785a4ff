#pragma once
/// @file
/// Centring in a thermal while climbing (paper §III; models.md §3), as soaring
/// pilots do it, and the search for lift where a thermal was believed:
///  - centring: after each full orbit the circle moves a part of the way
///    (centring_gain) toward the lift-weighted centroid of the orbit (weights:
///    climb rate above the orbit's lowest), and each shift divided by the orbit's
///    duration adds a part (centring_drift_gain) to a drift the circle follows.
///  - search: an orbit that felt no lift at all, before any centring, starts a
///    search: the circle grows by search_growth_mps up to search_radius_m until a
///    climb lasting search_lift_s is felt; the circle then moves to where it was
///    felt. A search that finds nothing in search_timeout_s has failed.
/// It owns the circle's offset from the believed centre; the autopilot owns the
/// climb around it (entry, exit, stall window) and flies the circle.

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "soarsim/common/geometry.hpp"
#include "soarsim/planner/guidance.hpp"

namespace soarsim::sim {

/// Where a search for lift stands after a step.
enum class SearchStep : std::uint8_t {
  searching,  ///< no lift yet: fly the growing circle
  found,      ///< lift felt for search_lift_s: the circle is now centred there
  timed_out,  ///< nothing in search_timeout_s: the climb is lost
};

class ThermalCentring {
 public:
  /// @param airspeed_mps sets an orbit's duration, 2 pi orbit_radius_m / airspeed_mps
  ThermalCentring(const planner::GuidanceParams& params, double airspeed_mps);

  /// A new climb at t_s: the first orbit is flown where the thermal is believed.
  void start(double t_s);

  /// The believed centre moved by shift_m and its drift by drift_shift_mps (a
  /// replanned climb, a refined or merged belief): the circle stays where it is.
  void rebase(const Vec2& shift_m, const Vec2& drift_shift_mps);

  /// The circle's offset from the believed centre.
  const Vec2& offset_m() const { return offset_m_; }
  /// What centring adds to the believed drift.
  const Vec2& drift_mps() const { return drift_mps_; }
  /// An orbit moved the circle (it felt uneven lift) since the climb began.
  bool centred() const { return centred_; }
  bool searching() const { return searching_; }
  /// The last orbit's lift centroid's distance from the circle's centre, in orbit
  /// radii (1 before any: as good as lost).
  double last_lift_offset() const { return last_lift_offset_; }
  /// The circle's radius at t_s: the orbit's, or a search's grown one.
  double radius_m(double t_s) const;
  /// Where the circle is centred, given the believed centre; nullopt if it never
  /// centred.
  std::optional<Vec2> centred_at(const Vec2& believed_centre_m) const;

  /// A step of step_s held level (no climb to learn from): a search's clock
  /// stops; otherwise the circle follows its drift.
  void hold(double step_s);

  /// A step of a search at t_s, at `here`, climbing at climb_rate_mps; on `found`
  /// the circle is centred on `here` and a new orbit begins.
  SearchStep search(double t_s, const Vec2& here, const Vec2& believed_centre_m,
                    double climb_rate_mps);

  /// A step of step_s of circling (not searching) at t_s: the circle follows its
  /// drift and the sample (here, climb_rate_mps) is taken; at the end of an orbit
  /// the circle centres (or a search begins). True when that moved the circle
  /// more than 10 m toward the core: still centring, not a stall.
  bool circle(double t_s, double step_s, const Vec2& here, double climb_rate_mps);

 private:
  bool end_orbit(double t_s);

  planner::GuidanceParams params_;
  double orbit_s_;  ///< one orbit's duration
  Vec2 offset_m_ = Vec2::Zero();
  Vec2 drift_mps_ = Vec2::Zero();
  bool centred_ = false;
  bool searching_ = false;
  double search_start_s_ = 0.0;
  double lift_since_s_ = -1.0;     ///< when the current run of climbing began
  double last_lift_offset_ = 1.0;
  double orbit_start_s_ = 0.0;
  std::vector<std::pair<Vec2, double>> orbit_samples_;  ///< position, climb rate
};

}  // namespace soarsim::sim
