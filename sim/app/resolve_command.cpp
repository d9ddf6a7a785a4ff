// soarsim resolve CASE.yaml [--json] [--strategy sequential|joint]
//                 [--algorithm rrt_star|rrt_shortcut] [--seed N]

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "soarsim/planner/ompl_seed.hpp"
#include "soarsim/sim/conflict_case.hpp"

namespace soarsim::app {
namespace {

struct ResolveOptions {
  std::string file;
  bool json = false;
  std::string strategy;
  std::string algorithm;
  std::optional<std::uint64_t> seed;
};

/// Points every second from the start, and the last.
nlohmann::json points(const planner::Trajectory& t) {
  nlohmann::json out = nlohmann::json::array();
  if (t.empty()) return out;
  const auto put = [&](const planner::TimedState& s) {
    out.push_back({{"t_s", s.t_s}, {"x_m", s.position_m.x()}, {"y_m", s.position_m.y()},
                   {"z_m", s.position_m.z()}, {"heading_rad", s.heading_rad}});
  };
  for (double t_s = t.front().t_s; t_s < t.back().t_s - 1e-9; t_s += 1.0) put(planner::state_at(t, t_s));
  put(t.back());
  return out;
}

int resolve(const ResolveOptions& o) {
  sim::ConflictCase c = sim::load_conflict_case(o.file);
  if (o.strategy == "joint") c.params.strategy = planner::DeconflictionStrategy::joint;
  if (o.strategy == "sequential") c.params.strategy = planner::DeconflictionStrategy::sequential;
  if (o.algorithm == "rrt_star") c.params.algorithm = planner::DeconflictionAlgorithm::rrt_star;
  if (o.algorithm == "rrt_shortcut") c.params.algorithm = planner::DeconflictionAlgorithm::rrt_shortcut;
  if (o.seed) c.seed = *o.seed;
  planner::seed_ompl(c.seed);
  const auto start = std::chrono::steady_clock::now();
  const planner::DeconflictionResult r = planner::deconflict(c.problem, c.params, c.seed);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const bool solved = r.status == planner::DeconflictionStatus::solved;
  const char* status = solved ? "solved"
                       : r.status == planner::DeconflictionStatus::fallback_hold ? "fallback_hold"
                                                                                  : "failed";
  nlohmann::json trajectories = nlohmann::json::array();
  nlohmann::json lengths = nlohmann::json::array(), direct = nlohmann::json::array();
  for (std::size_t k = 0; k < c.problem.uavs.size(); ++k) {
    trajectories.push_back({{"id", c.problem.uavs[k].id.value()},
                            {"points", points(r.trajectories[k])},
                            {"path_length_m", r.path_length_m[k]},
                            {"direct_length_m", r.direct_length_m[k]}});
    lengths.push_back(r.path_length_m[k]);
    direct.push_back(r.direct_length_m[k]);
  }
  const double min_sep = std::isfinite(r.min_separation_m) ? r.min_separation_m : -1.0;
  if (o.json) {
    std::cout << nlohmann::json{{"solved", solved},
                                {"status", status},
                                {"method", std::string(name_of(r.method))},
                                {"solve_time_s", seconds},
                                {"iterations", r.iterations},
                                {"trajectories", trajectories},
                                {"path_length_m", lengths},
                                {"direct_length_m", direct},
                                {"min_separation_m", min_sep}}
                     .dump()
              << "\n";
  } else {
    std::cout << "soarsim resolve " << o.file << "\n"
              << "status      " << status << " (" << name_of(r.method) << "), " << r.iterations
              << " iterations, " << seconds * 1e3 << " ms\n";
    for (std::size_t k = 0; k < c.problem.uavs.size(); ++k) {
      std::cout << "  uav " << c.problem.uavs[k].id.value() << ": " << r.path_length_m[k]
                << " m flown, direct " << r.direct_length_m[k] << " m\n";
    }
    std::cout << "separation  smallest horizontal distance while within "
              << c.problem.separation.vertical_m << " m vertically: "
              << (min_sep < 0.0 ? std::string("never that close") : std::to_string(min_sep) + " m")
              << "\n";
  }
  return solved ? kExitOk : kExitRuntimeFailure;
}

}  // namespace

Command add_resolve_command(CLI::App& app) {
  auto options = std::make_shared<ResolveOptions>();
  CLI::App* cmd = app.add_subcommand(
      "resolve", "Resolve one conflict: flyable, collision-free trajectories for its UAVs.");
  cmd->add_option("case", options->file, "Conflict case file (YAML)")->required();
  cmd->add_flag("--json", options->json, "Print the result as one JSON object");
  cmd->add_option("--strategy", options->strategy, "sequential (default) or joint")
      ->check(CLI::IsMember({"sequential", "joint"}));
  cmd->add_option("--algorithm", options->algorithm, "rrt_star or rrt_shortcut (default: the case's planner.algorithm)")
      ->check(CLI::IsMember({"rrt_star", "rrt_shortcut"}));
  add_seed_option(*cmd, options->seed, "Override planner.seed");
  return [options] { return resolve(*options); };
}

}  // namespace soarsim::app
