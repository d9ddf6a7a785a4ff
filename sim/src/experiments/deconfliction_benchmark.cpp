#include "soarsim/sim/experiments/deconfliction_benchmark.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "soarsim/common/angles.hpp"
#include "soarsim/common/random.hpp"
#include "soarsim/common/statistics.hpp"
#include "soarsim/planner/conflict.hpp"
#include "soarsim/sim/run_output.hpp"
#include "soarsim/thermals/truth/thermal.hpp"

namespace soarsim::sim::experiments {
namespace {

namespace fs = std::filesystem;

/// One UAV of a generated case: where it starts, how, and its goal.
struct CaseUav {
  Vec2 start_m;
  double heading_rad = 0.0;
  double z_m = 0.0;
  Vec2 goal_m;
};

/// A case's draws: its UAVs and the believed thermals' centres.
struct CaseGeometry {
  std::vector<CaseUav> uavs;
  std::vector<Vec2> thermals_m;
};

/// The draws every kind starts with: the first UAV's heading and the altitude.
struct CommonDraws {
  const ConflictCaseDesign& design;
  double heading_rad = 0.0;
  double z_m = 0.0;
};

/// A UAV flying through `through` on heading, `before` metres before it and
/// `after` past it.
CaseUav leg(Vec2 through, double heading_rad, double z_m, double before_m, double after_m) {
  const Vec2 u(std::cos(heading_rad), std::sin(heading_rad));
  return {through - before_m * u, heading_rad, z_m, through + after_m * u};
}

CaseUav leg(const CommonDraws& d, double heading_rad, double z_m) {
  return leg(d.design.conflict_point_m, heading_rad, z_m, d.design.leg_m, d.design.leg_m);
}

// The kinds, each drawing in the order the checked-in cases were made with.

CaseGeometry head_on(const CommonDraws& d, RandomStream& rng) {
  const double offset_m = rng.uniform(-15.0, 15.0);
  const double z2 = d.z_m + rng.uniform(-5.0, 5.0);
  const Vec2 n(-std::sin(d.heading_rad), std::cos(d.heading_rad));
  const CaseUav opposite = leg(d.design.conflict_point_m + offset_m * n, d.heading_rad + kPi, z2,
                               d.design.leg_m, d.design.leg_m);
  return {{leg(d, d.heading_rad, d.z_m), opposite}, {}};
}

CaseGeometry crossing(const CommonDraws& d, RandomStream& rng) {
  const double angle = deg_to_rad(15.0 * (1 + static_cast<int>(rng.uniform_index(11))));  // 15..165
  const double z2 = d.z_m + rng.uniform(-10.0, 10.0);
  return {{leg(d, d.heading_rad, d.z_m), leg(d, d.heading_rad + angle, z2)}, {}};
}

CaseGeometry near_miss(const CommonDraws& d, RandomStream& rng) {
  const double angle = rng.uniform(0.3, 2.8);
  const double delay_m = rng.uniform(20.0, 45.0);  // passes the crossing this much later
  const CaseUav late = leg(d.design.conflict_point_m, d.heading_rad + angle, d.z_m,
                           d.design.leg_m + delay_m, d.design.leg_m - delay_m);
  return {{leg(d, d.heading_rad, d.z_m), late}, {}};
}

CaseGeometry altitude_offset(const CommonDraws& d, RandomStream& rng) {
  const double angle = rng.uniform(1.0, 2.6);
  const double z2 = d.z_m + rng.uniform(8.0, 22.0);
  return {{leg(d, d.heading_rad, d.z_m), leg(d, d.heading_rad + angle, z2)}, {}};
}

CaseGeometry converging(const CommonDraws& d, RandomStream& rng) {
  const int n = 3 + static_cast<int>(rng.uniform_index(3));  // 3 to 5
  const double radius_m = rng.uniform(800.0, 1000.0);
  const Vec2 c = d.design.conflict_point_m;
  CaseGeometry g;
  for (int k = 0; k < n; ++k) {
    const double a = d.heading_rad + kTwoPi * k / n;
    const Vec2 out(std::cos(a), std::sin(a));
    const double z = d.z_m + rng.uniform(-10.0, 10.0);
    g.uavs.push_back({c + radius_m * out, a + kPi, z, c - radius_m * out});
  }
  return g;
}

CaseGeometry near_thermal(const CommonDraws& d, RandomStream& rng) {
  const double angle = rng.uniform(1.0, 2.6);
  CaseGeometry g{{leg(d, d.heading_rad, d.z_m), leg(d, d.heading_rad + angle, d.z_m)}, {}};
  const double side = rng.uniform(-kPi, kPi);
  const double distance_m = rng.uniform(100.0, 250.0);
  g.thermals_m.push_back(d.design.conflict_point_m + distance_m * Vec2(std::cos(side), std::sin(side)));
  return g;
}

CaseGeometry draw_case(ConflictKind kind, const ConflictCaseDesign& design, RandomStream& rng) {
  CommonDraws d{design};
  d.heading_rad = rng.uniform(-kPi, kPi);
  d.z_m = rng.uniform(design.min_altitude_m, design.max_altitude_m);
  switch (kind) {
    case ConflictKind::head_on: return head_on(d, rng);
    case ConflictKind::crossing: return crossing(d, rng);
    case ConflictKind::near_miss: return near_miss(d, rng);
    case ConflictKind::altitude_offset: return altitude_offset(d, rng);
    case ConflictKind::converging: return converging(d, rng);
    case ConflictKind::near_thermal: return near_thermal(d, rng);
  }
  return {};
}

/// The case file: its UAVs, believed thermals of Table I strength and radius,
/// and a planner seed of its own.
std::string case_text(ConflictKind kind, int index, const CaseGeometry& g) {
  std::ostringstream y;
  y.precision(10);
  y << "# " << to_string(kind) << " (case " << index << ", made by soarsim make-rrt-cases)\nuavs:\n";
  for (std::size_t k = 0; k < g.uavs.size(); ++k) {
    const CaseUav& u = g.uavs[k];
    y << "  - {id: " << k << ", x_m: " << u.start_m.x() << ", y_m: " << u.start_m.y()
      << ", z_m: " << u.z_m << ", heading_rad: " << u.heading_rad << ", goal_x_m: " << u.goal_m.x()
      << ", goal_y_m: " << u.goal_m.y() << "}\n";
  }
  if (!g.thermals_m.empty()) {
    const thermals::truth::Thermal table_i;
    y << "thermals:\n";
    for (const Vec2& t : g.thermals_m) {
      y << "  - {x_m: " << t.x() << ", y_m: " << t.y() << ", peak_mps: " << table_i.peak_mps
        << ", radius_m: " << table_i.radius_m << "}\n";
    }
  }
  y << "planner: {seed: " << index + 1 << "}\n";
  return y.str();
}

std::string case_file_name(int index) {
  char name[64];
  std::snprintf(name, sizeof name, "case_%03d.yaml", index);
  return name;
}

/// Wall-clock seconds that f takes.
template <typename F>
double wall_seconds(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Flyable and separated, re-simulated: the same checks for every planner.
PlannerOutcome score(const planner::DeconflictionProblem& p, const std::vector<planner::Trajectory>& tr,
                     bool solved, double wall_s, const std::vector<double>& length_m,
                     const std::vector<double>& direct_m) {
  PlannerOutcome o;
  o.solved = solved;
  o.wall_s = wall_s;
  if (!solved) return o;
  o.flyable = std::all_of(tr.begin(), tr.end(),
                          [&](const planner::Trajectory& t) { return planner::check_flyable(t, p).flyable; });
  o.separated = !(planner::min_separation(tr, p.others, p.separation) < p.separation.horizontal_m);
  if (!length_m.empty()) {
    double overhead = 0.0;
    for (std::size_t k = 0; k < length_m.size(); ++k) overhead += (length_m[k] - direct_m[k]) / direct_m[k];
    o.path_overhead = overhead / static_cast<double>(length_m.size());
  }
  return o;
}

PlannerOutcome run_ours(ConflictCase c, planner::DeconflictionStrategy strategy) {
  c.params.strategy = strategy;
  planner::DeconflictionResult r;
  const double s = wall_seconds([&] { r = planner::deconflict(c.problem, c.params, c.seed); });
  return score(c.problem, r.trajectories, r.status == planner::DeconflictionStatus::solved, s,
               r.path_length_m, r.direct_length_m);
}

PlannerOutcome run_baseline(const ConflictCase& c, const DeconflictionBenchmarkParams& params) {
  planner::BaselineResult b;
  const double s = wall_seconds([&] {
    b = planner::baseline_rrtstar(c.problem, params.baseline_iterations, params.baseline_time_bound_factor);
  });
  std::vector<double> length_m, direct_m;
  for (const planner::Trajectory& t : b.trajectories) {
    double l = 0.0;
    for (std::size_t i = 1; i < t.size(); ++i) l += horizontal(t[i].position_m - t[i - 1].position_m).norm();
    length_m.push_back(l);
  }
  for (const planner::DeconflictionUav& u : c.problem.uavs) {
    direct_m.push_back((horizontal(u.start.position_m) - u.goal_m).norm());
  }
  return score(c.problem, b.trajectories, b.solved, s, length_m, direct_m);
}

double rate(int count, int cases) { return cases ? double(count) / cases : 0.0; }

nlohmann::json to_json(const PlannerStatistics& s) {
  return {{"cases", s.cases},
          {"success_rate", s.success_rate},
          {"flyable_rate", s.flyable_rate},
          {"separation_rate", s.separation_rate},
          {"mean_s", s.mean_wall_s},
          {"std_s", s.std_wall_s},
          {"median_s", s.median_wall_s},
          {"p95_s", s.p95_wall_s},
          {"mean_overhead", s.mean_overhead}};
}

}  // namespace

std::string_view to_string(ConflictKind kind) {
  switch (kind) {
    case ConflictKind::head_on: return "head-on";
    case ConflictKind::crossing: return "crossing";
    case ConflictKind::near_miss: return "near-miss";
    case ConflictKind::altitude_offset: return "altitude-offset";
    case ConflictKind::converging: return "converging";
    case ConflictKind::near_thermal: return "near-thermal";
  }
  return "unknown";
}

bool direct_paths_conflict(const ConflictCase& conflict, double horizon_s) {
  std::vector<planner::PredictedPath> direct;
  for (const planner::DeconflictionUav& u : conflict.problem.uavs) {
    planner::FlightPlan plan;
    plan.waypoints = {planner::Waypoint{}, planner::Waypoint{}};
    plan.waypoints[0].kind = planner::WaypointKind::start;
    plan.waypoints[1].kind = planner::WaypointKind::poi;
    plan.waypoints[1].position_m = Vec3(u.goal_m.x(), u.goal_m.y(), 0.0);
    const planner::UavReport report{u.id, u.start.t_s, u.start.position_m, u.start.heading_rad, true};
    direct.push_back(planner::predict_path(report, plan, conflict.problem.glider, planner::GuidanceParams{}, horizon_s,
                                           conflict.params.check_step_s));
  }
  return !planner::find_conflicts(direct, conflict.problem.separation).empty();
}

std::vector<GeneratedCase> generate_conflict_cases(const ConflictCaseDesign& design) {
  RandomStream rng(design.seed, "rrt.cases");
  std::vector<GeneratedCase> cases;
  while (static_cast<int>(cases.size()) < design.count) {
    const int index = static_cast<int>(cases.size());
    const auto kind = static_cast<ConflictKind>(index % kConflictKinds);
    std::string text = case_text(kind, index, draw_case(kind, design, rng));
    // Keep only real conflicts: otherwise this case is drawn again.
    if (!direct_paths_conflict(parse_conflict_case("generated", text), design.direct_horizon_s)) continue;
    cases.push_back({index, kind, case_file_name(index), std::move(text)});
  }
  return cases;
}

void write_conflict_cases(std::span<const GeneratedCase> cases, const std::string& folder) {
  fs::create_directories(folder);
  for (const GeneratedCase& c : cases) {
    write_atomically((fs::path(folder) / c.file_name).string(), [&](const std::string& temporary) {
      std::ofstream f(temporary);
      f << c.text;
      if (!f) throw std::runtime_error("cannot write " + temporary);
    });
  }
}

std::vector<std::string> conflict_case_files(const std::string& dir, int limit) {
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  if (limit > 0 && static_cast<std::size_t>(limit) < files.size()) files.resize(static_cast<std::size_t>(limit));
  return files;
}

CaseRecord benchmark_case(const ConflictCase& conflict, const DeconflictionBenchmarkParams& params) {
  CaseRecord r;
  r.file = conflict.file;
  r.sequential = run_ours(conflict, planner::DeconflictionStrategy::sequential);
  r.joint = run_ours(conflict, planner::DeconflictionStrategy::joint);
  r.baseline = run_baseline(conflict, params);
  return r;
}

std::vector<CaseRecord> run_deconfliction_benchmark(const DeconflictionBenchmarkParams& params) {
  std::vector<CaseRecord> records;
  for (const std::string& file : conflict_case_files(params.dir, params.cases)) {
    records.push_back(benchmark_case(load_conflict_case(file), params));
  }
  return records;
}

PlannerStatistics planner_statistics(std::span<const CaseRecord> records,
                                     PlannerOutcome CaseRecord::*planner) {
  PlannerStatistics s;
  std::vector<double> wall_s, overhead;
  for (const CaseRecord& record : records) {
    const PlannerOutcome& o = record.*planner;
    ++s.cases;
    s.solved += o.solved;
    s.flyable += o.flyable;
    s.separated += o.separated;
    wall_s.push_back(o.wall_s);
    if (o.path_overhead) overhead.push_back(*o.path_overhead);
  }
  s.success_rate = rate(s.solved, s.cases);
  s.flyable_rate = rate(s.flyable, s.cases);
  s.separation_rate = rate(s.separated, s.cases);
  if (!wall_s.empty()) {
    s.mean_wall_s = mean(wall_s);
    s.median_wall_s = quantile(wall_s, 0.5);
    s.p95_wall_s = quantile(wall_s, 0.95);
  }
  if (wall_s.size() > 1) s.std_wall_s = sample_standard_deviation(wall_s);
  if (!overhead.empty()) s.mean_overhead = mean(overhead);
  return s;
}

DeconflictionStatistics deconfliction_statistics(std::span<const CaseRecord> records) {
  return {planner_statistics(records, &CaseRecord::sequential),
          planner_statistics(records, &CaseRecord::joint),
          planner_statistics(records, &CaseRecord::baseline)};
}

nlohmann::json to_json(const DeconflictionStatistics& s) {
  return {{"ours_sequential", to_json(s.sequential)},
          {"ours_joint", to_json(s.joint)},
          {"baseline_rrtstar", to_json(s.baseline)}};
}

std::string deconfliction_markdown_table(const DeconflictionStatistics& s) {
  std::string m =
      "| planner | success | flyable | separated | mean_s | std_s | median_s | p95_s | overhead |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [name, x] : {std::pair{"ours_sequential", &s.sequential},
                                std::pair{"ours_joint", &s.joint},
                                std::pair{"baseline_rrtstar", &s.baseline}}) {
    char line[256];
    std::snprintf(line, sizeof line, "| %s | %.2f | %.2f | %.2f | %.4f | %.4f | %.4f | %.4f | %.1f %% |\n",
                  name, x->success_rate, x->flyable_rate, x->separation_rate, x->mean_wall_s,
                  x->std_wall_s, x->median_wall_s, x->p95_wall_s, 100.0 * x->mean_overhead);
    m += line;
  }
  return m;
}

}  // namespace soarsim::sim::experiments
