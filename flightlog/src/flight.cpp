#include "soarsim/flightlog/flight.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "soarsim/common/angles.hpp"
#include "soarsim/common/statistics.hpp"

namespace soarsim::flightlog {
namespace {

// WGS-84, as scripts/results.py's to_geodetic.
constexpr double kSemiMajor_m = 6378137.0;
constexpr double kEccentricity2 = 6.69437999014e-3;
constexpr double kKmhToMps = 1.0 / 3.6;

double median_or_zero(const std::vector<double>& v) { return v.empty() ? 0.0 : median(v); }

/// The ground speed at i, over the fixes either side (one side at the ends).
double ground_speed(const std::vector<FlightSample>& s, std::size_t i) {
  const std::size_t a = i == 0 ? 0 : i - 1, b = std::min(i + 1, s.size() - 1);
  const double dt = s[b].t_s - s[a].t_s;
  return dt > 0.0 ? horizontal(s[b].position_m - s[a].position_m).norm() / dt : 0.0;
}

void add_airspeed(const IgcFile& file, std::vector<FlightSample>& samples) {
  const std::optional<std::size_t> tas = file.extension("TAS");
  if (!tas) return;
  std::vector<std::int64_t> values;
  std::vector<double> speeds;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& v = file.fixes[i].extensions[*tas];
    if (v && *v > 0) {
      values.push_back(*v);
      speeds.push_back(samples[i].ground_speed_mps);
    }
  }
  if (values.empty()) return;
  const double scale = airspeed_scale(values, median_or_zero(speeds));
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& v = file.fixes[i].extensions[*tas];
    if (v && *v > 0) samples[i].airspeed_mps = static_cast<double>(*v) * scale;
  }
}

}  // namespace

LocalFrame::LocalFrame(double latitude_deg, double longitude_deg)
    : latitude_deg_(latitude_deg), longitude_deg_(longitude_deg) {
  const double phi = latitude_deg * kPi / 180.0;
  const double s = 1.0 - kEccentricity2 * std::sin(phi) * std::sin(phi);
  metres_per_rad_north_ = kSemiMajor_m * (1.0 - kEccentricity2) / std::pow(s, 1.5);
  metres_per_rad_east_ = kSemiMajor_m / std::sqrt(s) * std::cos(phi);
}

Vec2 LocalFrame::to_local(double latitude_deg, double longitude_deg) const {
  const double dlon = std::remainder(longitude_deg - longitude_deg_, 360.0);
  return Vec2(dlon * kPi / 180.0 * metres_per_rad_east_, (latitude_deg - latitude_deg_) * kPi / 180.0 * metres_per_rad_north_);
}

std::pair<double, double> LocalFrame::to_geodetic(const Vec2& p_m) const {
  return {latitude_deg_ + p_m.y() / metres_per_rad_north_ * 180.0 / kPi,
          longitude_deg_ + p_m.x() / metres_per_rad_east_ * 180.0 / kPi};
}

double airspeed_scale(const std::vector<std::int64_t>& tas_values, double median_ground_speed_mps) {
  std::vector<double> v(tas_values.begin(), tas_values.end());
  const double m = median_or_zero(v) * kKmhToMps;
  double best = kKmhToMps, best_error = std::numeric_limits<double>::infinity();
  for (const double unit : {1.0, 0.1, 0.01}) {
    const double error = std::abs(std::log(std::max(m * unit, 1e-9) / std::max(median_ground_speed_mps, 1e-9)));
    if (error < best_error) {
      best_error = error;
      best = unit * kKmhToMps;
    }
  }
  return best;
}

std::vector<FlightSample> samples_of(const IgcFile& file, const LocalFrame& frame) {
  const bool baro = file.has_pressure_altitude();
  std::vector<FlightSample> out(file.fixes.size());
  for (std::size_t i = 0; i < file.fixes.size(); ++i) {
    const IgcFix& f = file.fixes[i];
    const Vec2 p = frame.to_local(f.latitude_deg, f.longitude_deg);
    out[i].t_s = f.t_s;
    out[i].position_m = Vec3(p.x(), p.y(), baro ? f.pressure_altitude_m : f.gnss_altitude_m);
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].ground_speed_mps = ground_speed(out, i);
    const Vec2 d = horizontal(out[i].position_m - out[i == 0 ? 0 : i - 1].position_m);
    out[i].track_rad = i == 0 || d.squaredNorm() == 0.0 ? (i == 0 ? 0.0 : out[i - 1].track_rad)
                                                       : std::atan2(d.y(), d.x());
  }
  add_airspeed(file, out);
  return out;
}

std::vector<FlightSpan> split_flights(const std::vector<FlightSample>& s, const SplitParams& params) {
  // Stops: runs of slow fixes lasting min_stop_s; flights: what lies between.
  std::vector<std::pair<std::size_t, std::size_t>> moving;  // [begin, end) between stops
  std::size_t begin = 0, i = 0;
  while (i < s.size()) {
    if (s[i].ground_speed_mps >= params.moving_speed_mps) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < s.size() && s[j].ground_speed_mps < params.moving_speed_mps) ++j;
    const double stopped_s = s[j - 1].t_s - s[i].t_s;
    if (stopped_s >= params.min_stop_s || i == 0 || j == s.size()) {
      if (i > begin) moving.emplace_back(begin, i);
      begin = j;
    }
    i = j;
  }
  if (begin < s.size()) moving.emplace_back(begin, s.size());
  std::vector<FlightSpan> out;
  for (const auto& [b, e] : moving) {
    if (e - b >= 2 && s[e - 1].t_s - s[b].t_s >= params.min_flight_s) {
      out.push_back(FlightSpan{b, e, s[b].t_s, s[e - 1].t_s});
    }
  }
  return out;
}

Flight read_flight(const IgcFile& file, int index, const SplitParams& params) {
  if (file.fixes.empty()) throw IgcError(file.path + ": no valid B record (no position fix to analyse)");
  Flight f;
  f.frame = LocalFrame(file.fixes.front().latitude_deg, file.fixes.front().longitude_deg);
  f.altitude_source = file.has_pressure_altitude() ? AltitudeSource::pressure : AltitudeSource::gnss;
  std::vector<FlightSample> all = samples_of(file, f.frame);
  const std::vector<FlightSpan> spans = split_flights(all, params);
  if (index < 0 || static_cast<std::size_t>(index) >= spans.size()) {
    throw IgcError(file.path + ": no flight " + std::to_string(index + 1) + " (the file holds " +
                   std::to_string(spans.size()) + " flight" + (spans.size() == 1 ? "" : "s") + ")");
  }
  f.index = index;
  f.span = spans[static_cast<std::size_t>(index)];
  f.samples.assign(all.begin() + static_cast<std::ptrdiff_t>(f.span.begin),
                   all.begin() + static_cast<std::ptrdiff_t>(f.span.end));
  return f;
}

}  // namespace soarsim::flightlog
