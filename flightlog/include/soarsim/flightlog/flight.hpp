#pragma once
/// @file
/// One flight of an IGC file in the simulator's frame: east-north metres on the
/// tangent plane at the file's first fix (the inverse of the projection that
/// scripts/results.py uses for KML, so a flight's points go back to where they
/// were logged), altitude from the barometer where the logger has one, else GNSS.
///
/// A file may hold several flights (a landing in the middle): a flight is the
/// time between stops, a stop being ground speed below moving_speed_mps for at
/// least min_stop_s. A pilot hovering in strong wind at almost no ground speed for
/// that long would be split too (not seen in the data; raise min_stop_s then).

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

#include "soarsim/common/enum_names.hpp"
#include "soarsim/common/geometry.hpp"
#include "soarsim/common/param.hpp"
#include "soarsim/flightlog/igc.hpp"

namespace soarsim::flightlog {

/// The local tangent plane at a WGS-84 point (x east, y north).
class LocalFrame {
 public:
  LocalFrame(double latitude_deg, double longitude_deg);
  Vec2 to_local(double latitude_deg, double longitude_deg) const;
  /// (latitude_deg, longitude_deg) of a local point.
  std::pair<double, double> to_geodetic(const Vec2& p_m) const;
  double latitude_deg() const { return latitude_deg_; }
  double longitude_deg() const { return longitude_deg_; }

 private:
  double latitude_deg_, longitude_deg_;
  double metres_per_rad_north_, metres_per_rad_east_;
};

enum class AltitudeSource : std::uint8_t { pressure, gnss };
inline constexpr std::array<std::string_view, 2> kAltitudeSourceNames = {"pressure", "gnss"};
constexpr std::span<const std::string_view> enum_names(AltitudeSource) { return kAltitudeSourceNames; }

struct FlightSample {
  double t_s = 0.0;                  ///< after the file's first B record
  Vec3 position_m = Vec3::Zero();    ///< east, north, altitude
  double ground_speed_mps = 0.0;     ///< over the fixes either side
  double track_rad = 0.0;            ///< ground track from the fix before, from east, counter-clockwise
  std::optional<double> airspeed_mps;  ///< true airspeed, where the logger records TAS
};

struct SplitParams {
  double moving_speed_mps = 4.0;  ///< below it, on the ground (a glider flies at 7 m/s or more)
  double min_stop_s = 60.0;       ///< a stop at least this long ends a flight
  double min_flight_s = 60.0;     ///< shorter movements (taxiing, a push to the launch point) are not flights
  static constexpr auto params() {
    using P = SplitParams;
    return std::tuple{
        param("moving_speed_mps", &P::moving_speed_mps, "m/s", ParamRange::positive(),
              "ground speed above which the aircraft is moving"),
        param("min_stop_s", &P::min_stop_s, "s", ParamRange::positive(), "a stop this long ends a flight"),
        param("min_flight_s", &P::min_flight_s, "s", ParamRange::positive(), "shortest flight"),
    };
  }
};

/// Fixes [begin, end) of the file's kept fixes.
struct FlightSpan {
  std::size_t begin = 0, end = 0;
  double start_s = 0.0, end_s = 0.0;
};

struct Flight {
  LocalFrame frame{0.0, 0.0};
  AltitudeSource altitude_source = AltitudeSource::pressure;
  int index = 0;  ///< 0-based, among the file's flights
  FlightSpan span;
  std::vector<FlightSample> samples;
  double duration_s() const { return samples.empty() ? 0.0 : samples.back().t_s - samples.front().t_s; }
};

/// A per-sample quantity, value(i), linear in time between samples at t (held
/// beyond the ends). @pre !samples.empty()
template <class Value>
double interpolated(const std::vector<FlightSample>& samples, double t, Value value) {
  const auto it = std::lower_bound(samples.begin(), samples.end(), t,
                                   [](const FlightSample& a, double x) { return a.t_s < x; });
  if (it == samples.begin()) return value(std::size_t{0});
  if (it == samples.end()) return value(samples.size() - 1);
  const auto k = static_cast<std::size_t>(it - samples.begin());
  const double f = (t - samples[k - 1].t_s) / (samples[k].t_s - samples[k - 1].t_s);
  return value(k - 1) + f * (value(k) - value(k - 1));
}

/// Every fix of the file as a sample in the frame of its first fix. @pre !file.fixes.empty()
std::vector<FlightSample> samples_of(const IgcFile& file, const LocalFrame& frame);

/// The flights of a file, in time order.
std::vector<FlightSpan> split_flights(const std::vector<FlightSample>& samples, const SplitParams& params = {});

/// Flight `index` (0-based) of a file.
/// @throws IgcError if the file has no fix or no such flight (the message says how many it has)
Flight read_flight(const IgcFile& file, int index, const SplitParams& params = {});

/// The factor turning the logged TAS values into m/s: km/h in units of 1, 0.1 or
/// 0.01 by the field's use (three digits are km/h; LX loggers write five, in
/// 0.01 km/h), chosen as the one whose median is nearest the median ground speed.
double airspeed_scale(const std::vector<std::int64_t>& tas_values, double median_ground_speed_mps);

}  // namespace soarsim::flightlog
