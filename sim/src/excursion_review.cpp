#include "soarsim/sim/excursion_review.hpp"

#include "soarsim/planner/fence_guard.hpp"

namespace soarsim::sim {

bool excursion_forced(const GliderState& start, const planner::PlanarBounds& area, const Vec2& wind_mps,
                      const GliderParams& glider) {
  const Vec2 p(start.x_m, start.y_m);
  if (!area.contains(p)) return true;
  // The autopilot's own viability test, at the fence itself (no margin), in the true wind.
  const planner::FenceGuard guard(area, glider.airspeed_mps, glider.max_turn_rate_radps(), 0.0);
  return !guard.recoverable(p, start.heading_rad, wind_mps);
}

}  // namespace soarsim::sim
