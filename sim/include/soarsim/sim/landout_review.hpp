#pragma once
/// @file
/// Whether a land-out could have been avoided (issue 15, part 3), judged on the
/// truth after the run: from where the UAV started (position, altitude, time),
/// could a straight glide at its airspeed, in the true mean wind at its height,
/// have met the lift of any true thermal (one that lived during the run) above
/// the minimum altitude? If none could, no planner could have saved it: the
/// land-out is unavoidable. Otherwise the lift was there and the mission's
/// planning missed it.
///
/// The lift is met within 0.7 of a thermal's radius of its centre (where lift
/// beats the glider's own sink, models.md), the thermal drifting on its own
/// drift; a UAV arriving before a thermal's birth waits for it, sinking; a
/// thermal's lift counts below its top and, with `climb_model: physical`, only
/// if its peak beats the glider's sink.

#include <optional>
#include <span>

#include "soarsim/common/ids.hpp"
#include "soarsim/sim/glider.hpp"
#include "soarsim/thermals/truth/thermal.hpp"
#include "soarsim/thermals/truth/wind.hpp"

namespace soarsim::sim {

struct LiftInReach {
  ThermalId thermal;
  double arrival_s = 0.0;
  double arrival_z_m = 0.0;  ///< the highest arrival of all reachable thermals
};

/// Share of a thermal's radius within which its lift is met.
inline constexpr double kLiftReachShare = 0.7;

/// The reachable thermal the UAV would arrive highest at from start at start_s;
/// nullopt if none (a land-out from there is unavoidable).
std::optional<LiftInReach> lift_in_reach(const GliderState& start, double start_s,
                                         std::span<const thermals::truth::Thermal> thermals,
                                         const GliderParams& glider, const thermals::truth::WindField& wind);

}  // namespace soarsim::sim
