#pragma once
/// @file
/// The thermal EKF of ArduPilot's soaring controller (models.md §3): a Gaussian
/// updraft w = W exp(-d^2 / R^2) centred at (x, y), state (W, R, x, y), one
/// update per sample of the UAV's netto climb rate (climb rate plus own sink),
/// process noise on every state, the radius floored at 40 m. The well-known
/// alternative to the paper's centroid estimates, to compare on the same flights.

#include <Eigen/Core>

#include "soarsim/common/geometry.hpp"
#include "soarsim/thermals/detector.hpp"
#include "soarsim/thermals/pass_estimate.hpp"

namespace soarsim::thermals {

struct EkfParams {
  double process_strength = 0.001;   ///< per sample, (m/s)^2
  double process_radius = 0.03;      ///< per sample, m^2
  double process_position = 0.03;    ///< per sample, m^2
  double measurement_sigma_mps = 0.45;
  double min_radius_m = 40.0;
  double initial_strength_sigma_mps = 1.0;
  double initial_radius_sigma_m = 20.0;
  double initial_position_sigma_m = 30.0;
};

/// The EKF's state: Gaussian strength and radius, centre.
struct EkfState {
  double strength_mps = 2.0;
  double gaussian_radius_m = 50.0;  ///< where w falls to W / e
  Vec2 centre_m = Vec2::Zero();
};

class ThermalEkf {
 public:
  ThermalEkf(const EkfParams& params, const EkfState& initial);

  /// One predict-and-update with the netto climb rate measured at position.
  void update(const Vec2& position_m, double netto_mps);

  const EkfState& state() const { return state_; }
  const Eigen::Matrix4d& covariance() const { return p_; }
  /// The model's prediction of the netto climb rate at position.
  double predicted(const Vec2& position_m) const;

 private:
  EkfParams params_;
  EkfState state_;
  Eigen::Matrix4d p_;
};

/// Allen's r2 with the same 1/e width as a Gaussian of radius R (R / 0.65 for r2 near 80 m).
double allen_radius_from_gaussian(double gaussian_radius_m);
/// The inverse of allen_radius_from_gaussian.
double gaussian_radius_from_allen(double allen_radius_m);

/// The EKF run over every sample of a pass, from `initial` (a believed thermal's
/// state, or the centroid estimate for a first pass).
PassEstimate estimate_by_ekf(const Pass& pass, double sink_rate_mps, const EkfParams& params,
                             const EkfState& initial);

}  // namespace soarsim::thermals
