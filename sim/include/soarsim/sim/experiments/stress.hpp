#pragma once
/// @file
/// The stress suite (issue 15): random crowded missions from a seeded family,
/// run as scenarios, and what went wrong in them. Mission i of seed S is drawn
/// from the random stream (S, "stress.mission", i) alone, so any mission can be
/// drawn again (its scenario is also written out) whatever the others are.
///
/// The family: 2 to 12 UAVs started low (250 to 600 m) at random headings in a
/// small area (0.8 to 2 km a side), at least 150 m apart (closer, a head-on start
/// is lost before any turn could part them), each where a full-bank turn keeps it
/// in the area in the mission's wind (excursion_review.hpp: a start heading out
/// a few tens of metres from an edge has left before any guidance acts); PoIs (the UAV count to three times it) that
/// converge on the area's centre, a quarter of them within 100 m of an edge (so
/// conflicts happen at the edges); one strong thermal at the centre shared by all
/// (3 to 4 m/s, 120 to 160 m, top 1200 to 1600 m, alive the whole mission) and a
/// few generated ones; half the missions with the barometer model, half in a
/// wind of 2 to 6 m/s.

#include <cstdint>
#include <string>
#include <vector>

#include "soarsim/sim/summary.hpp"

namespace soarsim::sim::experiments {

/// One mission of the family: what was drawn, as a scenario file's text.
struct StressMission {
  int index = 0;
  int uavs = 0;
  double side_m = 0.0;
  bool barometer = false;
  double wind_mps = 0.0;
  std::string yaml;  ///< a complete scenario (soarsim run takes it)
};

/// Mission `index` of the family of `seed`.
StressMission stress_mission(std::uint64_t seed, int index);

struct StressRecord {
  StressMission mission;
  RunSummary summary;
};

/// The report: totals, the closest approaches' distribution, and every mission
/// that lost separation, left the area, landed out or fell back, with its file.
std::string stress_markdown(const std::vector<StressRecord>& records, const std::string& command);

/// One row per mission (family draws, then the summary's scalar keys).
std::string stress_csv(const std::vector<StressRecord>& records);

}  // namespace soarsim::sim::experiments
