// Thermal-field speed: samples per second with 20 thermals (target: at least
// 50 million a second), and the time to make a 2 km x 2 km wind map at 10 m cells.

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "soarsim/common/random.hpp"
#include "soarsim/thermals/truth/field.hpp"
#include "soarsim/thermals/truth/generator.hpp"

namespace {

using namespace soarsim;
using namespace soarsim::thermals::truth;

/// The paper's wind map with 20 thermals on 2 km x 2 km (Table I noise and drift).
ThermalField twenty_thermals() {
  FieldParams p;
  p.min_separation_m = 300.0;
  GeneratorParams g;
  g.count = 20;
  RandomStream rng(1, "thermals.generator");
  IdSource<ThermalId> ids;
  ThermalField f(p, generate_thermals(p, g, {}, rng, ids), 1);
  f.advance_to(100.0);
  return f;
}

struct Point {
  double x, y, z, t;
};

std::vector<Point> points(const ThermalField& f, bool inside_thermals) {
  RandomStream rng(2, "bench.points");
  std::vector<Point> pts;
  for (int i = 0; i < 4096; ++i) {
    Point p{rng.uniform(0, 2000), rng.uniform(0, 2000), rng.uniform(100, 900),
            100.0 + rng.uniform(0, 0.1)};
    if (inside_thermals) {
      const Thermal& th = f.living()[static_cast<std::size_t>(i) % f.living().size()];
      const Vec2 c = th.centre_at(p.t);
      p.x = c.x() + rng.uniform(-60, 60);
      p.y = c.y() + rng.uniform(-60, 60);
    }
    pts.push_back(p);
  }
  return pts;
}

void sample_loop(benchmark::State& state, const ThermalField& f, const std::vector<Point>& pts) {
  std::size_t i = 0;
  double sum = 0.0;
  for (auto _ : state) {
    const Point& p = pts[i++ & 4095];
    sum += f.sample(p.x, p.y, p.z, p.t).w_mps;
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
}

void BM_FieldSample_Uniform(benchmark::State& state) {
  const ThermalField f = twenty_thermals();
  sample_loop(state, f, points(f, false));
}
BENCHMARK(BM_FieldSample_Uniform);

void BM_FieldSample_InsideThermals(benchmark::State& state) {
  const ThermalField f = twenty_thermals();
  sample_loop(state, f, points(f, true));
}
BENCHMARK(BM_FieldSample_InsideThermals);

void BM_FieldSample_AlongGliderPaths(benchmark::State& state) {
  // What the engine asks: points 1.4 m apart (13.89 m/s, 0.1 s) along straight
  // legs that cross the area, thermals included.
  const ThermalField f = twenty_thermals();
  RandomStream rng(3, "bench.paths");
  std::vector<Point> pts;
  while (pts.size() < 4096) {
    const double heading = rng.uniform(-3.14159, 3.14159);
    double x = rng.uniform(0, 2000), y = rng.uniform(0, 2000);
    for (int k = 0; k < 256; ++k) {
      pts.push_back({x, y, 400.0, 100.0 + 0.0001 * k});
      x += 1.389 * std::cos(heading);
      y += 1.389 * std::sin(heading);
    }
  }
  sample_loop(state, f, pts);
}
BENCHMARK(BM_FieldSample_AlongGliderPaths);

void BM_WindMap_2km_10m(benchmark::State& state) {
  const ThermalField f = twenty_thermals();
  for (auto _ : state) {
    const WindMap m = f.wind_map(100.0, 300.0);
    benchmark::DoNotOptimize(m.w_mps.data());
  }
}
BENCHMARK(BM_WindMap_2km_10m)->Unit(benchmark::kMillisecond);

}  // namespace

namespace {
void BM_FieldNoiseOnly(benchmark::State& state) {
  const ThermalField f = twenty_thermals();
  const std::vector<Point> pts = points(f, false);
  std::size_t i = 0;
  double sum = 0.0;
  for (auto _ : state) {
    const Point& p = pts[i++ & 4095];
    sum += f.noise_mps(p.x, p.y, p.t);
  }
  benchmark::DoNotOptimize(sum);
}
BENCHMARK(BM_FieldNoiseOnly);
}  // namespace
