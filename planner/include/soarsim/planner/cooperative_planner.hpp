#pragma once
/// @file
/// One planning round of the team (paper Fig. 2): every UAV due to plan runs its
/// Local Path Planner on the same snapshot of belief (propose); then, in
/// ascending UAV id, the Point Assigner and the Thermal Manager arbitrate
/// (commit): the plan's points are offered with their ETAs, its climbs checked
/// against the slots committed so far. A UAV refused its first point, or whose
/// climb is no longer safe, plans again against what is committed now, without
/// the refused points; after a bounded number of tries it keeps what it holds.

#include <span>
#include <vector>

#include "soarsim/planner/local_path_planner.hpp"
#include "soarsim/planner/point_assigner.hpp"
#include "soarsim/planner/thermal_manager.hpp"

namespace soarsim::planner {

/// What committing one UAV's plan did.
struct Commitment {
  LocalPlan plan;                             ///< the plan it flies
  std::vector<AssignmentDecision> decisions;  ///< every offer made, in order
  int replans = 0;                            ///< plans made after the first
};

class CooperativePlanner {
 public:
  explicit CooperativePlanner(LocalPathPlanner planner, int max_replans = 8)
      : planner_(std::move(planner)), max_replans_(max_replans) {}

  /// Plans from the snapshot; reads belief only.
  LocalPlan propose(const PlannerView& view) const { return planner_.plan(view); }

  /// Arbitrates a proposal against the assigner and the slots committed so far,
  /// updating both. view's assigner and access must be the ones passed here.
  Commitment commit(const PlannerView& view, LocalPlan proposal, PointAssigner& assigner,
                    ThermalAccess& access) const;

  const LocalPathPlanner& planner() const { return planner_; }

 private:
  LocalPathPlanner planner_;
  int max_replans_;
};

}  // namespace soarsim::planner
