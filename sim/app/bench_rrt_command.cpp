// soarsim make-rrt-cases --out DIR [--count N] [--seed S]
// soarsim bench-rrt [--cases N] [--dir DIR] [--json] [--baseline-iterations N]
//
// The deconfliction benchmark: conflict cases generated from a seed (head-on,
// crossings at many angles, near-misses, altitude offsets, 3 to 5 UAVs
// converging, conflicts near thermals) and kept under scenarios/rrt_cases/; our
// planner with both strategies and, as the baseline, the paper's formulation
// (vanilla OMPL RRTstar on the joint space), every output checked the same way:
// flyable (speed, turn rate, sink), separation kept (re-simulated every 0.25 s).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "commands.hpp"
#include "soarsim/common/angles.hpp"
#include "soarsim/common/random.hpp"
#include "soarsim/planner/ompl_seed.hpp"
#include "soarsim/sim/conflict_case.hpp"
#include "soarsim/sim/run_output.hpp"

namespace soarsim::app {
namespace {

namespace fs = std::filesystem;

struct MakeCasesOptions {
  std::string out = "scenarios/rrt_cases";
  int count = 120;
  std::uint64_t seed = 1;
};

struct BenchRrtOptions {
  int cases = 0;  // 0: all
  std::string dir = "scenarios/rrt_cases";
  bool json = false;
  int baseline_iterations = 3000;
};

/// OMPL's seed for bench-rrt: the baseline's samples.
constexpr std::uint64_t kBenchRrtOmplSeed = 1;

struct Start {
  Vec2 p;
  double heading;
  double z;
  Vec2 goal;
};

/// A UAV flying through `through` on heading, 1 km before and after it.
Start leg(Vec2 through, double heading, double z, double before = 1000.0, double after = 1000.0) {
  const Vec2 u(std::cos(heading), std::sin(heading));
  return {through - before * u, heading, z, through + after * u};
}

std::string case_yaml(const std::string& kind, int index, const std::vector<Start>& uavs,
                      const std::vector<Vec2>& thermals) {
  std::ostringstream y;
  y.precision(10);
  y << "# " << kind << " (case " << index << ", made by soarsim make-rrt-cases)\nuavs:\n";
  for (std::size_t k = 0; k < uavs.size(); ++k) {
    y << "  - {id: " << k << ", x_m: " << uavs[k].p.x() << ", y_m: " << uavs[k].p.y()
      << ", z_m: " << uavs[k].z << ", heading_rad: " << uavs[k].heading
      << ", goal_x_m: " << uavs[k].goal.x() << ", goal_y_m: " << uavs[k].goal.y() << "}\n";
  }
  if (!thermals.empty()) {
    y << "thermals:\n";
    for (const Vec2& t : thermals) {
      y << "  - {x_m: " << t.x() << ", y_m: " << t.y() << ", peak_mps: 3, radius_m: 80}\n";
    }
  }
  y << "planner: {seed: " << index + 1 << "}\n";
  return y.str();
}

int make_cases(const MakeCasesOptions& o) {
  RandomStream rng(o.seed, "rrt.cases");
  const char* kinds[] = {"head-on", "crossing", "near-miss", "altitude-offset", "converging",
                         "near-thermal"};
  fs::create_directories(o.out);
  const Vec2 c(1500.0, 1500.0);
  for (int i = 0; i < o.count; ++i) {
    const std::string kind = kinds[i % 6];
    const double h = rng.uniform(-kPi, kPi);
    const double z = rng.uniform(250.0, 600.0);
    std::vector<Start> uavs;
    std::vector<Vec2> thermals;
    if (kind == "head-on") {
      const double offset = rng.uniform(-15.0, 15.0);
      const Vec2 n(-std::sin(h), std::cos(h));
      uavs = {leg(c, h, z), leg(c + offset * n, h + kPi, z + rng.uniform(-5.0, 5.0))};
    } else if (kind == "crossing") {
      const double angle = deg_to_rad(15.0 * (1 + static_cast<int>(rng.uniform_index(11))));  // 15..165
      uavs = {leg(c, h, z), leg(c, h + angle, z + rng.uniform(-10.0, 10.0))};
    } else if (kind == "near-miss") {
      const double angle = rng.uniform(0.3, 2.8);
      const double delay_m = rng.uniform(20.0, 45.0);  // passes the crossing this much later
      uavs = {leg(c, h, z), leg(c, h + angle, z, 1000.0 + delay_m, 1000.0 - delay_m)};
    } else if (kind == "altitude-offset") {
      const double angle = rng.uniform(1.0, 2.6);
      uavs = {leg(c, h, z), leg(c, h + angle, z + rng.uniform(8.0, 22.0))};
    } else if (kind == "converging") {
      const int n = 3 + static_cast<int>(rng.uniform_index(3));  // 3 to 5
      const double radius = rng.uniform(800.0, 1000.0);
      for (int k = 0; k < n; ++k) {
        const double a = h + kTwoPi * k / n;
        const Vec2 p = c + radius * Vec2(std::cos(a), std::sin(a));
        uavs.push_back({p, a + kPi, z + rng.uniform(-10.0, 10.0), c - radius * Vec2(std::cos(a), std::sin(a))});
      }
    } else {  // near-thermal: a believed thermal beside the crossing
      const double angle = rng.uniform(1.0, 2.6);
      uavs = {leg(c, h, z), leg(c, h + angle, z)};
      const double side = rng.uniform(-kPi, kPi);
      thermals.push_back(c + rng.uniform(100.0, 250.0) * Vec2(std::cos(side), std::sin(side)));
    }
    // Keep only real conflicts: the UAVs' direct paths must lose separation.
    const std::string text = case_yaml(kind, i, uavs, thermals);
    const sim::ConflictCase generated = sim::parse_conflict_case("generated", text);
    std::vector<planner::PredictedPath> direct;
    for (const auto& u : generated.problem.uavs) {
      planner::FlightPlan plan;
      planner::Waypoint w;
      w.kind = planner::WaypointKind::poi;
      w.position_m = Vec3(u.goal_m.x(), u.goal_m.y(), 0.0);
      plan.waypoints = {planner::Waypoint{}, w};
      plan.waypoints[0].kind = planner::WaypointKind::start;
      direct.push_back(planner::predict_path(
          planner::UavReport{u.id, u.start.t_s, u.start.position_m, u.start.heading_rad, true}, plan,
          generated.problem.glider, 200.0, 0.25));
    }
    if (planner::find_conflicts(direct, generated.problem.separation).empty()) {
      --i;  // no conflict: draw this case again
      continue;
    }
    char name[64];
    std::snprintf(name, sizeof name, "case_%03d.yaml", i);
    const std::string path = (fs::path(o.out) / name).string();
    sim::write_atomically(path, [&](const std::string& tmp) { std::ofstream(tmp) << text; });
  }
  std::cout << "wrote " << o.count << " cases to " << o.out << "\n";
  return kExitOk;
}

struct Stats {
  int cases = 0, solved = 0, flyable = 0, separated = 0;
  std::vector<double> seconds, overhead;
  nlohmann::json to_json() const {
    std::vector<double> s = seconds;
    std::sort(s.begin(), s.end());
    const auto q = [&](double f) {
      return s.empty() ? 0.0 : s[std::min(s.size() - 1, static_cast<std::size_t>(f * static_cast<double>(s.size())))];
    };
    double mean = 0.0, var = 0.0;
    for (double v : s) mean += v;
    mean = s.empty() ? 0.0 : mean / static_cast<double>(s.size());
    for (double v : s) var += (v - mean) * (v - mean);
    double over = 0.0;
    for (double v : overhead) over += v;
    return {{"cases", cases},
            {"success_rate", cases ? double(solved) / cases : 0.0},
            {"flyable_rate", cases ? double(flyable) / cases : 0.0},
            {"separation_rate", cases ? double(separated) / cases : 0.0},
            {"mean_s", mean},
            {"std_s", s.size() > 1 ? std::sqrt(var / static_cast<double>(s.size() - 1)) : 0.0},
            {"median_s", q(0.5)},
            {"p95_s", q(0.95)},
            {"mean_overhead", overhead.empty() ? 0.0 : over / static_cast<double>(overhead.size())}};
  }
};

/// Flyable and separated, re-simulated: the same checks for every planner.
void score(const planner::DeconflictionProblem& p, const std::vector<planner::Trajectory>& tr,
           bool solved, double seconds, const std::vector<double>& length,
           const std::vector<double>& direct, Stats& stats) {
  ++stats.cases;
  stats.seconds.push_back(seconds);
  if (!solved) return;
  ++stats.solved;
  bool flyable = true;
  for (const auto& t : tr) flyable = flyable && planner::check_flyable(t, p).flyable;
  stats.flyable += flyable;
  const double sep = planner::min_separation(tr, p.others, p.separation);
  stats.separated += !(sep < p.separation.horizontal_m);
  double over = 0.0;
  for (std::size_t k = 0; k < length.size(); ++k) over += (length[k] - direct[k]) / direct[k];
  if (!length.empty()) stats.overhead.push_back(over / static_cast<double>(length.size()));
}

int bench_rrt(const BenchRrtOptions& o) {
  // Every case has its own planner seed; OMPL's, which the baseline draws from, is
  // the benchmark's (as before seed_ompl existed: 1).
  planner::seed_ompl(kBenchRrtOmplSeed);
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(o.dir)) {
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  if (o.cases > 0 && static_cast<std::size_t>(o.cases) < files.size()) files.resize(static_cast<std::size_t>(o.cases));
  Stats sequential, joint, baseline;
  for (const fs::path& f : files) {
    sim::ConflictCase c = sim::load_conflict_case(f.string());
    for (auto [strategy, stats] : {std::pair{planner::DeconflictionStrategy::sequential, &sequential},
                                   std::pair{planner::DeconflictionStrategy::joint, &joint}}) {
      c.params.strategy = strategy;
      const auto start = std::chrono::steady_clock::now();
      const planner::DeconflictionResult r = planner::deconflict(c.problem, c.params, c.seed);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      score(c.problem, r.trajectories, r.status == planner::DeconflictionStatus::solved, s,
            r.path_length_m, r.direct_length_m, *stats);
    }
    const auto start = std::chrono::steady_clock::now();
    const planner::BaselineResult b = planner::baseline_rrtstar(c.problem, o.baseline_iterations, 2.0);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::vector<double> length, direct;
    for (const auto& t : b.trajectories) {
      double l = 0.0;
      for (std::size_t i = 1; i < t.size(); ++i) l += horizontal(t[i].position_m - t[i - 1].position_m).norm();
      length.push_back(l);
    }
    for (std::size_t k = 0; k < c.problem.uavs.size(); ++k) {
      direct.push_back((horizontal(c.problem.uavs[k].start.position_m) - c.problem.uavs[k].goal_m).norm());
    }
    score(c.problem, b.trajectories, b.solved, s, length, direct, baseline);
  }
  const nlohmann::json j{{"ours_sequential", sequential.to_json()},
                         {"ours_joint", joint.to_json()},
                         {"baseline_rrtstar", baseline.to_json()}};
  if (o.json) {
    std::cout << j.dump() << "\n";
    return kExitOk;
  }
  std::cout << "soarsim bench-rrt: " << files.size() << " cases from " << o.dir << "\n\n"
            << "| planner | success | flyable | separated | mean_s | std_s | median_s | p95_s | overhead |\n"
            << "|---|---|---|---|---|---|---|---|---|\n";
  for (const char* key : {"ours_sequential", "ours_joint", "baseline_rrtstar"}) {
    const auto& x = j[key];
    char line[256];
    std::snprintf(line, sizeof line, "| %s | %.2f | %.2f | %.2f | %.4f | %.4f | %.4f | %.4f | %.1f %% |\n",
                  key, x["success_rate"].get<double>(), x["flyable_rate"].get<double>(),
                  x["separation_rate"].get<double>(), x["mean_s"].get<double>(),
                  x["std_s"].get<double>(), x["median_s"].get<double>(), x["p95_s"].get<double>(),
                  100.0 * x["mean_overhead"].get<double>());
    std::cout << line;
  }
  return kExitOk;
}

}  // namespace

Command add_make_rrt_cases_command(CLI::App& app) {
  auto options = std::make_shared<MakeCasesOptions>();
  CLI::App* cmd = app.add_subcommand("make-rrt-cases", "Generate the deconfliction benchmark's conflict cases.");
  cmd->add_option("--out", options->out, "Folder (default scenarios/rrt_cases)");
  cmd->add_option("--count", options->count, "Number of cases (default 120)")->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", options->seed, "Seed (default 1)");
  return [options] {
    planner::seed_ompl(options->seed);  // conflict prediction only today; seeded like every command that plans
    return make_cases(*options);
  };
}

Command add_bench_rrt_command(CLI::App& app) {
  auto options = std::make_shared<BenchRrtOptions>();
  CLI::App* cmd = app.add_subcommand("bench-rrt", "Benchmark the deconfliction planners on the conflict cases.");
  cmd->add_option("--cases", options->cases, "Use the first N cases (default all)")->check(CLI::Range(1, 100000));
  cmd->add_option("--dir", options->dir, "Folder of cases (default scenarios/rrt_cases)");
  cmd->add_flag("--json", options->json, "Print the results as one JSON object");
  cmd->add_option("--baseline-iterations", options->baseline_iterations,
                  "RRTstar iterations per case for the baseline (default 3000)")
      ->check(CLI::Range(1, 10000000));
  return [options] { return bench_rrt(*options); };
}

}  // namespace soarsim::app
