#pragma once
/// @file
/// Whether a UAV's excursion out of the mission area could have been avoided
/// (issue 15), judged on the truth after the run from where it started: its
/// position, heading and the true mean wind at its altitude. A UAV started a few
/// tens of metres from an edge and heading out of the area (or into a corner)
/// cannot turn back in without crossing it: the bank limit fixes its tightest
/// turn, and a wind blowing outward carries the turn further out.
///
/// The test is the autopilot's fence guard's (planner/fence_guard.hpp) at the
/// fence itself, in the true wind: a turn at the bank limit, to one side or the
/// other, until the ground track points away from every edge it is near (the
/// paths that stay closest to the edges; the turn's track over the ground is a
/// trochoid in the wind). The excursion is unavoidable when both turns leave the
/// area. A UAV that starts outside is out already.

#include "soarsim/common/geometry.hpp"
#include "soarsim/planner/planar_bounds.hpp"
#include "soarsim/sim/glider.hpp"

namespace soarsim::sim {

/// True when neither full-bank turn from `start` turns it away from the edges
/// of `area` it is near without leaving it, in the constant wind `wind_mps`.
bool excursion_forced(const GliderState& start, const planner::PlanarBounds& area, const Vec2& wind_mps,
                      const GliderParams& glider);

}  // namespace soarsim::sim
