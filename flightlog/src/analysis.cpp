#include "soarsim/flightlog/analysis.hpp"

#include <algorithm>
#include <cmath>

#include "soarsim/common/angles.hpp"
#include "soarsim/common/statistics.hpp"

namespace soarsim::flightlog {
namespace {

/// Ground velocity at sample i, over the samples either side.
Vec2 ground_velocity(const std::vector<FlightSample>& s, std::size_t i) {
  const std::size_t a = i == 0 ? 0 : i - 1, b = std::min(i + 1, s.size() - 1);
  const double dt = s[b].t_s - s[a].t_s;
  return dt > 0.0 ? Vec2(horizontal(s[b].position_m - s[a].position_m) / dt) : Vec2(Vec2::Zero());
}

/// The speed whose energy counts: the logged TAS, else the ground speed less the wind.
double energy_speed(const std::vector<FlightSample>& s, std::size_t i, const Vec2& wind_mps) {
  if (s[i].airspeed_mps) return *s[i].airspeed_mps;
  return (ground_velocity(s, i) - wind_mps).norm();
}

/// The flight as detector samples: z is the chosen signal.
std::vector<thermals::AltitudeSample> at_log_cadence(const Flight& f, AltitudeSignal signal, const Vec2& wind) {
  std::vector<thermals::AltitudeSample> out;
  out.reserve(f.samples.size());
  for (std::size_t i = 0; i < f.samples.size(); ++i) {
    const FlightSample& s = f.samples[i];
    Vec3 p = s.position_m;
    if (signal == AltitudeSignal::total_energy) {
      const double v = energy_speed(f.samples, i, wind);
      p.z() += v * v / (2.0 * kGravity_mps2);
    }
    out.push_back(thermals::AltitudeSample{s.t_s, p, s.track_rad});
  }
  return out;
}

/// Linear resampling at step_s; no sample inside a gap longer than max_gap_s.
std::vector<thermals::AltitudeSample> resampled(const std::vector<thermals::AltitudeSample>& in, double step_s,
                                                double max_gap_s) {
  std::vector<thermals::AltitudeSample> out;
  if (in.empty()) return out;
  std::size_t k = 0;
  for (double t = in.front().t_s; t <= in.back().t_s + 1e-9; t += step_s) {
    while (k + 1 < in.size() && in[k + 1].t_s < t) ++k;
    if (k + 1 >= in.size()) {
      out.push_back(in.back());
      break;
    }
    const thermals::AltitudeSample& a = in[k];
    const thermals::AltitudeSample& b = in[k + 1];
    if (b.t_s - a.t_s > max_gap_s) continue;
    const double f = std::clamp((t - a.t_s) / (b.t_s - a.t_s), 0.0, 1.0);
    out.push_back(thermals::AltitudeSample{t, a.position_m + f * (b.position_m - a.position_m),
                                           a.heading_rad + f * std::remainder(b.heading_rad - a.heading_rad, 2.0 * kPi)});
  }
  return out;
}

Detection estimate(const thermals::Pass& pass, const AnalysisParams& params) {
  // A logged altitude in whole metres can gain H_threshold in one step: the
  // estimators take such a climb from its origin sample (thermals::climb_start).
  Detection d;
  d.t_s = pass.detected_s;
  d.position_m = pass.samples.back().position_m;
  d.centroid = thermals::estimate_by_centroid(pass, params.sink_rate_mps, params.centroid);
  thermals::EkfState initial;
  initial.strength_mps = d.centroid.strength_mps;
  initial.gaussian_radius_m = thermals::gaussian_radius_from_allen(d.centroid.radius_m);
  initial.centre_m = d.centroid.centre_m;
  d.ekf = thermals::estimate_by_ekf(pass, params.sink_rate_mps, params.ekf, initial);
  return d;
}

/// Whether the glider detected within radius_m of where the climb began (its
/// mean centre may be far from there: the circles drift with the wind).
bool near(const Climb& c, const Detection& d, double radius_m) {
  return (horizontal(d.position_m) - c.entry_m).norm() <= radius_m;
}

}  // namespace

std::vector<thermals::AltitudeSample> detector_input(const Flight& flight, AltitudeSignal signal,
                                                     const AnalysisParams& params, std::optional<Vec2> wind_mps) {
  Vec2 wind = Vec2::Zero();
  if (signal == AltitudeSignal::total_energy) {
    if (!wind_mps) wind_mps = wind_from_climbs(find_climbs(flight, params.circling));
    wind = wind_mps.value_or(Vec2::Zero());
  }
  std::vector<thermals::AltitudeSample> samples = at_log_cadence(flight, signal, wind);
  if (params.resample_step_s) return resampled(samples, *params.resample_step_s, params.max_gap_s);
  return samples;
}

std::vector<Detection> detect_thermals(const Flight& flight, AltitudeSignal signal, const AnalysisParams& params,
                                       std::optional<Vec2> wind_mps) {
  thermals::ThermalDetector detector(params.detector);
  std::vector<Detection> out;
  double previous_s = -1e300;
  for (const thermals::AltitudeSample& s : detector_input(flight, signal, params, wind_mps)) {
    if (s.t_s - previous_s > params.max_gap_s) detector.reset();
    previous_s = s.t_s;
    if (const std::optional<thermals::Pass> pass = detector.step(s)) {
      out.push_back(estimate(*pass, params));
      // the glider's altitude, not the energy signal
      out.back().position_m.z() =
          interpolated(flight.samples, out.back().t_s, [&](std::size_t k) { return flight.samples[k].position_m.z(); });
    }
  }
  return out;
}

bool scored(const Climb& climb, const ScoreParams& params) {
  return climb.duration_s() >= params.min_climb_s && climb.climb_mps >= params.min_climb_mps;
}

Scores score(const std::vector<Climb>& climbs, const std::vector<Detection>& detections, double duration_s,
             const ScoreParams& params) {
  Scores out;
  for (const Climb& c : climbs) {
    if (!scored(c, params)) continue;
    ++out.climbs;
    const bool found = std::any_of(detections.begin(), detections.end(), [&](const Detection& d) {
      return d.t_s >= c.start_s - params.before_s && d.t_s <= c.start_s + params.after_s && near(c, d, params.radius_m);
    });
    out.climbs_detected += found;
  }
  out.recall = out.climbs > 0 ? static_cast<double>(out.climbs_detected) / out.climbs : 0.0;
  out.detections = static_cast<int>(detections.size());
  for (const Detection& d : detections) {
    const bool confirmed = std::any_of(climbs.begin(), climbs.end(), [&](const Climb& c) {
      return std::abs(c.start_s - d.t_s) <= params.unconfirmed_s || (d.t_s >= c.start_s && d.t_s <= c.end_s);
    });
    out.unconfirmed += !confirmed;
  }
  out.unconfirmed_per_hour = duration_s > 0.0 ? out.unconfirmed / (duration_s / 3600.0) : 0.0;
  return out;
}

std::optional<double> centre_scatter_m(const std::vector<Climb>& climbs, const std::vector<Detection>& detections,
                                       bool ekf, const ScoreParams& params) {
  std::vector<double> spreads;
  for (const Climb& c : climbs) {
    std::vector<Vec2> centres;
    for (const Detection& d : detections) {
      if (d.t_s >= c.start_s - params.before_s && d.t_s <= c.end_s && near(c, d, params.radius_m)) {
        centres.push_back((ekf ? d.ekf : d.centroid).centre_m);
      }
    }
    if (centres.size() < 2) continue;
    Vec2 mean = Vec2::Zero();
    for (const Vec2& p : centres) mean += p;
    mean /= static_cast<double>(centres.size());
    double ss = 0.0;
    for (const Vec2& p : centres) ss += (p - mean).squaredNorm();
    spreads.push_back(std::sqrt(ss / static_cast<double>(centres.size())));
  }
  if (spreads.empty()) return std::nullopt;
  return median(spreads);
}

FlightAnalysis analyse_flight(Flight flight, const AnalysisParams& params) {
  FlightAnalysis a;
  a.climbs = find_climbs(flight, params.circling);
  a.wind_mps = wind_from_climbs(a.climbs);
  // The wind is the climbs' (none known: still air), found once for both signals.
  const Vec2 wind = a.wind_mps.value_or(Vec2::Zero());
  a.plain = detect_thermals(flight, AltitudeSignal::plain, params, wind);
  a.total_energy = detect_thermals(flight, AltitudeSignal::total_energy, params, wind);
  a.plain_scores = score(a.climbs, a.plain, flight.duration_s(), params.scores);
  a.total_energy_scores = score(a.climbs, a.total_energy, flight.duration_s(), params.scores);
  a.flight = std::move(flight);
  return a;
}

}  // namespace soarsim::flightlog
