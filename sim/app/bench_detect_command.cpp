// soarsim bench-detect [--passes N] [--seed S] [--out FILE.md] [--json]
//
// The detection quality experiment (sim/experiments/detection_quality.hpp):
// parse the options, run it (the true altitude, then each altimeter), write its
// markdown tables and print.

#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "cli_checks.hpp"
#include "commands.hpp"
#include "soarsim/planner/ompl_seed.hpp"
#include "soarsim/sim/experiments/detection_quality.hpp"
#include "soarsim/sim/run_output.hpp"

namespace soarsim::app {
namespace {

namespace ex = sim::experiments;

struct BenchDetectOptions {
  ex::DetectionQualityParams design;
  std::string out = "results/detection_quality.md";
  bool json = false;
};

int bench_detect(const BenchDetectOptions& o) {
  planner::seed_ompl(o.design.seed);  // the passes' engines may resolve conflicts
  if (!o.out.empty() && !output_file_usable(o.out)) return kExitBadInput;
  // The first case is the true altitude: the tables of the paper's detection.
  const std::vector<ex::SensorComparison> cases = ex::run_sensor_comparison(o.design);
  const ex::DetectionStatistics& centroid = cases.front().centroid;
  const ex::DetectionStatistics& ekf = cases.front().ekf;
  const std::string markdown = ex::detection_quality_markdown(o.design, centroid, ekf) +
                               ex::sensor_comparison_markdown(o.design, cases);
  if (!o.out.empty()) sim::write_text_atomically(o.out, markdown);
  if (o.json) {
    nlohmann::json sensors = nlohmann::json::array();
    for (const ex::SensorComparison& c : cases) sensors.push_back(ex::to_json(c));
    std::cout << nlohmann::json{{"centroid", ex::to_json(centroid)}, {"ekf", ex::to_json(ekf)},
                                {"sensors", sensors}}.dump()
              << "\n";
  } else {
    std::cout << markdown << (o.out.empty() ? "" : "\noutput      " + o.out + "\n");
  }
  return kExitOk;
}

}  // namespace

Command add_bench_detect_command(CLI::App& app) {
  auto options = std::make_shared<BenchDetectOptions>();
  ex::DetectionQualityParams& d = options->design;
  CLI::App* cmd = app.add_subcommand(
      "bench-detect", "Measure thermal detection and estimation over seeded random passes.");
  cmd->add_option("--passes", d.passes, "Number of random passes (default 200)")
      ->check(CLI::Range(1, 100000));
  add_seed_option(*cmd, d.seed, "Seed of the passes (default 1)");
  cmd->add_option("--out", options->out,
                  "Markdown table to write (default results/detection_quality.md; '' for none)");
  cmd->add_flag("--json", options->json, "Print the results as one JSON object");
  cmd->add_option("--cross-track-sigma", d.cross_track_sigma_m,
                  "Override detection.cross_track_sigma_m (m)")
      ->check(finite_number())
      ->check(CLI::PositiveNumber);
  cmd->add_option("--drift-sigma", d.drift_sigma_mps, "Override detection.drift_sigma_mps (m/s)")
      ->check(finite_number())
      ->check(CLI::PositiveNumber);
  return [options] { return bench_detect(*options); };
}

}  // namespace soarsim::app
