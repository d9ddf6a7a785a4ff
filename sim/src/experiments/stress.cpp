#include "soarsim/sim/experiments/stress.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "soarsim/common/random.hpp"
#include "soarsim/common/statistics.hpp"
#include "soarsim/sim/excursion_review.hpp"
#include "soarsim/sim/sweep.hpp"
#include "soarsim/thermals/truth/wind.hpp"
#include "written_decimal.hpp"

namespace soarsim::sim::experiments {
namespace {

/// A point near the centre (the PoIs converge), inside [margin, side - margin].
double converging(RandomStream& rng, double side_m, double margin_m) {
  return std::clamp(side_m / 2.0 + 0.18 * side_m * rng.normal(), margin_m, side_m - margin_m);
}

/// Two UAVs head-on at one height part in time from this far: the 50 m minimum,
/// a full-bank turn radius (34 m) each before their turns diverge, and a second
/// of closing (28 m) for the planner to act.
constexpr double kStartSpacing_m = 150.0;

/// A point within 100 m of one of the four edges.
void near_an_edge(RandomStream& rng, double side_m, double& x, double& y) {
  const double along = rng.uniform(20.0, side_m - 20.0);
  const double in = rng.uniform(20.0, 100.0);
  switch (rng.uniform_index(4)) {
    case 0: x = along, y = in; break;
    case 1: x = along, y = side_m - in; break;
    case 2: x = in, y = along; break;
    default: x = side_m - in, y = along; break;
  }
}

/// The UAVs' starts as the scenario's `uavs.list`: low, spread over the area, at
/// least kStartSpacing_m apart (the list is not spaced for us): closer, two UAVs
/// starting head-on at one height lose separation before any turn could part
/// them, a start no planner can save. For the same reason a start from which no
/// full-bank turn keeps the UAV in the area (near an edge heading out, or into a
/// corner, in the wind) is drawn again: its excursion is decided before the
/// first step (excursion_review.hpp), judged on the values the file will hold.
void write_starts(RandomStream& rng, const StressMission& m, double wind_direction, std::ostringstream& y) {
  std::vector<std::pair<double, double>> starts;
  const planner::PlanarBounds area{Vec2::Zero(), Vec2(m.side_m, m.side_m)};
  thermals::truth::WindParams wind_params;  // as the scenario's atmosphere.wind will read
  wind_params.speed_mps = as_written(m.wind_mps);
  wind_params.direction_rad = as_written(wind_direction);
  const thermals::truth::WindField wind(wind_params, 0);
  while (static_cast<int>(starts.size()) < m.uavs) {
    const double x = rng.uniform(40.0, m.side_m - 40.0), yy = rng.uniform(40.0, m.side_m - 40.0);
    const double z = std::round(rng.uniform(250.0, 600.0));
    const double heading = rng.uniform(-std::numbers::pi, std::numbers::pi);
    const bool spaced = std::all_of(starts.begin(), starts.end(), [&](const auto& s) {
      return std::hypot(s.first - x, s.second - yy) >= kStartSpacing_m;
    });
    if (!spaced) continue;
    const GliderState start{as_written(x), as_written(yy), z, as_written(heading)};
    if (excursion_forced(start, area, wind.mean_at(z), GliderParams{})) continue;
    starts.emplace_back(x, yy);
    y << "    - {x_m: " << written_text(x) << ", y_m: " << written_text(yy) << ", z_m: " << written_text(z) << ", heading_rad: " << written_text(heading)
      << "}\n";
  }
}

}  // namespace

StressMission stress_mission(std::uint64_t seed, int index) {
  RandomStream rng(seed, "stress.mission", static_cast<std::uint64_t>(index));
  StressMission m;
  m.index = index;
  m.uavs = 2 + static_cast<int>(rng.uniform_index(11));
  m.side_m = std::round(rng.uniform(800.0, 2000.0));
  m.barometer = rng.uniform01() < 0.5;
  m.wind_mps = rng.uniform01() < 0.5 ? std::round(10.0 * rng.uniform(2.0, 6.0)) / 10.0 : 0.0;
  const double wind_direction = rng.uniform(-std::numbers::pi, std::numbers::pi);
  const int pois = m.uavs + static_cast<int>(rng.uniform_index(static_cast<std::uint64_t>(2 * m.uavs + 1)));
  const double centre = m.side_m / 2.0;
  std::ostringstream y;
  y << "# stress mission " << index << " of seed " << seed << " (soarsim stress; sim/experiments/stress.hpp)\n"
    << "simulation: {dt_s: 0.1, duration_limit_s: 1800, seed: " << stream_key(seed, "stress.run", index).value
    << "}\n"
    << "environment: {width_m: " << written_text(m.side_m) << ", height_m: " << written_text(m.side_m) << ", cell_size_m: 10}\n"
    << "uavs:\n  list:\n";
  write_starts(rng, m, wind_direction, y);
  y << "pois:\n  list:\n";
  for (int k = 0; k < pois; ++k) {
    double x = 0.0, yy = 0.0;
    if (rng.uniform01() < 0.25) {
      near_an_edge(rng, m.side_m, x, yy);
    } else {
      x = converging(rng, m.side_m, 20.0);
      yy = converging(rng, m.side_m, 20.0);
    }
    y << "    - {x_m: " << written_text(x) << ", y_m: " << written_text(yy) << "}\n";
  }
  y << "thermals:\n  model: paper\n  count: " << rng.uniform_index(4) << "\n  min_separation_m: 300\n"
    << "  list:\n    - {x_m: " << written_text(centre) << ", y_m: " << written_text(centre)
    << ", peak_mps: " << written_text(std::round(10.0 * rng.uniform(3.0, 4.0)) / 10.0)
    << ", radius_m: " << written_text(std::round(rng.uniform(120.0, 160.0)))
    << ", max_altitude_m: " << written_text(std::round(rng.uniform(1200.0, 1600.0))) << ", lifetime_s: 3600}\n";
  if (m.barometer) y << "sensors: {barometer: {enabled: true}}\n";
  if (m.wind_mps > 0.0) {
    y << "atmosphere: {wind: {speed_mps: " << written_text(m.wind_mps) << ", direction_rad: " << written_text(wind_direction) << "}}\n";
  }
  m.yaml = y.str();
  return m;
}

std::string stress_csv(const std::vector<StressRecord>& records) {
  std::ostringstream csv;
  csv << "mission,family_uavs,side_m,barometer,wind_mps," << summary_csv_keys() << "\n";
  for (const StressRecord& r : records) {
    csv << r.mission.index << ',' << r.mission.uavs << ',' << written_text(r.mission.side_m) << ','
        << (r.mission.barometer ? 1 : 0) << ',' << written_text(r.mission.wind_mps) << ',' << summary_csv_values(r.summary)
        << '\n';
  }
  return csv.str();
}

namespace {

std::string tenths(double v) { return written_text(std::round(10.0 * v) / 10.0); }

/// The totals and the closest approaches' distribution.
void write_totals(const std::vector<StressRecord>& records, std::ostringstream& md) {
  std::int64_t losses = 0, lossy = 0, excursions = 0, outside = 0, forced = 0, landouts = 0, landed = 0,
               unavoidable = 0, calls = 0, failures = 0, fallbacks = 0, complete = 0;
  double farthest = 0.0;
  std::vector<double> closest;
  for (const StressRecord& r : records) {
    const RunSummary& s = r.summary;
    losses += s.separation_losses;
    lossy += s.separation_losses > 0;
    excursions += s.area_excursions;
    outside += s.area_excursions > 0;
    forced += s.excursions_unavoidable;
    farthest = std::max(farthest, s.max_excursion_m);
    landouts += s.uavs_failed;
    landed += s.uavs_failed > 0;
    unavoidable += s.landouts_unavoidable;
    calls += s.rrt_calls;
    failures += s.rrt_failures;
    fallbacks += s.rrt_fallbacks;
    complete += s.mission_complete;
    if (!std::isnan(s.closest_approach_m)) closest.push_back(s.closest_approach_m);
  }
  md << "| what | count | missions |\n|---|---|---|\n"
     << "| losses of separation (any distance below the minima) | " << losses << " | " << lossy << " |\n"
     << "| excursions out of the area (farthest " << tenths(farthest) << " m) | " << excursions << " | " << outside
     << " |\n"
     << "| ... unavoidable (no full-bank turn from the start keeps it in: sim/excursion_review.hpp) | " << forced
     << " | |\n"
     << "| land-outs (UAVs below the minimum altitude) | " << landouts << " | " << landed << " |\n"
     << "| ... unavoidable (no lift within glide of the start: sim/landout_review.hpp) | " << unavoidable << " | |\n"
     << "| deconfliction calls | " << calls << " | |\n"
     << "| ... that found no plan | " << failures << " | |\n"
     << "| ... that flew the fallback | " << fallbacks << " | |\n"
     << "| missions complete | " << complete << " | |\n\n";
  md << "Closest approach per mission (the smallest horizontal distance between two UAVs closer than the vertical "
        "minimum; " << closest.size() << " missions had two that close):\n\n"
     << "| min | 1 % | 5 % | median | max |\n|---|---|---|---|---|\n";
  if (closest.empty()) {
    md << "| - | - | - | - | - |\n";
  } else {
    const auto q = [&](double p) { return tenths(quantile(closest, p)); };
    md << "| " << q(0.0) << " | " << q(0.01) << " | " << q(0.05) << " | " << q(0.5) << " | " << q(1.0) << " |\n";
  }
}

/// Every mission that lost separation, left the area, landed out or fell back.
void write_missions(const std::vector<StressRecord>& records, std::ostringstream& md) {
  md << "\nMissions with a loss, an excursion, a land-out or a fallback:\n\n"
     << "| mission | UAVs | side_m | barometer | wind_mps | losses | closest_m | excursions (unavoidable) | "
        "farthest_m | land-outs (unavoidable) | fallbacks |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const StressRecord& r : records) {
    const RunSummary& s = r.summary;
    if (s.separation_losses == 0 && s.area_excursions == 0 && s.uavs_failed == 0 && s.rrt_fallbacks == 0) continue;
    md << "| " << r.mission.index << " | " << s.uavs << " | " << written_text(r.mission.side_m) << " | "
       << (r.mission.barometer ? "on" : "off") << " | " << written_text(r.mission.wind_mps) << " | " << s.separation_losses
       << " | " << (std::isnan(s.closest_approach_m) ? std::string("-") : tenths(s.closest_approach_m)) << " | "
       << s.area_excursions;
    if (s.area_excursions > 0) md << " (" << s.excursions_unavoidable << ")";
    md << " | " << tenths(s.max_excursion_m) << " | " << s.uavs_failed;
    if (s.uavs_failed > 0) md << " (" << s.landouts_unavoidable << ")";
    md << " | " << s.rrt_fallbacks << " |\n";
  }
}

}  // namespace

std::string stress_markdown(const std::vector<StressRecord>& records, const std::string& command) {
  std::int64_t uav_count = 0;
  for (const StressRecord& r : records) uav_count += r.summary.uavs;
  std::ostringstream md;
  md << "# Stress missions\n\nMade by `" << command << "`: " << records.size()
     << " random crowded missions of the family in `sim/include/soarsim/sim/experiments/stress.hpp` (" << uav_count
     << " UAVs in all). Each mission's scenario is in `missions/` of the output folder: `soarsim run` repeats it.\n\n";
  write_totals(records, md);
  write_missions(records, md);
  return md.str();
}

}  // namespace soarsim::sim::experiments
