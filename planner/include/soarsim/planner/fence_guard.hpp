#pragma once
/// @file
/// Keeping a glider inside the mission area (issue 15: no excursions): a
/// viability check, not a heuristic. A state is recoverable when a full-bank
/// turn, to one side or the other, brings the ground track back to point into
/// the area without leaving it (flown in the believed wind: circles in the air
/// mass are trochoids over the ground). Each step the autopilot's command is
/// kept when the state one step of it leads to is still recoverable; otherwise
/// the UAV turns at full bank now, to the side that stays inside (or leaves it
/// least far). From a recoverable start and in the wind believed, the UAV
/// therefore never leaves the area; it also never turns earlier than it must.

#include <optional>

#include "soarsim/common/geometry.hpp"
#include "soarsim/planner/planar_bounds.hpp"

namespace soarsim::planner {

class FenceGuard {
 public:
  /// The glider's airspeed and full-bank turn rate; margin_m: how far inside the
  /// fence an escape must stay (the steps between checks, gusts).
  FenceGuard(const PlanarBounds& fence, double airspeed_mps, double max_turn_rate_radps,
             double margin_m = kMargin_m);

  /// The turn rate to fly for dt_s from (here, heading) in wind_mps: rate_radps,
  /// or the full-bank escape when one step of it would leave no escape. Outside
  /// the fence itself, rate_radps (the plan brings the UAV back).
  double turn_rate(const Vec2& here, double heading_rad, double rate_radps, double dt_s, const Vec2& wind_mps);

  /// How far outside the (margin-inset) fence a full-bank turn to side (+1 left,
  /// -1 right) from (p, heading) takes the UAV before its ground track points
  /// back into the area: 0 when it stays inside.
  double escape_excursion_m(const Vec2& p, double heading_rad, double side, const Vec2& wind_mps) const;

  /// A full-bank turn to one side or the other from (p, heading) brings the
  /// ground track back to point into the area without leaving the (margin-inset)
  /// fence: the state is one the guard can still save.
  bool recoverable(const Vec2& p, double heading_rad, const Vec2& wind_mps) const {
    return clear(p, wind_mps, 0.0) || escape_excursion_m(p, heading_rad, 1.0, wind_mps) <= 0.0 ||
           escape_excursion_m(p, heading_rad, -1.0, wind_mps) <= 0.0;
  }

  /// Far enough from every edge that no command flown for dt_s from p needs an
  /// escape (turn_rate then returns the command unchanged).
  bool clear(const Vec2& p, const Vec2& wind_mps, double dt_s) const { return clear_of_every_edge(p, wind_mps, dt_s); }

  /// The last escape was to this side (0: the command was kept).
  double escaping_side() const { return side_; }

  static constexpr double kMargin_m = 2.0;

 private:
  /// How far an escape can reach: the edges nearer than this are the ones it
  /// must turn away from.
  double reach_m(const Vec2& wind_mps, double dt_s) const;
  /// Far enough from each edge that no escape is needed within a step.
  bool clear_of_every_edge(const Vec2& p, const Vec2& wind_mps, double dt_s) const;

  PlanarBounds room_;  ///< the fence less the margin
  double margin_m_;
  double airspeed_mps_;
  double max_turn_rate_radps_;
  double side_ = 0.0;
};

}  // namespace soarsim::planner
