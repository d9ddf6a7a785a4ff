#include "soarsim/thermals/truth/field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

#include "soarsim/common/angles.hpp"
#include "floor_to_int.hpp"
#include "soarsim/thermals/truth/generator.hpp"

namespace soarsim::thermals::truth {
namespace {

constexpr double kIndexWindow_s = 20.0;  // the index stays valid this long after a rebuild
constexpr int kBirthPlacementAttempts = 200;
// A Gaussian's lift is cut off at this many 1/e radii, where it is exp(-9), about
// 1e-4 of the peak: below the field's noise, and it bounds the spatial index.
constexpr double kGaussianReach = 3.0;
// A leaning thermal's reach is its furthest lean at this many heights, grown by
// the margin (the lean is smooth in height: the samples miss little of it).
constexpr int kLeanSamples = 32;
constexpr double kLeanMargin = 1.1;

bool finite_positive(double v) { return std::isfinite(v) && v > 0.0; }

void check_params(const FieldParams& p) {
  const auto fail = [](const std::string& what) {
    throw std::invalid_argument("ThermalField: " + what);
  };
  if (!finite_positive(p.area.width_m) || !finite_positive(p.area.height_m)) fail("area size");
  if (!finite_positive(p.area.cell_size_m)) fail("cell size");
  if (!(p.noise_std_mps >= 0.0) || !(p.noise_period_s >= 0.0)) fail("noise");
  if (!(p.birth_probability >= 0.0 && p.birth_probability <= 1.0)) fail("birth probability");
  if (!finite_positive(p.birth_period_s)) fail("birth period");
  if (!(p.sink_mps <= 0.0)) fail("a sink is negative");
  if (!finite_positive(p.draw.lifetime_s)) fail("lifetime");
  if (!(p.draw.radius_m.min > 0.0)) fail("radius");
  if (!(p.draw.max_altitude_m.min > 0.0)) fail("maximum altitude");
  if (p.sink == EnvironmentalSink::mass_balance && p.model != UpdraftModel::paper &&
      p.model != UpdraftModel::allen) {
    fail("a mass-balance sink is for the paper and allen models");
  }
  if (!(p.bubble_elongation > 0.0) || !(p.bubble_rise_fraction >= 0.0)) fail("bubble shape");
}

// Allen's combination of an updraft w2 (centre velocity wc, inner radius r1) with
// an environmental sink we (<= 0), at squared distance r2 from the centre.
double with_sink(double w2, double wc, double r2, double r1, double we) {
  if (we == 0.0 || r2 <= r1 * r1) return w2;
  if (std::abs(wc) < 1e-12) return w2 + we;
  return w2 * (1.0 - we / wc) + we;
}


}  // namespace

std::string_view to_string(UpdraftModel model) {
  return kUpdraftModelNames.at(static_cast<std::size_t>(model));
}

std::string_view to_string(EnvironmentalSink sink) {
  switch (sink) {
    case EnvironmentalSink::none: return "none";
    case EnvironmentalSink::mass_balance: return "mass_balance";
    case EnvironmentalSink::constant: return "constant";
  }
  return "?";
}

ThermalField::ThermalField(FieldParams params, std::vector<Thermal> thermals, std::uint64_t seed)
    : params_(std::move(params)),
      birth_rng_(seed, "thermals.births"),
      noise_key_(stream_key(seed, "thermals.noise")) {
  check_params(params_);
  check_wind(params_.wind);
  inv_cell_size_ = 1.0 / params_.area.cell_size_m;
  inv_noise_period_ = params_.noise_period_s > 0.0 ? 1.0 / params_.noise_period_s : 0.0;
  std::set<std::int64_t> ids;
  std::int64_t max_id = -1;
  for (const Thermal& t : thermals) {
    if (!t.id.valid() || !ids.insert(t.id.value()).second) {
      throw std::invalid_argument("ThermalField: thermal ids must be distinct and valid");
    }
    if (!finite_positive(t.radius_m) || !finite_positive(t.lifetime_s) || !(t.peak_mps >= 0.0) ||
        !finite_positive(t.max_altitude_m)) {
      throw std::invalid_argument(
          "ThermalField: a thermal's radius, lifetime, peak or maximum altitude is invalid");
    }
    max_id = std::max(max_id, t.id.value());
  }
  while (ids_.issued() <= max_id) ids_.next();
  std::sort(thermals.begin(), thermals.end(),
            [](const Thermal& a, const Thermal& b) { return a.id < b.id; });
  for (Thermal& t : thermals) add_wind_drift(t);
  ever_ = thermals;
  for (const Thermal& t : thermals) {
    if (t.alive_at(0.0)) {
      living_.push_back(t);
    } else if (t.birth_s > 0.0) {
      pending_.push_back(t);
    }
  }
  std::stable_sort(pending_.begin(), pending_.end(),
                   [](const Thermal& a, const Thermal& b) { return a.birth_s < b.birth_s; });
  update_sink();
  rebuild_index();
}

void ThermalField::add_wind_drift(Thermal& t) const {
  if (!params_.wind.thermals_drift) return;
  const Vec2 wind = column_mean_wind_mps(params_.wind, t.max_altitude_m);
  t.drift_mps += wind;
  // The wind carries it from max(birth, 0) on: one alive at the start stays where it
  // was placed (or given) at t = 0, inside the area and clear of the others.
  if (t.birth_s < 0.0) t.centre_at_birth_m += wind * t.birth_s;
}

double ThermalField::peak_at(const Thermal& thermal, double t_s) const {
  return thermal.peak_mps * decay_factor(params_.decay, thermal.age_s(t_s), thermal.lifetime_s);
}

std::optional<Thermal> ThermalField::draw_birth(double t_s) {
  const std::optional<Vec2> p = place_thermal(params_.area, params_.min_separation_m, living_, t_s,
                                              birth_rng_, kBirthPlacementAttempts);
  if (!p) return std::nullopt;
  Thermal born = draw_thermal(params_.draw, birth_rng_, ids_.next(), *p, t_s, t_s);
  add_wind_drift(born);
  return born;
}

std::vector<FieldEvent> ThermalField::advance_to(double t_s) {
  if (t_s < now_s_) throw std::invalid_argument("ThermalField::advance_to: time goes back");
  std::vector<FieldEvent> events;
  bool changed = false;
  double cursor_s = now_s_;  // the last moment of change walked
  // Walk the moments of change (deaths, explicit births, birth draws) in time order.
  for (;;) {
    double next_death = std::numeric_limits<double>::infinity();
    for (const Thermal& t : living_) next_death = std::min(next_death, t.death_s());
    const double next_pending =
        pending_.empty() ? std::numeric_limits<double>::infinity() : pending_.front().birth_s;
    const double next_draw =
        static_cast<double>(birth_epochs_done_ + 1) * params_.birth_period_s;
    double next_exit = std::numeric_limits<double>::infinity();
    if (params_.boundary == FieldBoundary::periodic) {
      for (const Thermal& t : living_) next_exit = std::min(next_exit, exit_s(t, cursor_s));
    }
    const double next = std::min({next_death, next_pending, next_draw, next_exit});
    if (next > t_s) break;
    cursor_s = next;
    if (next == next_exit) {
      changed = true;
      reenter_leaving(next, cursor_s, events);
    } else if (next == next_death) {
      changed = true;
      for (auto it = living_.begin(); it != living_.end();) {
        if (it->death_s() <= next) {
          events.push_back({FieldEvent::Kind::died, it->death_s(), *it, ThermalId::none()});
          it = living_.erase(it);
        } else {
          ++it;
        }
      }
    } else if (next == next_pending) {
      changed = true;
      living_.push_back(pending_.front());
      events.push_back({FieldEvent::Kind::born, next, pending_.front(), ThermalId::none()});
      pending_.erase(pending_.begin());
    } else {
      ++birth_epochs_done_;
      if (birth_rng_.bernoulli(params_.birth_probability)) {
        if (std::optional<Thermal> born = draw_birth(next)) {
          changed = true;
          living_.push_back(*born);
          ever_.push_back(*born);
          events.push_back({FieldEvent::Kind::born, next, *born, ThermalId::none()});
        } else {
          events.push_back({FieldEvent::Kind::birth_skipped, next, Thermal{}, ThermalId::none()});
        }
      }
    }
  }
  now_s_ = t_s;
  // The sink follows the thermals' decay; the index is rebuilt when the living
  // thermals change or before its window ends.
  if (params_.sink == EnvironmentalSink::mass_balance) update_sink();
  if (changed || now_s_ >= index_built_s_ + 0.5 * kIndexWindow_s) rebuild_index();
  return events;
}

void ThermalField::reenter_leaving(double t_s, double from_s, std::vector<FieldEvent>& events) {
  // Every thermal leaving now is replaced by its image at the opposite edge.
  std::vector<Thermal> entering;
  for (auto it = living_.begin(); it != living_.end();) {
    if (exit_s(*it, from_s) <= t_s) {
      const Thermal image = reentry(*it, t_s);
      events.push_back({FieldEvent::Kind::left, t_s, *it, image.id});
      entering.push_back(image);
      it = living_.erase(it);
    } else {
      ++it;
    }
  }
  for (const Thermal& image : entering) {
    living_.push_back(image);
    ever_.push_back(image);
    events.push_back({FieldEvent::Kind::born, t_s, image, ThermalId::none()});
  }
}

std::array<double, 2> ThermalField::exit_times_s(const Thermal& t, double from_s) const {
  const double reach_m = influence_radius_m(t);
  const Vec2 c = t.centre_at(from_s);
  // Outward through the far edge, or the near one; already beyond it: from_s.
  const auto axis = [&](double p, double v, double extent_m) {
    if (v > 0.0) return from_s + std::max(0.0, (extent_m + reach_m - p) / v);
    if (v < 0.0) return from_s + std::max(0.0, (-reach_m - p) / v);
    return std::numeric_limits<double>::infinity();
  };
  return {axis(c.x(), t.drift_mps.x(), params_.area.width_m),
          axis(c.y(), t.drift_mps.y(), params_.area.height_m)};
}

double ThermalField::exit_s(const Thermal& t, double from_s) const {
  const std::array<double, 2> e = exit_times_s(t, from_s);
  return std::min(e[0], e[1]);
}

Thermal ThermalField::reentry(const Thermal& t, double t_s) {
  // The period is the area grown by the reach on both sides: the image's reach
  // just touches the opposite edge, so the area sees a seamless stream. The axis
  // wrapped is the one whose exit is due (not a test of the position, which
  // round-off could leave a hair inside the edge).
  const double reach_m = influence_radius_m(t);
  const std::array<double, 2> exits = exit_times_s(t, t_s);
  const std::array<double, 2> extent_m = {params_.area.width_m, params_.area.height_m};
  Vec2 c = t.centre_at(t_s);
  for (int k = 0; k < 2; ++k) {
    if (exits[k] > t_s) continue;
    const double period_m = extent_m[k] + 2.0 * reach_m;
    c[k] += t.drift_mps[k] > 0.0 ? -period_m : period_m;
  }
  Thermal image = t;
  image.id = ids_.next();
  image.centre_at_birth_m = c - t.drift_mps * (t_s - t.birth_s);  // the same age and decay
  return image;
}

void ThermalField::update_sink() {
  environmental_sink_mps_ = 0.0;
  if (params_.sink == EnvironmentalSink::constant) {
    environmental_sink_mps_ = params_.sink_mps;
  } else if (params_.sink == EnvironmentalSink::mass_balance &&
             params_.model == UpdraftModel::paper) {
    // What the thermals lift sinks over the rest of the area (Allen's we).
    double lifted = 0.0, covered = 0.0;
    for (const Thermal& t : living_) {
      const double disc = kPi * t.radius_m * t.radius_m;
      lifted += peak_at(t, now_s_) * mean_over_peak(t.radius_m) * disc;
      covered += disc;
    }
    const double area = params_.area.width_m * params_.area.height_m;
    if (covered < area) environmental_sink_mps_ = std::min(0.0, -lifted / (area - covered));
  }
}

double ThermalField::influence_radius_m(const Thermal& t) const {
  switch (params_.model) {
    case UpdraftModel::paper:
      return shape_table(inner_radius_ratio(t.radius_m)).cutoff() * t.radius_m;
    case UpdraftModel::allen:
      // r2 peaks at the top of the mixing layer; the downdraft ring reaches 2 r2.
      return 2.0 * std::max(0.102 * 0.75 * t.max_altitude_m, 10.0);
    case UpdraftModel::gaussian:
      return kGaussianReach * t.radius_m;
    case UpdraftModel::lenschow:
      return kGaussianReach * kLenschowWidestRadiusOverZi * t.max_altitude_m;
    case UpdraftModel::bubble:
      return 2.0 * t.radius_m;  // the sinking ring's outer edge
  }
  return 0.0;
}

void ThermalField::rebuild_index() {
  index_built_s_ = now_s_;
  index_valid_until_s_ = now_s_ + kIndexWindow_s;
  const std::vector<double> reach = index_live_thermals();
  double widest = 0.0;
  for (const double r : reach) widest = std::max(widest, r);
  // A grid over the box that every thermal's reach (swept over the window) lies
  // in: a point outside it is reached by none.
  std::vector<Extent> extents;
  Extent all{0.0, 0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < living_.size(); ++i) {
    const Vec2 a = living_[i].centre_at(index_built_s_);
    const Vec2 b = living_[i].centre_at(index_valid_until_s_);
    const Extent e{std::min(a.x(), b.x()) - reach[i], std::max(a.x(), b.x()) + reach[i],
                   std::min(a.y(), b.y()) - reach[i], std::max(a.y(), b.y()) + reach[i]};
    all.x0 = i == 0 ? e.x0 : std::min(all.x0, e.x0);
    all.x1 = i == 0 ? e.x1 : std::max(all.x1, e.x1);
    all.y0 = i == 0 ? e.y0 : std::min(all.y0, e.y0);
    all.y1 = i == 0 ? e.y1 : std::max(all.y1, e.y1);
    extents.push_back(e);
  }
  lay_out_grid(all, widest);
  fill_buckets(extents);
}

std::vector<double> ThermalField::index_live_thermals() {
  live_.clear();
  std::vector<double> reach;
  const bool lean = params_.wind.thermals_leaning();
  for (const Thermal& t : living_) {
    // A leaning column reaches as far as its furthest lean (sampled over its height).
    double lean_m = 0.0;
    for (int k = 1; lean && k <= kLeanSamples; ++k) {
      const double z = t.max_altitude_m * k / kLeanSamples;
      lean_m = std::max(lean_m, thermal_lean_m(params_.wind, t.max_altitude_m, t.peak_mps, z).norm());
    }
    const double r = influence_radius_m(t) + t.drift_mps.norm() * kIndexWindow_s + kLeanMargin * lean_m;
    const double ratio = inner_radius_ratio(t.radius_m);
    const bool leans = lean && t.peak_mps > 0.0;
    live_.push_back(Live{t.centre_at_birth_m.x(), t.centre_at_birth_m.y(), t.drift_mps.x(),
                         t.drift_mps.y(), t.birth_s, t.death_s(), t.lifetime_s, t.peak_mps,
                         t.max_altitude_m, 1.0 / t.radius_m, 1.0 / (t.radius_m * t.radius_m),
                         r * r, t.radius_m,
                         ratio * t.radius_m, &shape_table(ratio), t.id,
                         leans ? 1.0 / t.peak_mps : 0.0,
                         leans ? column_mean_wind_mps(params_.wind, t.max_altitude_m) : Vec2::Zero()});
    reach.push_back(r);
  }
  return reach;
}

void ThermalField::lay_out_grid(const Extent& all, double widest_m) {
  // Buckets about as wide as a thermal's reach, but no more than about 64 a
  // thermal, so that a rebuild costs in proportion to the thermals, not the area.
  const double box_area = (all.x1 - all.x0) * (all.y1 - all.y0);
  const double sparse =
      std::sqrt(box_area / (64.0 * std::max(1.0, static_cast<double>(living_.size()))));
  bucket_m_ = std::max(std::clamp(widest_m, 50.0, 500.0), sparse);
  inv_bucket_m_ = 1.0 / bucket_m_;
  grid_x0_ = all.x0;
  grid_y0_ = all.y0;
  grid_nx_ = living_.empty() ? 0 : static_cast<std::int64_t>((all.x1 - all.x0) * inv_bucket_m_) + 1;
  grid_ny_ = living_.empty() ? 0 : static_cast<std::int64_t>((all.y1 - all.y0) * inv_bucket_m_) + 1;
}

void ThermalField::fill_buckets(const std::vector<Extent>& extents) {
  const auto buckets = static_cast<std::size_t>(grid_nx_ * grid_ny_);
  // Two passes (count, then fill) into one flat array: no allocation per bucket.
  struct Box {
    std::int64_t x0, x1, y0, y1;
  };
  std::vector<Box> boxes;
  const auto bucket = [&](double v, double origin, std::int64_t n) {
    return std::clamp<std::int64_t>(floor_to_int((v - origin) * inv_bucket_m_), 0, n - 1);
  };
  for (const Extent& e : extents) {
    boxes.push_back({bucket(e.x0, grid_x0_, grid_nx_), bucket(e.x1, grid_x0_, grid_nx_),
                     bucket(e.y0, grid_y0_, grid_ny_), bucket(e.y1, grid_y0_, grid_ny_)});
  }
  bucket_start_.assign(buckets + 1, 0);
  for (const Box& box : boxes) {
    for (std::int64_t by = box.y0; by <= box.y1; ++by) {
      for (std::int64_t bx = box.x0; bx <= box.x1; ++bx) {
        ++bucket_start_[static_cast<std::size_t>(by * grid_nx_ + bx) + 1];
      }
    }
  }
  for (std::size_t k = 0; k < buckets; ++k) bucket_start_[k + 1] += bucket_start_[k];
  bucket_items_.assign(bucket_start_[buckets], 0);
  std::vector<std::uint32_t> fill(bucket_start_.begin(), bucket_start_.end() - 1);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    for (std::int64_t by = boxes[i].y0; by <= boxes[i].y1; ++by) {
      for (std::int64_t bx = boxes[i].x0; bx <= boxes[i].x1; ++bx) {
        bucket_items_[fill[static_cast<std::size_t>(by * grid_nx_ + bx)]++] =
            static_cast<std::uint32_t>(i);
      }
    }
  }
}

// The hot path (sample -> sample_over -> noise_mps) is inlined into one
// function: calls and register spills were a third of a sample's instructions.
[[gnu::always_inline]] inline double ThermalField::noise_at(double x_m, double y_m,
                                                            double t_s) const {
  if (params_.noise_std_mps == 0.0) return 0.0;
  const auto cell = [&](double v) {
    return static_cast<std::uint64_t>(floor_to_int(v * inv_cell_size_));
  };
  const std::uint64_t epoch =
      inv_noise_period_ > 0.0 ? static_cast<std::uint64_t>(floor_to_int(t_s * inv_noise_period_))
                              : 0u;
  return params_.noise_std_mps * hashed_normal(noise_key_, cell(x_m), cell(y_m), epoch);
}

Vec2 ThermalField::centre_m(const Thermal& thermal, double t_s, double z_m) const {
  return thermal.centre_at(t_s) + thermal_lean_m(params_.wind, thermal.max_altitude_m, thermal.peak_mps, z_m);
}

double ThermalField::noise_mps(double x_m, double y_m, double t_s) const {
  return noise_at(x_m, y_m, t_s);
}

double ThermalField::decayed_peak(const Live& t, double t_s) const {
  return t.peak_mps * decay_factor(params_.decay, t_s - t.birth_s, t.lifetime_s);
}

template <class Indices>
[[gnu::always_inline]] inline AirSample ThermalField::sample_over(const Indices& candidates, double x_m, double y_m, double z_m,
                                    double t_s) const {
  // The thermal that applies: among those reaching the point, the one nearest in
  // units of its own radius (Allen's "nearest updraft" when radii are equal).
  const Live* best = nullptr;
  double best_ratio2 = std::numeric_limits<double>::infinity();
  double best_r2 = 0.0;
  // Leaning: the integral of the wind from the ground to z, once for all thermals.
  const bool leaning = params_.wind.thermals_leaning();
  const Vec2 shear_m2ps =
      leaning && z_m > 0.0 ? Vec2(z_m * column_mean_wind_mps(params_.wind, z_m)) : Vec2::Zero();
  for (const std::uint32_t i : candidates) {
    const Live& t = live_[i];
    if (z_m >= t.max_altitude_m || t_s >= t.death_s) continue;
    double dx = x_m - (t.x0_m + t.vx_mps * (t_s - t.birth_s));
    double dy = y_m - (t.y0_m + t.vy_mps * (t_s - t.birth_s));
    if (leaning) {
      const Vec2 lean = (shear_m2ps - z_m * t.column_wind_mps) * t.inv_rise_mps;
      dx -= lean.x();
      dy -= lean.y();
    }
    const double r2 = dx * dx + dy * dy;
    if (r2 >= t.reach2_m2) continue;
    if (!reaches(t, z_m, t_s)) continue;
    const double ratio2 = r2 * inv_radius2_at(t, z_m);
    if (ratio2 < best_ratio2) {
      best_ratio2 = ratio2;
      best = &t;
      best_r2 = r2;
    }
  }
  AirSample s;
  if (best != nullptr) {
    s = updraft_of(*best, best_r2, z_m, t_s);
  } else {
    s.w_mps = environmental_sink_mps_;
  }
  s.w_mps += noise_at(x_m, y_m, t_s);
  return s;
}

// A bubble reaches only the heights its body spans; a column reaches every height
// below its top (checked by the caller).
[[gnu::always_inline]] inline bool ThermalField::reaches(const Live& t, double z_m, double t_s) const {
  if (params_.model != UpdraftModel::bubble) return true;
  return std::abs(z_m - bubble_centre_m(t, t_s)) <= params_.bubble_elongation * t.radius_m;
}

// It rises at a constant speed: its core's at birth times the rise fraction.
[[gnu::always_inline]] inline double ThermalField::bubble_centre_m(const Live& t, double t_s) const {
  const BubbleShape shape{t.peak_mps, t.radius_m, params_.bubble_elongation};
  return bubble_centre_altitude_m(shape, params_.bubble_rise_fraction * t.peak_mps, t_s - t.birth_s);
}

// The radius the nearest-thermal rule measures in: Lenschow's width at this height
// (its radius_m plays no part), else the thermal's radius.
[[gnu::always_inline]] inline double ThermalField::inv_radius2_at(const Live& t, double z_m) const {
  if (params_.model != UpdraftModel::lenschow) return t.inv_radius2;
  const double half_width_m = 0.5 * lenschow_profile(z_m, t.max_altitude_m, 1.0).diameter_m;
  return half_width_m > 0.0 ? 1.0 / (half_width_m * half_width_m) : std::numeric_limits<double>::infinity();
}

[[gnu::always_inline]] inline AirSample ThermalField::updraft_of(const Live& t, double r2_m2,
                                                                  double z_m, double t_s) const {
  AirSample s;
  const double sink = environmental_sink_mps_;
  const double peak = decayed_peak(t, t_s);
  const double r = std::sqrt(r2_m2);
  s.thermal = t.id;
  switch (params_.model) {
    case UpdraftModel::paper:
      s.updraft_mps = peak * (*t.shape)(r * t.inv_radius);
      s.w_mps = with_sink(s.updraft_mps, peak, r2_m2, t.r1_m, sink);
      break;
    case UpdraftModel::gaussian:
      s.updraft_mps = r < kGaussianReach * t.radius_m ? gaussian_updraft(peak, t.radius_m, r) : 0.0;
      s.w_mps = s.updraft_mps + sink;
      break;
    case UpdraftModel::lenschow: {
      const LenschowProfile profile = lenschow_profile(z_m, t.max_altitude_m, peak);
      const double w = r < kGaussianReach * 0.5 * profile.diameter_m ? lenschow_updraft(profile, r) : 0.0;
      s.updraft_mps = std::max(0.0, w);
      s.w_mps = w + sink;
      break;
    }
    case UpdraftModel::bubble: {
      // the caller has skipped it at and above max_altitude_m
      const BubbleShape bubble{peak, t.radius_m, params_.bubble_elongation};
      const double w = bubble_updraft(bubble, r, z_m - bubble_centre_m(t, t_s));
      s.updraft_mps = std::max(0.0, w);
      s.w_mps = w + sink;
      break;
    }
    case UpdraftModel::allen: {
      AllenInputs in;
      in.z_m = std::max(z_m, 1e-3);
      in.mixing_layer_m = t.max_altitude_m;
      in.convective_velocity_mps = peak;
      if (params_.sink == EnvironmentalSink::mass_balance) {
        in.area_m2 = params_.area.width_m * params_.area.height_m;
        in.updraft_count = static_cast<int>(living_.size());
      }
      AllenProfile profile = allen_profile(in);
      if (params_.sink == EnvironmentalSink::constant) profile.sink_mps = sink;
      s.w_mps = allen_vertical_velocity(profile, r);
      AllenProfile no_sink = profile;
      no_sink.sink_mps = 0.0;
      s.updraft_mps = std::max(0.0, allen_vertical_velocity(no_sink, r));
      break;
    }
  }
  if (s.updraft_mps <= 0.0) s.thermal = ThermalId::none();
  return s;
}

AirSample ThermalField::sample(double x_m, double y_m, double z_m, double t_s) const {
  if (t_s < index_built_s_ || t_s > index_valid_until_s_) {
    return sample_brute_force(x_m, y_m, z_m, t_s);
  }
  const std::int64_t bx = floor_to_int((x_m - grid_x0_) * inv_bucket_m_);
  const std::int64_t by = floor_to_int((y_m - grid_y0_) * inv_bucket_m_);
  std::span<const std::uint32_t> candidates;  // none outside the grid: no thermal reaches there
  if (bx >= 0 && by >= 0 && bx < grid_nx_ && by < grid_ny_) {
    const auto k = static_cast<std::size_t>(by * grid_nx_ + bx);
    candidates = std::span<const std::uint32_t>(bucket_items_.data() + bucket_start_[k],
                                                bucket_start_[k + 1] - bucket_start_[k]);
  }
  return sample_over(candidates, x_m, y_m, z_m, t_s);
}

AirSample ThermalField::sample_brute_force(double x_m, double y_m, double z_m, double t_s) const {
  // Every living thermal; reach grown for the index window is still an upper bound.
  struct AllLiving {
    std::uint32_t n;
    struct It {
      std::uint32_t i;
      std::uint32_t operator*() const { return i; }
      It& operator++() {
        ++i;
        return *this;
      }
      bool operator!=(const It& o) const { return i != o.i; }
    };
    It begin() const { return {0}; }
    It end() const { return {n}; }
  };
  return sample_over(AllLiving{static_cast<std::uint32_t>(live_.size())}, x_m, y_m, z_m, t_s);
}

WindMap ThermalField::wind_map(double t_s, double z_m) const {
  WindMap m;
  const double cell = params_.area.cell_size_m;
  m.nx = static_cast<std::size_t>(std::ceil(params_.area.width_m / cell - 1e-9));
  m.ny = static_cast<std::size_t>(std::ceil(params_.area.height_m / cell - 1e-9));
  for (std::size_t i = 0; i < m.nx; ++i) m.x_m.push_back((static_cast<double>(i) + 0.5) * cell);
  for (std::size_t j = 0; j < m.ny; ++j) m.y_m.push_back((static_cast<double>(j) + 0.5) * cell);
  m.w_mps.resize(m.nx * m.ny);
  for (std::size_t j = 0; j < m.ny; ++j) {
    for (std::size_t i = 0; i < m.nx; ++i) {
      m.w_mps[j * m.nx + i] = sample(m.x_m[i], m.y_m[j], z_m, t_s).w_mps;
    }
  }
  return m;
}

}  // namespace soarsim::thermals::truth
