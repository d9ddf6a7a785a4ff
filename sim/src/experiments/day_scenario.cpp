// A scenario of the day a real flight was flown (real_flights.hpp).

#include <algorithm>
#include <cmath>
#include <sstream>

#include "soarsim/common/paper.hpp"
#include "soarsim/sim/experiments/real_flights.hpp"
#include "soarsim/sim/glider.hpp"
#include "written_decimal.hpp"

namespace soarsim::sim::experiments {
namespace fl = flightlog;

namespace {

constexpr double kMinStartAboveFloor_m = 300.0;     ///< a few minutes of glide at the least
/// A climb says when a thermal was used, not how long it lived: each lives Table I's
/// 25 min (or its climb and a minute either side, if longer), centred on its use.
constexpr double kLifetime_s = paper::kThermalLifetime_s;
constexpr double kMargin_s = 60.0;
constexpr double kCellSize_m = 100.0;               ///< a real day's area is tens of km wide
constexpr double kUavSpacing_m = 200.0;

struct Box {
  Vec2 lo, hi;
};

/// A climb as a thermal of the scenario (local frame, not yet shifted).
struct DayThermal {
  Vec2 at_birth_m, drift_mps;
  double birth_s, lifetime_s, peak_mps, radius_m, top_m;
};

DayThermal thermal_of(const fl::Climb& c, double t0, double sink_mps, const DayScenarioParams& p,
                      const fl::Flight& f) {
  DayThermal th;
  th.lifetime_s = std::max(kLifetime_s, c.duration_s() + 2.0 * kMargin_s);
  const double used_s = 0.5 * (c.start_s + c.end_s) - t0;
  th.birth_s = std::max(0.0, used_s - 0.5 * th.lifetime_s);
  th.drift_mps = c.drift_mps;
  th.at_birth_m = c.centre_m - c.drift_mps * (used_s - th.birth_s);  // where it was at birth
  th.peak_mps = c.climb_mps + sink_mps;
  th.radius_m = std::max(p.thermal_radius_m, 2.0 * c.circling_radius_m);
  th.top_m = f.samples[c.end - 1].position_m.z();
  return th;
}

/// The flight and every thermal's whole track, grown by margin_m.
Box day_box(const fl::Flight& f, const std::vector<DayThermal>& thermals, double margin_m) {
  Box b{horizontal(f.samples.front().position_m), horizontal(f.samples.front().position_m)};
  const auto grow = [&](const Vec2& q) {
    b.lo = b.lo.cwiseMin(q);
    b.hi = b.hi.cwiseMax(q);
  };
  for (const fl::FlightSample& s : f.samples) grow(horizontal(s.position_m));
  for (const DayThermal& th : thermals) {
    grow(th.at_birth_m);
    grow(th.at_birth_m + th.drift_mps * th.lifetime_s);
  }
  b.lo -= Vec2::Constant(margin_m);
  b.hi += Vec2::Constant(margin_m);
  return b;
}

/// A point's keys as scenario text.
std::string xy_text(const Vec2& p) { return "x_m: " + written_text(p.x()) + ", y_m: " + written_text(p.y()); }

/// The height the pilot had to work with: the launch (a hill) or the top of the
/// first climb (after a tow or a winch launch), whichever is higher; without a
/// climb, the highest point of the first ten minutes.
double start_altitude_m(const fl::FlightAnalysis& a) {
  double z = a.flight.samples.front().position_m.z();
  if (!a.climbs.empty()) return std::max(z, a.flight.samples[a.climbs.front().end - 1].position_m.z());
  for (const fl::FlightSample& s : a.flight.samples) {
    if (s.t_s - a.flight.samples.front().t_s > 600.0) break;
    z = std::max(z, s.position_m.z());
  }
  return z;
}

/// The lowest altitude flown: with no terrain model, the floor (the pilot was
/// safe there; launch sites on hills are above the valleys flown over).
double lowest_altitude_m(const fl::Flight& f) {
  double z = f.samples.front().position_m.z();
  for (const fl::FlightSample& s : f.samples) z = std::min(z, s.position_m.z());
  return z;
}

void write_thermals(std::ostream& o, const std::vector<DayThermal>& thermals, const Box& box) {
  o << "thermals:\n"
    << "  count: 0                # only the flight's climbs\n"
    << "  birth_probability: 0\n"
    << "  noise_std_mps: 0\n"
    << "  model: paper\n"
    << "  decay: constant\n"
    << "  list:                   # one per circling climb: strength = climb rate + the glider's sink,\n"
    << "                          # top = the climb's top, drift = its circles' drift; each lives\n"
    << "                          # Table I's 25 min (longer climbs: their time + 2 min), centred on its use\n";
  for (const DayThermal& th : thermals) {
    const Vec2 at = th.at_birth_m - box.lo;
    o << "    - {" << xy_text(at) << ", peak_mps: " << written_text(th.peak_mps)
      << ", radius_m: " << written_text(th.radius_m) << ", max_altitude_m: " << written_text(th.top_m)
      << ", lifetime_s: " << written_text(th.lifetime_s) << ", drift_x_mps: " << written_text(th.drift_mps.x())
      << ", drift_y_mps: " << written_text(th.drift_mps.y()) << ", birth_s: " << written_text(th.birth_s) << "}\n";
  }
}

}  // namespace

std::string day_scenario_yaml(const fl::IgcFile& file, const fl::FlightAnalysis& a, const DayScenarioParams& p,
                              const std::string& command) {
  const fl::Flight& f = a.flight;
  const double sink_mps = GliderParams{}.sink_rate_mps();  // the simulated UAV's own (Table I)
  std::vector<DayThermal> thermals;
  for (const fl::Climb& c : a.climbs) thermals.push_back(thermal_of(c, f.samples.front().t_s, sink_mps, p, f));
  const Box box = day_box(f, thermals, p.margin_m);
  const auto [lat, lon] = f.frame.to_geodetic(box.lo);
  const double floor_m = lowest_altitude_m(f);
  const double start_z = std::max(start_altitude_m(a), floor_m + kMinStartAboveFloor_m);
  const Vec2 start = horizontal(f.samples.front().position_m) - box.lo;
  std::ostringstream o;
  o << "# The day of " << file.path << ", flight " << f.index + 1 << ", as a scenario.\n"
    << "# Made by: " << command << "\n"
    << "# Thermals are the flight's circling climbs where and when they were used; the\n"
    << "# radius is max(" << written_text(p.thermal_radius_m)
    << " m, twice the pilot's circling radius): a sailplane\n"
    << "# circles in the core, so lift beat its sink at that radius. Horizontal wind is not\n"
    << "# modelled yet: the thermals drift with the drift of the circles instead.\n"
    << "simulation:\n  dt_s: 0.1\n  duration_limit_s: " << written_text(std::ceil(f.duration_s()))
    << "\n  seed: 1\n"
    << "environment:\n  width_m: " << written_text(std::ceil(box.hi.x() - box.lo.x())) << "\n  height_m: "
    << written_text(std::ceil(box.hi.y() - box.lo.y())) << "\n  cell_size_m: " << written_text(kCellSize_m)
    << "\n  origin: {latitude_deg: " << written_text(lat) << ", longitude_deg: " << written_text(lon) << "}\n"
    << "uavs:\n  min_altitude_m: " << written_text(floor_m)
    << "   # the lowest the pilot flew (no terrain model)\n"
    << "  climb_model: physical\n  list:                   # where the flight started, at its launch or first climb's top\n";
  for (int k = 0; k < p.uavs; ++k) {
    const double side = (k % 2 == 0 ? 1.0 : -1.0) * kUavSpacing_m * ((k + 1) / 2);
    const Vec2 at = (start + Vec2(side, 0.0)).cwiseMax(Vec2::Zero()).cwiseMin(box.hi - box.lo);
    o << "    - {" << xy_text(at) << ", z_m: " << written_text(start_z + 30.0 * k)
      << ", heading_rad: " << written_text(f.samples.size() > 1 ? f.samples[1].track_rad : 0.0) << "}\n";
  }
  o << "pois:                     # the pilot's route, a point every 2 km along the track\n  list:\n";
  Vec2 last = horizontal(f.samples.front().position_m);
  int pois = 0;
  for (const fl::FlightSample& s : f.samples) {
    if ((horizontal(s.position_m) - last).norm() < 2000.0) continue;
    last = horizontal(s.position_m);
    const Vec2 at = last - box.lo;
    o << "    - {" << xy_text(at) << "}\n";
    ++pois;
  }
  if (pois == 0) o << "    - {" << xy_text(start) << "}\n";
  write_thermals(o, thermals, box);
  return o.str();
}

}  // namespace soarsim::sim::experiments
