// Local Path Planner time per call, with the paper's sizes: 50 PoIs, thermal
// points of 5 thermals seen once, 17 identified thermals, and 4 other UAVs whose
// points and climb slots it must respect; each call is a propose and a commit
// (Point Assigner and Thermal Manager checks included), from a random state
// (position, altitude 100 to 900 m), so that some calls must chain climbs.
// Reports the median and p99 per call (target: p99 at most 20 us).

#include <benchmark/benchmark.h>

#include <chrono>
#include <vector>

#include "soarsim/common/random.hpp"
#include "soarsim/common/statistics.hpp"
#include "soarsim/planner/cooperative_planner.hpp"

namespace {

using namespace soarsim;
using namespace soarsim::planner;

struct PlannerWorld {
  MissionPoints points;
  std::vector<BelievedThermal> thermals;
  PointAssigner assigner{5.0};
  ThermalAccess access;

  PlannerWorld() {
    RandomStream rng(1, "bench.planner");
    for (int i = 0; i < 50; ++i) points.add_poi(Vec2(rng.uniform(100, 1900), rng.uniform(100, 1900)));
    for (int i = 0; i < 22; ++i) {
      BelievedThermal t;
      t.id = ThermalId{i};
      t.identified = i < 17;
      t.passes = t.identified ? 2 : 1;
      t.expires_s = 1e9;
      t.strength_mps = 3.0;
      t.radius_m = 80.0;
      t.reference_centre_m = Vec2(rng.uniform(100, 1900), rng.uniform(100, 1900));
      t.drift_mps = Vec2(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5));
      t.last_observed_s = 0.0;
      thermals.push_back(t);
      if (!t.identified) {
        const Vec2 c = t.reference_centre_m;
        points.add_thermal_points(t.id, {c + Vec2(0, 150), c, c - Vec2(0, 150)}, Vec2::Zero(), UavId::none(), 0.0);
      }
    }
    // Four other UAVs hold points and climb slots.
    for (int u = 1; u <= 4; ++u) {
      const std::vector<Proposal> held = {{UavId{u}, PointId{u * 7}, 40.0 + u}};
      assigner.offer(held);
      ClimbSlot s;
      s.uav = UavId{u};
      s.thermal = ThermalId{u};
      s.entry_s = 10.0 * u;
      s.entry_z_m = 200.0 + 50.0 * u;
      s.top_m = 1000.0;
      access.set(UavId{u}, {s});
    }
  }
};

void BM_LocalPathPlanner(benchmark::State& state) {
  const PlannerWorld world;
  const CooperativePlanner planner(LocalPathPlanner(LocalPlannerParams{}, GlidePerformance{}));
  RandomStream rng(2, "bench.states");
  std::vector<double> us;
  std::int64_t nodes = 0;
  for (auto _ : state) {
    PointAssigner assigner = world.assigner;  // a fresh copy: each call commits
    ThermalAccess access = world.access;
    PlannerView v;
    v.now_s = 60.0;
    v.self = UavReport{UavId{0}, 60.0,
                       Vec3(rng.uniform(0, 2000), rng.uniform(0, 2000), rng.uniform(100, 900)), 0.0,
                       true};
    v.points = world.points.all();
    v.thermals = world.thermals;
    v.assigner = &assigner;
    v.access = &access;
    v.team_size = 5;
    const auto start = std::chrono::steady_clock::now();
    LocalPlan proposal = planner.propose(v);
    nodes += proposal.nodes;
    Commitment c = planner.commit(v, std::move(proposal), assigner, access);
    const auto end = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(c.plan.plan.waypoints.data());
    us.push_back(std::chrono::duration<double, std::micro>(end - start).count());
  }
  // Wall-clock microseconds per call; quantiles as everywhere (common/statistics.hpp).
  state.counters["median_us"] = median(us);
  state.counters["p99_us"] = quantile(us, 0.99);
  state.counters["nodes_per_call"] = static_cast<double>(nodes) / static_cast<double>(us.size());
}
BENCHMARK(BM_LocalPathPlanner)->Iterations(20000);

}  // namespace
