#include "soarsim/sim/thermal_centring.hpp"

#include <algorithm>
#include <limits>

#include "soarsim/common/angles.hpp"

namespace soarsim::sim {

namespace {

// Around an orbit, climb rates within this of each other are even lift.
constexpr double kEvenLiftMps = 0.2;

}  // namespace

ThermalCentring::ThermalCentring(const planner::GuidanceParams& params, double airspeed_mps)
    : params_(params), orbit_s_(kTwoPi * params.orbit_radius_m / airspeed_mps) {}

void ThermalCentring::rebase(const Vec2& shift_m, const Vec2& drift_shift_mps) {
  offset_m_ -= shift_m;
  drift_mps_ -= drift_shift_mps;
}

void ThermalCentring::start(double t_s) {
  offset_m_ = Vec2::Zero();
  drift_mps_ = Vec2::Zero();
  centred_ = false;
  last_lift_offset_ = 1.0;  // nothing felt yet: as good as lost
  searching_ = false;  // the first orbit is flown where the thermal is believed
  lift_since_s_ = -1.0;
  orbit_start_s_ = t_s;
  orbit_samples_.clear();
}

double ThermalCentring::radius_m(double t_s) const {
  if (!searching_) return params_.orbit_radius_m;
  return std::min(params_.search_radius_m,
                  params_.orbit_radius_m + params_.search_growth_mps * (t_s - search_start_s_));
}

std::optional<Vec2> ThermalCentring::centred_at(const Vec2& believed_centre_m) const {
  if (!centred_) return std::nullopt;
  return Vec2(believed_centre_m + offset_m_);
}

void ThermalCentring::hold(double step_s) {
  if (searching_) {
    search_start_s_ += step_s;  // the search's clock stops while held
    lift_since_s_ = -1.0;
  } else {
    offset_m_ += step_s * drift_mps_;
  }
}

SearchStep ThermalCentring::search(double t_s, const Vec2& here, const Vec2& believed_centre_m,
                                   double climb_rate_mps) {
  lift_since_s_ = climb_rate_mps > 0.0 ? (lift_since_s_ < 0.0 ? t_s : lift_since_s_) : -1.0;
  if (lift_since_s_ >= 0.0 && t_s - lift_since_s_ >= params_.search_lift_s) {
    searching_ = false;
    offset_m_ = here - believed_centre_m;  // circle where the lift is
    orbit_start_s_ = t_s;
    orbit_samples_.clear();
    return SearchStep::found;
  }
  if (t_s - search_start_s_ >= params_.search_timeout_s) return SearchStep::timed_out;
  return SearchStep::searching;
}

bool ThermalCentring::circle(double t_s, double step_s, const Vec2& here, double climb_rate_mps) {
  offset_m_ += step_s * drift_mps_;
  orbit_samples_.emplace_back(here, climb_rate_mps);
  if (params_.centring_gain <= 0.0 || t_s - orbit_start_s_ < orbit_s_) return false;
  return end_orbit(t_s);
}

bool ThermalCentring::end_orbit(double t_s) {
  // The orbit's mean position, and its lift-weighted centroid.
  double lowest = std::numeric_limits<double>::infinity();
  double highest = -lowest;
  Vec2 centre = Vec2::Zero();
  for (const auto& [p, rate] : orbit_samples_) {
    lowest = std::min(lowest, rate);
    highest = std::max(highest, rate);
    centre += p;
  }
  centre /= static_cast<double>(orbit_samples_.size());
  double weight = 0.0;
  Vec2 weighted = Vec2::Zero();
  for (const auto& [p, rate] : orbit_samples_) {
    weight += rate - lowest;
    weighted += (rate - lowest) * p;
  }
  // The lift-weighted centroid lies toward the thermal's core; even lift all
  // round puts it on the circle's centre.
  const bool felt_lift =
      std::any_of(orbit_samples_.begin(), orbit_samples_.end(),
                  [](const auto& sample) { return sample.second > 0.0; });
  bool moving_to_core = false;
  if (!felt_lift && !centred_) {
    // Nothing all round where it was believed: search outward.
    searching_ = true;
    search_start_s_ = t_s;
  } else if (highest - lowest > kEvenLiftMps) {  // lift even all round: centred already
    const Vec2 shift = weighted / weight - centre;
    last_lift_offset_ = shift.norm() / params_.orbit_radius_m;
    offset_m_ += params_.centring_gain * shift;
    drift_mps_ += params_.centring_drift_gain * shift / (t_s - orbit_start_s_);
    centred_ = true;
    moving_to_core = params_.centring_gain * shift.norm() > 10.0;
  }
  orbit_start_s_ = t_s;
  orbit_samples_.clear();
  return moving_to_core;
}

}  // namespace soarsim::sim
