// soarsim bench-detect [--passes N] [--seed S] [--out FILE.md] [--json]
//
// Detection quality over seeded random passes, each flown by the whole engine:
// one UAV crosses a Table I thermal (R 80 m, 3 m/s, drifting 0.5 m/s in a random
// direction, noise 0.3 m/s) on a random heading at a random offset from its
// centre; on a detection the Mission Planner's thermal points give the second,
// perpendicular pass. Each trial is flown with both estimators (the first pass is
// the same flight; the second follows each estimator's thermal points).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <vector>

#include "commands.hpp"
#include "soarsim/common/angles.hpp"
#include "soarsim/common/random.hpp"
#include "soarsim/planner/ompl_seed.hpp"
#include "soarsim/sim/engine.hpp"
#include "soarsim/sim/run_output.hpp"

namespace soarsim::app {
namespace {

struct BenchDetectOptions {
  int passes = 200;
  std::uint64_t seed = 1;
  std::string out = "results/detection_quality.md";
  bool json = false;
  std::optional<double> cross_track_sigma_m;
  std::optional<double> drift_sigma_mps;
};

constexpr double kRadius = 80.0;
constexpr double kMaxOffset = 1.2 * kRadius;
constexpr int kOffsetBins = 6;  // 16 m wide

struct Trial {
  double offset_m = 0.0;
  bool detected = false;
  double centre_error_m = 0.0, strength_error_mps = 0.0, radius_error_m = 0.0;
  bool identified = false;
  double id_centre_error_m = 0.0, drift_error_mps = 0.0;
};

std::string trial_scenario(RandomStream& rng, const char* estimator, const BenchDetectOptions& o,
                           double* offset_out) {
  const double heading = rng.uniform(-kPi, kPi);
  const double drift_heading = rng.uniform(-kPi, kPi);
  const double offset = rng.uniform(-kMaxOffset, kMaxOffset);
  *offset_out = std::abs(offset);
  const Vec2 u(std::cos(heading), std::sin(heading)), n(-u.y(), u.x());
  const Vec2 drift = 0.5 * Vec2(std::cos(drift_heading), std::sin(drift_heading));
  const Vec2 crossing(1500.0, 1500.0);
  const double t_cross = 700.0 / 13.89;
  // Where the thermal must be at t = 0 to sit `offset` from the track at t_cross.
  const Vec2 centre0 = crossing + offset * n - drift * t_cross;
  const Vec2 start = crossing - 700.0 * u;
  const Vec2 poi = crossing + 1300.0 * u;
  std::ostringstream y;
  y.precision(10);
  y << "simulation: {duration_limit_s: 260, seed: " << rng.next_u64() % 1000000007 << "}\n"
    << "environment: {width_m: 3000, height_m: 3000}\n"
    << "detection: {estimator: " << estimator;
  if (o.cross_track_sigma_m) y << ", cross_track_sigma_m: " << *o.cross_track_sigma_m;
  if (o.drift_sigma_mps) y << ", drift_sigma_mps: " << *o.drift_sigma_mps;
  y << "}\n"
    << "thermals:\n  count: 0\n  birth_probability: 0\n  noise_std_mps: 0.3\n"
    << "  list: [{x_m: " << centre0.x() << ", y_m: " << centre0.y()
    << ", peak_mps: 3, radius_m: 80, max_altitude_m: 2000, lifetime_s: 1500, drift_x_mps: "
    << drift.x() << ", drift_y_mps: " << drift.y() << "}]\n"
    << "uavs: {list: [{x_m: " << start.x() << ", y_m: " << start.y()
    << ", z_m: 800, heading_rad: " << heading << "}]}\n"
    << "pois: {list: [{x_m: " << std::clamp(poi.x(), 0.0, 3000.0) << ", y_m: "
    << std::clamp(poi.y(), 0.0, 3000.0) << "}]}\n";
  return y.str();
}

Trial run_trial(const std::string& yaml, double offset) {
  const sim::Scenario s = sim::resolve_scenario(sim::parse_scenario_text("bench-detect", yaml), {});
  const sim::RunResult r = sim::Engine(s).run();
  Trial t;
  t.offset_m = offset;
  const sim::EventTable& d = r.log.table("thermal_detected");
  for (std::size_t i = 0; i < d.rows(); ++i) {
    if (d.at(i, d.column("kind")) != 0.0 || d.at(i, d.column("truth_id")) != 0.0) continue;
    t.detected = true;
    t.centre_error_m = d.at(i, d.column("centre_error_m"));
    t.strength_error_mps = std::abs(d.at(i, d.column("strength_error_mps")));
    t.radius_error_m = std::abs(d.at(i, d.column("radius_error_m")));
    break;
  }
  const sim::EventTable& id = r.log.table("thermal_identified");
  for (std::size_t i = 0; i < id.rows(); ++i) {
    if (id.at(i, id.column("truth_id")) != 0.0) continue;
    t.identified = true;
    t.id_centre_error_m = id.at(i, id.column("centre_error_m"));
    t.drift_error_mps = id.at(i, id.column("drift_error_mps"));
    break;
  }
  return t;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] + f * (v[i + 1] - v[i]) : v[i];
}

nlohmann::json summarize(const std::vector<Trial>& trials) {
  nlohmann::json j;
  nlohmann::json bins = nlohmann::json::array();
  for (int b = 0; b < kOffsetBins; ++b) {
    const double lo = b * kMaxOffset / kOffsetBins, hi = (b + 1) * kMaxOffset / kOffsetBins;
    int n = 0, hit = 0;
    for (const Trial& t : trials) {
      if (t.offset_m >= lo && t.offset_m < hi) {
        ++n;
        hit += t.detected;
      }
    }
    bins.push_back({{"offset_min_m", lo}, {"offset_max_m", hi}, {"passes", n},
                    {"detection_rate", n > 0 ? double(hit) / n : 0.0}});
  }
  j["detection_rate_by_offset"] = bins;
  std::vector<double> centre, strength, radius, id_centre, drift;
  int detected = 0, identified = 0;
  for (const Trial& t : trials) {
    if (t.detected) {
      ++detected;
      centre.push_back(t.centre_error_m);
      strength.push_back(t.strength_error_mps);
      radius.push_back(t.radius_error_m);
    }
    if (t.identified) {
      ++identified;
      id_centre.push_back(t.id_centre_error_m);
      drift.push_back(t.drift_error_mps);
    }
  }
  const auto stats = [](const std::vector<double>& v) {
    return nlohmann::json{{"median", quantile(v, 0.5)}, {"p90", quantile(v, 0.9)}};
  };
  j["passes"] = trials.size();
  j["detected"] = detected;
  j["identified"] = identified;
  j["first_pass_centre_error_m"] = stats(centre);
  j["first_pass_strength_error_mps"] = stats(strength);
  j["first_pass_radius_error_m"] = stats(radius);
  j["identified_centre_error_m"] = stats(id_centre);
  j["identified_drift_error_mps"] = stats(drift);
  return j;
}

std::string markdown(const BenchDetectOptions& o, const nlohmann::json& c, const nlohmann::json& e) {
  std::ostringstream m;
  char line[256];
  m << "# Thermal detection quality\n\n"
    << "Made by `build/soarsim bench-detect --passes " << o.passes << " --seed " << o.seed
    << "` (soarsim " << sim::version() << "). Each trial is the whole engine: one UAV crosses a "
    << "Table I thermal (R = 80 m, 3 m/s, drifting 0.5 m/s in a random direction, noise "
    << "0.3 m/s per 10 m cell) at a random heading and offset up to 1.2 R; the Mission "
    << "Planner's thermal points then give the perpendicular second pass. Default "
    << "H_threshold (2 m). Offsets are from the thermal's centre at the crossing.\n\n"
    << "## Detection rate on the first pass\n\n| offset (m) | passes | centroid | ekf |\n|---|---|---|---|\n";
  for (std::size_t b = 0; b < c["detection_rate_by_offset"].size(); ++b) {
    const auto& x = c["detection_rate_by_offset"][b];
    std::snprintf(line, sizeof line, "| %.0f-%.0f | %d | %.2f | %.2f |\n",
                  x["offset_min_m"].get<double>(), x["offset_max_m"].get<double>(),
                  x["passes"].get<int>(), x["detection_rate"].get<double>(),
                  e["detection_rate_by_offset"][b]["detection_rate"].get<double>());
    m << line;
  }
  m << "\n## Errors (median / p90)\n\n| quantity | centroid | ekf |\n|---|---|---|\n";
  const auto row = [&](const char* label, const char* key, const char* unit) {
    std::snprintf(line, sizeof line, "| %s (%s) | %.2f / %.2f | %.2f / %.2f |\n", label, unit,
                  c[key]["median"].get<double>(), c[key]["p90"].get<double>(),
                  e[key]["median"].get<double>(), e[key]["p90"].get<double>());
    m << line;
  };
  row("first-pass centre error", "first_pass_centre_error_m", "m");
  row("first-pass strength error", "first_pass_strength_error_mps", "m/s");
  row("first-pass radius error", "first_pass_radius_error_m", "m");
  row("centre error at identification", "identified_centre_error_m", "m");
  row("drift error at identification (two passes)", "identified_drift_error_mps", "m/s");
  std::snprintf(line, sizeof line,
                "\nDetected %d and %d of %d passes; identified %d and %d (centroid, ekf).\n",
                c["detected"].get<int>(), e["detected"].get<int>(), o.passes,
                c["identified"].get<int>(), e["identified"].get<int>());
  m << line
    << "\nA straight pass fixes the centre along its track only; two perpendicular passes fix "
       "the drift along the second one when the first was close to the centre, and the drift "
       "along the first pass needs a later pass (thermals/centre_track.hpp). The drift error "
       "after two passes is therefore about the first pass's cross-track offset divided by the "
       "time between the passes.\n";
  return m.str();
}

int bench_detect(const BenchDetectOptions& o) {
  planner::seed_ompl(o.seed);  // the trials' engines may resolve conflicts
  std::vector<Trial> centroid, ekf;
  for (int i = 0; i < o.passes; ++i) {
    double offset = 0.0;
    RandomStream a(o.seed, "bench.detect", static_cast<std::uint64_t>(i));
    RandomStream b(o.seed, "bench.detect", static_cast<std::uint64_t>(i));
    const std::string yc = trial_scenario(a, "centroid", o, &offset);
    const std::string ye = trial_scenario(b, "ekf", o, &offset);
    centroid.push_back(run_trial(yc, offset));
    ekf.push_back(run_trial(ye, offset));
  }
  const nlohmann::json c = summarize(centroid), e = summarize(ekf);
  if (!o.out.empty()) {
    const std::string text = markdown(o, c, e);
    sim::write_atomically(o.out, [&](const std::string& temporary) {
      std::ofstream f(temporary);
      f << text;
      if (!f) throw std::runtime_error("cannot write " + temporary);
    });
  }
  if (o.json) {
    std::cout << nlohmann::json{{"centroid", c}, {"ekf", e}}.dump() << "\n";
  } else {
    std::cout << markdown(o, c, e) << (o.out.empty() ? "" : "\noutput      " + o.out + "\n");
  }
  return kExitOk;
}

}  // namespace

Command add_bench_detect_command(CLI::App& app) {
  auto options = std::make_shared<BenchDetectOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench-detect", "Measure thermal detection and estimation over seeded random passes.");
  cmd->add_option("--passes", options->passes, "Number of random passes (default 200)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--seed", options->seed, "Seed of the passes (default 1)");
  cmd->add_option("--out", options->out,
                  "Markdown table to write (default results/detection_quality.md; '' for none)");
  cmd->add_flag("--json", options->json, "Print the results as one JSON object");
  cmd->add_option("--cross-track-sigma", options->cross_track_sigma_m,
                  "Override detection.cross_track_sigma_m (m)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--drift-sigma", options->drift_sigma_mps,
                  "Override detection.drift_sigma_mps (m/s)")
      ->check(CLI::PositiveNumber);
  return [options] { return bench_detect(*options); };
}

}  // namespace soarsim::app
