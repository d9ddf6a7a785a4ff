#include "soarsim/planner/mission_planner.hpp"

#include <cmath>

namespace soarsim::planner {

std::array<Vec2, 3> thermal_points(const Vec2& centre_m, double pass_heading_rad,
                                   double distance_m, const Vec2& from_m) {
  // Step 1: the perpendicular to the first pass, through the centre.
  const Vec2 normal(-std::sin(pass_heading_rad), std::cos(pass_heading_rad));
  // Steps 2-3: its crossings with the circle of radius distance_m around the centre.
  Vec2 a = centre_m + distance_m * normal;
  Vec2 b = centre_m - distance_m * normal;
  if ((b - from_m).squaredNorm() < (a - from_m).squaredNorm()) std::swap(a, b);
  return {a, centre_m, b};
}

}  // namespace soarsim::planner
