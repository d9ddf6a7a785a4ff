// The books kept in flight (sim/mission_account.hpp): separation and the area.

#include "soarsim/sim/mission_account.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace soarsim::sim {
namespace {

std::vector<Uav> two_uavs() {
  GliderParams glider;
  std::vector<Uav> uavs;
  for (int k = 0; k < 2; ++k) {
    uavs.emplace_back(UavId{k}, Autopilot(AutopilotParams{}, glider),
                      thermals::ThermalDetector(thermals::DetectorParams{}), Schedule{});
  }
  return uavs;
}

GliderState at(double x, double y, double z) {
  GliderState g;
  g.x_m = x;
  g.y_m = y;
  g.z_m = z;
  return g;
}

TEST(SeparationMonitor, TheClosestApproachIsTakenOnlyWithinTheVerticalMinimum) {
  const std::vector<Uav> uavs = two_uavs();
  SeparationMonitor m(2, planner::SeparationMinima{50.0, 25.0}, 25.0);
  EXPECT_TRUE(std::isnan(m.closest_approach_m()));
  // 10 m apart across but 30 m apart vertically: not an approach.
  std::vector<GliderState> g = {at(0, 0, 500), at(10, 0, 530)};
  EXPECT_TRUE(m.check(0.0, g, uavs).empty());
  EXPECT_TRUE(std::isnan(m.closest_approach_m()));
  // 80 m across, 10 m vertically: an approach, no loss; then 40 m: a loss.
  g = {at(0, 0, 500), at(80, 0, 510)};
  EXPECT_TRUE(m.check(1.0, g, uavs).empty());
  EXPECT_DOUBLE_EQ(m.closest_approach_m(), 80.0);
  g = {at(0, 0, 500), at(0, 40, 510)};
  EXPECT_EQ(m.check(2.0, g, uavs).size(), 1u);
  EXPECT_DOUBLE_EQ(m.closest_approach_m(), 40.0);
  g = {at(0, 0, 500), at(0, 60, 510)};
  m.check(3.0, g, uavs);
  EXPECT_DOUBLE_EQ(m.closest_approach_m(), 40.0);  // the smallest stays
  EXPECT_EQ(m.losses(), 1);
}

TEST(AreaWatch, EachFlightOutOfTheAreaCountsOnceWithTheFarthestPoint) {
  std::vector<Uav> uavs = two_uavs();
  AreaWatch w(2, 1000.0, 500.0);
  std::vector<GliderState> g = {at(10, 10, 500), at(1000, 500, 500)};  // on the edge is inside
  w.check(g, uavs);
  EXPECT_EQ(w.excursions(), 0);
  g = {at(-30, 10, 500), at(1040, 530, 500)};
  w.check(g, uavs);
  g = {at(-20, 10, 500), at(1000, 520, 500)};
  w.check(g, uavs);
  EXPECT_EQ(w.excursions(), 2);
  EXPECT_DOUBLE_EQ(w.farthest_m(), 50.0);  // (40, 30) beyond the corner
  g = {at(5, 10, 500), at(900, 400, 500)};
  w.check(g, uavs);
  g = {at(-1, 10, 500), at(900, 400, 500)};  // out again: a second excursion
  w.check(g, uavs);
  EXPECT_EQ(w.excursions(), 3);
  uavs[1].failed = true;  // a failed UAV is not watched
  g = {at(5, 10, 500), at(5000, 400, 500)};
  w.check(g, uavs);
  EXPECT_EQ(w.excursions(), 3);
}

}  // namespace
}  // namespace soarsim::sim
