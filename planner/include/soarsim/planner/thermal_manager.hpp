#pragma once
/// @file
/// The Thermal Manager block (paper §III, Fig. 2): it stores what the team
/// believes about thermals, from the UAVs' detections only. A pass that does not
/// fall near a believed thermal starts a new one (a first detection); a pass near
/// one is a pass through it again: a second pass identifies it (refined centre,
/// strength, radius, and the drift from the passes' centres and times), later
/// passes keep refining. Two beliefs whose centres a pass or a centring brings
/// within the association distance of each other (a wide thermal's first passes,
/// too far apart to associate, then refined toward its core) are one thermal and
/// become one.
/// Believed thermals move with their estimated drift and
/// are forgotten belief_lifetime_s after their first detection. Every UAV reads
/// the same store: what one detects, all know at once.

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "soarsim/common/geometry.hpp"
#include "soarsim/common/enum_names.hpp"
#include "soarsim/common/ids.hpp"
#include "soarsim/common/paper.hpp"
#include "soarsim/common/param.hpp"
#include "soarsim/planner/thermal_access.hpp"
#include "soarsim/thermals/centre_track.hpp"
#include "soarsim/thermals/detector.hpp"
#include "soarsim/thermals/ekf.hpp"
#include "soarsim/thermals/pass_estimate.hpp"

namespace soarsim::planner {

/// A thermal as the team believes it to be.
struct BelievedThermal {
  ThermalId id;  ///< the team's own numbering (not the truth's), never reused
  bool identified = false;
  int passes = 0;
  UavId detected_by;
  double first_detected_s = 0.0;
  double last_pass_s = 0.0;
  double last_observed_s = 0.0;  ///< its last pass or centring
  double expires_s = 0.0;
  double strength_mps = 0.0;
  double radius_m = 0.0;
  Vec2 reference_centre_m = Vec2::Zero();  ///< at reference_time_s
  double reference_time_s = 0.0;
  Vec2 drift_mps = Vec2::Zero();
  /// Where climbs in it ended without reaching their exit (the top it showed), or
  /// +infinity while no climb has stalled in it.
  double believed_top_m = std::numeric_limits<double>::infinity();
  bool lost = false;  ///< a climb could not find it since it was last seen
  Vec2 centre_at(double t_s) const { return reference_centre_m + drift_mps * (t_s - reference_time_s); }
  bool alive_at(double t_s) const { return t_s < expires_s; }
  bool usable_at(double t_s) const { return alive_at(t_s) && !lost; }
};

struct ThermalManagerParams {
  thermals::EstimatorKind estimator = thermals::EstimatorKind::centroid;
  thermals::CentroidParams centroid;
  thermals::EkfParams ekf;
  double association_distance_m = 150.0;  ///< a pass this near a believed centre is a re-pass; beliefs this near merge
  double belief_lifetime_s = paper::kThermalLifetime_s;  ///< belief ages like the thermals
  double drift_sigma_mps = paper::kDriftSpeed_mps;  ///< prior on the drift (Table I drift as its scale)

  static constexpr auto params() {
    using P = ThermalManagerParams;
    using R = ParamRange;
    return std::tuple{
        param("estimator", &P::estimator, "", R::any(),
              "`centroid` (the paper's, after Allen) or `ekf` (ArduPilot's 4-state EKF)"),
        param("association_distance_m", &P::association_distance_m, "m", R::open_closed(0.0, 1e5),
              "a pass this near a believed centre is a pass through it again; two beliefs this near are one"),
        param("belief_lifetime_s", &P::belief_lifetime_s, "s", R::open_closed(0.0, 1e7),
              "believed thermals are forgotten this long after their first detection (default: "
              "`thermals.lifetime_s`)"),
        param("drift_sigma_mps", &P::drift_sigma_mps, "m/s", R::open_closed(0.0, 100.0),
              "prior scale of the drift before passes show it (Table I drift)"),
        flatten(&P::centroid),
        group("ekf", &P::ekf,
              "ArduPilot's soaring EKF: its defaults (SOAR_Q1, SOAR_Q2, SOAR_R), each a standard "
              "deviation per update (the covariances are their squares, as in ArduPilot)"),
    };
  }
};

/// A detection handed to the Thermal Manager.
struct DetectionReport {
  UavId uav;
  thermals::Pass pass;
  double sink_rate_mps = 0.0;  ///< the detecting UAV's own sink
  /// The wind it believes: its pass is estimated in the air mass, which the
  /// thermal drifts with (zero: over the ground, as in still air).
  Vec2 wind_mps = Vec2::Zero();
};

/// What one detection did to the belief.
struct ThermalUpdate {
  enum class Kind : std::uint8_t { first_detection, identification, refinement };
  Kind kind = Kind::first_detection;
  UavId uav;
  double t_s = 0.0;
  thermals::PassEstimate pass;  ///< the pass's own estimate
  BelievedThermal thermal;      ///< the believed thermal after the update
};

inline constexpr std::array<std::string_view, 3> kThermalUpdateKindNames = {
    "first_detection", "identification", "refinement"};
constexpr std::span<const std::string_view> enum_names(ThermalUpdate::Kind) {
  return kThermalUpdateKindNames;
}

/// Two beliefs found to be one thermal (ThermalManager::merge_coincident).
struct ThermalMerge {
  ThermalId absorbed;      ///< the newer belief, gone
  BelievedThermal thermal;  ///< the older one after the merge: its id is kept
};

class ThermalManager {
 public:
  explicit ThermalManager(const ThermalManagerParams& params) : params_(params) {}

  /// Applies the detections of one tick, in the order given (ascending UAV id).
  std::vector<ThermalUpdate> learn(std::span<const DetectionReport> reports);

  /// A climb in a thermal stalled at z_m: at its top, or (lost) because the UAV
  /// could not find its lift, which makes it unusable until a pass sees it again.
  void climb_stalled(ThermalId id, double z_m, bool lost);

  /// A UAV circling in the thermal centred on its lift at centre_m at t_s: one
  /// more measurement of its centre track (sigma_m each way).
  void centred(ThermalId id, double t_s, const Vec2& centre_m, double sigma_m);

  /// Two beliefs whose centres are within association_distance_m of each other
  /// at t_s, one of them observed (a pass or a centring) since the last call, are
  /// one thermal: no pass could tell them apart, as a pass there would be
  /// associated with either. Each such pair becomes the older belief (the lower
  /// id), with both beliefs' passes and centrings, and the newer one's climb
  /// slots. Returns the merges in order (several chain into one). Two beliefs
  /// that only drift together, neither seen there, stay apart: their centres
  /// are then extrapolations, and two thermals' drifts can be believed wrong.
  std::vector<ThermalMerge> merge_coincident(double t_s);

  /// Believed thermals created so far (ids issued).
  std::int64_t created() const { return ids_.issued(); }

  /// The team's wind: the prior drift of every centre track from now on, the
  /// tracks refitted (a thermal seen once drifts with the wind).
  void set_drift_prior(const Vec2& wind_mps);

  /// Forgets the thermals whose belief has expired at t_s; returns their ids.
  std::vector<ThermalId> expire(double t_s);

  /// Every believed thermal, identified or not, in ascending id.
  const std::vector<BelievedThermal>& thermals() const { return thermals_; }
  const BelievedThermal* find(ThermalId id) const;
  const ThermalManagerParams& params() const { return params_; }

  /// Access control: the climb slots of the UAVs' plans.
  ThermalAccess& access() { return access_; }
  const ThermalAccess& access() const { return access_; }

 private:
  struct Track {
    thermals::CentreTrack centre;
    thermals::EkfState ekf;
  };
  thermals::PassEstimate estimate(const DetectionReport& report, const Track* track,
                                  const thermals::PassEstimate& centroid) const;
  /// The believed thermal nearest a pass's centroid within association_distance_m
  /// (its index), or thermals_.size().
  std::size_t associate(const thermals::PassEstimate& centroid) const;
  /// A pass through no believed thermal: a new belief.
  BelievedThermal& believe_new(const DetectionReport& report, const thermals::PassEstimate& pass,
                               double t_s);
  /// Another pass through thermals_[index]: it is identified, and its estimate and
  /// drift refined. Returns what update.kind says of it.
  ThermalUpdate::Kind pass_again(std::size_t index, const thermals::PassEstimate& pass, double t_s);
  /// thermals_[absorbed] is thermals_[kept] (kept < absorbed): merged into kept, and erased.
  void merge(std::size_t kept, std::size_t absorbed);
  /// The first pair of beliefs (i < j) within association_distance_m of each other at t_s.
  std::optional<std::pair<std::size_t, std::size_t>> coincident_pair(double t_s) const;

  ThermalManagerParams params_;
  IdSource<ThermalId> ids_;
  std::vector<BelievedThermal> thermals_;
  std::vector<Track> tracks_;  ///< parallel to thermals_
  ThermalAccess access_;
  Vec2 drift_prior_mps_ = Vec2::Zero();
  std::vector<ThermalId> observed_;  ///< beliefs passed through or centred on since the last merge check
};

}  // namespace soarsim::planner
