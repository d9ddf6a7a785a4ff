#pragma once
/// @file
/// The team's belief of the horizontal wind: each UAV's latest estimate from its
/// own circles (thermals::WindEstimator), shared as thermals are. A UAV flies and
/// plans with its own estimate once it has one (it was measured where it flies);
/// before that with the team's, the mean of every latest estimate, so a UAV that
/// has not circled yet still corrects for the wind the others measured. No
/// estimate at all, or one below kStillAir_mps, is still air: that little is
/// within what circles measure in calm air, and still air stays exactly the
/// paper's guidance and planning.

#include <optional>
#include <vector>

#include "soarsim/common/geometry.hpp"
#include "soarsim/common/ids.hpp"

namespace soarsim::planner {

class WindBelief {
 public:
  /// A UAV's new estimate replaces its previous one.
  void report(UavId uav, double t_s, const Vec2& wind_mps);

  static constexpr double kStillAir_mps = 0.3;

  /// The mean of every UAV's latest estimate (zero below kStillAir_mps); none
  /// before the first.
  std::optional<Vec2> team_mps() const;
  /// What uav flies with: its own latest estimate, else the team's, else still air.
  Vec2 for_uav(UavId uav) const;
  /// How many UAVs have reported.
  std::size_t reporters() const { return latest_.size(); }

 private:
  struct Latest {
    UavId uav;
    double t_s = 0.0;
    Vec2 wind_mps = Vec2::Zero();
  };
  std::vector<Latest> latest_;  ///< by ascending UAV id, so the mean's order is fixed
};

}  // namespace soarsim::planner
