#pragma once
/// @file
/// What a UAV learns of the horizontal wind from its own circles (belief): as a
/// gliding computer does, it takes the drift of its circles over the ground as the
/// wind. A circle flown at constant bank closes in the air mass, so its ground
/// displacement over its duration is the wind; the autopilot's orbits follow a
/// ground-referenced vector field, whose circles need not close in the air, so the
/// estimate subtracts the UAV's own air path over the circle (its known airspeed
/// along its heading):
///
///   W = (p_end - p_start - integral of V (cos h, sin h) dt) / (t_end - t_start)
///
/// exact in a steady wind whatever the path, and over whole circles the air path
/// nearly closes, so errors in the assumed airspeed or heading nearly cancel. The
/// estimate is the mean over the last `circles` circles; gusts average out over them.
///
/// Before its first circle a UAV would know nothing of the wind, and every thermal
/// it believes in would stand still while the true one drifts away. So, as a
/// gliding computer with an airspeed sensor also does in straight flight (XCSoar's
/// "straight wind"), the same difference is taken over windows of straight flight
/// (`straight_window_s`). A straight window does not cancel an airspeed or heading
/// error as a circle does; the simulated UAV knows both exactly.

#include <cstddef>
#include <deque>
#include <optional>
#include <tuple>

#include "soarsim/common/geometry.hpp"
#include "soarsim/common/param.hpp"

namespace soarsim::thermals {

struct WindEstimatorParams {
  int circles = 3;  ///< the estimate is the mean over this many last circles (or windows)
  double straight_window_s = 30.0;  ///< 0: from circles only

  static constexpr auto params() {
    using P = WindEstimatorParams;
    return std::tuple{
        param("circles", &P::circles, "", ParamRange::closed(1, 100),
              "the wind estimate is the mean drift of this many last circles (or straight "
              "windows)"),
        param("straight_window_s", &P::straight_window_s, "s", ParamRange::closed(0.0, 1e5),
              "ours: windows of straight flight this long also give the wind (ground "
              "displacement less the air path, as in circles; a gliding computer's straight "
              "wind from its airspeed sensor); 0: circles only"),
    };
  }
};

/// One sample of the UAV's own state, as its navigation knows it.
struct OwnSample {
  double t_s = 0.0;
  Vec2 position_m = Vec2::Zero();
  double heading_rad = 0.0;
};

struct WindEstimate {
  double t_s = 0.0;        ///< when the last circle closed
  Vec2 wind_mps = Vec2::Zero();
  int circles = 0;         ///< circles averaged (at most params.circles)
  Vec2 last_circle_mps = Vec2::Zero();  ///< the last circle's drift alone
};

class WindEstimator {
 public:
  /// @throws std::invalid_argument unless airspeed > 0 and circles >= 1.
  WindEstimator(const WindEstimatorParams& params, double airspeed_mps);

  /// One sample, in time order; circling: the UAV is orbiting (climbing or holding).
  /// A circle is a run of circling samples whose heading has turned a full turn, a
  /// straight window a run of other samples `straight_window_s` long; leaving either
  /// early drops it. @return the new estimate when a circle closed.
  std::optional<WindEstimate> add(const OwnSample& sample, bool circling);

  /// The latest estimate (none before the first whole circle).
  const std::optional<WindEstimate>& estimate() const { return estimate_; }

 private:
  WindEstimatorParams params_;
  double airspeed_mps_;
  bool in_segment_ = false;
  bool segment_circling_ = false;
  OwnSample start_, last_;
  double turned_rad_ = 0.0;
  Vec2 air_path_m_ = Vec2::Zero();
  std::deque<Vec2> drifts_;
  std::optional<WindEstimate> estimate_;
};

}  // namespace soarsim::thermals
