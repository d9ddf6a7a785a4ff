#pragma once
#include <array>
#include <cstdint>
/// @file
/// Tuning constants, in one documented place (after OMPL's MagicConstants.h):
/// choices of ours, not the paper's, that a user is not expected to change and
/// that are therefore not scenario parameters (those sit in the params structs'
/// tables, common/param.hpp). Each says what it is and why it has its value.
/// Changing one changes results: the golden tests will say so.

namespace soarsim::tuning {

// ---- Deconfliction (planner/src/deconfliction.cpp) ----

/// Steering toward a point takes the heading error out in this long (the
/// commanded turn rate is error / this, within the bank limit): half a second
/// turns at the limit for any error above 12 degrees, so steered paths are tight
/// but do not oscillate at a 0.5 s step.
inline constexpr double kSteeringTimeConstant_s = 0.5;
/// The step of the steered direct path (the benchmark's reference length) and of
/// steered connections to the goal: fine enough that the steering above is
/// stable, coarse enough to be cheap.
inline constexpr double kSteeringStep_s = 0.5;
/// The steered direct path gives up after this many steps (1000 s of flight).
inline constexpr int kDirectPathMaxSteps = 2000;
/// A restart's iteration budget is the previous one times this (a geometric
/// schedule: the total stays within a constant factor of the last budget).
inline constexpr double kRestartBudgetGrowth = 1.5;
/// The thermal bias samples around believed thermals within this of the
/// start-goal segment (a detour of a few hundred metres can pay in a thermal) ...
inline constexpr double kThermalBiasCorridor_m = 300.0;
/// ... uniformly out to this many of the thermal's radii from its centre.
inline constexpr double kThermalBiasSpread = 2.0;
/// A node that does not improve the best cost-to-go still tries to connect to the
/// goal with this probability (keeps the anytime search from starving a branch).
inline constexpr double kConnectProbability = 0.05;
/// RRT*'s neighbours: k = this * ln(n) nearest, e (1 + 1/d) for the plane and
/// heading (d = 3), Karaman and Frazzoli's bound for k-nearest RRT*.
inline constexpr double kRrtStarKFactor = 2.718281828459045 * (1.0 + 1.0 / 3.0);
/// ... of which those whose Dubins path is at most this many extension lengths.
inline constexpr double kRrtStarNeighbourReach = 1.5;
/// A rewire whose retimed subtree needs more check steps than this is skipped
/// (bounds the work of one iteration).
inline constexpr std::int64_t kRrtStarRetimeCheckLimit = 20000;
/// Rounds of waypoint relaxation on our RRT*'s solution (each tries every waypoint once).
inline constexpr int kRrtStarRelaxRounds = 4;
/// Our RRT* planning one after another tries the reverse order too when its plan
/// is longer than the direct paths by more than this fraction (results/bench_rrt.md).
inline constexpr double kRrtStarReverseOverhead = 0.05;
/// The roundabout's radii tried, smallest first, as multiples of the radius at
/// which its waypoints are a horizontal minimum apart (planner/src/roundabout.hpp).
inline constexpr std::array<double, 6> kRoundaboutRadii = {1.0, 1.1, 1.25, 1.45, 1.7, 2.0};
/// A roundabout within this fraction of the direct paths is taken without
/// planning the UAVs in turn (planner/src/deconfliction.cpp, results/bench_rrt.md).
inline constexpr double kRoundaboutAcceptOverhead = 0.02;
/// Two UAVs whose directions are closer than this do not limit the roundabout's radius.
inline constexpr double kRoundaboutParallel_rad = 0.2;
/// rrt_star: draws tried for an informed sample inside the sampling box before
/// falling back to the box.
inline constexpr int kInformedSampleAttempts = 8;
/// With the engine's step as quantum, a rewiring edge must arrive this close
/// to the node it replaces the parent of (a 0.1 s rounding at 13.9 m/s is 0.7 m
/// and 0.02 rad per segment end).
inline constexpr double kRrtStarQuantumReach_m = 1.5;
inline constexpr double kRrtStarQuantumReach_rad = 0.05;
/// Believed lift counts out to this many radii (the paper's updraft is 0 beyond
/// about 1.25 R; 1.5 covers it with margin and keeps far thermals out of the sum).
inline constexpr double kBelievedLiftReach = 1.5;

// ---- Flyability (check_flyable, planner/deconfliction.hpp) ----

/// Speed within this relative error of the airspeed: resampling exact arcs off
/// their 0.25 s samples shortens them by well under 1 %.
inline constexpr double kFlyableSpeedTolerance = 0.02;
/// Turn rate within this factor of the bank limit (5 %: resampling rounds).
inline constexpr double kFlyableTurnRateFactor = 1.05;
/// Sink within this of the glide slope plus the believed wind (m/s): the wind is
/// taken at an interval's middle, the flown path integrates it.
inline constexpr double kFlyableSinkTolerance_mps = 0.25;

// ---- Local path planner (planner/src/local_path_planner.cpp) ----

/// Beardwood-Halton-Hammersley: an optimal tour of n points spread over an area A
/// is about this times sqrt(n A) ...
inline constexpr double kBhhTourConstant = 0.7124;
/// ... and nearest-first tours run about 25 % longer (Johnson and McGeoch).
inline constexpr double kNearestFirstTourFactor = 1.25;

}  // namespace soarsim::tuning
