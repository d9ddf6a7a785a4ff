#include "soarsim/thermals/centre_track.hpp"

#include <Eigen/Dense>
#include <algorithm>

namespace soarsim::thermals {

void CentreTrack::add(const PassEstimate& pass) {
  Eigen::Matrix2d cov = pass.centre_covariance;
  cov += 1e-6 * Eigen::Matrix2d::Identity();  // keep it invertible
  passes_.push_back({pass.t_s, pass.centre_m, cov.inverse()});
  refit();
}

void CentreTrack::absorb(const CentreTrack& other) {
  if (other.passes_.empty()) return;
  passes_.insert(passes_.end(), other.passes_.begin(), other.passes_.end());
  std::stable_sort(passes_.begin(), passes_.end(),
                   [](const Measurement& a, const Measurement& b) { return a.t_s < b.t_s; });
  refit();
}

void CentreTrack::set_drift_prior(const Vec2& mean_mps) {
  drift_prior_mps_ = mean_mps;
  if (!passes_.empty()) refit();
}

void CentreTrack::refit() {
  // Unknowns z = (c0x, c0y, vx, vy) at t0 = the first pass's time: each pass k
  // says c0 + v (t_k - t0) = centre_k with information I_k; the prior says v = 0
  // v = drift_prior with information 1 / drift_sigma^2. Normal equations A z = b.
  t0_s_ = passes_.front().t_s;
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  Eigen::Vector4d b = Eigen::Vector4d::Zero();
  const double prior = 1.0 / (drift_sigma_mps_ * drift_sigma_mps_);
  a(2, 2) += prior;
  a(3, 3) += prior;
  b.tail<2>() += prior * drift_prior_mps_;
  for (const Measurement& m : passes_) {
    Eigen::Matrix<double, 2, 4> h;
    const double dt = m.t_s - t0_s_;
    h << 1.0, 0.0, dt, 0.0, 0.0, 1.0, 0.0, dt;
    a += h.transpose() * m.information * h;
    b += h.transpose() * m.information * m.centre;
  }
  const Eigen::Vector4d z = a.ldlt().solve(b);
  centre0_ = z.head<2>();
  drift_ = z.tail<2>();
}

}  // namespace soarsim::thermals
