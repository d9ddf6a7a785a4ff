#include "soarsim/thermals/updraft.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace soarsim::thermals {
namespace {

constexpr double kPi = std::numbers::pi;

// Allen (2006), Table 1, as in his MATLAB reference code.
constexpr std::array<ShapeConstants, 7> kShapeRows = {{
    {0.14, 1.5352, 2.5826, -0.0113, -0.1950},
    {0.25, 1.5265, 3.6054, -0.0176, -0.1265},
    {0.36, 1.4866, 4.8356, -0.0320, -0.0818},
    {0.47, 1.2042, 7.7904, 0.0848, -0.0445},
    {0.58, 0.8816, 13.9720, 0.3404, -0.0216},
    {0.69, 0.7067, 23.9940, 0.5689, -0.0099},
    {0.80, 0.6189, 42.7965, 0.7157, -0.0033},
}};

}  // namespace

double inner_radius_ratio(double r2_m) { return r2_m < 600.0 ? 0.0011 * r2_m + 0.14 : 0.8; }

const ShapeConstants& shape_constants(double r1_over_r2) {
  // A row is taken while the ratio is below the midpoint to the next breakpoint.
  for (std::size_t i = 0; i + 1 < kShapeRows.size(); ++i) {
    if (r1_over_r2 < 0.5 * (kShapeRows[i].r1_over_r2 + kShapeRows[i + 1].r1_over_r2)) {
      return kShapeRows[i];
    }
  }
  return kShapeRows.back();
}

double updraft_shape(const ShapeConstants& k, double rr2) {
  const double bell = 1.0 / (1.0 + std::pow(k.k1 * std::abs(rr2 + k.k3), k.k2));
  return std::max(0.0, bell + k.k4 * rr2);
}

double shape_cutoff(const ShapeConstants& k) {
  // The shape falls monotonically past its peak; bisect for its first zero.
  double lo = 0.5, hi = 4.0;
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (updraft_shape(k, mid) > 0.0 ? lo : hi) = mid;
  }
  return hi;
}

ShapeTable::ShapeTable(const ShapeConstants& k) : cutoff_(shape_cutoff(k)) {
  per_step_ = (kPoints - 1) / cutoff_;
  for (int i = 0; i < kPoints; ++i) values_[i] = updraft_shape(k, i / per_step_);
  values_[kPoints - 1] = 0.0;
}

const ShapeTable& shape_table(double r1_over_r2) {
  static const std::array<ShapeTable, kShapeRows.size()> tables = [] {
    return std::array<ShapeTable, kShapeRows.size()>{
        ShapeTable(kShapeRows[0]), ShapeTable(kShapeRows[1]), ShapeTable(kShapeRows[2]),
        ShapeTable(kShapeRows[3]), ShapeTable(kShapeRows[4]), ShapeTable(kShapeRows[5]),
        ShapeTable(kShapeRows[6])};
  }();
  const ShapeConstants& row = shape_constants(r1_over_r2);
  return tables[static_cast<std::size_t>(&row - kShapeRows.data())];
}

AllenProfile allen_profile(const AllenInputs& in) {
  if (!(in.z_m > 0.0) || !(in.mixing_layer_m > 0.0) || !(in.convective_velocity_mps >= 0.0) ||
      in.updraft_count < 0 || in.area_m2 < 0.0) {
    throw std::invalid_argument("allen_profile: z, zi must be positive, w*, A, N non-negative");
  }
  AllenProfile p;
  p.zzi = in.z_m / in.mixing_layer_m;
  if (p.zzi >= 1.0) return p;  // no convection at and above the mixing layer
  const double cube_root = std::cbrt(p.zzi);
  p.mean_radius_m = 0.102 * cube_root * (1.0 - 0.25 * p.zzi) * in.mixing_layer_m;
  p.mean_updraft_mps = cube_root * (1.0 - 1.1 * p.zzi) * in.convective_velocity_mps;
  p.r2_m = std::max(p.mean_radius_m, 10.0);
  const double ratio = inner_radius_ratio(p.r2_m);
  p.r1_m = ratio * p.r2_m;
  p.shape = shape_constants(ratio);
  const double r2 = p.r2_m, r1 = p.r1_m;
  p.peak_mps = 3.0 * p.mean_updraft_mps * (r2 * r2 * r2 - r2 * r2 * r1) / (r2 * r2 * r2 - r1 * r1 * r1);
  p.downdraft_scale = (p.zzi > 0.5 && p.zzi <= 0.9) ? 2.5 * (p.zzi - 0.5) : 0.0;
  if (in.area_m2 > 0.0 && in.updraft_count > 0) {
    const double covered = in.updraft_count * kPi * p.mean_radius_m * p.mean_radius_m;
    if (covered >= in.area_m2) {
      throw std::invalid_argument("allen_profile: the updrafts cover the whole area");
    }
    p.sink_mps = std::min(
        -covered * p.mean_updraft_mps * (1.0 - p.downdraft_scale) / (in.area_m2 - covered), 0.0);
  }
  return p;
}

double allen_vertical_velocity(const AllenProfile& p, double r_m) {
  if (p.zzi >= 1.0 || p.r2_m <= 0.0) return 0.0;
  const double rr2 = r_m / p.r2_m;
  const double ws = p.zzi < 1.0 ? updraft_shape(p.shape, rr2) : 0.0;
  const double wl = (r_m > p.r1_m && rr2 < 2.0) ? (kPi / 6.0) * std::sin(kPi * rr2) : 0.0;
  const double wd = std::min(p.downdraft_scale * wl, 0.0);
  const double w2 = ws * p.peak_mps + wd * p.mean_updraft_mps;
  if (r_m <= p.r1_m) return w2;
  if (std::abs(p.peak_mps) < 1e-12) return w2 + p.sink_mps;
  return w2 * (1.0 - p.sink_mps / p.peak_mps) + p.sink_mps;
}

double paper_updraft(double peak_mps, double radius_m, double r_m) {
  return peak_mps * updraft_shape(shape_constants(inner_radius_ratio(radius_m)), r_m / radius_m);
}

double mean_over_peak(double radius_m) {
  const double r2 = radius_m;
  const double r1 = inner_radius_ratio(r2) * r2;
  return (r2 * r2 * r2 - r1 * r1 * r1) / (3.0 * (r2 * r2 * r2 - r2 * r2 * r1));
}

double gaussian_updraft(double peak_mps, double radius_m, double r_m) {
  const double u = r_m / radius_m;
  return peak_mps * std::exp(-u * u);
}

LenschowProfile lenschow_profile(double z_m, double mixing_layer_m, double convective_velocity_mps) {
  if (!(mixing_layer_m > 0.0) || !(convective_velocity_mps >= 0.0)) {
    throw std::invalid_argument("lenschow_profile: zi must be positive and w* non-negative");
  }
  LenschowProfile p;
  p.zzi = z_m / mixing_layer_m;
  if (!(p.zzi > 0.0) || p.zzi >= 1.0) return LenschowProfile{p.zzi, 0.0, 0.0};
  const double cube_root = std::cbrt(p.zzi);
  p.diameter_m = 0.16 * cube_root * (1.0 - 0.25 * p.zzi) * mixing_layer_m;
  p.peak_mps = convective_velocity_mps * cube_root * (1.0 - 1.1 * p.zzi);
  return p;
}

double lenschow_updraft(const LenschowProfile& p, double r_m) {
  if (!(p.diameter_m > 0.0)) return 0.0;
  const double u = 2.0 * r_m / p.diameter_m;
  return p.peak_mps * std::exp(-u * u);
}

double bubble_updraft(const BubbleShape& b, double horizontal_m, double above_centre_m) {
  const double half_height_m = b.elongation * b.radius_m;
  if (!(horizontal_m <= 2.0 * b.radius_m) || !(std::abs(above_centre_m) <= half_height_m)) {
    return 0.0;
  }
  // sin(pi x) / (pi x), with its limit 1 on the axis
  const double x = horizontal_m / b.radius_m;
  const double radial = x < 1e-9 ? 1.0 : std::sin(kPi * x) / (kPi * x);
  const double vertical = 0.5 * (1.0 + std::cos(kPi * above_centre_m / half_height_m));
  return b.core_mps * radial * vertical;
}

std::string_view to_string(DecayProfile profile) {
  switch (profile) {
    case DecayProfile::linear: return "linear";
    case DecayProfile::constant: return "constant";
    case DecayProfile::half_sine: return "half_sine";
  }
  return "?";
}

}  // namespace soarsim::thermals
