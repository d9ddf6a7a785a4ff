#pragma once
// Cross-field checks that a parameter table cannot say, shared by the scenario
// reader (section deconfliction) and the conflict-case reader (section planner),
// so that both accept and reject the same deconfliction parameters.

#include "soarsim/planner/deconfliction.hpp"
#include "yaml_reader.hpp"

namespace soarsim::sim {

/// goal_bias + thermal_bias <= 1 and max_control_s >= min_control_s.
inline void check_deconfliction(const yaml::Map& m, const planner::DeconflictionParams& d) {
  if (d.goal_bias + d.thermal_bias > 1.0) m.fail("thermal_bias", "goal_bias + thermal_bias must be <= 1");
  if (d.max_control_s < d.min_control_s) m.fail("max_control_s", "must be >= min_control_s");
}

}  // namespace soarsim::sim
