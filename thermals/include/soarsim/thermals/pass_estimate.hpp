#pragma once
/// @file
/// What one pass through a thermal says about it (paper §IV-B, models.md §3),
/// from either estimator:
///  - centroid (the paper's, after Allen and Lin): the lift-weighted centroid of
///    the climb, sum(dz_i p_i) / sum(dz_i); strength = the highest 1-s climb rate
///    plus the UAV's own sink; radius from the chord flown in lift and Allen's
///    profile (lift exceeds the sink out to rho_s R, where ws(rho_s) = sink / w).
///    The centroid lies on the pass line: the cross-track position is not seen.
///  - ekf: ArduPilot's 4-state EKF (ekf.hpp) run over the pass.
/// Each gives a 2-D centre with a covariance, for the centre track (centre_track.hpp).

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <array>
#include <span>
#include <string_view>
#include <tuple>

#include "soarsim/common/enum_names.hpp"
#include "soarsim/common/geometry.hpp"
#include "soarsim/common/param.hpp"
#include "soarsim/thermals/detector.hpp"

namespace soarsim::thermals {

enum class EstimatorKind : std::uint8_t {
  centroid,  ///< the paper's (Allen's) estimates from the climb
  ekf,       ///< ArduPilot's soaring EKF over the pass
};
inline constexpr std::array<std::string_view, 2> kEstimatorKindNames = {"centroid", "ekf"};
constexpr std::span<const std::string_view> enum_names(EstimatorKind) { return kEstimatorKindNames; }

std::string_view to_string(EstimatorKind kind);

/// One pass's estimate of the thermal it crossed.
struct PassEstimate {
  double t_s = 0.0;                 ///< the time the centre estimate refers to
  Vec2 centre_m = Vec2::Zero();
  Eigen::Matrix2d centre_covariance = Eigen::Matrix2d::Identity();  ///< m^2
  double strength_mps = 0.0;        ///< peak vertical velocity of the air
  double radius_m = 0.0;            ///< Allen's r2 (outer radius)
  double heading_rad = 0.0;         ///< direction of the pass
  double chord_m = 0.0;             ///< distance flown in lift
};

struct CentroidParams {
  double along_track_sigma_m = 5.0;   ///< error of the centroid along the pass
  /// What the pass line says of the cross-track centre: about the half-width of the
  /// band a pass detects in, over sqrt(3) (detections reach about 40 m off an 80 m
  /// thermal's centre; results/detection_quality.md). A small value (1 m) makes
  /// each centroid the centre, the paper's (C2 - C1) / (t2 - t1) drift.
  double cross_track_sigma_m = 25.0;
  double min_radius_m = 20.0;
  double max_radius_m = 500.0;

  static constexpr auto params() {
    using P = CentroidParams;
    return std::tuple{
        param("along_track_sigma_m", &P::along_track_sigma_m, "m", ParamRange::open_closed(0.0, 1e4),
              "error of a pass's centroid along the pass"),
        param("cross_track_sigma_m", &P::cross_track_sigma_m, "m", ParamRange::open_closed(0.0, 1e4),
              "what a pass line says of the cross-track centre; 1 gives the paper's (C2 - C1) / dt "
              "drift. 25 m and 0.5 m/s are the best of a 3 x 3 grid in `soarsim bench-detect` "
              "(two-pass drift error median 0.50, p90 0.69 m/s, against 0.73 / 1.30 for the "
              "paper's)"),
    };
  }
};

/// The first sample of a pass's climb as the estimators take it: climb_begin, or,
/// for a climb of one sample, the origin sample before it, so that the climb spans
/// the step that made it. An altimeter sampled every few seconds (sim/altimeter.hpp)
/// or a flight log in whole metres can gain H_threshold in one step; the true
/// altitude at the engine's step never does.
std::size_t climb_start(const Pass& pass);

/// The paper's estimates from a detected pass.
/// @throws std::invalid_argument if the pass has no climbing sample.
PassEstimate estimate_by_centroid(const Pass& pass, double sink_rate_mps,
                                  const CentroidParams& params = {});

/// Allen's r2 for a thermal whose lift exceeds sink_mps out to half_chord_m from
/// its centre, with peak strength_mps (the inverse of the paper-mode profile).
double radius_from_chord(double half_chord_m, double strength_mps, double sink_mps);

}  // namespace soarsim::thermals
