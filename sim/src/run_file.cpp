#include "soarsim/sim/run_file.hpp"

#include <hdf5.h>

#include <filesystem>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <type_traits>

#include "record_io.hpp"
#include "soarsim/sim/run_output.hpp"

namespace soarsim::sim {
namespace {

/// Closes the file however reading ends.
struct OpenFile {
  hid_t id;
  ~OpenFile() { H5Fclose(id); }
};

template <class R>
R required_attributes(hid_t file, const char* object, const std::string& path) {
  std::optional<R> record = read_record_attributes<R>(file, object);
  if (!record) throw std::runtime_error(path + ": " + object + ": attributes missing or unreadable (not a run file?)");
  return *record;
}

RunFile read_open_file(hid_t f, const std::string& path) {
  RunFile out;
  out.meta = required_attributes<RunMeta>(f, "/meta", path);
  out.origin = read_record_attributes<OriginMeta>(f, "/meta");
  out.settings = detail::read_string_attribute(f, "/meta", "settings").value_or("");
  out.summary = required_attributes<RunSummary>(f, "/summary", path);
  out.summary.per_uav = read_record_table<UavSummary>(f, "/summary/per_uav");
  for (std::int64_t i = 0; i < out.summary.uavs; ++i) {
    out.log.tracks.push_back(read_record_arrays<TrackSample>(f, "/uavs/" + std::to_string(i)));
  }
  out.log.events.for_each([&](auto& table) {
    using R = typename std::decay_t<decltype(table)>::value_type;
    table = read_record_table<R>(f, "/events/" + std::string(R::info.name));
  });
  out.log.thermal_track = read_record_table<ThermalTrackSample>(f, "/thermals/track");
  out.pois = read_record_arrays<PoiRecord>(f, "/pois");
  out.thermals = read_record_table<ThermalRecord>(f, "/thermals/all");
  return out;
}

FlightFile read_open_flight(hid_t f, const std::string& path) {
  FlightFile out;
  out.meta = required_attributes<FlightMeta>(f, "/meta", path);
  out.track = read_record_arrays<TrackSample>(f, "/uavs/0");
  out.detections = read_record_table<ThermalDetectedEvent>(f, "/events/thermal_detected");
  out.climbs = read_record_table<ClimbRecord>(f, "/climbs");
  return out;
}

/// reader(open file, path), its errors naming path.
template <class Reader>
auto read_hdf5(const std::string& path, Reader reader) {
  std::lock_guard<std::mutex> lock(hdf5_mutex());
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error(path + ": no such file");
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error(path + ": not an HDF5 file (or unreadable)");
  const OpenFile open{f};
  try {
    return reader(f, path);
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    throw std::runtime_error(what.rfind(path, 0) == 0 ? what : path + ": " + what);
  }
}

}  // namespace

RunFile read_run_file(const std::string& path) { return read_hdf5(path, read_open_file); }

FlightFile read_flight_file(const std::string& path) { return read_hdf5(path, read_open_flight); }

bool is_flight_file(const std::string& path) {
  try {
    return read_hdf5(path, [](hid_t f, const std::string&) {
      return detail::read_string_attribute(f, "/meta", "source_file").has_value();
    });
  } catch (const std::runtime_error&) {
    return false;
  }
}

RunMeta run_meta_of(const Scenario& scenario) {
  RunMeta m;
  m.soarsim_version = version();
  m.soarsim_build = build_id();
  m.seed = scenario.simulation.seed;
  m.scenario_file = scenario.file;
  m.scenario_yaml = scenario.source_text;
  m.dt_s = scenario.simulation.dt_s;
  m.log_period_s = scenario.output.log_period_s;
  m.frame = "x east, y north, z up (m); heading from x, counter-clockwise (rad)";
  return m;
}

std::vector<PoiRecord> poi_records(const std::vector<planner::MissionPoint>& points) {
  std::vector<PoiRecord> pois;
  for (const planner::MissionPoint& p : points) {
    if (p.kind != planner::PointKind::poi) continue;  // thermal points: /events/thermal_point_visited
    pois.push_back(PoiRecord{p.id, p.position_m.x(), p.position_m.y(),
                             p.visited ? p.visited_s : std::numeric_limits<double>::quiet_NaN(),
                             p.visited ? p.visitor : UavId::none()});
  }
  return pois;
}

std::vector<ThermalRecord> birth_records(const std::vector<thermals::truth::Thermal>& thermals) {
  std::vector<ThermalRecord> rows;
  for (const thermals::truth::Thermal& th : thermals) {
    const Vec2 c = th.centre_at(th.birth_s);
    rows.push_back(ThermalRecord{th.id, c.x(), c.y(), th.peak_mps, th.radius_m, th.max_altitude_m,
                                 th.drift_mps.x(), th.drift_mps.y(), th.birth_s, th.lifetime_s});
  }
  return rows;
}

std::vector<ThermalRecord> alive_records(const thermals::truth::ThermalField& field, double t_s) {
  std::vector<ThermalRecord> rows;
  for (const thermals::truth::Thermal& th : field.living()) {
    if (!th.alive_at(t_s)) continue;
    const Vec2 c = th.centre_at(t_s);
    rows.push_back(ThermalRecord{th.id, c.x(), c.y(), field.peak_at(th, t_s), th.radius_m, th.max_altitude_m,
                                 th.drift_mps.x(), th.drift_mps.y(), th.birth_s, th.lifetime_s});
  }
  return rows;
}

RunFile run_file_of(const Scenario& scenario, const RunResult& result) {
  RunFile out;
  out.meta = run_meta_of(scenario);
  if (const std::optional<GeodeticOrigin>& o = scenario.environment.origin) {
    out.origin = OriginMeta{o->latitude_deg, o->longitude_deg, o->altitude_m};
  }
  out.settings = settings_text(scenario.settings);
  out.summary = result.summary;
  out.log = result.log;
  out.pois = poi_records(result.points);
  out.thermals = birth_records(result.thermals);
  return out;
}

}  // namespace soarsim::sim
