#pragma once
/// @file
/// Circling climbs of a real flight, found as a pilot would describe them: the
/// ground track turning steadily one way (the turn rate, averaged over a window,
/// held above a threshold), for long enough, while gaining height.
///
/// Each climb is cut into circles (every 360 deg of track turned); the circles'
/// centres drift with the air mass, and their least-squares velocity is the
/// climb's drift. Gliding computers take the mean drift as the wind (the
/// thermal's own motion included, which cannot be told apart from one glider).

#include <optional>
#include <tuple>
#include <vector>

#include "soarsim/common/geometry.hpp"
#include "soarsim/common/param.hpp"
#include "soarsim/flightlog/flight.hpp"

namespace soarsim::flightlog {

struct CirclingParams {
  /// The turn rate is the track turned over this window, centred, divided by it.
  double window_s = 20.0;
  /// Circling: at least this mean turn rate (6 deg/s: a circle in 60 s; sailplanes
  /// circle in 20 to 35 s, paragliders in 15 to 25 s; cruise S-turns average less).
  double min_turn_rate_radps = 0.1047;
  /// Circling pieces closer than this in time are one climb (a change of turn
  /// direction or a re-centring).
  double merge_gap_s = 20.0;
  /// Shorter circling is a turn, not a climb.
  double min_duration_s = 30.0;
  static constexpr auto params() {
    using P = CirclingParams;
    return std::tuple{
        param("window_s", &P::window_s, "s", ParamRange::positive(), "turn-rate window"),
        param("min_turn_rate_radps", &P::min_turn_rate_radps, "rad/s", ParamRange::positive(),
              "mean turn rate that is circling"),
        param("merge_gap_s", &P::merge_gap_s, "s", ParamRange::non_negative(), "gaps merged into one climb"),
        param("min_duration_s", &P::min_duration_s, "s", ParamRange::positive(), "shortest climb"),
    };
  }
};

/// One circling climb.
struct Climb {
  double start_s = 0.0, end_s = 0.0;
  std::size_t begin = 0, end = 0;  ///< the flight's samples [begin, end)
  Vec2 centre_m = Vec2::Zero();    ///< the mean position while circling
  Vec2 entry_m = Vec2::Zero();     ///< the first circle's centre: where the thermal was found
  double gain_m = 0.0;             ///< altitude at the end less at the start
  double climb_mps = 0.0;          ///< gain / duration
  int circles = 0;                 ///< full circles flown
  Vec2 drift_mps = Vec2::Zero();   ///< of the circles' centres (zero with fewer than two)
  double circling_radius_m = 0.0;  ///< mean distance from each circle's centre (0 without a circle)
  double duration_s() const { return end_s - start_s; }
};

/// The circling pieces of a flight, merged and at least min_duration_s long,
/// that gain height (gain_m > 0).
std::vector<Climb> find_climbs(const Flight& flight, const CirclingParams& params = {});

/// The wind from the climbs' drifts: their mean, each weighted by its circles
/// beyond the first; none without a climb of two circles or more.
std::optional<Vec2> wind_from_climbs(const std::vector<Climb>& climbs);

}  // namespace soarsim::flightlog
