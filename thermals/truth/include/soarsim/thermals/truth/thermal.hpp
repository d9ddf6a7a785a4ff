#pragma once
/// @file
/// One true thermal (paper §IV-A): centre at birth, drift, peak vertical
/// velocity, radius, maximum altitude, birth time and lifetime. Truth: only the
/// engine sees it; UAVs learn about it by flying through it.

#include "soarsim/common/geometry.hpp"
#include "soarsim/common/ids.hpp"
#include "soarsim/common/paper.hpp"

namespace soarsim::thermals::truth {

struct Thermal {
  ThermalId id;                     ///< never reused within a run
  Vec2 centre_at_birth_m = Vec2::Zero();
  Vec2 drift_mps = Vec2::Zero();    ///< the centre moves at this constant velocity
  double peak_mps = paper::kThermalPeak_mps;  ///< centre velocity at birth (w* in Allen mode)
  double radius_m = 80.0;           ///< Allen's outer radius r2 (paper mode)
  double max_altitude_m = 1200.0;   ///< no lift at and above it (zi in Allen mode)
  double birth_s = 0.0;
  double lifetime_s = paper::kThermalLifetime_s;

  Vec2 centre_at(double t_s) const { return centre_at_birth_m + drift_mps * (t_s - birth_s); }
  double age_s(double t_s) const { return t_s - birth_s; }
  double death_s() const { return birth_s + lifetime_s; }
  bool alive_at(double t_s) const { return t_s >= birth_s && t_s < death_s(); }
};

}  // namespace soarsim::thermals::truth
