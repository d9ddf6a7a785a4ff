#pragma once
/// @file
/// What the team knows and shares (paper §III, Fig. 2's shared blocks): the
/// Thermal Manager's believed thermals and climb slots, the Mission Planner's
/// points (PoIs and thermal points), the Point Assigner's holdings and the
/// team's wind (each UAV's latest estimate from its circles). The learn
/// stage feeds it the tick's detections, the account stage the visits; a UAV out
/// of the mission is released. Every UAV reads the same belief.

#include <limits>
#include <span>
#include <vector>

#include "soarsim/common/geometry.hpp"
#include "soarsim/common/ids.hpp"
#include "soarsim/planner/mission_planner.hpp"
#include "soarsim/planner/point_assigner.hpp"
#include "soarsim/planner/points.hpp"
#include "soarsim/planner/thermal_manager.hpp"
#include "soarsim/planner/wind_belief.hpp"

namespace soarsim::planner {

struct SharedBeliefParams {
  ThermalManagerParams manager;
  MissionPlannerParams mission;
  double t_visit_s = 5.0;  ///< the Point Assigner's margin
  /// Thermal points go to the assigner (the cooperative planners); false: to the
  /// detecting UAV (the nearest-first baseline).
  bool assign_thermal_points = true;
};

class SharedBelief {
 public:
  SharedBelief(const SharedBeliefParams& params, std::span<const Vec2> pois);

  /// What a learn step changed, in order, for the log.
  struct Learnt {
    std::vector<ThermalUpdate> updates;     ///< detections, identifications, refinements
    std::vector<ThermalMerge> merged;       ///< beliefs found to be one thermal
    std::vector<ThermalId> forgotten;       ///< beliefs expired
    std::vector<ThermalId> points_expired;  ///< thermals whose points were not flown in time
  };
  /// The tick's detections (in ascending UAV id) become belief: first detections
  /// get thermal points, identified, merged-away and forgotten thermals lose theirs, and
  /// thermal points older than the mission's tp_max_age_s are dropped.
  /// reports: every UAV's, by id (where a detecting UAV is).
  Learnt learn(double t_s, std::span<const DetectionReport> detections,
               std::span<const UavReport> reports);

  /// The open points within radius_m of position_m, visited by uav at t_s
  /// (in point order); the assigner lets go of them.
  std::vector<MissionPoint> visit(double t_s, UavId uav, const Vec2& position_m, double radius_m);
  /// Any point left open.
  bool any_open() const { return !open_.empty(); }
  /// A UAV out of the mission: its points and climb slots are free for the others.
  void release(UavId uav);

  const ThermalManager& thermal_manager() const { return thermal_manager_; }
  ThermalManager& thermal_manager() { return thermal_manager_; }
  const MissionPoints& points() const { return points_; }
  PointAssigner& assigner() { return assigner_; }
  const WindBelief& wind() const { return wind_; }
  /// A UAV's new wind estimate: shared, and the prior of every drift the Thermal
  /// Manager fits from then on (thermals drift with the wind).
  void wind_estimated(UavId uav, double t_s, const Vec2& wind_mps);

 private:
  void share(double t_s, const ThermalUpdate& u, std::span<const UavReport> reports);
  void forget_points(const std::vector<PointId>& ids);
  void expire_thermal_points(double t_s, Learnt& learnt);

  SharedBeliefParams params_;
  ThermalManager thermal_manager_;
  MissionPoints points_;
  PointAssigner assigner_;
  WindBelief wind_;
  std::vector<std::size_t> open_;  ///< indices of open points, ascending
  bool points_changed_ = true;
  double next_tp_expiry_s_ = std::numeric_limits<double>::infinity();  ///< of the open thermal points
};

}  // namespace soarsim::planner
