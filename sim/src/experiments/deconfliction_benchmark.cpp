#include "soarsim/sim/experiments/deconfliction_benchmark.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "soarsim/common/enum_names.hpp"
#include "soarsim/common/parallel.hpp"
#include "soarsim/common/statistics.hpp"
#include "soarsim/planner/paper_rrtstar.hpp"

namespace soarsim::sim::experiments {
namespace {

namespace fs = std::filesystem;

/// Wall-clock seconds that f takes.
template <typename F>
double wall_seconds(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double horizontal_length_m(const planner::Trajectory& t) {
  double l = 0.0;
  for (std::size_t i = 1; i < t.size(); ++i) l += horizontal(t[i].position_m - t[i - 1].position_m).norm();
  return l;
}

/// Above the minimum altitude throughout, and inside the area if it starts there.
bool within_limits(const planner::Trajectory& t, const planner::DeconflictionProblem& p) {
  if (t.empty()) return false;
  const bool bounded = p.area && p.area->contains(horizontal(t.front().position_m));
  return std::all_of(t.begin(), t.end(), [&](const planner::TimedState& s) {
    return s.position_m.z() >= p.glider.min_altitude_m && (!bounded || p.area->contains(horizontal(s.position_m)));
  });
}

/// The improvement budget the algorithm reads.
int& improve_budget(planner::DeconflictionParams& params, planner::DeconflictionAlgorithm algorithm) {
  return algorithm == planner::DeconflictionAlgorithm::rrt_star ? params.rrt_star_improve_iterations
                                                                : params.improve_iterations;
}

PlannerRun run_ours(ConflictCase c, planner::DeconflictionStrategy strategy, planner::DeconflictionAlgorithm algorithm,
                    int improve_iterations, bool roundabout) {
  c.params.strategy = strategy;
  c.params.algorithm = algorithm;
  c.params.roundabout = roundabout;
  if (improve_iterations >= 0) {
    improve_budget(c.params, algorithm) = improve_iterations;
    c.params.rrt_star_stall_iterations = 0;  // the whole budget: what further iterations buy
  }
  const planner::DeconflictionResult r = planner::deconflict(c.problem, c.params, c.seed);
  return {r.status == planner::DeconflictionStatus::solved, r.trajectories, r.iterations, r.progress, {}, {}};
}

PlannerRun run_paper(const ConflictCase& c, planner::PaperRrtStarParams params) {
  params.seed = c.seed;  // the case's own random numbers, as ours
  planner::PaperRrtStarResult r = planner::paper_rrtstar(c.problem, params);
  PlannerRun run{r.solved, std::move(r.trajectories), r.iterations, {}, {}, {}};
  char text[320];
  if (!r.solved) {
    std::snprintf(text, sizeof text,
                  "no path for UAV %zu (planned %zu of %zu) within %lld iterations; edges refused: %lld below the "
                  "minimum altitude, %lld outside the area, %lld losing separation",
                  r.unsolved_uav, r.unsolved_uav, c.problem.uavs.size(), static_cast<long long>(params.iterations),
                  static_cast<long long>(r.rejected.below_minimum), static_cast<long long>(r.rejected.outside_area),
                  static_cast<long long>(r.rejected.separation));
    run.why_unsolved = text;
  } else if (r.stale_edges > 0) {
    std::snprintf(text, sizeof text, "%d edges kept times from before a rewire (worst %.2f s)", r.stale_edges,
                  r.worst_timing_error_s);
    run.remark = text;
  }
  return run;
}

/// improve_iterations < 0: the case's own; otherwise that many, and no stall rule.
BenchmarkPlanner ours(std::string name, planner::DeconflictionStrategy strategy,
                      planner::DeconflictionAlgorithm algorithm, int improve_iterations = -1, bool roundabout = true) {
  const std::string s(name_of(strategy)), a(name_of(algorithm));
  std::vector<std::pair<std::string, std::string>> settings{{"strategy", s}, {"algorithm", a}};
  if (algorithm == planner::DeconflictionAlgorithm::rrt_star) settings.emplace_back("roundabout", roundabout ? "true" : "false");
  if (improve_iterations >= 0) {
    if (algorithm == planner::DeconflictionAlgorithm::rrt_star) settings.emplace_back("rrt_star_stall_iterations", "0");
    settings.emplace_back(algorithm == planner::DeconflictionAlgorithm::rrt_star ? "rrt_star_improve_iterations"
                                                                                 : "improve_iterations",
                          std::to_string(improve_iterations));
  }
  return {std::move(name), std::move(settings), [strategy, algorithm, improve_iterations, roundabout](const ConflictCase& c) {
            return run_ours(c, strategy, algorithm, improve_iterations, roundabout);
          }};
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
          {"mean_overhead", s.mean_overhead},
          {"mean_iterations", s.mean_iterations}};
}

nlohmann::json to_json(const ClassStatistics& c) {
  nlohmann::json j = nlohmann::json::object();
  for (const PlannerStatistics& p : c.planners) j[p.planner] = to_json(p);
  return j;
}

/// "2.5 %", or "-" when nothing was measured.
std::string percent(double fraction, bool measured, const char* format) {
  if (!measured) return "-";
  char text[64];
  std::snprintf(text, sizeof text, format, 100.0 * fraction);
  return text;
}

std::string table_row(const std::string& lead, const PlannerStatistics& x) {
  char line[512];
  std::snprintf(line, sizeof line, "| %s%s | %d | %.2f | %.2f | %.2f | %.4f | %.4f | %.4f | %.4f | %s | %.0f |\n",
                lead.c_str(), x.planner.c_str(), x.cases, x.success_rate, x.flyable_rate, x.separation_rate,
                x.mean_wall_s, x.std_wall_s, x.median_wall_s, x.p95_wall_s,
                percent(x.mean_overhead, x.solved > 0, "%.1f %%").c_str(), x.mean_iterations);
  return line;
}

constexpr const char* kColumns = "planner | cases | success | flyable | separated | mean_s | std_s | median_s | p95_s | overhead | iterations |\n";
constexpr const char* kRule = "---|---|---|---|---|---|---|---|---|---|---|\n";

/// The plan's length after `iterations` past the first solution.
double length_after(const std::vector<planner::AnytimePoint>& progress, std::int64_t iterations) {
  const std::int64_t until = progress.front().iterations + iterations;
  double length_m = progress.front().length_m;
  for (const planner::AnytimePoint& p : progress) {
    if (p.iterations <= until) length_m = p.length_m;
  }
  return length_m;
}

}  // namespace

std::vector<BenchmarkPlanner> benchmark_planners(const DeconflictionBenchmarkParams& params) {
  using planner::DeconflictionAlgorithm;
  using planner::DeconflictionStrategy;
  planner::PaperRrtStarParams paper;
  paper.iterations = params.baseline_iterations;
  paper.time_budget_s = params.baseline_time_s;
  return {
      ours("ours_rrt_star", DeconflictionStrategy::sequential, DeconflictionAlgorithm::rrt_star),
      ours("ours_rrt_star_in_turn", DeconflictionStrategy::sequential, DeconflictionAlgorithm::rrt_star, -1, false),
      ours("ours_rrt_shortcut", DeconflictionStrategy::sequential, DeconflictionAlgorithm::rrt_shortcut),
      ours("ours_joint", DeconflictionStrategy::joint, DeconflictionAlgorithm::rrt_shortcut),
      ours(std::string(kAnytimePlanner), DeconflictionStrategy::sequential, DeconflictionAlgorithm::rrt_star,
           kAnytimeImproveIterations, false),
      {"paper_rrtstar",
       {{"iterations_per_uav", std::to_string(paper.iterations)},
        {"time_budget_per_uav_s", std::to_string(paper.time_budget_s)}},
       [paper](const ConflictCase& c) { return run_paper(c, paper); }},
  };
}

std::vector<double> direct_lengths_m(const ConflictCase& conflict) {
  std::vector<double> lengths;
  for (const planner::DeconflictionUav& u : conflict.problem.uavs) {
    const planner::Trajectory path = predict_direct_path(u, conflict.problem, conflict.params).samples;
    double l = 0.0;
    for (std::size_t i = 1; i < path.size(); ++i) {
      l += horizontal(path[i].position_m - path[i - 1].position_m).norm();
      if ((horizontal(path[i].position_m) - u.goal_m).norm() <= conflict.problem.goal_radius_m) break;
    }
    lengths.push_back(l);
  }
  return lengths;
}

/// Why a solved plan is not good, from the checks: the first trajectory that is
/// not flyable and which limit it breaks; the closest approach if separation is
/// lost; with the planner's remark.
std::string failure_of(const planner::DeconflictionProblem& p, const PlannerRun& run, bool flyable, bool separated,
                       double closest_m) {
  std::string why;
  char text[200];
  for (std::size_t k = 0; !flyable && k < run.trajectories.size() && why.empty(); ++k) {
    const planner::Flyability f = planner::check_flyable(run.trajectories[k], p);
    if (f.flyable && within_limits(run.trajectories[k], p)) continue;
    std::snprintf(text, sizeof text, "UAV %zu not flyable (speed %.3f, turn %.3f rad/s, sink %.2f m/s, track %.3f rad%s)",
                  k, f.worst_speed_error, f.worst_turn_rate_radps, f.worst_sink_error_mps, f.worst_track_error_rad,
                  within_limits(run.trajectories[k], p) ? "" : ", below the minimum or outside the area");
    why = text;
  }
  if (!separated) {
    std::snprintf(text, sizeof text, "%sseparation lost: closest %.1f m", why.empty() ? "" : "; ", closest_m);
    why += text;
  }
  if (!why.empty() && !run.remark.empty()) why += "; " + run.remark;
  return why;
}

PlannerOutcome score(const planner::DeconflictionProblem& p, const PlannerRun& run, double wall_s,
                     const std::vector<double>& direct_m) {
  PlannerOutcome o;
  o.solved = run.solved && run.trajectories.size() == p.uavs.size();
  o.wall_s = wall_s;
  o.iterations = run.iterations;
  o.progress = run.progress;
  if (!o.solved) {
    o.failure = run.why_unsolved.empty() ? "no plan within the budget" : run.why_unsolved;
    return o;
  }
  o.flyable = std::all_of(run.trajectories.begin(), run.trajectories.end(), [&](const planner::Trajectory& t) {
    return planner::check_flyable(t, p).flyable && within_limits(t, p);
  });
  const double closest_m = planner::min_separation(run.trajectories, p.others, p.separation);
  o.separated = !(closest_m < p.separation.horizontal_m);
  o.failure = failure_of(p, run, o.flyable, o.separated, closest_m);
  double overhead = 0.0;
  o.length_m = 0.0;
  for (std::size_t k = 0; k < direct_m.size(); ++k) {
    const double l = horizontal_length_m(run.trajectories[k]);
    *o.length_m += l;
    overhead += (l - direct_m[k]) / direct_m[k];
  }
  o.path_overhead = overhead / static_cast<double>(direct_m.size());
  return o;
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

CaseRecord benchmark_case(const ConflictCase& conflict, std::span<const BenchmarkPlanner> planners) {
  CaseRecord r;
  r.file = conflict.file;
  r.case_class = conflict.case_class;
  const std::vector<double> direct_m = direct_lengths_m(conflict);
  for (const double l : direct_m) r.direct_length_m += l;
  for (const BenchmarkPlanner& p : planners) {
    PlannerRun run;
    const double s = wall_seconds([&] { run = p.solve(conflict); });
    r.outcomes.push_back(score(conflict.problem, run, s, direct_m));
  }
  return r;
}

std::vector<CaseRecord> run_deconfliction_benchmark(const DeconflictionBenchmarkParams& params,
                                                    std::span<const BenchmarkPlanner> planners) {
  std::vector<ConflictCase> cases;
  for (const std::string& file : conflict_case_files(params.dir, params.cases)) {
    cases.push_back(load_conflict_case(file));
  }
  std::vector<CaseRecord> records(cases.size());
  parallel_for(cases.size(), params.jobs, [&](std::size_t i) { records[i] = benchmark_case(cases[i], planners); });
  return records;
}

PlannerStatistics planner_statistics(std::span<const CaseRecord> records, std::size_t planner,
                                     const std::string& name) {
  PlannerStatistics s;
  s.planner = name;
  std::vector<double> wall_s, overhead;
  double iterations = 0.0;
  for (const CaseRecord& record : records) {
    const PlannerOutcome& o = record.outcomes.at(planner);
    ++s.cases;
    s.solved += o.solved;
    s.flyable += o.flyable;
    s.separated += o.separated;
    wall_s.push_back(o.wall_s);
    iterations += static_cast<double>(o.iterations);
    if (o.path_overhead) overhead.push_back(*o.path_overhead);
  }
  s.success_rate = rate(s.solved, s.cases);
  s.flyable_rate = rate(s.flyable, s.cases);
  s.separation_rate = rate(s.separated, s.cases);
  if (!wall_s.empty()) {
    s.mean_wall_s = mean(wall_s);
    s.median_wall_s = quantile(wall_s, 0.5);
    s.p95_wall_s = quantile(wall_s, 0.95);
    s.mean_iterations = iterations / static_cast<double>(s.cases);
  }
  if (wall_s.size() > 1) s.std_wall_s = sample_standard_deviation(wall_s);
  if (!overhead.empty()) s.mean_overhead = mean(overhead);
  return s;
}

DeconflictionStatistics deconfliction_statistics(std::span<const CaseRecord> records,
                                                 std::span<const std::string> planner_names) {
  const auto statistics = [&](std::string name, std::span<const CaseRecord> of) {
    ClassStatistics c{std::move(name), static_cast<int>(of.size()), {}};
    for (std::size_t k = 0; k < planner_names.size(); ++k) {
      c.planners.push_back(planner_statistics(of, k, planner_names[k]));
    }
    return c;
  };
  std::map<std::string, std::vector<CaseRecord>> by_class;  // in name order
  for (const CaseRecord& r : records) by_class[r.case_class].push_back(r);
  DeconflictionStatistics s;
  for (const auto& [name, of] : by_class) s.classes.push_back(statistics(name, of));
  s.overall = statistics("overall", records);
  return s;
}

std::span<const std::int64_t> anytime_iterations() {
  static constexpr std::int64_t kIterations[] = {0, 50, 100, 200, 400, 800, 1600, 3200};
  return kIterations;
}

std::vector<AnytimeRow> anytime_curve(std::span<const CaseRecord> records, std::size_t planner) {
  std::vector<AnytimeRow> rows;
  for (const std::int64_t k : anytime_iterations()) {
    AnytimeRow row{k, 0, 0.0};
    for (const CaseRecord& r : records) {
      const PlannerOutcome& o = r.outcomes.at(planner);
      if (!o.solved || o.progress.empty() || r.direct_length_m <= 0.0) continue;
      ++row.cases;
      row.mean_overhead += length_after(o.progress, k) / r.direct_length_m - 1.0;
    }
    if (row.cases > 0) row.mean_overhead /= row.cases;
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json to_json(const DeconflictionStatistics& s, std::span<const AnytimeRow> anytime) {
  nlohmann::json j;
  j["classes"] = nlohmann::json::object();
  for (const ClassStatistics& c : s.classes) j["classes"][c.case_class] = to_json(c);
  j["overall"] = to_json(s.overall);
  j["anytime"] = {{"planner", kAnytimePlanner}, {"points", nlohmann::json::array()}};
  for (const AnytimeRow& row : anytime) {
    j["anytime"]["points"].push_back({{"iterations_after_first", row.iterations_after_first},
                                      {"cases", row.cases},
                                      {"mean_overhead", row.mean_overhead}});
  }
  return j;
}

std::string deconfliction_markdown_table(const ClassStatistics& s) {
  std::string m = std::string("| ") + kColumns + "|" + kRule;
  for (const PlannerStatistics& x : s.planners) m += table_row("", x);
  return m;
}

std::string deconfliction_class_table(const DeconflictionStatistics& s) {
  std::string m = std::string("| class | ") + kColumns + "|---|" + kRule;
  for (const ClassStatistics* c : [&] {
         std::vector<const ClassStatistics*> all;
         for (const ClassStatistics& x : s.classes) all.push_back(&x);
         all.push_back(&s.overall);
         return all;
       }()) {
    for (const PlannerStatistics& x : c->planners) m += table_row(c->case_class + " | ", x);
  }
  return m;
}

std::string failures_markdown_table(std::span<const CaseRecord> records,
                                    std::span<const std::string> planner_names) {
  std::string m = "| case | class | planner | why |\n|---|---|---|---|\n";
  bool any = false;
  for (const CaseRecord& r : records) {
    for (std::size_t k = 0; k < r.outcomes.size() && k < planner_names.size(); ++k) {
      if (r.outcomes[k].failure.empty()) continue;
      m += "| " + fs::path(r.file).filename().string() + " | " + r.case_class + " | " + planner_names[k] + " | " +
           r.outcomes[k].failure + " |\n";
      any = true;
    }
  }
  return any ? m : "none\n";
}

std::string anytime_markdown_table(std::span<const AnytimeRow> anytime) {
  std::string m = "| iterations after the first solution | cases | mean overhead |\n|---|---|---|\n";
  for (const AnytimeRow& row : anytime) {
    char line[128];
    std::snprintf(line, sizeof line, "| %lld | %d | %s |\n", static_cast<long long>(row.iterations_after_first),
                  row.cases, percent(row.mean_overhead, row.cases > 0, "%.2f %%").c_str());
    m += line;
  }
  return m;
}

}  // namespace soarsim::sim::experiments
