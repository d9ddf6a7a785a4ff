#pragma once
/// @file
/// The Mission Planner block (paper §III, §IV-C): from the first detection of a
/// thermal, its thermal points. On the line through the estimated centre,
/// perpendicular to the first pass, TP1 and TP2 lie tp_distance_m either side of
/// the centre and TPc at it; flying TP1, TPc, TP2 crosses the thermal through its
/// estimated centre at right angles to the first pass.

#include <array>

#include <tuple>

#include "soarsim/common/geometry.hpp"
#include "soarsim/common/param.hpp"

namespace soarsim::planner {

struct MissionPlannerParams {
  double tp_distance_m = 150.0;  ///< the radius of the paper's dashed red circle
  /// Thermal points not flown this long after the first detection are dropped
  /// (ours: they do not drift, and a thermal drifting at the 0.5 m/s prior has
  /// moved the TP distance by then, so the second pass would likely miss it).
  double tp_max_age_s = 300.0;

  static constexpr auto params() {
    using P = MissionPlannerParams;
    return std::tuple{
        param("tp_distance_m", &P::tp_distance_m, "m", ParamRange::open_closed(0.0, 1e4),
              "TP1 and TP2 lie this far from the estimated centre"),
        param("tp_max_age_s", &P::tp_max_age_s, "s", ParamRange::open_closed(0.0, 1e7),
              "ours: thermal points not flown this long after the first detection are dropped "
              "(they do not drift; at the 0.5 m/s drift prior the thermal has moved the TP "
              "distance by then). The belief stays, unidentified, for a later pass"),
    };
  }
};

/// (TP1, TPc, TP2), TP1 being the one nearer `from` (where the detecting UAV is),
/// so that it flies the line in one go.
std::array<Vec2, 3> thermal_points(const Vec2& centre_m, double pass_heading_rad,
                                   double distance_m, const Vec2& from_m);

}  // namespace soarsim::planner
