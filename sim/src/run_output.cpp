#include "soarsim/sim/run_output.hpp"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <system_error>
#include <type_traits>

#include "hdf5_file.hpp"
#include "soarsim_build_id.hpp"
#include "soarsim/planner/flight_plan.hpp"

namespace soarsim::sim {
namespace {

namespace fs = std::filesystem;

void write_meta(h5::Group& root, const Scenario& scenario) {
  const h5::Group meta = root.group("meta");
  meta.attribute("soarsim_version", std::string(version()));
  meta.attribute("soarsim_build", std::string(build_id()));
  meta.attribute("seed", static_cast<std::uint64_t>(scenario.simulation.seed));
  meta.attribute("scenario_file", scenario.file);
  meta.attribute("scenario_yaml", scenario.source_text);
  meta.attribute("dt_s", scenario.simulation.dt_s);
  meta.attribute("log_period_s", scenario.output.log_period_s);
  meta.attribute("frame", std::string("x east, y north, z up (m); heading from x, counter-clockwise (rad)"));
  if (scenario.environment.origin) {
    // Where (0, 0, 0) of the local frame is on the WGS-84 ellipsoid, for exports.
    meta.attribute("origin_latitude_deg", scenario.environment.origin->latitude_deg);
    meta.attribute("origin_longitude_deg", scenario.environment.origin->longitude_deg);
    meta.attribute("origin_altitude_m", scenario.environment.origin->altitude_m);
  }
}

void write_tracks(h5::Group& root, const RunLog& log) {
  const h5::Group uavs = root.group("uavs");
  std::string mode_names;
  for (int m = 0; m < kFlightModeCount; ++m) {
    if (m > 0) mode_names += ',';
    mode_names += std::to_string(m);
    mode_names += '=';
    mode_names += to_string(static_cast<FlightMode>(m));
  }
  for (std::size_t i = 0; i < log.tracks.size(); ++i) {
    const UavTrack& t = log.tracks[i];
    const h5::Group g = uavs.group(std::to_string(i));
    g.write("t_s", t.t_s);
    g.write("x_m", t.x_m);
    g.write("y_m", t.y_m);
    g.write("z_m", t.z_m);
    g.write("heading_rad", t.heading_rad);
    g.write("bank_rad", t.bank_rad);
    g.write("climb_rate_mps", t.climb_rate_mps);
    g.write("mode", t.mode);
    g.attribute("mode_values", mode_names);
  }
}

void write_pois(h5::Group& root, const std::vector<planner::MissionPoint>& points) {
  const h5::Group pois = root.group("pois");
  std::vector<std::int64_t> id, visitor;
  std::vector<double> x, y, visit_t;
  for (const planner::MissionPoint& p : points) {
    if (p.kind != planner::PointKind::poi) continue;  // thermal points: /events/thermal_point_visited
    id.push_back(p.id.value());
    x.push_back(p.position_m.x());
    y.push_back(p.position_m.y());
    visit_t.push_back(p.visited ? p.visited_s : std::numeric_limits<double>::quiet_NaN());
    visitor.push_back(p.visited ? p.visitor.value() : -1);
  }
  pois.write("id", id);
  pois.write("x_m", x);
  pois.write("y_m", y);
  pois.write("visit_t_s", visit_t);
  pois.write("visitor", visitor);
}

std::vector<double> table_values(const EventTable& table) {
  std::vector<double> values;
  values.reserve(table.rows() * table.columns().size());
  for (std::size_t r = 0; r < table.rows(); ++r) {
    for (std::size_t c = 0; c < table.columns().size(); ++c) values.push_back(table.at(r, c));
  }
  return values;
}

std::vector<h5::Group::Field> table_fields(const EventTable& table) {
  std::vector<h5::Group::Field> fields;
  for (const EventTable::Column& c : table.columns()) {
    fields.push_back({c.name, c.type == EventTable::Type::i64});
  }
  return fields;
}

void write_events(h5::Group& root, const RunLog& log) {
  const h5::Group events = root.group("events");
  for (const EventTable& table : log.events) {
    events.write_table(table.name(), table_fields(table), table_values(table));
  }
}

// One row per thermal: where it is and how strong at t_s (or at its birth when
// at_birth), and its fixed parameters.
void write_thermal_table(const h5::Group& group, const std::string& name,
                         const std::vector<thermals::truth::Thermal>& thermals,
                         const thermals::truth::ThermalField* field, double t_s) {
  std::vector<double> rows;
  for (const thermals::truth::Thermal& th : thermals) {
    const double t = field != nullptr ? t_s : th.birth_s;
    const Vec2 c = th.centre_at(t);
    const double peak = field != nullptr ? field->peak_at(th, t) : th.peak_mps;
    rows.insert(rows.end(), {static_cast<double>(th.id.value()), c.x(), c.y(), peak, th.radius_m,
                             th.max_altitude_m, th.drift_mps.x(), th.drift_mps.y(), th.birth_s,
                             th.lifetime_s});
  }
  group.write_table(name,
                    {{"id", true},
                     {"x_m", false},
                     {"y_m", false},
                     {"peak_mps", false},
                     {"radius_m", false},
                     {"max_altitude_m", false},
                     {"drift_x_mps", false},
                     {"drift_y_mps", false},
                     {"birth_s", false},
                     {"lifetime_s", false}},
                    rows);
}

void write_thermals(h5::Group& root, const RunResult& result) {
  const h5::Group g = root.group("thermals");
  // /thermals/all: every thermal that lived, at its birth.
  write_thermal_table(g, "all", result.thermals, nullptr, 0.0);
  g.write_table("track", table_fields(result.log.thermal_track),
                table_values(result.log.thermal_track));
}

void write_summary(h5::Group& root, const RunSummary& s) {
  const h5::Group g = root.group("summary");
  g.attribute("mission_complete", static_cast<std::int64_t>(s.mission_complete));
  g.attribute("elapsed_s", s.elapsed_s);
  g.attribute("pois_total", s.pois_total);
  g.attribute("pois_visited", s.pois_visited);
  g.attribute("min_altitude_m", s.min_altitude_m);
  g.attribute("wall_s", s.wall_s);
  g.attribute("seed", static_cast<std::uint64_t>(s.seed));
  g.attribute("uavs", s.uavs);
  g.attribute("uavs_failed", s.uavs_failed);
  g.attribute("sim_time_s", s.sim_time_s);
  g.attribute("steps", s.steps);
  g.attribute("end_reason", s.end_reason);
  g.attribute("detections", s.detections);
  g.attribute("thermals_detected", s.thermals_detected);
  g.attribute("thermals_identified", s.thermals_identified);
  g.attribute("false_detections", s.false_detections);
  g.attribute("thermal_beliefs", s.thermal_beliefs);
  g.attribute("planner_calls", s.planner_calls);
  g.attribute("planner_median_us", s.planner_median_us);
  g.attribute("planner_p99_us", s.planner_p99_us);
  g.attribute("reassignments", s.reassignments);
  g.attribute("thermal_climbs", s.thermal_climbs);
  g.attribute("conflicts_detected", s.conflicts_detected);
  g.attribute("rrt_calls", s.rrt_calls);
  g.attribute("rrt_failures", s.rrt_failures);
  g.attribute("separation_losses", s.separation_losses);
  std::vector<double> rows;
  for (const UavSummary& u : s.per_uav) {
    rows.insert(rows.end(), {static_cast<double>(u.id), u.distance_m, u.time_climbing_s,
                             u.altitude_gained_m, static_cast<double>(u.pois_visited),
                             static_cast<double>(u.failed), u.final_z_m});
  }
  g.write_table("per_uav",
                {{"id", true},
                 {"distance_m", false},
                 {"time_climbing_s", false},
                 {"altitude_gained_m", false},
                 {"pois_visited", true},
                 {"failed", true},
                 {"final_z_m", false}},
                rows);
}

void write_profile(h5::Group& root, const StageProfile& profile) {
  // Wall-clock measurements: the only part of the file that differs between runs.
  const h5::Group g = root.group("profile");
  g.attribute("ticks", profile.ticks);
  for (const Stage stage : kStages) {
    g.attribute(std::string(to_string(stage)) + "_s",
                profile.seconds[static_cast<std::size_t>(stage)]);
  }
}

}  // namespace

const char* version() { return "0.1.0"; }

const char* build_id() { return SOARSIM_BUILD_ID; }

std::mutex& hdf5_mutex() {
  static std::mutex m;
  return m;
}

namespace {

std::optional<std::string> read_string_attribute(hid_t file, const char* object, const char* name) {
  const hid_t a = H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) return std::nullopt;
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  char* text = nullptr;
  std::optional<std::string> out;
  if (H5Aread(a, type, &text) >= 0 && text != nullptr) {
    out = std::string(text);
    H5free_memory(text);
  }
  H5Tclose(type);
  H5Aclose(a);
  return out;
}

std::optional<std::uint64_t> read_u64_attribute(hid_t file, const char* object, const char* name) {
  const hid_t a = H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) return std::nullopt;
  std::uint64_t v = 0;
  const bool ok = H5Aread(a, H5T_NATIVE_UINT64, &v) >= 0;
  H5Aclose(a);
  return ok ? std::optional<std::uint64_t>(v) : std::nullopt;
}

}  // namespace

std::optional<RunSummary> read_run_summary(const std::string& path) {
  std::lock_guard<std::mutex> lock(hdf5_mutex());
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (!fs::exists(path)) return std::nullopt;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return std::nullopt;
  RunSummary s;
  bool ok = true;
  const auto number = [&](const char* name, auto& out) {
    const hid_t a = H5Aopen_by_name(f, "/summary", name, H5P_DEFAULT, H5P_DEFAULT);
    if (a < 0) {
      ok = false;
      return;
    }
    double v = 0.0;
    ok = ok && H5Aread(a, H5T_NATIVE_DOUBLE, &v) >= 0;
    H5Aclose(a);
    out = static_cast<std::remove_reference_t<decltype(out)>>(v);
  };
  double complete = 0.0;
  number("mission_complete", complete);
  s.mission_complete = complete != 0.0;
  number("elapsed_s", s.elapsed_s);
  number("pois_total", s.pois_total);
  number("pois_visited", s.pois_visited);
  number("min_altitude_m", s.min_altitude_m);
  number("wall_s", s.wall_s);
  if (const auto seed = read_u64_attribute(f, "/summary", "seed")) {
    s.seed = *seed;  // all 64 bits: a double would round it
  } else {
    ok = false;
  }
  number("uavs", s.uavs);
  number("uavs_failed", s.uavs_failed);
  number("sim_time_s", s.sim_time_s);
  number("steps", s.steps);
  number("detections", s.detections);
  number("thermals_detected", s.thermals_detected);
  number("thermals_identified", s.thermals_identified);
  number("false_detections", s.false_detections);
  number("conflicts_detected", s.conflicts_detected);
  number("rrt_calls", s.rrt_calls);
  number("rrt_failures", s.rrt_failures);
  number("separation_losses", s.separation_losses);
  number("thermal_climbs", s.thermal_climbs);
  H5Fclose(f);
  if (!ok) return std::nullopt;
  return s;
}

bool run_file_matches(const std::string& path, const RunIdentity& identity) {
  std::lock_guard<std::mutex> lock(hdf5_mutex());
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (!fs::exists(path)) return false;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return false;
  const std::optional<std::string> file_version = read_string_attribute(f, "/meta", "soarsim_version");
  const std::optional<std::string> file_build = read_string_attribute(f, "/meta", "soarsim_build");
  const std::optional<std::string> yaml = read_string_attribute(f, "/meta", "scenario_yaml");
  const std::optional<std::uint64_t> seed = read_u64_attribute(f, "/meta", "seed");
  const std::optional<std::uint64_t> uavs = read_u64_attribute(f, "/summary", "uavs");
  H5Fclose(f);
  return file_version == std::string(version()) && file_build == std::string(build_id()) &&
         yaml == identity.scenario_yaml &&
         seed == identity.seed && uavs == static_cast<std::uint64_t>(identity.uavs);
}

void write_atomically(const std::string& path,
                      const std::function<void(const std::string& temporary_path)>& write) {
  static std::atomic<unsigned> counter{0};
  const fs::path target(path);
  if (target.has_parent_path()) fs::create_directories(target.parent_path());
  const fs::path temporary = target.string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                             std::to_string(counter++);
  try {
    write(temporary.string());
    fs::rename(temporary, target);
  } catch (...) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
}

void write_run_file(const std::string& path, const Scenario& scenario, const RunResult& result) {
  std::lock_guard<std::mutex> lock(hdf5_mutex());
  write_atomically(path, [&](const std::string& temporary) {
    h5::File file(temporary);
    h5::Group& root = file.root();
    write_meta(root, scenario);
    write_tracks(root, result.log);
    write_pois(root, result.points);
    write_events(root, result.log);
    write_thermals(root, result);
    write_summary(root, result.summary);
    write_profile(root, result.profile);
    file.close();
  });
}

void write_field_file(const std::string& path, const Scenario& scenario,
                      const thermals::truth::ThermalField& field, double t_s, double z_m) {
  const thermals::truth::WindMap map = field.wind_map(t_s, z_m);
  std::vector<thermals::truth::Thermal> alive;
  for (const thermals::truth::Thermal& th : field.living()) {
    if (th.alive_at(t_s)) alive.push_back(th);
  }
  std::lock_guard<std::mutex> lock(hdf5_mutex());
  write_atomically(path, [&](const std::string& temporary) {
    h5::File file(temporary);
    h5::Group& root = file.root();
    write_meta(root, scenario);
    const h5::Group wind = root.group("wind_map");
    wind.write_matrix("w", map.w_mps, map.ny, map.nx);
    wind.write("x_m", map.x_m);
    wind.write("y_m", map.y_m);
    wind.attribute("t_s", t_s);
    wind.attribute("z_m", z_m);
    wind.attribute("layout", std::string("w[j][i] at (x_m[i], y_m[j]), m/s, cell centres"));
    write_thermal_table(root.group("thermals"), "truth", alive, &field, t_s);
    file.close();
  });
}

}  // namespace soarsim::sim
