#include "soarsim/thermals/wind_estimator.hpp"

#include <cmath>
#include <stdexcept>

#include "soarsim/common/angles.hpp"
#include "soarsim/common/arc.hpp"

namespace soarsim::thermals {
WindEstimator::WindEstimator(const WindEstimatorParams& params, double airspeed_mps)
    : params_(params), airspeed_mps_(airspeed_mps) {
  if (!(airspeed_mps_ > 0.0) || params_.circles < 1 || !(params_.straight_window_s >= 0.0)) {
    throw std::invalid_argument(
        "WindEstimator: airspeed must be > 0, circles >= 1 and the straight window >= 0");
  }
}

std::optional<WindEstimate> WindEstimator::add(const OwnSample& s, bool circling) {
  const bool straight_windows = params_.straight_window_s > 0.0;
  if (!circling && !straight_windows) {
    in_segment_ = false;
    return std::nullopt;
  }
  if (!in_segment_ || circling != segment_circling_) {
    // A new segment; one left before it is whole is dropped.
    in_segment_ = true;
    segment_circling_ = circling;
    start_ = last_ = s;
    turned_rad_ = 0.0;
    air_path_m_ = Vec2::Zero();
    return std::nullopt;
  }
  const double dt_s = s.t_s - last_.t_s;
  // The air path over the step, the heading turning at a constant rate (the
  // wind triangle's air side, as the autopilot measures the wind it flies in).
  const double dh = wrap_pi(s.heading_rad - last_.heading_rad);
  air_path_m_ += air_path_m(last_.heading_rad, s.heading_rad, airspeed_mps_, dt_s);
  turned_rad_ += dh;
  last_ = s;
  const double duration_s = s.t_s - start_.t_s;
  const bool whole = circling ? std::abs(turned_rad_) >= kTwoPi
                              : duration_s >= params_.straight_window_s;
  if (!whole) return std::nullopt;

  const Vec2 drift = (s.position_m - start_.position_m - air_path_m_) / duration_s;
  drifts_.push_back(drift);
  while (drifts_.size() > static_cast<std::size_t>(params_.circles)) drifts_.pop_front();
  Vec2 mean = Vec2::Zero();
  for (const Vec2& d : drifts_) mean += d;
  mean /= static_cast<double>(drifts_.size());
  estimate_ = WindEstimate{s.t_s, mean, static_cast<int>(drifts_.size()), drift};
  // The next segment starts here.
  start_ = s;
  turned_rad_ = 0.0;
  air_path_m_ = Vec2::Zero();
  return estimate_;
}

}  // namespace soarsim::thermals
