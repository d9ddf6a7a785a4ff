#include "soarsim/thermals/pass_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "soarsim/thermals/updraft.hpp"

namespace soarsim::thermals {

std::string_view to_string(EstimatorKind kind) {
  return kind == EstimatorKind::centroid ? "centroid" : "ekf";
}

double radius_from_chord(double half_chord_m, double strength_mps, double sink_mps) {
  const double level = strength_mps > 0.0 ? sink_mps / strength_mps : 1.0;
  if (!(level < 1.0)) return half_chord_m;  // too weak to tell: the chord is the lift
  // ws(rho) = level; the shape row depends on r2 itself, so iterate twice from 80 m.
  double r2 = 80.0;
  for (int iteration = 0; iteration < 3; ++iteration) {
    const ShapeConstants& k = shape_constants(inner_radius_ratio(r2));
    double lo = 0.0, hi = shape_cutoff(k);
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (updraft_shape(k, mid) > level ? lo : hi) = mid;
    }
    r2 = half_chord_m / std::max(0.5 * (lo + hi), 1e-3);
  }
  return r2;
}

std::size_t climb_start(const Pass& pass) {
  const bool one_sample = pass.climb_end == pass.climb_begin + 1;
  return one_sample && pass.climb_begin > 0 ? pass.climb_begin - 1 : pass.climb_begin;
}

PassEstimate estimate_by_centroid(const Pass& pass, double sink_rate_mps,
                                  const CentroidParams& params) {
  if (pass.climb_end <= pass.climb_begin || pass.climb_end > pass.samples.size()) {
    throw std::invalid_argument("estimate_by_centroid: the pass has no climb");
  }
  const std::size_t begin = climb_start(pass);
  PassEstimate e;
  // Lift-weighted centroid of the climbing samples (Allen and Lin).
  double weight = 0.0, t_weighted = 0.0;
  Vec2 weighted = Vec2::Zero();
  for (std::size_t i = begin; i < pass.climb_end; ++i) {
    const PassSample& s = pass.samples[i];
    const double dz = i > 0 ? s.position_m.z() - pass.samples[i - 1].position_m.z() : 0.0;
    if (dz <= 0.0) continue;
    weight += dz;
    weighted += dz * s.position_m.head<2>();
    t_weighted += dz * s.t_s;
  }
  const PassSample& first = pass.samples[begin];
  const PassSample& last = pass.samples[pass.climb_end - 1];
  e.centre_m = weight > 0.0 ? Vec2(weighted / weight) : Vec2(first.position_m.head<2>());
  e.t_s = weight > 0.0 ? t_weighted / weight : first.t_s;
  const Vec2 along = (last.position_m - first.position_m).head<2>();
  e.chord_m = along.norm();
  const Vec2 span = (pass.samples.back().position_m - pass.samples.front().position_m).head<2>();
  const Vec2 direction = e.chord_m > 1.0 ? along : span;
  e.heading_rad = std::atan2(direction.y(), direction.x());

  // Strength: the highest climb rate over about a second, plus the own sink.
  double best = -1e9;
  for (std::size_t i = begin; i < pass.climb_end; ++i) {
    double sum = 0.0, time = 0.0;
    for (std::size_t j = i; j < pass.climb_end && time < 1.0 - 1e-9; ++j) {
      const double dt = j > 0 ? pass.samples[j].t_s - pass.samples[j - 1].t_s : 0.0;
      sum += pass.samples[j].climb_rate_mps * dt;
      time += dt;
    }
    if (time > 0.0) best = std::max(best, sum / time);
  }
  e.strength_mps = std::max(0.0, best) + sink_rate_mps;

  // Radius: lift beats the sink over the chord (one step longer than the samples span).
  const double step =
      e.chord_m / static_cast<double>(std::max<std::size_t>(1, pass.climb_end - begin - 1));
  e.radius_m = std::clamp(radius_from_chord(0.5 * (e.chord_m + step), e.strength_mps, sink_rate_mps),
                          params.min_radius_m, params.max_radius_m);

  // The centroid is precise along the pass and says little across it.
  const Vec2 u(std::cos(e.heading_rad), std::sin(e.heading_rad));
  const Vec2 n(-u.y(), u.x());
  e.centre_covariance = params.along_track_sigma_m * params.along_track_sigma_m * u * u.transpose() +
                        params.cross_track_sigma_m * params.cross_track_sigma_m * n * n.transpose();
  return e;
}

}  // namespace soarsim::thermals
