#pragma once
/// @file
/// What a wind adds to the tour still to fly, as a plan's cost to go. The Local
/// Path Planner's plans end at one task and cost its ETA; in still air that is
/// the paper's rule, but in a wind it is greedy in a way that strands a UAV:
/// tailwind legs are the shortest through the air, so it works downwind first and
/// leaves the PoIs upwind for last, to be reached low, into the wind, at the end.
///
/// The points still to visit span [lowest, highest] along the wind (downwind
/// positive). Any tour from a point at a reaches both ends; flying along the wind
/// at V - W upwind and V + W downwind, the quicker order takes
///
///   T(a) = min(t(a, lowest) + span / (V + W), t(a, highest) + span / (V - W)),
///
/// t(a, b) the time from a to b (upwind or downwind). The cost to go is T(a) in
/// the wind less T(a) at V both ways: what the wind adds to that least time.
/// Ending a plan downwind of work left upwind then costs the way back into the
/// wind; a leg upwind costs about what it would in still air. It is 0 in still
/// air (the paper's plans unchanged), and off in a wind of 0.9 V or more, where
/// upwind legs are barely flown at all.

#include "soarsim/common/geometry.hpp"

namespace soarsim::planner {

class WindCostToGo {
 public:
  WindCostToGo(const Vec2& wind_mps, double airspeed_mps);

  /// A point still to be visited (inline: the planner calls it for every task).
  void include(const Vec2& point_m) {
    if (!on_) return;
    const double a = downwind_.dot(point_m);
    lowest_m_ = any_ && lowest_m_ < a ? lowest_m_ : a;
    highest_m_ = any_ && highest_m_ > a ? highest_m_ : a;
    any_ = true;
  }

  /// The cost to go, in seconds, of a plan that ends at p (a point between the
  /// ends of the span along the wind); 0 when inactive.
  double at_s(const Vec2& p_m) const;
  /// Its least value for any point between the ends, at the upwind end (it
  /// only grows downwind): a bound for plans that have not reached their task.
  double least_s() const;

  /// Off in still air, in a wind of 0.9 V or more, and before any point.
  bool active() const { return on_ && any_; }

 private:
  double at_along_s(double along_m) const;

  bool on_ = false;
  bool any_ = false;
  Vec2 downwind_ = Vec2::Zero();  ///< unit vector along the wind
  double lowest_m_ = 0.0;         ///< the span of the points along it
  double highest_m_ = 0.0;
  double airspeed_mps_ = 1.0;
  double upwind_mps_ = 1.0;    ///< ground speed straight into the wind
  double downwind_mps_ = 1.0;  ///< ... and straight down it
};

}  // namespace soarsim::planner
