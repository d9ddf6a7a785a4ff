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

#include <cstddef>
#include <deque>
#include <optional>
#include <tuple>

#include "soarsim/common/geometry.hpp"
#include "soarsim/common/param.hpp"

namespace soarsim::thermals {

struct WindEstimatorParams {
  int circles = 3;  ///< the estimate is the mean over this many last circles

  static constexpr auto params() {
    return std::tuple{param("circles", &WindEstimatorParams::circles, "", ParamRange::closed(1, 100),
                            "the wind estimate is the mean drift of this many last circles")};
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
  /// A circle is a run of circling samples whose heading has turned a full turn;
  /// leaving the circle early drops it. @return the new estimate when a circle closed.
  std::optional<WindEstimate> add(const OwnSample& sample, bool circling);

  /// The latest estimate (none before the first whole circle).
  const std::optional<WindEstimate>& estimate() const { return estimate_; }

 private:
  WindEstimatorParams params_;
  double airspeed_mps_;
  bool in_circle_ = false;
  OwnSample start_, last_;
  double turned_rad_ = 0.0;
  Vec2 air_path_m_ = Vec2::Zero();
  std::deque<Vec2> drifts_;
  std::optional<WindEstimate> estimate_;
};

}  // namespace soarsim::thermals
