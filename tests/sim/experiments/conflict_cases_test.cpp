// make-rrt-cases as library code (sim/experiments/conflict_cases.cpp): the
// checked-in cases are what the generator draws, and each class is what it
// says it is.

#include "soarsim/sim/experiments/conflict_cases.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "soarsim/sim/glider.hpp"
#include "support/temp_dir.hpp"
#include "support/paths.hpp"

namespace soarsim::sim::experiments {
namespace {

const std::vector<GeneratedCase>& all_cases() {
  static const std::vector<GeneratedCase> cases = generate_conflict_cases(ConflictCaseDesign{});
  return cases;
}

ConflictCase parsed(const GeneratedCase& c) { return parse_conflict_case(c.file_name, c.text); }

TEST(ConflictCases, GeneratesEveryCheckedInCaseFromItsSeed) {
  ASSERT_EQ(all_cases().size(), 180u);
  for (const GeneratedCase& c : all_cases()) {
    const std::string path = test::source_path("scenarios/rrt_cases/") + c.file_name;
    EXPECT_EQ(c.text, test::read_text(path)) << path << ": regenerate with soarsim make-rrt-cases";
    EXPECT_EQ(parsed(c).case_class, to_string(c.kind));
    EXPECT_TRUE(direct_paths_conflict(parsed(c))) << c.file_name;
  }
}

TEST(ConflictCases, ClassicKindsComeFirstThenTwelveOfEachHarderKind) {
  std::map<ConflictKind, int> count;
  for (const GeneratedCase& c : all_cases()) ++count[c.kind];
  for (int k = 0; k < kConflictKinds; ++k) {
    EXPECT_EQ(count[static_cast<ConflictKind>(k)], k < kClassicConflictKinds ? 20 : 12) << k;
  }
  const ConflictCaseDesign d;
  EXPECT_EQ(conflict_kind(d, 119), ConflictKind::near_thermal);
  EXPECT_EQ(conflict_kind(d, 120), ConflictKind::converging_many);
  EXPECT_EQ(conflict_kind(d, 124), ConflictKind::committed_traffic);
  EXPECT_EQ(conflict_kind(d, 125), ConflictKind::converging_many);
}

std::vector<ConflictCase> of_kind(ConflictKind kind) {
  std::vector<ConflictCase> cases;
  for (const GeneratedCase& c : all_cases()) {
    if (c.kind == kind) cases.push_back(parsed(c));
  }
  return cases;
}

TEST(ConflictCases, ConvergingManyHasFiveToEightUavs) {
  for (const ConflictCase& c : of_kind(ConflictKind::converging_many)) {
    EXPECT_GE(c.problem.uavs.size(), 5u);
    EXPECT_LE(c.problem.uavs.size(), 8u);
  }
}

TEST(ConflictCases, SharedThermalGoalsAreNearItsOneThermal) {
  for (const ConflictCase& c : of_kind(ConflictKind::shared_thermal)) {
    ASSERT_EQ(c.problem.thermals.size(), 1u);
    EXPECT_GE(c.problem.uavs.size(), 3u);
    EXPECT_LE(c.problem.uavs.size(), 5u);
    for (const planner::DeconflictionUav& u : c.problem.uavs) {
      EXPECT_LE((u.goal_m - c.problem.thermals[0].reference_centre_m).norm(), 100.0 + 1e-9) << c.file;
    }
  }
}

TEST(ConflictCases, LowAltitudeUavsMeetTenToFortyMetresAboveTheMinimum) {
  const GliderParams g;
  const double slope = g.sink_rate_mps() / g.airspeed_mps;
  for (const ConflictCase& c : of_kind(ConflictKind::low_altitude)) {
    for (const planner::DeconflictionUav& u : c.problem.uavs) {
      const double at_conflict_m = u.start.position_m.z() - 400.0 * slope;  // 400 m legs
      EXPECT_GE(at_conflict_m - g.min_altitude_m, 10.0 - 1e-6) << c.file;
      EXPECT_LE(at_conflict_m - g.min_altitude_m, 40.0 + 1e-6) << c.file;
      // The direct flight reaches the goal above the minimum.
      const double direct_m = (horizontal(u.start.position_m) - u.goal_m).norm();
      EXPECT_GT(u.start.position_m.z() - direct_m * slope, g.min_altitude_m) << c.file;
    }
  }
}

TEST(ConflictCases, AreaEdgeConflictsAreWithin150MetresOfTheEdgeAndGoalsInside) {
  const Vec2 point = ConflictCaseDesign{}.conflict_point_m;
  for (const ConflictCase& c : of_kind(ConflictKind::area_edge)) {
    ASSERT_TRUE(c.problem.area.has_value()) << c.file;
    const planner::PlanarBounds& a = *c.problem.area;
    const double to_edge_m = std::min({point.x() - a.min_m.x(), point.y() - a.min_m.y(), a.max_m.x() - point.x(),
                                       a.max_m.y() - point.y()});
    EXPECT_GE(to_edge_m, 50.0 - 1e-6);
    EXPECT_LE(to_edge_m, 150.0 + 1e-6);
    for (const planner::DeconflictionUav& u : c.problem.uavs) {
      EXPECT_TRUE(a.contains(u.goal_m)) << c.file;
      EXPECT_TRUE(a.contains(horizontal(u.start.position_m))) << c.file;
    }
  }
}

TEST(ConflictCases, CommittedTrafficMeetsTheUavsAndHasIdsOfItsOwn) {
  for (const ConflictCase& c : of_kind(ConflictKind::committed_traffic)) {
    ASSERT_EQ(c.problem.uavs.size(), 2u);
    EXPECT_GE(c.problem.others.size(), 1u);
    EXPECT_LE(c.problem.others.size(), 3u);
    bool meets = false;
    for (const planner::Conflict& x : direct_conflicts(c)) meets = meets || x.b.value() >= 100;
    EXPECT_TRUE(meets) << c.file << ": the traffic must matter";
    for (const planner::PredictedPath& o : c.problem.others) EXPECT_GE(o.uav.value(), 100);
  }
}

TEST(ConflictCases, WritesEveryCaseIntoTheFolder) {
  const std::string dir = ::testing::TempDir() + "/conflict_cases_written";
  ConflictCaseDesign d;
  d.count = 2;
  const std::vector<GeneratedCase> cases = generate_conflict_cases(d);
  write_conflict_cases(cases, dir);
  for (const GeneratedCase& c : cases) EXPECT_EQ(test::read_text(dir + "/" + c.file_name), c.text);
}

}  // namespace
}  // namespace soarsim::sim::experiments
