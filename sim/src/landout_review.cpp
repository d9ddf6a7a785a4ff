#include "soarsim/sim/landout_review.hpp"

#include <algorithm>
#include <cmath>

#include "soarsim/planner/ground_glide.hpp"

namespace soarsim::sim {

std::optional<LiftInReach> lift_in_reach(const GliderState& start, double start_s,
                                         std::span<const thermals::truth::Thermal> thermals,
                                         const GliderParams& glider, const thermals::truth::WindField& wind) {
  const planner::GroundGlide ground(glider.airspeed_mps, wind.mean_at(start.z_m));
  const Vec2 here(start.x_m, start.y_m);
  const double loss_per_air_m = std::sin(glider.descent_angle_rad);
  std::optional<LiftInReach> best;
  for (const thermals::truth::Thermal& t : thermals) {
    if (glider.climb_model == ClimbModel::physical && t.peak_mps <= glider.sink_rate_mps()) continue;
    if (t.death_s() <= start_s) continue;
    // Met where it is at start_s, or at its birth if it is born later.
    const double from_s = std::max(start_s, t.birth_s);
    const double air_m = ground.intercept_air_m(t.centre_at(from_s) - here, t.drift_mps);
    if (!std::isfinite(air_m)) continue;
    const double flown_m = std::max(0.0, air_m - kLiftReachShare * t.radius_m);
    double arrival_s = start_s + flown_m / glider.airspeed_mps;
    double arrival_z_m = start.z_m - loss_per_air_m * flown_m;
    if (arrival_s < t.birth_s) {  // waits for it, sinking
      arrival_z_m -= glider.sink_rate_mps() * (t.birth_s - arrival_s);
      arrival_s = t.birth_s;
    }
    if (arrival_z_m < glider.min_altitude_m || arrival_z_m >= t.max_altitude_m || !t.alive_at(arrival_s)) continue;
    if (!best || arrival_z_m > best->arrival_z_m) best = LiftInReach{t.id, arrival_s, arrival_z_m};
  }
  return best;
}

}  // namespace soarsim::sim
