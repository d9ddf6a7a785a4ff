#pragma once
/// @file
/// The thermal EKF of ArduPilot's soaring controller (models.md §3): a Gaussian
/// updraft w = W exp(-d^2 / R^2) centred at (x, y), state (W, R, x, y), one
/// update per sample of the UAV's netto climb rate (climb rate plus own sink),
/// process noise on every state, the radius floored at 40 m. The well-known
/// alternative to the paper's centroid estimates, to compare on the same flights.
///
/// Noise parameters are standard deviations, as ArduPilot's SOAR_Q1, SOAR_Q2 and
/// SOAR_R are (its SoaringController squares them into the covariances Q and R;
/// models.md §7), with ArduPilot's defaults.

#include <Eigen/Core>

#include <tuple>

#include "soarsim/common/geometry.hpp"
#include "soarsim/common/param.hpp"
#include "soarsim/thermals/detector.hpp"
#include "soarsim/thermals/pass_estimate.hpp"

namespace soarsim::thermals {

/// The EKF's parameters: every noise a standard deviation (1 sigma).
struct EkfParams {
  double strength_process_sigma_mps = 0.001;  ///< strength's random walk per update (SOAR_Q1)
  double radius_process_sigma_m = 0.03;       ///< radius's random walk per update (SOAR_Q2)
  double position_process_sigma_m = 0.03;     ///< the centre's, per axis, per update (SOAR_Q2)
  double measurement_sigma_mps = 0.45;        ///< of a netto climb-rate sample (SOAR_R)
  double min_radius_m = 40.0;
  double initial_strength_sigma_mps = 1.0;
  double initial_radius_sigma_m = 20.0;
  double initial_position_sigma_m = 30.0;

  static constexpr auto params() {
    using P = EkfParams;
    using R = ParamRange;
    return std::tuple{
        param("strength_process_sigma_mps", &P::strength_process_sigma_mps, "m/s", R::non_negative(),
              "strength's random walk per update (SOAR_Q1)"),
        param("radius_process_sigma_m", &P::radius_process_sigma_m, "m", R::non_negative(),
              "radius's random walk per update (SOAR_Q2)"),
        param("position_process_sigma_m", &P::position_process_sigma_m, "m", R::non_negative(),
              "the centre's, per axis, per update (SOAR_Q2)"),
        param("measurement_sigma_mps", &P::measurement_sigma_mps, "m/s", R::positive(),
              "of a netto climb-rate sample (SOAR_R)"),
        param("min_radius_m", &P::min_radius_m, "m", R::positive(),
              "ArduPilot's floor on the Gaussian radius"),
    };
  }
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

  /// One predict-and-update with the netto climb rate measured at position:
  /// predict P += Q (the state is constant; Q the process sigmas squared), then
  /// the EKF update with the Jacobian of w = W exp(-d^2 / R^2) and the
  /// measurement sigma squared; the radius floored at min_radius_m.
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
