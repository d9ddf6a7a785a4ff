#include "soarsim/flightlog/climbs.hpp"

#include <algorithm>
#include <cmath>

#include "soarsim/common/angles.hpp"

namespace soarsim::flightlog {
namespace {

/// The track unwrapped: a continuous angle, so that differences are turns.
std::vector<double> unwrapped_track(const std::vector<FlightSample>& s) {
  std::vector<double> out(s.size(), 0.0);
  for (std::size_t i = 1; i < s.size(); ++i) out[i] = out[i - 1] + wrap_pi(s[i].track_rad - s[i - 1].track_rad);
  return out;
}

/// [begin, end) sample ranges where the windowed turn rate is circling.
std::vector<std::pair<std::size_t, std::size_t>> circling_pieces(const Flight& f, const CirclingParams& p) {
  const std::vector<FlightSample>& s = f.samples;
  const std::vector<double> track = unwrapped_track(s);
  std::vector<std::pair<std::size_t, std::size_t>> pieces;
  std::size_t i = 0;
  while (i < s.size()) {
    const double t = s[i].t_s, h = 0.5 * p.window_s;
    const auto turned = [&](std::size_t k) { return track[k]; };
    const double rate = (interpolated(s, t + h, turned) - interpolated(s, t - h, turned)) / p.window_s;
    const bool circling = std::abs(rate) >= p.min_turn_rate_radps;
    if (circling && (pieces.empty() || pieces.back().second != i)) pieces.emplace_back(i, i + 1);
    if (circling) pieces.back().second = i + 1;
    ++i;
  }
  // Merge pieces separated by short gaps.
  std::vector<std::pair<std::size_t, std::size_t>> merged;
  for (const auto& piece : pieces) {
    if (!merged.empty() && s[piece.first].t_s - s[merged.back().second - 1].t_s <= p.merge_gap_s) {
      merged.back().second = piece.second;
    } else {
      merged.push_back(piece);
    }
  }
  return merged;
}

/// Cuts [begin, end) into full circles; fills circles and drift.
void add_circles(const std::vector<FlightSample>& s, const std::vector<double>& track, Climb& c) {
  std::vector<double> times;
  std::vector<Vec2> centres;
  std::size_t from = c.begin;
  double radius_sum = 0.0;
  for (std::size_t i = c.begin + 1; i < c.end; ++i) {
    if (std::abs(track[i] - track[from]) < 2.0 * kPi) continue;
    Vec2 sum = Vec2::Zero();
    for (std::size_t k = from; k < i; ++k) sum += horizontal(s[k].position_m);
    const Vec2 centre = sum / static_cast<double>(i - from);
    double r = 0.0;
    for (std::size_t k = from; k < i; ++k) r += (horizontal(s[k].position_m) - centre).norm();
    radius_sum += r / static_cast<double>(i - from);
    centres.push_back(centre);
    times.push_back(0.5 * (s[from].t_s + s[i - 1].t_s));
    from = i;
  }
  c.circles = static_cast<int>(centres.size());
  c.entry_m = centres.empty() ? c.centre_m : centres.front();
  if (!centres.empty()) c.circling_radius_m = radius_sum / static_cast<double>(centres.size());
  if (centres.size() < 2) return;
  double mt = 0.0;
  Vec2 mc = Vec2::Zero();
  for (std::size_t k = 0; k < centres.size(); ++k) {
    mt += times[k];
    mc += centres[k];
  }
  mt /= static_cast<double>(times.size());
  mc /= static_cast<double>(centres.size());
  double stt = 0.0;
  Vec2 stc = Vec2::Zero();
  for (std::size_t k = 0; k < centres.size(); ++k) {
    stt += (times[k] - mt) * (times[k] - mt);
    stc += (times[k] - mt) * (centres[k] - mc);
  }
  if (stt > 0.0) c.drift_mps = stc / stt;
}

}  // namespace

std::vector<Climb> find_climbs(const Flight& flight, const CirclingParams& params) {
  const std::vector<FlightSample>& s = flight.samples;
  std::vector<Climb> out;
  if (s.size() < 2) return out;
  const std::vector<double> track = unwrapped_track(s);
  for (const auto& [b, e] : circling_pieces(flight, params)) {
    Climb c;
    c.begin = b;
    c.end = e;
    c.start_s = s[b].t_s;
    c.end_s = s[e - 1].t_s;
    if (c.duration_s() < params.min_duration_s) continue;
    c.gain_m = s[e - 1].position_m.z() - s[b].position_m.z();
    if (c.gain_m <= 0.0) continue;
    c.climb_mps = c.gain_m / c.duration_s();
    Vec2 sum = Vec2::Zero();
    for (std::size_t k = b; k < e; ++k) sum += horizontal(s[k].position_m);
    c.centre_m = sum / static_cast<double>(e - b);
    add_circles(s, track, c);
    out.push_back(c);
  }
  return out;
}

std::optional<Vec2> wind_from_climbs(const std::vector<Climb>& climbs) {
  Vec2 sum = Vec2::Zero();
  double weight = 0.0;
  for (const Climb& c : climbs) {
    if (c.circles < 2) continue;
    sum += static_cast<double>(c.circles - 1) * c.drift_mps;
    weight += static_cast<double>(c.circles - 1);
  }
  if (weight == 0.0) return std::nullopt;
  return sum / weight;
}

}  // namespace soarsim::flightlog
