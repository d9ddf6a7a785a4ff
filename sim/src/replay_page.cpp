#include "soarsim/sim/replay_page.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "replay_page_template.hpp"  // generated from sim/viewer/replay.html
#include "soarsim/common/enum_names.hpp"
#include "soarsim/sim/run_file.hpp"
#include "soarsim/thermals/truth/field.hpp"

namespace soarsim::sim {
namespace {

using nlohmann::json;

std::string base64(const void* data, std::size_t bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = static_cast<const unsigned char*>(data);
  std::string out;
  out.reserve((bytes + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes; i += 3) {
    const std::uint32_t n = (std::uint32_t{p[i]} << 16) | (i + 1 < bytes ? std::uint32_t{p[i + 1]} << 8 : 0u) |
                            (i + 2 < bytes ? std::uint32_t{p[i + 2]} : 0u);
    out += kDigits[(n >> 18) & 63];
    out += kDigits[(n >> 12) & 63];
    out += i + 1 < bytes ? kDigits[(n >> 6) & 63] : '=';
    out += i + 2 < bytes ? kDigits[n & 63] : '=';
  }
  return out;
}

template <class T>
std::string base64_of(const std::vector<T>& values) {
  return base64(values.data(), values.size() * sizeof(T));
}

/// A planar box that grows to hold what is added.
struct Box {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  void add(double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
  }
  json to_json() const { return {{"x0", x0}, {"y0", y0}, {"x1", x1}, {"y1", y1}}; }
};

/// The tracks, every stride-th sample and each track's last, as float32 and int8 arrays.
json tracks_json(const std::vector<std::vector<TrackSample>>& tracks, std::size_t stride, Box& box,
                 ReplayPageStats& stats) {
  json out = json::array();
  for (std::size_t u = 0; u < tracks.size(); ++u) {
    std::vector<float> t, x, y, z;
    std::vector<std::int8_t> mode;
    const std::vector<TrackSample>& track = tracks[u];
    for (std::size_t i = 0; i < track.size(); ++i) {
      if (i % stride != 0 && i + 1 != track.size()) continue;
      const TrackSample& s = track[i];
      t.push_back(static_cast<float>(s.t_s)), x.push_back(static_cast<float>(s.x_m));
      y.push_back(static_cast<float>(s.y_m)), z.push_back(static_cast<float>(s.z_m));
      mode.push_back(static_cast<std::int8_t>(s.mode));
      box.add(s.x_m, s.y_m);
    }
    stats.track_samples += t.size();
    out.push_back({{"id", u}, {"t", base64_of(t)}, {"x", base64_of(x)}, {"y", base64_of(y)}, {"z", base64_of(z)},
                   {"mode", base64_of(mode)}});
  }
  return out;
}

std::size_t stride_for(const std::vector<std::vector<TrackSample>>& tracks, std::size_t max_samples) {
  std::size_t total = 0;
  for (const auto& t : tracks) total += t.size();
  return std::max<std::size_t>(1, (total + max_samples - 1) / std::max<std::size_t>(1, max_samples));
}

/// The mean altitude at t_s of the UAVs whose tracks span it (fallback if none).
double mean_altitude_at(const std::vector<std::vector<TrackSample>>& tracks, double t_s, double fallback) {
  double sum = 0.0;
  int n = 0;
  for (const auto& track : tracks) {
    if (track.empty() || track.front().t_s > t_s || track.back().t_s < t_s) continue;
    const auto it = std::lower_bound(track.begin(), track.end(), t_s,
                                     [](const TrackSample& s, double t) { return s.t_s < t; });
    if (it == track.end() || it->mode == FlightMode::failed) continue;
    sum += it->z_m, ++n;
  }
  return n > 0 ? sum / n : fallback;
}

/// One wind map block-averaged by `block` cells each way, quantised to 8 bits.
json frame_json(const thermals::truth::WindMap& map, std::size_t block, std::size_t nx, std::size_t ny, double t_s,
                double z_m) {
  std::vector<double> w(nx * ny, 0.0);
  std::vector<int> n(nx * ny, 0);
  for (std::size_t j = 0; j < map.ny; ++j) {
    for (std::size_t i = 0; i < map.nx; ++i) {
      const std::size_t k = (j / block) * nx + i / block;
      w[k] += map.w_mps[j * map.nx + i], ++n[k];
    }
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t k = 0; k < w.size(); ++k) {
    w[k] /= std::max(1, n[k]);
    lo = std::min(lo, w[k]), hi = std::max(hi, w[k]);
  }
  if (!(hi > lo)) hi = lo + 1e-6;
  std::vector<std::uint8_t> q(w.size());
  for (std::size_t k = 0; k < w.size(); ++k) q[k] = static_cast<std::uint8_t>(std::lround((w[k] - lo) / (hi - lo) * 255.0));
  return {{"t", t_s}, {"z", z_m}, {"lo", lo}, {"hi", hi}, {"w", base64_of(q)}};
}

/// The true wind map over the run, from the scenario and seed its file keeps.
json wind_json(const RunFile& run, const Scenario& parsed, double t_end_s, const ReplayOptions& o,
               ReplayPageStats& stats) {
  const Scenario s = resolve_scenario(parsed, {run.meta.seed, static_cast<int>(run.summary.uavs)});
  thermals::truth::ThermalField field(s.thermals.field, s.initial_thermals, s.field_seed());
  const double cell = s.environment.cell_size_m;
  const auto cells_x = static_cast<std::size_t>(std::ceil(s.environment.width_m / cell));
  const auto cells_y = static_cast<std::size_t>(std::ceil(s.environment.height_m / cell));
  const std::size_t block = std::max<std::size_t>(1, (std::max(cells_x, cells_y) + o.max_cells_per_side - 1) /
                                                         o.max_cells_per_side);
  const std::size_t nx = (cells_x + block - 1) / block, ny = (cells_y + block - 1) / block;
  const double period = std::max(o.min_frame_period_s, t_end_s / static_cast<double>(std::max<std::size_t>(1, o.max_frames)));
  json frames = json::array();
  for (double t = 0.0; t <= t_end_s + 1e-9; t += period) {
    field.advance_to(t);
    const double z = mean_altitude_at(run.log.tracks, t, s.uavs.z_m);
    frames.push_back(frame_json(field.wind_map(t, z), block, nx, ny, t, z));
  }
  stats.frames = frames.size();
  return {{"nx", nx}, {"ny", ny}, {"x0", 0.0}, {"y0", 0.0}, {"dx", cell * static_cast<double>(block)},
          {"dy", cell * static_cast<double>(block)}, {"period_s", period}, {"frames", frames}};
}

/// The believed thermals: estimates [t, x, y, r, drift x, drift y, identified] from
/// the first detection on, until forgotten or merged into another.
json beliefs_json(const EventLog& events) {
  struct Belief {
    double from = 0.0;
    std::optional<double> until;
    json estimates = json::array();
  };
  std::map<std::int64_t, Belief> beliefs;
  for (const ThermalDetectedEvent& d : events.of<ThermalDetectedEvent>()) {
    if (d.kind != planner::ThermalUpdate::Kind::first_detection) continue;
    Belief& b = beliefs[d.thermal.value()];
    b.from = d.t_s;
    b.estimates.push_back({d.t_s, d.x_m, d.y_m, d.radius_m, 0.0, 0.0, false});
  }
  for (const ThermalIdentifiedEvent& e : events.of<ThermalIdentifiedEvent>()) {
    beliefs[e.thermal.value()].estimates.push_back(
        {e.t_s, e.x_m, e.y_m, e.radius_m, e.drift_x_mps, e.drift_y_mps, true});
  }
  for (const ThermalMergedEvent& m : events.of<ThermalMergedEvent>()) {
    beliefs[m.thermal.value()].until = m.t_s;
    beliefs[m.into.value()].estimates.push_back(
        {m.t_s, m.x_m, m.y_m, m.radius_m, m.drift_x_mps, m.drift_y_mps, m.identified});
  }
  for (const ThermalForgottenEvent& f : events.of<ThermalForgottenEvent>()) beliefs[f.thermal.value()].until = f.t_s;
  json out = json::array();
  for (auto& [id, b] : beliefs) {
    if (b.estimates.empty()) continue;
    // The page reads each belief's estimates in time order (a merge's among its passes').
    std::stable_sort(b.estimates.begin(), b.estimates.end(),
                     [](const json& x, const json& y) { return x[0].get<double>() < y[0].get<double>(); });
    out.push_back({{"id", id}, {"from", b.from}, {"until", b.until ? json(*b.until) : json(nullptr)},
                   {"estimates", b.estimates}});
  }
  return out;
}

/// Where a UAV was at t_s (its track's last sample before; the origin if none).
std::pair<double, double> where(const std::vector<std::vector<TrackSample>>& tracks, UavId uav, double t_s) {
  const auto u = static_cast<std::size_t>(std::max<std::int64_t>(0, uav.value()));
  if (u >= tracks.size() || tracks[u].empty()) return {0.0, 0.0};
  const auto it = std::upper_bound(tracks[u].begin(), tracks[u].end(), t_s,
                                   [](double t, const TrackSample& s) { return t < s.t_s; });
  const TrackSample& s = it == tracks[u].begin() ? *it : *(it - 1);
  return {s.x_m, s.y_m};
}

json event(double t_s, const char* kind, std::int64_t uav, const std::string& text, double x = 0.0, double y = 0.0) {
  return {{"t", t_s}, {"kind", kind}, {"uav", uav}, {"text", text}, {"x", x}, {"y", y}};
}

/// The timeline, in time order.
json events_json(const RunLog& log) {
  const EventLog& e = log.events;
  json out = json::array();
  const auto uav = [](UavId id) { return "UAV " + std::to_string(id.value()); };
  for (const auto& d : e.of<ThermalDetectedEvent>()) {
    out.push_back(event(d.t_s, "detection", d.uav.value(), uav(d.uav) + ": thermal " + std::to_string(d.thermal.value()) +
                                                               " " + std::string(name_of(d.kind))));
  }
  for (const auto& i : e.of<ThermalIdentifiedEvent>()) {
    out.push_back(event(i.t_s, "identification", i.uav.value(),
                        "thermal " + std::to_string(i.thermal.value()) + " identified (" + std::to_string(i.passes) +
                            " passes)"));
  }
  for (const auto& r : e.of<RrtResolutionEvent>()) {
    out.push_back(event(r.t_s, "conflict", r.uav.value(),
                        "conflict: " + std::to_string(r.uavs) + " UAVs replanned, " + std::string(name_of(r.status))));
  }
  for (const auto& l : e.of<SeparationLossEvent>()) {
    const auto [x, y] = where(log.tracks, l.uav_a, l.t_s);
    out.push_back(event(l.t_s, "loss", l.uav_a.value(),
                        "LOSS of separation: " + uav(l.uav_a) + " and " + uav(l.uav_b) + ", " +
                            std::to_string(static_cast<int>(l.horizontal_m)) + " m apart",
                        x, y));
  }
  for (const auto& f : e.of<UavFailedEvent>()) {
    out.push_back(event(f.t_s, "failure", f.uav.value(), uav(f.uav) + " below the minimum altitude", f.x_m, f.y_m));
  }
  for (const auto& v : e.of<PoiVisitedEvent>()) {
    out.push_back(event(v.t_s, "visit", v.uav.value(), uav(v.uav) + " visited PoI " + std::to_string(v.point.value())));
  }
  std::stable_sort(out.begin(), out.end(), [](const json& a, const json& b) { return a["t"] < b["t"]; });
  return out;
}

std::string fill(json data) {
  std::string text = data.dump();
  // Inside <script>: "</" would end it.
  for (std::size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 3)) text.insert(at + 1, "\\");
  std::string page(kReplayPageTemplate);
  const std::string marker = "/*SOARSIM_DATA*/";
  const std::size_t at = page.find(marker);
  if (at == std::string::npos) throw std::logic_error("replay page template: no data marker");
  return page.replace(at, marker.size(), text);
}

json modes_json() {
  json modes = json::array();
  for (const std::string_view m : kFlightModeNames) modes.push_back(std::string(m));
  return modes;
}

json run_data(const std::string& path, const ReplayOptions& o, ReplayPageStats& stats) {
  const RunFile run = read_run_file(path);
  Box box;
  box.add(0.0, 0.0);
  double t_end = 0.0;
  for (const auto& t : run.log.tracks) {
    if (!t.empty()) t_end = std::max(t_end, t.back().t_s);
  }
  const std::size_t stride = stride_for(run.log.tracks, o.max_track_samples);
  json d;
  d["uavs"] = tracks_json(run.log.tracks, stride, box, stats);
  const Scenario parsed = parse_scenario_text(run.meta.scenario_file, run.meta.scenario_yaml,
                                              parse_settings_text(run.settings));
  box.add(parsed.environment.width_m, parsed.environment.height_m);
  d["wind"] = wind_json(run, parsed, t_end, o, stats);
  json maneuvers = json::array();
  for (const ManeuverEvent& m : run.log.events.of<ManeuverEvent>()) {
    maneuvers.push_back({m.uav.value(), m.t_s, m.t_s + m.duration_s});
  }
  d["maneuvers"] = maneuvers;
  json pois = json::array();
  for (const PoiRecord& p : run.pois) pois.push_back({p.x_m, p.y_m, std::isnan(p.visit_t_s) ? json(nullptr) : json(p.visit_t_s)});
  d["pois"] = pois;
  d["beliefs"] = beliefs_json(run.log.events);
  d["events"] = events_json(run.log);
  d["area"] = box.to_json();
  d["t_start"] = 0.0;
  d["t_end"] = t_end;
  d["step_s"] = run.meta.log_period_s;
  d["title"] = run.meta.scenario_file + ", seed " + std::to_string(run.meta.seed) + ", " +
               std::to_string(run.summary.uavs) + (run.summary.uavs == 1 ? " UAV: " : " UAVs: ") +
               (run.summary.mission_complete ? "complete" : "not complete") + " at " +
               std::to_string(static_cast<int>(std::lround(run.summary.elapsed_s))) + " s";
  stats.track_stride = stride;
  return d;
}

json flight_data(const std::string& path, const ReplayOptions& o, ReplayPageStats& stats) {
  const FlightFile f = read_flight_file(path);
  const std::vector<std::vector<TrackSample>> tracks{f.track};
  Box box;
  const std::size_t stride = stride_for(tracks, o.max_track_samples);
  json d;
  d["uavs"] = tracks_json(tracks, stride, box, stats);
  const double margin = std::max(100.0, 0.05 * std::max(box.x1 - box.x0, box.y1 - box.y0));
  box.add(box.x0 - margin, box.y0 - margin);
  box.add(box.x1 + margin, box.y1 + margin);
  d["wind"] = nullptr;
  json climbs = json::array();
  for (const ClimbRecord& c : f.climbs) climbs.push_back({c.start_s, c.end_s, c.x_m, c.y_m, c.gain_m});
  d["climbs"] = climbs;
  RunLog log;
  log.tracks = tracks;
  log.events.of<ThermalDetectedEvent>() = f.detections;
  d["events"] = events_json(log);
  d["beliefs"] = json::array();
  d["area"] = box.to_json();
  d["t_start"] = f.track.empty() ? 0.0 : f.track.front().t_s;
  d["t_end"] = f.track.empty() ? 0.0 : f.track.back().t_s;
  d["step_s"] = f.track.size() > 1 ? (f.track.back().t_s - f.track.front().t_s) / static_cast<double>(f.track.size() - 1) : 1.0;
  d["title"] = std::filesystem::path(f.meta.source_file).filename().string() + ", flight " +
               std::to_string(f.meta.flight) + ": " + std::to_string(f.climbs.size()) + " climbs, " +
               std::to_string(f.detections.size()) + " detections (" + std::string(name_of(f.meta.signal)) + ")";
  stats.track_stride = stride;
  stats.flight = true;
  return d;
}

}  // namespace

std::string replay_page(const std::string& path, const ReplayOptions& options, ReplayPageStats* stats) {
  ReplayPageStats s;
  json data = is_flight_file(path) ? flight_data(path, options, s) : run_data(path, options, s);
  data["modes"] = modes_json();
  data["trail_s"] = options.trail_s;
  data["decimation"] = {{"track_stride", s.track_stride}, {"frames", s.frames}};
  s.uavs = data["uavs"].size();
  s.events = data["events"].size();
  std::string page = fill(std::move(data));
  s.bytes = page.size();
  if (stats != nullptr) *stats = s;
  return page;
}

}  // namespace soarsim::sim
