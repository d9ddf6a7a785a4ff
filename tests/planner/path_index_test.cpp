// Predicted paths indexed in space and time (planner/path_index.hpp).

#include "soarsim/planner/path_index.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <vector>

namespace soarsim::planner {
namespace {

/// A path of n samples every second from t0, wandering from start.
PredictedPath wander(int id, Vec3 start, double t0, int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> turn(-0.3, 0.3);
  PredictedPath p;
  p.uav = UavId{id};
  double heading = turn(rng) * 10.0;
  for (int k = 0; k < n; ++k) {
    p.samples.push_back(TimedState{t0 + k, start, heading, ThermalId::none()});
    heading += turn(rng);
    start += Vec3(14.0 * std::cos(heading), 14.0 * std::sin(heading), -0.8);
  }
  return p;
}

// Every path whose interpolated position at the query's time is within reach must
// be offered, whatever the query: near paths, between samples, at pieces' ends,
// before and after the paths' spans, and far outside the grid.
TEST(PathIndex, EveryPathWithinReachIsACandidate) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<PredictedPath> paths;
  for (int k = 0; k < 60; ++k) {
    paths.push_back(wander(k, Vec3(6000 * u(rng), 6000 * u(rng), 600 + 200 * u(rng)), 100.0 + 20 * u(rng),
                           1 + static_cast<int>(120 * u(rng)), rng));
  }
  const SeparationMinima reach{90.0, 40.0};
  const PathIndex index(paths, reach);
  int near = 0, offered_far = 0;
  for (int q = 0; q < 20000; ++q) {
    // Half the queries close to a path's sample or between two, the rest anywhere.
    const PredictedPath& home = paths[static_cast<std::size_t>(u(rng) * static_cast<double>(paths.size()))];
    const double t = home.samples.front().t_s + static_cast<double>(home.samples.size() + 4) * u(rng) - 2.0;
    Vec3 p = q % 2 == 0 ? state_at(home.samples, t).position_m + Vec3(200 * u(rng) - 100, 200 * u(rng) - 100,
                                                                        100 * u(rng) - 50)
                        : Vec3(8000 * u(rng) - 1000, 8000 * u(rng) - 1000, 500 + 400 * u(rng));
    std::multiset<std::size_t> seen;
    index.any(p, t, [&](std::size_t k) {
      seen.insert(k);
      return false;
    });
    for (std::size_t k = 0; k < paths.size(); ++k) {
      EXPECT_LE(seen.count(k), 1u);
      const Trajectory& s = paths[k].samples;
      const bool in_span = t >= s.front().t_s && t <= s.back().t_s;
      const bool within = in_span && separation_lost(p, state_at(s, t).position_m, reach);
      if (within) {
        ++near;
        EXPECT_EQ(seen.count(k), 1u) << "query " << q << " path " << k;
      } else {
        offered_far += static_cast<int>(seen.count(k));
      }
    }
  }
  EXPECT_GT(near, 3000);
  // Candidates are few: a query sees little more than what is near it.
  EXPECT_LT(offered_far, 3 * near);
  // Outside the grid and with NaN nothing is offered; the search ends at the first true.
  EXPECT_FALSE(index.any(Vec3(1e7, 1e7, 600), 150.0, [](std::size_t) { return true; }));
  EXPECT_FALSE(index.any(Vec3(std::nan(""), 0, 600), 150.0, [](std::size_t) { return true; }));
  const Vec3 on = paths[0].samples.front().position_m;
  int calls = 0;
  EXPECT_TRUE(index.any(on, paths[0].samples.front().t_s, [&](std::size_t) { return ++calls > 0; }));
  EXPECT_EQ(calls, 1);
}

TEST(PathIndex, NoPathsNoCandidates) {
  const PathIndex index({}, SeparationMinima{});
  EXPECT_FALSE(index.any(Vec3::Zero(), 0.0, [](std::size_t) { return true; }));
}

}  // namespace
}  // namespace soarsim::planner
