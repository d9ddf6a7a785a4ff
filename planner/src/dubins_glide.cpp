#include "soarsim/planner/dubins_glide.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "soarsim/common/angles.hpp"
#include "soarsim/common/arc.hpp"

namespace soarsim::planner {

namespace {

/// [-pi, pi) for an angle at most one turn outside it (a heading after one step).
double wrap_once(double a) {
  if (a >= kPi) return a - kTwoPi;
  if (a < -kPi) return a + kTwoPi;
  return a;
}

}  // namespace

TimedState advance_glide(const TimedState& s, double rate, double dt, const DeconflictionProblem& p) {
  return advance_glide(s, rate, dt, arc_step(s.heading_rad, rate, p.glider.airspeed_mps, dt).displacement_m, p);
}

TimedState advance_glide(const TimedState& s, double rate, double dt, const Vec2& air_displacement_m,
                         const DeconflictionProblem& p) {
  TimedState n = s;
  n.position_m.x() += air_displacement_m.x() + p.wind_mps.x() * dt;
  n.position_m.y() += air_displacement_m.y() + p.wind_mps.y() * dt;
  const Vec2 mid = 0.5 * (horizontal(s.position_m) + horizontal(n.position_m));
  const double w = believed_vertical_wind(p.thermals, mid, s.t_s + 0.5 * dt);
  n.position_m.z() += (w - p.glider.sink_rate_mps) * dt;
  n.heading_rad = wrap_once(s.heading_rad + rate * dt);
  n.t_s = s.t_s + dt;
  return n;
}

namespace {

constexpr double kNone = std::numeric_limits<double>::infinity();
/// Rounding below this keeps a word that exists exactly (a straight part of
/// length zero, as in a quarter turn onto a point one radius ahead and aside).
constexpr double kDubinsTolerance = 1e-9;

/// [0, 2 pi).
double mod_2pi(double x) {
  const double m = x - kTwoPi * std::floor(x / kTwoPi);
  return m >= kTwoPi ? 0.0 : m;
}

/// A Dubins word: turn directions (+1 left, 0 straight, -1 right) and the three
/// lengths in turn radii (angles for turns); infinite length if it does not exist.
struct Word {
  std::array<int, 3> turn{};
  std::array<double, 3> length{kNone, kNone, kNone};
  double total() const { return length[0] + length[1] + length[2]; }
};

/// The six words for normalised distance d and headings alpha, beta relative to
/// the line from start to goal.
std::array<Word, 6> words(double d, double a, double b) {
  const double sa = std::sin(a), sb = std::sin(b), ca = std::cos(a), cb = std::cos(b);
  const double cab = std::cos(a - b);
  std::array<Word, 6> w;
  w[0].turn = {1, 0, 1};  // LSL
  if (const double p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sa - sb); p2 >= -kDubinsTolerance) {
    const double th = std::atan2(cb - ca, d + sa - sb);
    w[0].length = {mod_2pi(th - a), std::sqrt(std::max(p2, 0.0)), mod_2pi(b - th)};
  }
  w[1].turn = {-1, 0, -1};  // RSR
  if (const double p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sb - sa); p2 >= -kDubinsTolerance) {
    const double th = std::atan2(ca - cb, d - sa + sb);
    w[1].length = {mod_2pi(a - th), std::sqrt(std::max(p2, 0.0)), mod_2pi(th - b)};
  }
  w[2].turn = {1, 0, -1};  // LSR
  if (const double p2 = -2.0 + d * d + 2.0 * cab + 2.0 * d * (sa + sb); p2 >= -kDubinsTolerance) {
    const double p = std::sqrt(std::max(p2, 0.0));
    const double th = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
    w[2].length = {mod_2pi(th - a), p, mod_2pi(th - b)};
  }
  w[3].turn = {-1, 0, 1};  // RSL
  if (const double p2 = d * d - 2.0 + 2.0 * cab - 2.0 * d * (sa + sb); p2 >= -kDubinsTolerance) {
    const double p = std::sqrt(std::max(p2, 0.0));
    const double th = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, p);
    w[3].length = {mod_2pi(a - th), p, mod_2pi(b - th)};
  }
  w[4].turn = {-1, 1, -1};  // RLR
  if (const double c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sa - sb)) / 8.0; std::abs(c) <= 1.0 + kDubinsTolerance) {
    const double p = mod_2pi(kTwoPi - std::acos(std::clamp(c, -1.0, 1.0)));
    const double t = mod_2pi(a - std::atan2(ca - cb, d - sa + sb) + 0.5 * p);
    w[4].length = {t, p, mod_2pi(a - b - t + p)};
  }
  w[5].turn = {1, -1, 1};  // LRL
  if (const double c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sb - sa)) / 8.0; std::abs(c) <= 1.0 + kDubinsTolerance) {
    const double p = mod_2pi(kTwoPi - std::acos(std::clamp(c, -1.0, 1.0)));
    const double t = mod_2pi(-a + std::atan2(-ca + cb, d + sa - sb) + 0.5 * p);
    w[5].length = {t, p, mod_2pi(b - a - t + p)};
  }
  return w;
}

Word shortest(const Vec2& from, double hf, const Vec2& to, double ht, double radius_m) {
  const Vec2 delta = to - from;
  const double d = delta.norm() / radius_m;
  const double th = d > 0.0 ? std::atan2(delta.y(), delta.x()) : 0.0;
  const std::array<Word, 6> all = words(d, mod_2pi(hf - th), mod_2pi(ht - th));
  return *std::min_element(all.begin(), all.end(), [](const Word& x, const Word& y) { return x.total() < y.total(); });
}

}  // namespace

DubinsGlide::DubinsGlide(double airspeed_mps, double max_turn_rate_radps)
    : airspeed_mps_(airspeed_mps),
      max_turn_rate_radps_(max_turn_rate_radps),
      radius_m_(airspeed_mps / max_turn_rate_radps) {}

GlideEdge DubinsGlide::steer(const Vec2& from, double hf, const Vec2& to, double ht) const {
  const Word word = shortest(from, hf, to, ht, radius_m_);
  GlideEdge edge;
  for (int k = 0; k < 3; ++k) {
    const double length = word.length[k] * radius_m_;
    if (!(length > 1e-9)) continue;
    edge.segments.push_back(ManeuverSegment{length / airspeed_mps_, word.turn[k] * max_turn_rate_radps_});
    edge.length_m += length;
  }
  return edge;
}

double DubinsGlide::length_m(const Vec2& from, double hf, const Vec2& to, double ht) const {
  return shortest(from, hf, to, ht, radius_m_).total() * radius_m_;
}

GlideEdge DubinsGlide::truncated(const GlideEdge& edge, double length_m, double airspeed_mps) {
  if (edge.length_m <= length_m) return edge;
  GlideEdge out;
  double left_s = length_m / airspeed_mps;
  for (const ManeuverSegment& seg : edge.segments) {
    if (left_s <= 1e-9) break;
    const double d = std::min(seg.duration_s, left_s);
    out.segments.push_back(ManeuverSegment{d, seg.turn_rate_radps});
    left_s -= d;
  }
  out.length_m = length_m;
  return out;
}

Pose2 DubinsGlide::pose_along(const Pose2& from, const GlideEdge& edge, double length_m) const {
  Pose2 p = from;
  double left_s = length_m / airspeed_mps_;
  for (const ManeuverSegment& seg : edge.segments) {
    if (left_s <= 0.0) break;
    const double d = std::min(seg.duration_s, left_s);
    const ArcStep arc = arc_step(p.heading_rad, seg.turn_rate_radps, airspeed_mps_, d);
    p.position_m += arc.displacement_m;
    p.heading_rad = wrap_pi(arc.heading_rad);
    left_s -= d;
  }
  return p;
}

}  // namespace soarsim::planner
