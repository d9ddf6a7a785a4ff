#include "soarsim/sim/run_output.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <system_error>
#include <type_traits>

#include "hdf5_file.hpp"
#include "record_io.hpp"
#include "soarsim/sim/run_file.hpp"
#include "soarsim/sim/run_meta.hpp"
#include "soarsim_build_id.hpp"
#include "soarsim/planner/flight_plan.hpp"

namespace soarsim::sim {
namespace {

namespace fs = std::filesystem;

void write_meta(h5::Group& root, const Scenario& scenario) {
  const h5::Group meta = root.group("meta");
  write_record_attributes(meta, run_meta_of(scenario));
  if (const std::optional<GeodeticOrigin>& o = scenario.environment.origin) {
    write_record_attributes(meta, OriginMeta{o->latitude_deg, o->longitude_deg, o->altitude_m});
  }
  if (!scenario.settings.empty()) write_record_attributes(meta, SettingsMeta{settings_text(scenario.settings)});
}

void write_tracks(h5::Group& root, const RunLog& log) {
  const h5::Group uavs = root.group("uavs");
  for (std::size_t i = 0; i < log.tracks.size(); ++i) {
    write_record_arrays(uavs.group(std::to_string(i)), log.tracks[i]);
  }
}

void write_pois(h5::Group& root, const std::vector<planner::MissionPoint>& points) {
  write_record_arrays(root.group("pois"), poi_records(points));
}

void write_events(h5::Group& root, const RunLog& log) {
  const h5::Group events = root.group("events");
  log.events.for_each([&](const auto& table) {
    using R = typename std::decay_t<decltype(table)>::value_type;
    write_record_table(events, std::string(R::info.name), table);
  });
}

void write_thermals(h5::Group& root, const RunResult& result) {
  const h5::Group g = root.group("thermals");
  // /thermals/all: every thermal that lived, at its birth.
  write_record_table(g, "all", birth_records(result.thermals));
  write_record_table(g, "track", result.log.thermal_track);
}

void write_summary(h5::Group& root, const RunSummary& s) {
  const h5::Group g = root.group("summary");
  write_record_attributes(g, s);
  write_record_table(g, "per_uav", s.per_uav);
}

void write_profile(h5::Group& root, const StageProfile& profile) {
  // Wall-clock measurements: the only part of the file that differs between runs.
  const h5::Group g = root.group("profile");
  write_record_attributes(g, profile);
  for (std::size_t i = 0; i < kStageCount; ++i) {
    g.attribute(std::string(StageProfile::kSecondsNames[i]), profile.seconds[i]);
  }
}

}  // namespace

const char* version() { return "0.1.0"; }

const char* build_id() { return SOARSIM_BUILD_ID; }

std::mutex& hdf5_mutex() {
  static std::mutex m;
  return m;
}

namespace detail {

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

std::optional<double> read_double_attribute(hid_t file, const char* object, const char* name) {
  const hid_t a = H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) return std::nullopt;
  double v = 0.0;
  const bool ok = H5Aread(a, H5T_NATIVE_DOUBLE, &v) >= 0;
  H5Aclose(a);
  return ok ? std::optional<double>(v) : std::nullopt;
}

std::optional<std::uint64_t> read_u64_attribute(hid_t file, const char* object, const char* name) {
  const hid_t a = H5Aopen_by_name(file, object, name, H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) return std::nullopt;
  std::uint64_t v = 0;
  const bool ok = H5Aread(a, H5T_NATIVE_UINT64, &v) >= 0;
  H5Aclose(a);
  return ok ? std::optional<std::uint64_t>(v) : std::nullopt;
}

}  // namespace detail

std::optional<RunSummary> read_run_summary(const std::string& path) {
  std::lock_guard<std::mutex> lock(hdf5_mutex());
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (!fs::exists(path)) return std::nullopt;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return std::nullopt;
  std::optional<RunSummary> s = read_record_attributes<RunSummary>(f, "/summary");
  H5Fclose(f);
  return s;
}

bool run_file_matches(const std::string& path, const RunIdentity& identity) {
  std::lock_guard<std::mutex> lock(hdf5_mutex());
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (!fs::exists(path)) return false;
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return false;
  const std::optional<std::string> file_version = detail::read_string_attribute(f, "/meta", "soarsim_version");
  const std::optional<std::string> file_build = detail::read_string_attribute(f, "/meta", "soarsim_build");
  const std::optional<std::string> yaml = detail::read_string_attribute(f, "/meta", "scenario_yaml");
  const std::optional<std::uint64_t> seed = detail::read_u64_attribute(f, "/meta", "seed");
  const std::optional<std::uint64_t> uavs = detail::read_u64_attribute(f, "/summary", "uavs");
  const std::string settings = detail::read_string_attribute(f, "/meta", "settings").value_or("");
  H5Fclose(f);
  return file_version == std::string(version()) && file_build == std::string(build_id()) &&
         yaml == identity.scenario_yaml && settings == identity.settings &&
         seed == identity.seed && uavs == static_cast<std::uint64_t>(identity.uavs);
}

void write_atomically(const std::string& path,
                      const std::function<void(const std::string& temporary_path)>& write) {
  static std::atomic<unsigned> counter{0};
  const fs::path target(path);
  const fs::path temporary = target.string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                             std::to_string(counter++);
  const auto not_replaceable = [&] {
    std::error_code ec;
    const fs::file_status s = fs::symlink_status(target, ec);
    return fs::exists(s) && !fs::is_regular_file(s) && !fs::is_symlink(s);
  };
  try {
    if (not_replaceable()) throw std::runtime_error("exists and is not a regular file; not replaced");
    if (target.has_parent_path()) fs::create_directories(target.parent_path());
    write(temporary.string());
    if (not_replaceable()) throw std::runtime_error("exists and is not a regular file; not replaced");
    fs::rename(temporary, target);
  } catch (const std::exception& e) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    const fs::filesystem_error* fe = dynamic_cast<const fs::filesystem_error*>(&e);
    throw std::runtime_error(path + ": " + (fe != nullptr ? fe->code().message() : std::string(e.what())));
  }
}

void write_text_atomically(const std::string& path, const std::string& text) {
  write_atomically(path, [&](const std::string& temporary) { write_whole_file(temporary, text); });
}

void write_whole_file(const std::string& path, std::string_view contents) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) throw std::runtime_error(std::string("cannot be written (") + std::strerror(errno) + ")");
  const bool written = std::fwrite(contents.data(), 1, contents.size(), f) == contents.size();
  const int write_errno = errno;
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) {
    throw std::runtime_error(std::string("cannot be written (") + std::strerror(written ? errno : write_errno) + ")");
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

double wind_map_cells(const EnvironmentParams& e) {
  return std::ceil(e.width_m / e.cell_size_m) * std::ceil(e.height_m / e.cell_size_m);
}

void write_field_file(const std::string& path, const Scenario& scenario,
                      const thermals::truth::ThermalField& field, double t_s, double z_m) {
  const thermals::truth::WindMap map = field.wind_map(t_s, z_m);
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
    write_record_table(root.group("thermals"), "truth", alive_records(field, t_s));
    file.close();
  });
}

}  // namespace soarsim::sim
