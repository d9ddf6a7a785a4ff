#pragma once
/// @file
/// A thermal's centre over time, c(t) = c0 + v (t - t0), estimated from the
/// centres its passes measured (paper §IV-B: "the drift is computed ... by
/// considering the center estimated in each pass"). Each pass gives a 2-D centre
/// with a covariance; the track is their weighted least-squares fit, with a
/// prior on the drift (mean drift_prior_mps, zero until the wind is believed, and
/// scale drift_sigma_mps) so that one pass gives a centre and the prior's drift:
/// a thermal drifts with the wind.
///
/// Observability: a straight pass fixes the centre along its track only (the
/// centroid lies on the pass line). Two perpendicular passes, as the paper flies
/// them, fix the drift along the second pass's direction when the first pass was
/// close to the centre; the drift along the first pass's direction needs a later
/// pass. With the pass line weighted as the cross-track centre
/// (CentroidParams::cross_track_sigma_m) the two-pass drift is the paper's
/// (C2 - C1) / (t2 - t1) in the limit of a small sigma.

#include <Eigen/Core>
#include <vector>

#include "soarsim/common/geometry.hpp"
#include "soarsim/thermals/pass_estimate.hpp"

namespace soarsim::thermals {

class CentreTrack {
 public:
  explicit CentreTrack(double drift_sigma_mps = 1.0) : drift_sigma_mps_(drift_sigma_mps) {}

  /// Adds one pass's centre and refits.
  void add(const PassEstimate& pass);
  /// Adds every centre other measured (two tracks of one thermal become one) and
  /// refits; the measurements stay in time order.
  void absorb(const CentreTrack& other);
  /// The drift believed before passes show it (the believed wind); refits.
  void set_drift_prior(const Vec2& mean_mps);

  std::size_t passes() const { return passes_.size(); }
  /// @pre passes() > 0
  Vec2 centre_at(double t_s) const { return centre0_ + drift_ * (t_s - t0_s_); }
  Vec2 drift_mps() const { return drift_; }
  double reference_time_s() const { return t0_s_; }

 private:
  struct Measurement {
    double t_s;
    Vec2 centre;
    Eigen::Matrix2d information;
  };
  void refit();

  double drift_sigma_mps_;
  Vec2 drift_prior_mps_ = Vec2::Zero();
  std::vector<Measurement> passes_;
  double t0_s_ = 0.0;
  Vec2 centre0_ = Vec2::Zero();
  Vec2 drift_ = Vec2::Zero();
};

}  // namespace soarsim::thermals
