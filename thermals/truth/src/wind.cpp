#include "soarsim/thermals/truth/wind.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "floor_to_int.hpp"

namespace soarsim::thermals::truth {

void check_wind(const WindParams& p) {
  const auto fail = [](const char* what) { throw std::invalid_argument(std::string("wind: ") + what); };
  if (!(p.speed_mps >= 0.0) || !std::isfinite(p.speed_mps)) fail("speed must be >= 0");
  if (!std::isfinite(p.direction_rad)) fail("direction must be finite");
  if (!(p.reference_height_m > 0.0)) fail("reference height must be > 0");
  if (!(p.power_law_exponent >= 0.0)) fail("power-law exponent must be >= 0");
  if (!(p.roughness_length_m > 0.0)) fail("roughness length must be > 0");
  if (p.profile == WindProfile::logarithmic && !(p.reference_height_m > p.roughness_length_m)) {
    fail("the reference height must be above the roughness length");
  }
  const TurbulenceParams& t = p.turbulence;
  if (!(t.std_mps >= 0.0) || !(t.length_scale_m > 0.0) || !(t.time_scale_s > 0.0)) {
    fail("turbulence: std >= 0, length and time scales > 0");
  }
}

namespace {

Vec2 toward(double direction_rad) { return {std::cos(direction_rad), std::sin(direction_rad)}; }

// 3 s^2 - 2 s^3: weights whose derivative vanishes at the nodes.
inline double smoothstep(double s) { return s * s * (3.0 - 2.0 * s); }

}  // namespace

double mean_wind_speed_mps(const WindParams& p, double z_m) {
  switch (p.profile) {
    case WindProfile::constant: return p.speed_mps;
    case WindProfile::power_law:
      return z_m <= 0.0 ? 0.0 : p.speed_mps * std::pow(z_m / p.reference_height_m, p.power_law_exponent);
    case WindProfile::logarithmic:
      return z_m <= p.roughness_length_m
                 ? 0.0
                 : p.speed_mps * std::log(z_m / p.roughness_length_m) /
                       std::log(p.reference_height_m / p.roughness_length_m);
  }
  return 0.0;
}

Vec2 mean_wind_mps(const WindParams& p, double z_m) {
  return mean_wind_speed_mps(p, z_m) * toward(p.direction_rad);
}

Vec2 column_mean_wind_mps(const WindParams& p, double top_m) {
  if (!(top_m > 0.0)) return mean_wind_mps(p, 0.0);
  double mean = 0.0;
  switch (p.profile) {
    case WindProfile::constant: mean = p.speed_mps; break;
    case WindProfile::power_law:
      // (1 / H) integral_0^H U (z / zr)^a dz = U (H / zr)^a / (1 + a)
      mean = p.speed_mps * std::pow(top_m / p.reference_height_m, p.power_law_exponent) /
             (1.0 + p.power_law_exponent);
      break;
    case WindProfile::logarithmic: {
      // (1 / H) integral_z0^H ln(z / z0) dz = (H ln(H / z0) - H + z0) / H
      const double z0 = p.roughness_length_m;
      if (top_m > z0) {
        mean = p.speed_mps * (top_m * std::log(top_m / z0) - top_m + z0) /
               (top_m * std::log(p.reference_height_m / z0));
      }
      break;
    }
  }
  return mean * toward(p.direction_rad);
}

WindField::WindField(const WindParams& params, std::uint64_t seed)
    : params_(params),
      key_x_(stream_key(seed, "atmosphere.turbulence", 0)),
      key_y_(stream_key(seed, "atmosphere.turbulence", 1)) {
  check_wind(params_);
  inv_length_ = 1.0 / params_.turbulence.length_scale_m;
  inv_time_ = 1.0 / params_.turbulence.time_scale_s;
  advection_mps_ = mean_wind_mps(params_, params_.reference_height_m);
  toward_ = toward(params_.direction_rad);
  constant_mps_ = params_.speed_mps * toward_;
  if (params_.profile != WindProfile::constant) {
    const auto n = static_cast<std::size_t>(kProfileTable_m) + 1;
    profile_mps_.assign(n, std::numeric_limits<double>::quiet_NaN());
  }
}

void WindField::draw_cell(Cell& c, std::int64_t i, std::int64_t j, std::int64_t k) const {
  // The cache (cell()) is direct-mapped: a glider stays in one cell for about
  // length_scale / airspeed seconds, so its corners' normals are drawn once, not
  // at every stage of every step. The values depend on (i, j, k) alone.
  c.i = i;
  c.j = j;
  c.k = k;
  c.valid = true;
  for (int n = 0; n < 8; ++n) {
    const auto a = static_cast<std::uint64_t>(i + (n & 1));
    const auto b = static_cast<std::uint64_t>(j + ((n >> 1) & 1));
    const auto e = static_cast<std::uint64_t>(k + ((n >> 2) & 1));
    c.x[n] = hashed_normal(key_x_, a, b, e);
    c.y[n] = hashed_normal(key_y_, a, b, e);
  }
}

Vec2 WindField::gust_at(double x_m, double y_m, double t_s) const {
  if (params_.turbulence.std_mps == 0.0) return Vec2::Zero();
  // Lattice coordinates of the point in the air mass the gusts ride with.
  const double u = (x_m - advection_mps_.x() * t_s) * inv_length_;
  const double v = (y_m - advection_mps_.y() * t_s) * inv_length_;
  const double s = t_s * inv_time_;
  const std::int64_t i = floor_to_int(u), j = floor_to_int(v), k = floor_to_int(s);
  const double wu = smoothstep(u - static_cast<double>(i));
  const double wv = smoothstep(v - static_cast<double>(j));
  const double ws = smoothstep(s - static_cast<double>(k));
  const Cell& c = cell(i, j, k);
  // The blend of the eight corners, as nested lerps (corner n: bit 0 in u, 1 in v, 2 in t).
  const auto blend = [&](const double* corner) {
    const auto lerp = [](double a, double b, double w) { return a + w * (b - a); };
    const double b0 = lerp(lerp(corner[0], corner[1], wu), lerp(corner[2], corner[3], wu), wv);
    const double b1 = lerp(lerp(corner[4], corner[5], wu), lerp(corner[6], corner[7], wu), wv);
    return lerp(b0, b1, ws);
  };
  // The weights' squared norm factorises: prod over the axes of w^2 + (1 - w)^2.
  const auto square_sum = [](double w) { return w * w + (1.0 - w) * (1.0 - w); };
  const double scale = params_.turbulence.std_mps /
                       std::sqrt(square_sum(wu) * square_sum(wv) * square_sum(ws));
  return {blend(c.x) * scale, blend(c.y) * scale};
}

Vec2 WindField::at(double x_m, double y_m, double z_m, double t_s) const {
  return mean_at(z_m) + gust_at(x_m, y_m, t_s);
}

Vec2 thermal_lean_m(const WindParams& p, double top_m, double rise_mps, double z_m) {
  if (!p.thermals_leaning() || !(rise_mps > 0.0) || !(z_m > 0.0)) return Vec2::Zero();
  const double z = std::min(z_m, top_m);
  return (z * column_mean_wind_mps(p, z) - z * column_mean_wind_mps(p, top_m)) / rise_mps;
}

}  // namespace soarsim::thermals::truth
