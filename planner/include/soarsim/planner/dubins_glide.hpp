#pragma once
/// @file
/// Dubins-with-glide steering (paper §V: "z and heading are computed in the
/// extend procedure ... taking into account the current heading and the wind
/// map"): the plane part of an edge is the shortest Dubins path (the best of
/// the six words LSL, RSR, LSR, RSL, RLR, LRL; Dubins 1957, in the closed forms
/// of Shkel and Lumelsky 2001) at the minimum turn radius V / max_turn_rate =
/// V^2 / (g tan(max bank)); it is flown as at most three constant-turn-rate
/// segments (left, straight, right at the bank limit), each an exact arc at
/// constant airspeed, so time follows from length; altitude from the glide
/// slope plus the believed vertical wind at each step's midpoint.
///
/// OMPL's DubinsStateSpace computes the same paths, but Debian's OMPL 1.5.2 is
/// built with assertions that fail on ordinary poses (dubinsLSR's
/// `fabs(p * sin(alpha + t) - 2 cos(alpha + t) + ca + cb) < 2e-6`, e.g. from
/// (1600.73, 1494.06, -2.414) to (1384.14, 1389.14, 0.354) at radius 34 m) and
/// abort the process; so the words are computed here, and tested by flying them.

#include <vector>

#include "soarsim/common/arc.hpp"

#include "soarsim/planner/deconfliction.hpp"

namespace soarsim::planner {

/// One step of the glider model at a constant turn rate: an exact arc at the
/// airspeed, sinking at the glide slope less the believed vertical wind at the
/// step's midpoint.
TimedState advance_glide(const TimedState& s, double turn_rate_radps, double dt_s,
                         const DeconflictionProblem& problem);
/// The same step with its horizontal displacement in the air mass given (from an
/// ArcStepper along one segment).
TimedState advance_glide(const TimedState& s, double turn_rate_radps, double dt_s, const Vec2& air_displacement_m,
                         const DeconflictionProblem& problem);

/// An edge: the segments of a Dubins path and its length.
struct GlideEdge {
  std::vector<ManeuverSegment> segments;  ///< zero-length segments left out
  double length_m = 0.0;
};

/// A pose in the plane.
struct Pose2 {
  Vec2 position_m = Vec2::Zero();
  double heading_rad = 0.0;
};

class DubinsGlide {
 public:
  /// Turn radius airspeed / max turn rate.
  DubinsGlide(double airspeed_mps, double max_turn_rate_radps);

  double turn_radius_m() const { return radius_m_; }

  /// The shortest Dubins path from (from, from_heading) to (to, to_heading).
  GlideEdge steer(const Vec2& from, double from_heading_rad, const Vec2& to, double to_heading_rad) const;

  /// Its length alone.
  double length_m(const Vec2& from, double from_heading_rad, const Vec2& to, double to_heading_rad) const;

  /// The first length_m of an edge (all of it if shorter).
  static GlideEdge truncated(const GlideEdge& edge, double length_m, double airspeed_mps);

  /// The pose length_m along an edge from `from` (the plane part only).
  Pose2 pose_along(const Pose2& from, const GlideEdge& edge, double length_m) const;

 private:
  double airspeed_mps_;
  double max_turn_rate_radps_;
  double radius_m_;
};

/// Flies segments from s every check_step_s (a step ends where a segment
/// does), calling visit(state) after each step; stops early when visit returns
/// false. Returns the last state reached.
template <typename Visit>
TimedState fly_segments(TimedState s, const std::vector<ManeuverSegment>& segments, double check_step_s,
                        const DeconflictionProblem& problem, Visit&& visit, bool* completed = nullptr) {
  if (completed != nullptr) *completed = false;
  for (const ManeuverSegment& seg : segments) {
    ArcStepper arc(s.heading_rad, seg.turn_rate_radps, problem.glider.airspeed_mps, check_step_s);
    for (double t = 0.0; t < seg.duration_s - 1e-9; t += check_step_s) {
      const double dt = seg.duration_s - t;
      s = dt < check_step_s ? advance_glide(s, seg.turn_rate_radps, dt, problem)  // the segment's last, short step
                            : advance_glide(s, seg.turn_rate_radps, check_step_s, arc.next(), problem);
      if (!visit(s)) return s;
    }
  }
  if (completed != nullptr) *completed = true;
  return s;
}

}  // namespace soarsim::planner
