#include "soarsim/planner/thermal_manager.hpp"

#include <algorithm>
#include <limits>

namespace soarsim::planner {

using thermals::PassEstimate;

namespace {

/// The belief's centre and drift are its centre track's.
void fit_to_track(BelievedThermal& t, const thermals::CentreTrack& track) {
  t.reference_time_s = track.reference_time_s();
  t.reference_centre_m = track.centre_at(t.reference_time_s);
  t.drift_mps = track.drift_mps();
}

}  // namespace

const BelievedThermal* ThermalManager::find(ThermalId id) const {
  for (const BelievedThermal& t : thermals_) {
    if (t.id == id) return &t;
  }
  return nullptr;
}

PassEstimate ThermalManager::estimate(const DetectionReport& report, const Track* track,
                                      const PassEstimate& centroid) const {
  if (params_.estimator == thermals::EstimatorKind::centroid) return centroid;
  // The EKF starts from what is believed, or from the centroid on a first pass.
  thermals::EkfState initial;
  if (track != nullptr) {
    initial = track->ekf;
  } else {
    initial.strength_mps = centroid.strength_mps;
    initial.gaussian_radius_m = thermals::gaussian_radius_from_allen(centroid.radius_m);
    initial.centre_m = centroid.centre_m;
  }
  return thermals::estimate_by_ekf(report.pass, report.sink_rate_mps, params_.ekf, initial);
}

std::size_t ThermalManager::associate(const PassEstimate& centroid) const {
  std::size_t nearest = thermals_.size();
  double nearest_d = params_.association_distance_m;
  for (std::size_t i = 0; i < thermals_.size(); ++i) {
    const double d = (thermals_[i].centre_at(centroid.t_s) - centroid.centre_m).norm();
    if (d < nearest_d) {
      nearest_d = d;
      nearest = i;
    }
  }
  return nearest;
}

BelievedThermal& ThermalManager::believe_new(const DetectionReport& report, const PassEstimate& pass,
                                             double t_s) {
  BelievedThermal t;
  t.id = ids_.next();
  t.passes = 1;
  t.detected_by = report.uav;
  t.first_detected_s = t.last_pass_s = t.last_observed_s = t_s;
  t.expires_s = t_s + params_.belief_lifetime_s;
  t.strength_mps = pass.strength_mps;
  t.radius_m = pass.radius_m;
  Track track{thermals::CentreTrack(params_.drift_sigma_mps), {}};
  track.centre.set_drift_prior(drift_prior_mps_);
  track.centre.add(pass);
  track.ekf = {pass.strength_mps, thermals::gaussian_radius_from_allen(pass.radius_m), pass.centre_m};
  fit_to_track(t, track.centre);  // its drift: the prior (the wind) until a second pass
  thermals_.push_back(t);
  tracks_.push_back(track);
  observed_.push_back(t.id);
  return thermals_.back();
}

ThermalUpdate::Kind ThermalManager::pass_again(std::size_t index, const PassEstimate& pass, double t_s) {
  BelievedThermal& t = thermals_[index];
  Track& track = tracks_[index];
  track.centre.add(pass);
  track.ekf = {pass.strength_mps, thermals::gaussian_radius_from_allen(pass.radius_m), pass.centre_m};
  ++t.passes;
  t.last_pass_s = t.last_observed_s = t_s;
  observed_.push_back(t.id);
  t.lost = false;  // seen again
  // Passes off the centre see less than the peak and a shorter chord: keep the most.
  const bool ekf = params_.estimator == thermals::EstimatorKind::ekf;
  t.strength_mps = ekf ? pass.strength_mps : std::max(t.strength_mps, pass.strength_mps);
  t.radius_m = ekf ? pass.radius_m : std::max(t.radius_m, pass.radius_m);
  fit_to_track(t, track.centre);
  const ThermalUpdate::Kind kind =
      t.identified ? ThermalUpdate::Kind::refinement : ThermalUpdate::Kind::identification;
  t.identified = true;
  return kind;
}

void ThermalManager::set_drift_prior(const Vec2& wind_mps) {
  if (wind_mps == drift_prior_mps_) return;  // the tracks stand as they are
  drift_prior_mps_ = wind_mps;
  for (std::size_t i = 0; i < thermals_.size(); ++i) {
    Track& track = tracks_[i];
    track.centre.set_drift_prior(wind_mps);
    BelievedThermal& t = thermals_[i];
    t.reference_centre_m = track.centre.centre_at(t.reference_time_s);
    t.drift_mps = track.centre.drift_mps();
  }
}

std::vector<ThermalUpdate> ThermalManager::learn(std::span<const DetectionReport> in) {
  std::vector<ThermalUpdate> updates;
  for (const DetectionReport& given : in) {
    PassEstimate centroid =
        thermals::estimate_by_centroid(given.pass, given.sink_rate_mps, params_.centroid);
    // In a believed wind, the pass in the air mass: each sample moved back by the
    // wind's drift since the centroid's time, so the centroid is the centre then.
    DetectionReport air_mass;
    const bool windy = given.wind_mps.x() != 0.0 || given.wind_mps.y() != 0.0;
    if (windy) {
      air_mass = given;
      for (thermals::PassSample& s : air_mass.pass.samples) {
        s.position_m.head<2>() -= given.wind_mps * (s.t_s - centroid.t_s);
      }
      centroid = thermals::estimate_by_centroid(air_mass.pass, given.sink_rate_mps, params_.centroid);
    }
    const DetectionReport& report = windy ? air_mass : given;
    // The believed thermal nearest the pass, if near enough: a pass through it again.
    const std::size_t nearest = associate(centroid);
    const bool known = nearest < thermals_.size();
    const PassEstimate pass = estimate(report, known ? &tracks_[nearest] : nullptr, centroid);

    ThermalUpdate update;
    update.uav = report.uav;
    update.t_s = report.pass.detected_s;
    update.pass = pass;
    if (!known) {
      update.kind = ThermalUpdate::Kind::first_detection;
      update.thermal = believe_new(report, pass, update.t_s);
    } else {
      update.kind = pass_again(nearest, pass, update.t_s);
      update.thermal = thermals_[nearest];
    }
    updates.push_back(update);
  }
  return updates;
}

std::optional<std::pair<std::size_t, std::size_t>> ThermalManager::coincident_pair(double t_s) const {
  const double reach_sq = params_.association_distance_m * params_.association_distance_m;
  const auto observed = [&](ThermalId id) { return std::find(observed_.begin(), observed_.end(), id) != observed_.end(); };
  for (std::size_t i = 0; i < thermals_.size(); ++i) {
    const Vec2 a = thermals_[i].centre_at(t_s);
    const bool seen = observed(thermals_[i].id);
    for (std::size_t j = i + 1; j < thermals_.size(); ++j) {
      if (!seen && !observed(thermals_[j].id)) continue;
      if ((thermals_[j].centre_at(t_s) - a).squaredNorm() < reach_sq) return std::pair{i, j};
    }
  }
  return std::nullopt;
}

void ThermalManager::merge(std::size_t kept, std::size_t absorbed) {
  BelievedThermal& k = thermals_[kept];
  const BelievedThermal& a = thermals_[absorbed];
  Track& track = tracks_[kept];
  track.centre.absorb(tracks_[absorbed].centre);
  // As over passes: the centroid keeps the most it saw, the EKF its latest estimate.
  if (params_.estimator == thermals::EstimatorKind::ekf) {
    if (a.last_pass_s > k.last_pass_s) {
      track.ekf = tracks_[absorbed].ekf;
      k.strength_mps = a.strength_mps;
      k.radius_m = a.radius_m;
    }
  } else {
    k.strength_mps = std::max(k.strength_mps, a.strength_mps);
    k.radius_m = std::max(k.radius_m, a.radius_m);
  }
  k.passes += a.passes;
  k.identified = k.identified || a.identified;
  k.first_detected_s = std::min(k.first_detected_s, a.first_detected_s);
  k.last_pass_s = std::max(k.last_pass_s, a.last_pass_s);
  k.last_observed_s = std::max(k.last_observed_s, a.last_observed_s);
  k.believed_top_m = std::min(k.believed_top_m, a.believed_top_m);
  k.lost = k.lost && a.lost;  // lift seen in either is lift there
  fit_to_track(k, track.centre);
  access_.rename(a.id, k.id);
  observed_.push_back(k.id);  // its centre moved: it may meet another
  thermals_.erase(thermals_.begin() + static_cast<std::ptrdiff_t>(absorbed));
  tracks_.erase(tracks_.begin() + static_cast<std::ptrdiff_t>(absorbed));
}

std::vector<ThermalMerge> ThermalManager::merge_coincident(double t_s) {
  std::vector<ThermalMerge> merges;
  if (observed_.empty()) return merges;  // most ticks: nothing seen, nothing to check
  while (const auto pair = coincident_pair(t_s)) {
    const ThermalId absorbed = thermals_[pair->second].id;
    merge(pair->first, pair->second);
    merges.push_back({absorbed, thermals_[pair->first]});
  }
  observed_.clear();
  return merges;
}

void ThermalManager::climb_stalled(ThermalId id, double z_m, bool lost) {
  for (BelievedThermal& t : thermals_) {
    if (t.id != id) continue;
    if (lost) {
      t.lost = true;
    } else {
      t.believed_top_m = std::min(t.believed_top_m, z_m);
    }
  }
}

void ThermalManager::centred(ThermalId id, double t_s, const Vec2& centre_m, double sigma_m) {
  for (std::size_t i = 0; i < thermals_.size(); ++i) {
    if (thermals_[i].id != id) continue;
    PassEstimate m;
    m.t_s = t_s;
    m.centre_m = centre_m;
    m.centre_covariance = sigma_m * sigma_m * Eigen::Matrix2d::Identity();
    Track& track = tracks_[i];
    track.centre.add(m);
    BelievedThermal& t = thermals_[i];
    fit_to_track(t, track.centre);
    track.ekf.centre_m = track.centre.centre_at(t_s);
    t.last_observed_s = std::max(t.last_observed_s, t_s);
    observed_.push_back(id);
    t.lost = false;
  }
}

std::vector<ThermalId> ThermalManager::expire(double t_s) {
  std::vector<ThermalId> gone;
  for (std::size_t i = thermals_.size(); i-- > 0;) {
    if (thermals_[i].alive_at(t_s)) continue;
    gone.push_back(thermals_[i].id);
    thermals_.erase(thermals_.begin() + static_cast<std::ptrdiff_t>(i));
    tracks_.erase(tracks_.begin() + static_cast<std::ptrdiff_t>(i));
  }
  std::reverse(gone.begin(), gone.end());
  return gone;
}

}  // namespace soarsim::planner
