#include "soarsim/sim/experiments/real_flights.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "soarsim/common/enum_names.hpp"
#include "soarsim/common/statistics.hpp"

namespace soarsim::sim::experiments {
namespace fl = flightlog;
using nlohmann::json;

namespace {

json scores_json(const fl::Scores& s) {
  return json{{"climbs", s.climbs},           {"climbs_detected", s.climbs_detected},
              {"recall", s.recall},           {"detections", s.detections},
              {"unconfirmed", s.unconfirmed}, {"unconfirmed_per_hour", s.unconfirmed_per_hour}};
}

json detection_json(const fl::Flight& f, const fl::Detection& d) {
  const auto [lat, lon] = f.frame.to_geodetic(horizontal(d.position_m));
  return json{{"t_s", d.t_s},
              {"lat_deg", lat},
              {"lon_deg", lon},
              {"x_m", d.position_m.x()},
              {"y_m", d.position_m.y()},
              {"z_m", d.position_m.z()},
              {"w_mps", d.centroid.strength_mps},
              {"centre_x_m", d.centroid.centre_m.x()},
              {"centre_y_m", d.centroid.centre_m.y()},
              {"radius_m", d.centroid.radius_m},
              {"ekf_w_mps", d.ekf.strength_mps},
              {"ekf_centre_x_m", d.ekf.centre_m.x()},
              {"ekf_centre_y_m", d.ekf.centre_m.y()},
              {"ekf_radius_m", d.ekf.radius_m}};
}

json climb_json(const fl::Flight& f, const fl::Climb& c, const fl::ScoreParams& p) {
  const auto [lat, lon] = f.frame.to_geodetic(c.centre_m);
  return json{{"start_s", c.start_s},
              {"end_s", c.end_s},
              {"lat_deg", lat},
              {"lon_deg", lon},
              {"x_m", c.centre_m.x()},
              {"y_m", c.centre_m.y()},
              {"climb_mps", c.climb_mps},
              {"gain_m", c.gain_m},
              {"circles", c.circles},
              {"circling_radius_m", c.circling_radius_m},
              {"drift_east_mps", c.drift_mps.x()},
              {"drift_north_mps", c.drift_mps.y()},
              {"scored", fl::scored(c, p)}};
}

double median_cadence_s(const fl::Flight& f) {
  std::vector<double> dt;
  for (std::size_t i = 1; i < f.samples.size(); ++i) dt.push_back(f.samples[i].t_s - f.samples[i - 1].t_s);
  return dt.empty() ? 0.0 : median(dt);
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

std::string optional_m(const std::optional<double>& v) { return v ? fixed(*v, 0) + " m" : "-"; }

std::string recall_text(const fl::Scores& s) {
  if (s.climbs == 0) return "-";
  return std::to_string(s.climbs_detected) + "/" + std::to_string(s.climbs) + " (" + fixed(100.0 * s.recall, 0) + " %)";
}

}  // namespace

json flight_json(const fl::IgcFile& file, const fl::FlightAnalysis& a, fl::AltitudeSignal signal) {
  const fl::Flight& f = a.flight;
  const fl::ScoreParams score_params;
  json out;
  out["flight"] = json{{"file", file.path},
                       {"flight", f.index + 1},
                       {"fixes", f.samples.size()},
                       {"duration_s", f.duration_s()},
                       {"start_s", f.span.start_s},
                       {"origin_lat_deg", f.frame.latitude_deg()},
                       {"origin_lon_deg", f.frame.longitude_deg()},
                       {"altitude_source", std::string(name_of(f.altitude_source))},
                       {"airspeed_logged", file.extension("TAS").has_value()},
                       {"repeated_timestamps", file.stats.repeated_timestamps},
                       {"backward_timestamps", file.stats.backward_timestamps},
                       {"invalid_fixes", file.stats.invalid_fixes},
                       {"midnight_rollovers", file.stats.midnight_rollovers},
                       {"longest_gap_s", file.stats.longest_gap_s}};
  out["signal"] = std::string(name_of(signal));
  out["detections"] = json::array();
  for (const fl::Detection& d : a.detections(signal)) out["detections"].push_back(detection_json(f, d));
  out["climbs"] = json::array();
  for (const fl::Climb& c : a.climbs) out["climbs"].push_back(climb_json(f, c, score_params));
  out["wind"] = a.wind_mps ? json{{"east_mps", a.wind_mps->x()}, {"north_mps", a.wind_mps->y()}} : json(nullptr);
  out["scores"] = scores_json(a.scores(signal));
  out["scores_by_signal"] = json{{"plain", scores_json(a.plain_scores)},
                                 {"total_energy", scores_json(a.total_energy_scores)}};
  return out;
}

std::vector<RealFlightRow> real_flight_rows(const std::string& path, const fl::AnalysisParams& params) {
  const fl::IgcFile file = fl::read_igc(path);
  std::vector<RealFlightRow> rows;
  if (file.fixes.empty()) return rows;
  const fl::LocalFrame frame(file.fixes.front().latitude_deg, file.fixes.front().longitude_deg);
  const std::size_t flights = fl::split_flights(fl::samples_of(file, frame)).size();
  for (std::size_t k = 0; k < flights; ++k) {
    const fl::FlightAnalysis a = fl::analyse_flight(fl::read_flight(file, static_cast<int>(k)), params);
    RealFlightRow r;
    r.file = std::filesystem::path(path).filename().string();
    r.flight = static_cast<int>(k) + 1;
    r.flights_in_file = static_cast<int>(flights);
    r.duration_s = a.flight.duration_s();
    r.fixes = a.flight.samples.size();
    r.cadence_s = median_cadence_s(a.flight);
    r.altitude_source = a.flight.altitude_source;
    r.airspeed_logged = file.extension("TAS").has_value();
    r.climbs = static_cast<int>(a.climbs.size());
    r.scored_climbs = a.plain_scores.climbs;
    r.plain = a.plain_scores;
    r.total_energy = a.total_energy_scores;
    // Algorithm 1 as written: the same climbs and wind, only the detector differs.
    fl::AnalysisParams at_end = params;
    at_end.detector.sustained_climb_s.reset();
    r.total_energy_at_end =
        fl::score(a.climbs,
                  fl::detect_thermals(a.flight, fl::AltitudeSignal::total_energy, at_end, a.wind_mps.value_or(Vec2::Zero())),
                  a.flight.duration_s(), params.scores);
    r.scatter_centroid_m = fl::centre_scatter_m(a.climbs, a.total_energy, false, params.scores);
    r.scatter_ekf_m = fl::centre_scatter_m(a.climbs, a.total_energy, true, params.scores);
    r.wind_mps = a.wind_mps;
    rows.push_back(r);
  }
  return rows;
}

std::string real_flights_markdown(const std::vector<RealFlightRow>& rows, const std::string& command,
                                  const fl::AnalysisParams& params) {
  const std::optional<double>& sustained_s = params.detector.sustained_climb_s;
  std::ostringstream o;
  o << "# Real flights through Algorithm 1 (soarsim real-flights)\n\n    " << command << "\n\n"
    << "Every flight of every IGC file (../shared/data/igc, copied in tests/data/igc). Climbs: circling\n"
    << "climbs found by the turn rate (flightlog/climbs.hpp); scored: those of 60 s or more at 0.5 m/s\n"
    << "or more. Recall: scored climbs with a detection from 60 s before their start to 30 s after,\n"
    << "the glider then within 300 m of the climb's first circle. Unconfirmed: detections with no climb\n"
    << "starting within 120 s and outside every climb (per hour of flight). Plain: on the altitude;\n"
    << "total energy: altitude + v^2/2g, v the logged TAS, else the ground speed less the wind.\n"
    << (sustained_s ? "Algorithm 1 also detects a climb still going on after " + fixed(*sustained_s, 0) +
                          " s (a circling glider climbs until\nthe lift ends); "
                    : std::string("Algorithm 1 detects a climb at its end only; "))
    << "'at its end' is Algorithm 1 as the paper writes it, on the total energy.\n"
    << "Scatter: the median over climbs of the RMS spread of the centre estimates of the passes\n"
    << "detected in one climb (total-energy signal). Wind: the circles' mean drift.\n\n"
    << "| file | flight | duration | fixes | cadence | altitude | TAS | climbs | scored | recall plain | "
       "recall total energy | recall total energy at its end | unconfirmed/h plain | unconfirmed/h total energy | scatter centroid | "
       "scatter EKF | wind (east, north) |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const RealFlightRow& r : rows) {
    o << "| " << r.file << " | " << r.flight << " of " << r.flights_in_file << " | " << fixed(r.duration_s / 3600.0, 2)
      << " h | " << r.fixes << " | " << fixed(r.cadence_s, 0) << " s | " << name_of(r.altitude_source) << " | "
      << (r.airspeed_logged ? "yes" : "no") << " | " << r.climbs << " | " << r.scored_climbs << " | "
      << recall_text(r.plain) << " | " << recall_text(r.total_energy) << " | " << recall_text(r.total_energy_at_end)
      << " | "
      << fixed(r.plain.unconfirmed_per_hour, 1) << " | " << fixed(r.total_energy.unconfirmed_per_hour, 1) << " | "
      << optional_m(r.scatter_centroid_m) << " | " << optional_m(r.scatter_ekf_m) << " | "
      << (r.wind_mps ? "(" + fixed(r.wind_mps->x(), 1) + ", " + fixed(r.wind_mps->y(), 1) + ") m/s" : "-")
      << " |\n";
  }
  return o.str();
}

}  // namespace soarsim::sim::experiments
