// The books kept in flight (sim/mission_account.hpp): separation and the area.

#include "soarsim/sim/mission_account.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace soarsim::sim {
namespace {

std::vector<Uav> uavs_of(int n) {
  GliderParams glider;
  std::vector<Uav> uavs;
  for (int k = 0; k < n; ++k) {
    uavs.emplace_back(UavId{k}, Autopilot(AutopilotParams{}, glider),
                      thermals::ThermalDetector(thermals::DetectorParams{}), Schedule{});
  }
  return uavs;
}

std::vector<Uav> two_uavs() { return uavs_of(2); }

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

// The sweep along x compares only neighbours: against every pair compared, over a
// crowd that gathers, loses separation, parts and has UAVs fail, it must report the
// same losses at the same times and the same closest approach.
TEST(SeparationMonitor, TheSweepFindsWhatComparingEveryPairFinds) {
  constexpr int n = 40;
  std::vector<Uav> uavs = uavs_of(n);
  const planner::SeparationMinima minima{50.0, 25.0};
  SeparationMonitor m(n, minima, 25.0);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<GliderState> g;
  for (int k = 0; k < n; ++k) g.push_back(at(2000 * u(rng), 2000 * u(rng), 500 + 100 * u(rng)));
  std::set<std::pair<int, int>> in_loss;
  double closest = std::numeric_limits<double>::quiet_NaN();
  std::int64_t losses = 0;
  for (int step = 0; step < 400; ++step) {
    for (GliderState& s : g) {  // drawn together toward the middle, with jitter
      s.x_m += -0.01 * s.x_m + 15 * u(rng);
      s.y_m += -0.01 * s.y_m + 15 * u(rng);
      s.z_m += 2 * u(rng);
    }
    if (step == 200) uavs[3].failed = true;
    std::vector<std::pair<int, int>> begun_expected;
    std::set<std::pair<int, int>> now;
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        if (uavs[i].failed || uavs[j].failed) continue;
        const Vec3 a(g[i].x_m, g[i].y_m, g[i].z_m), b(g[j].x_m, g[j].y_m, g[j].z_m);
        if (planner::separation_lost(a, b, minima)) {
          now.insert({i, j});
          if (!in_loss.contains({i, j})) begun_expected.emplace_back(i, j);
        }
        if (std::abs(a.z() - b.z()) < minima.vertical_m) {
          const double d = std::hypot(a.x() - b.x(), a.y() - b.y());
          if (!(d >= closest)) closest = d;
        }
      }
    }
    in_loss = now;
    losses += static_cast<std::int64_t>(begun_expected.size());
    const std::vector<SeparationLossEvent> begun = m.check(step, g, uavs);
    ASSERT_EQ(begun.size(), begun_expected.size()) << "step " << step;
    for (std::size_t k = 0; k < begun.size(); ++k) {
      EXPECT_EQ(begun[k].uav_a.value(), begun_expected[k].first);
      EXPECT_EQ(begun[k].uav_b.value(), begun_expected[k].second);
    }
    ASSERT_EQ(m.closest_approach_m(), closest) << "step " << step;
  }
  EXPECT_EQ(m.losses(), losses);
  EXPECT_GT(losses, 20);  // the crowd did meet
}

TEST(AreaWatch, EachFlightOutOfTheAreaCountsOnceWithTheFarthestPoint) {
  std::vector<Uav> uavs = two_uavs();
  AreaWatch w(2, 1000.0, 500.0);
  std::vector<GliderState> g = {at(10, 10, 500), at(1000, 500, 500)};  // on the edge is inside
  EXPECT_TRUE(w.check(0.0, g, uavs).empty());
  EXPECT_EQ(w.excursions(), 0);
  g = {at(-30, 10, 500), at(1040, 530, 500)};
  const std::vector<AreaExitEvent> left = w.check(1.0, g, uavs);
  ASSERT_EQ(left.size(), 2u);  // each exit is an event, where it happened
  EXPECT_EQ(left[0].uav, uavs[0].id);
  EXPECT_EQ(left[0].x_m, -30.0);
  EXPECT_EQ(left[1].uav, uavs[1].id);
  EXPECT_EQ(left[1].y_m, 530.0);
  EXPECT_EQ(left[1].t_s, 1.0);
  EXPECT_FALSE(left[1].maneuvering);
  g = {at(-20, 10, 500), at(1000, 520, 500)};
  EXPECT_TRUE(w.check(2.0, g, uavs).empty());  // still out: the same excursion
  EXPECT_EQ(w.excursions(), 2);
  EXPECT_DOUBLE_EQ(w.farthest_m(), 50.0);  // (40, 30) beyond the corner
  g = {at(5, 10, 500), at(900, 400, 500)};
  w.check(3.0, g, uavs);
  g = {at(-1, 10, 500), at(900, 400, 500)};  // out again: a second excursion
  EXPECT_EQ(w.check(4.0, g, uavs).size(), 1u);
  EXPECT_EQ(w.excursions(), 3);
  uavs[1].failed = true;  // a failed UAV is not watched
  g = {at(5, 10, 500), at(5000, 400, 500)};
  EXPECT_TRUE(w.check(5.0, g, uavs).empty());
  EXPECT_EQ(w.excursions(), 3);
}

TEST(AreaWatch, AnExitDuringAManeuverSaysSo) {
  std::vector<Uav> uavs = two_uavs();
  uavs[0].autopilot.set_maneuver(0.0, {planner::ManeuverSegment{10.0, 0.0}});
  AreaWatch w(2, 1000.0, 500.0);
  std::vector<GliderState> g = {at(-5, 10, 500), at(500, 250, 500)};
  const std::vector<AreaExitEvent> left = w.check(4.0, g, uavs);
  ASSERT_EQ(left.size(), 1u);
  EXPECT_TRUE(left[0].maneuvering);
  EXPECT_EQ(left[0].mode, FlightMode::glide);
}

}  // namespace
}  // namespace soarsim::sim
