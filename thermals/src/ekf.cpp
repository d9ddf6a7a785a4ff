#include "soarsim/thermals/ekf.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "soarsim/thermals/updraft.hpp"

namespace soarsim::thermals {

ThermalEkf::ThermalEkf(const EkfParams& params, const EkfState& initial)
    : params_(params), state_(initial) {
  p_ = Eigen::Vector4d(params.initial_strength_sigma_mps * params.initial_strength_sigma_mps,
                       params.initial_radius_sigma_m * params.initial_radius_sigma_m,
                       params.initial_position_sigma_m * params.initial_position_sigma_m,
                       params.initial_position_sigma_m * params.initial_position_sigma_m)
           .asDiagonal();
  state_.gaussian_radius_m = std::max(state_.gaussian_radius_m, params.min_radius_m);
}

double ThermalEkf::predicted(const Vec2& position_m) const {
  const double r = state_.gaussian_radius_m;
  return state_.strength_mps * std::exp(-(position_m - state_.centre_m).squaredNorm() / (r * r));
}

void ThermalEkf::update(const Vec2& position_m, double netto_mps) {
  // Predict: the state is constant; uncertainty grows by the process variances
  // (ArduPilot squares its sigmas the same way).
  const auto variance = [](double sigma) { return sigma * sigma; };
  p_ += Eigen::Vector4d(variance(params_.strength_process_sigma_mps),
                        variance(params_.radius_process_sigma_m),
                        variance(params_.position_process_sigma_m),
                        variance(params_.position_process_sigma_m))
            .asDiagonal();
  // Update with the measurement's Jacobian.
  const double w = state_.strength_mps;
  const double r = state_.gaussian_radius_m;
  const Vec2 d = position_m - state_.centre_m;
  const double d2 = d.squaredNorm();
  const double e = std::exp(-d2 / (r * r));
  const Eigen::RowVector4d h(e, 2.0 * w * e * d2 / (r * r * r), 2.0 * w * e * d.x() / (r * r),
                             2.0 * w * e * d.y() / (r * r));
  const double s = (h * p_ * h.transpose())(0, 0) + variance(params_.measurement_sigma_mps);
  const Eigen::Vector4d k = p_ * h.transpose() / s;
  const double innovation = netto_mps - w * e;
  state_.strength_mps += k(0) * innovation;
  state_.gaussian_radius_m = std::max(params_.min_radius_m, r + k(1) * innovation);
  state_.centre_m += Vec2(k(2), k(3)) * innovation;
  p_ = (Eigen::Matrix4d::Identity() - k * h) * p_;
}

namespace {

// Where Allen's shape (row of an 80 m thermal) falls to 1/e of its peak.
double allen_one_over_e() {
  static const double rho = [] {
    const ShapeConstants& k = shape_constants(inner_radius_ratio(80.0));
    double lo = 0.0, hi = shape_cutoff(k);
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (updraft_shape(k, mid) > std::exp(-1.0) ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }();
  return rho;
}

}  // namespace

double allen_radius_from_gaussian(double gaussian_radius_m) {
  return gaussian_radius_m / allen_one_over_e();
}

double gaussian_radius_from_allen(double allen_radius_m) {
  return allen_radius_m * allen_one_over_e();
}

PassEstimate estimate_by_ekf(const Pass& pass, double sink_rate_mps, const EkfParams& params,
                             const EkfState& initial) {
  ThermalEkf ekf(params, initial);
  for (std::size_t i = 1; i < pass.samples.size(); ++i) {
    const PassSample& s = pass.samples[i];
    ekf.update(s.position_m.head<2>(), s.climb_rate_mps + sink_rate_mps);
  }
  PassEstimate e;
  const std::size_t begin = climb_start(pass);
  const PassSample& first = pass.samples[begin];
  const PassSample& last = pass.samples[std::max(begin, pass.climb_end - 1)];
  e.t_s = 0.5 * (first.t_s + last.t_s);
  e.centre_m = ekf.state().centre_m;
  e.centre_covariance = ekf.covariance().block<2, 2>(2, 2);
  e.strength_mps = ekf.state().strength_mps;
  e.radius_m = allen_radius_from_gaussian(ekf.state().gaussian_radius_m);
  const Vec2 along = (last.position_m - first.position_m).head<2>();
  e.chord_m = along.norm();
  e.heading_rad = std::atan2(along.y(), along.x());
  return e;
}

}  // namespace soarsim::thermals
