// The circling-climb finder against an independent one: the thermals igc_lib's
// detector reports on the same files (tests/data/igc/*.thermals.csv). Target:
// at least 95 % of the climbs of 60 s or more at 0.5 m/s or more are found.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>

#include "soarsim/flightlog/climbs.hpp"
#include "support/paths.hpp"

namespace soarsim::flightlog {
namespace {

using test::igc_data;

struct Reference {
  double start_s, end_s, climb_mps;
};

std::vector<Reference> references(const std::string& name, double first_fix_utc_s) {
  std::ifstream in(igc_data(name + ".thermals.csv"));
  std::string line;
  std::getline(in, line);  // header
  std::vector<Reference> out;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) v.push_back(std::stod(cell));
    out.push_back({v[0] - first_fix_utc_s, v[1] - first_fix_utc_s, v[6]});
  }
  return out;
}

/// Scored reference climbs that one of ours overlaps by half of it or more.
std::pair<int, int> found(const std::string& name) {
  const IgcFile file = read_igc(igc_data(name + ".igc"));
  std::vector<Climb> ours;
  for (int k = 0; k < 2; ++k) {
    try {
      for (const Climb& c : find_climbs(read_flight(file, k))) ours.push_back(c);
    } catch (const IgcError&) {
      break;  // no second flight
    }
  }
  int scored = 0, hits = 0;
  for (const Reference& r : references(name, file.first_fix_utc_s)) {
    if (r.end_s - r.start_s < 60.0 || r.climb_mps < 0.5) continue;
    ++scored;
    hits += std::any_of(ours.begin(), ours.end(), [&](const Climb& c) {
      return std::min(c.end_s, r.end_s) - std::max(c.start_s, r.start_s) >= 0.5 * (r.end_s - r.start_s);
    });
  }
  return {hits, scored};
}

TEST(Segmentation, FindsNineteenInTwentyOfTheClimbsAnIndependentFinderReports) {
  int hits = 0, scored = 0;
  for (const char* name : {"olsztyn", "new_zealand", "napret", "flight_with_middle_landing"}) {
    const auto [h, n] = found(name);
    EXPECT_GE(h, 0.95 * n - 1.0) << name << ": " << h << " of " << n;  // one miss allowed per file
    std::cout << name << ": " << h << " of " << n << " found\n";
    hits += h;
    scored += n;
  }
  EXPECT_GE(hits, 0.95 * scored) << hits << " of " << scored;
}

}  // namespace
}  // namespace soarsim::flightlog
