#pragma once
/// @file
/// The Thermal Detector block (paper §III, §IV-B): one per UAV, on its own
/// altitude samples. Algorithm 1 of the paper, as written:
///
///   for each altitude h_i: dh = h_i - h_{i-1}
///     dh > 0:  no origin yet -> save X_i, the origin of a potential thermal is h_i;
///              else          -> save X_i, h_gain (above the origin), h_final (highest)
///     dh <= 0: h_i below the origin or below h_final (a descent after a climb)
///                -> a thermal is detected when h_gain > H_threshold; reset either way
///              else -> save X_i, the origin follows h_i
///
/// An unset origin plays the pseudocode's "thermal_origin = 0"; a reset clears the
/// origin, h_gain and h_final.
///
/// Algorithm 1 detects when the climb ends, as it does for the paper's UAVs, which
/// fly straight through a thermal. A glider that circles in lift climbs until the
/// thermal weakens: with `sustained_climb_s` set, a climb that has gained more than
/// H_threshold and lasted that long is detected while it goes on (once: its end is
/// then not detected again). Absent, as in the paper.
///
/// On a detection the detector hands out the pass: the climb and the samples
/// around it, for an estimator (pass_estimate.hpp, ekf.hpp) to turn into a
/// centre, strength and radius.

#include <deque>
#include <optional>
#include <tuple>
#include <vector>

#include "soarsim/common/geometry.hpp"
#include "soarsim/common/param.hpp"

namespace soarsim::thermals {

/// What a UAV knows of itself at one instant (its autopilot's state).
struct AltitudeSample {
  double t_s = 0.0;
  Vec3 position_m = Vec3::Zero();
  double heading_rad = 0.0;
};

struct DetectorParams {
  /// Algorithm 1's H_threshold: the smallest height gained in one climb that counts
  /// as a thermal (scenarios/README.md justifies the default).
  double h_threshold_m = 2.0;
  /// Samples kept before the climb starts and after it ends, for the estimators.
  double context_s = 15.0;
  /// Detect a climb still going on once it has lasted this long (see above).
  std::optional<double> sustained_climb_s;

  static constexpr auto params() {
    using P = DetectorParams;
    return std::tuple{
        param("h_threshold_m", &P::h_threshold_m, "m", ParamRange::open_closed(0.0, 1000.0),
              "Algorithm 1's H_threshold (see below)"),
        param("context_s", &P::context_s, "s", ParamRange::closed(0.0, 600.0),
              "samples kept before a climb, for the estimators"),
        param("sustained_climb_s", &P::sustained_climb_s, "s", ParamRange::open_closed(0.0, 3600.0),
              "detect a climb still going on after this long (absent: at its end, as Algorithm 1)"),
    };
  }
};

/// One sample of a pass, with the climb rate over the step that ended at it.
struct PassSample {
  double t_s = 0.0;
  Vec3 position_m = Vec3::Zero();
  double climb_rate_mps = 0.0;
};

/// A detected climb: Algorithm 1's saved data.
struct Pass {
  double detected_s = 0.0;      ///< when the climb ended (or had lasted sustained_climb_s)
  double origin_altitude_m = 0.0;  ///< thermal_origin
  double gain_m = 0.0;          ///< h_gain
  double final_altitude_m = 0.0;   ///< h_final
  std::vector<PassSample> samples;  ///< context, climb, end: in time order
  std::size_t climb_begin = 0;  ///< first climb sample in samples
  std::size_t climb_end = 0;    ///< one past the last climb sample
};

class ThermalDetector {
 public:
  explicit ThermalDetector(const DetectorParams& params) : params_(params) {}

  /// Algorithm 1 on one more altitude sample; a Pass when it detects a thermal.
  std::optional<Pass> step(const AltitudeSample& sample);

  /// Forget the candidate (the UAV entered a thermal to climb in it, for example).
  void reset();

  bool climbing() const { return origin_.has_value() && gain_m_ > 0.0; }

 private:
  void clear_candidate();
  /// The candidate as a detected pass at t_s, its climb ending before climb_end.
  Pass pass_until(double t_s, std::size_t climb_end) const;

  DetectorParams params_;
  std::optional<AltitudeSample> previous_;
  std::optional<double> origin_;  ///< thermal_origin
  double gain_m_ = 0.0;           ///< h_gain
  double final_m_ = 0.0;          ///< h_final
  std::deque<PassSample> window_;
  std::size_t climb_begin_ = 0;   ///< index into window_ of the first climb sample
  bool climb_open_ = false;
};

}  // namespace soarsim::thermals
