#include "soarsim/sim/flight_file.hpp"

#include <cmath>
#include <limits>
#include <mutex>

#include "hdf5_file.hpp"
#include "record_io.hpp"
#include "soarsim/sim/events.hpp"
#include "soarsim/sim/run_log.hpp"
#include "soarsim/sim/run_meta.hpp"
#include "soarsim/sim/run_output.hpp"

namespace soarsim::sim {
namespace {

namespace fl = flightlog;

std::vector<TrackSample> track_of(const fl::FlightAnalysis& a) {
  const std::vector<fl::FlightSample>& s = a.flight.samples;
  std::vector<TrackSample> out(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double dt = i == 0 ? 0.0 : s[i].t_s - s[i - 1].t_s;
    out[i] = TrackSample{s[i].t_s, s[i].position_m.x(), s[i].position_m.y(), s[i].position_m.z(), s[i].track_rad,
                         std::numeric_limits<double>::quiet_NaN(),  // a logger does not record the bank
                         dt > 0.0 ? (s[i].position_m.z() - s[i - 1].position_m.z()) / dt : 0.0, FlightMode::glide};
  }
  for (const fl::Climb& c : a.climbs) {
    for (std::size_t i = c.begin; i < c.end; ++i) out[i].mode = FlightMode::climb;
  }
  return out;
}

std::vector<ThermalDetectedEvent> detected_events(const std::vector<fl::Detection>& detections) {
  std::vector<ThermalDetectedEvent> out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < detections.size(); ++k) {
    const fl::Detection& d = detections[k];
    ThermalDetectedEvent e;
    e.t_s = d.t_s;
    e.uav = UavId{0};
    e.thermal = ThermalId{static_cast<std::int64_t>(k)};
    e.x_m = d.centroid.centre_m.x();
    e.y_m = d.centroid.centre_m.y();
    e.w_mps = d.centroid.strength_mps;
    e.radius_m = d.centroid.radius_m;
    e.pass_heading_rad = d.centroid.heading_rad;
    e.truth_id = ThermalId::none();
    e.centre_error_m = e.strength_error_mps = e.radius_error_m = nan;
    out.push_back(e);
  }
  return out;
}

std::vector<FlightDetectionRecord> detection_records(const std::vector<fl::Detection>& detections) {
  std::vector<FlightDetectionRecord> out;
  for (const fl::Detection& d : detections) {
    out.push_back(FlightDetectionRecord{d.t_s, d.position_m.x(), d.position_m.y(), d.position_m.z(),
                                        d.centroid.centre_m.x(), d.centroid.centre_m.y(), d.centroid.strength_mps,
                                        d.centroid.radius_m, d.ekf.centre_m.x(), d.ekf.centre_m.y(),
                                        d.ekf.strength_mps, d.ekf.radius_m});
  }
  return out;
}

std::vector<ClimbRecord> climb_records(const std::vector<fl::Climb>& climbs) {
  std::vector<ClimbRecord> out;
  for (const fl::Climb& c : climbs) {
    out.push_back(ClimbRecord{c.start_s, c.end_s, c.centre_m.x(), c.centre_m.y(), c.gain_m, c.climb_mps, c.circles,
                              c.circling_radius_m, c.drift_mps.x(), c.drift_mps.y()});
  }
  return out;
}

}  // namespace

void write_flight_file(const std::string& path, const std::string& source_file, const fl::FlightAnalysis& a,
                       fl::AltitudeSignal signal) {
  std::lock_guard<std::mutex> lock(hdf5_mutex());
  write_atomically(path, [&](const std::string& temporary) {
    h5::File file(temporary);
    h5::Group& root = file.root();
    const h5::Group meta = root.group("meta");
    write_record_attributes(meta, FlightMeta{version(), build_id(), source_file, a.flight.index + 1,
                                             a.flight.altitude_source, signal,
                                             "x east, y north, z altitude (m) on the tangent plane at the origin; "
                                             "heading: ground track from x, counter-clockwise (rad)"});
    write_record_attributes(meta, OriginMeta{a.flight.frame.latitude_deg(), a.flight.frame.longitude_deg(), 0.0});
    write_record_arrays(root.group("uavs").group("0"), track_of(a));
    const h5::Group events = root.group("events");
    write_record_table(events, std::string(ThermalDetectedEvent::info.name), detected_events(a.detections(signal)));
    write_record_table(events, std::string(ThermalIdentifiedEvent::info.name), std::vector<ThermalIdentifiedEvent>{});
    write_record_table(root, "detections", detection_records(a.detections(signal)));
    write_record_table(root, "climbs", climb_records(a.climbs));
    file.close();
  });
}

}  // namespace soarsim::sim
