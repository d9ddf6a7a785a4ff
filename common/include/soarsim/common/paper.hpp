#pragma once
/// @file
/// The paper's Table I ("Configuration parameters used in the simulations"),
/// written once. Every params struct whose default is a Table I value uses the
/// constant here, so a change to the configuration is one edit.

#include "soarsim/common/angles.hpp"

namespace soarsim::paper {

// Table I, "Wind Map".
inline constexpr double kCellSize_m = 10.0;             ///< Table I: cell size
inline constexpr double kDriftSpeed_mps = 0.5;          ///< Table I: drift
inline constexpr double kThermalLifetime_s = 25.0 * 60.0;  ///< Table I: lifetime, 25 min
inline constexpr double kNoiseStd_mps = 0.3;            ///< Table I: noise std
inline constexpr double kThermalPeak_mps = 3.0;         ///< Table I: (thermal) windspeed

// Table I, "System Configuration".
inline constexpr double kVerticalSeparation_m = 25.0;    ///< Table I: vertical separation
inline constexpr double kHorizontalSeparation_m = 50.0;  ///< Table I: horizontal separation
inline constexpr double kDSafety_m = 25.0;               ///< Table I: d_safety
inline constexpr double kTVisit_s = 5.0;                 ///< Table I: t_visit

// Table I, "UAV Model".
inline constexpr double kDescentAngle_rad = 0.08;  ///< Table I: descent angle
inline constexpr double kAirspeed_mps = 13.89;     ///< Table I: (UAV) windspeed, the airspeed
inline constexpr double kClimbRate_mps = 1.9;      ///< Table I: climb rate
inline constexpr double kMinAltitude_m = 80.0;     ///< Table I: min alt.

/// Not in Table I: the paper's own sink rate, V sin(descent angle) = 1.1098 m/s
/// rounded as the planners' glide model has always used it.
inline constexpr double kSinkRate_mps = 1.11;

/// Not in Table I (the paper's ref. [22] model): the bank limit, 30 degrees.
inline constexpr double kMaxBank_rad = deg_to_rad(30.0);
/// tan(kMaxBank_rad), 1 / sqrt(3) (std::tan is not constexpr).
inline constexpr double kTanMaxBank = 0.57735026918962573;
/// The turn rate at full bank and Table I airspeed, g tan(bank) / V (0.41 rad/s).
inline constexpr double kMaxTurnRate_radps = kGravity_mps2 * kTanMaxBank / kAirspeed_mps;

}  // namespace soarsim::paper
