#pragma once
/// @file
/// Allen's updraft model (Allen 2006, "Updraft model for development of autonomous
/// soaring uninhabited air vehicles", NASA Dryden; models.md §1) as pure functions,
/// and the paper's 2-D reading of it (paper §IV-A).
///
/// We follow the reference variant of Allen's own MATLAB code: the shape is
/// 1 / (1 + (k1 |r/r2 + k3|)^k2) + k4 r/r2, floored at zero, with the shape
/// constants' row chosen as the breakpoint nearest to r1/r2. Public ports
/// disagree on this (some print a fifth column as k4, some write |k1 r/r2 + k3|).

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <string_view>

#include "soarsim/common/enum_names.hpp"

namespace soarsim::thermals {

/// One row of Allen's shape constants.
struct ShapeConstants {
  double r1_over_r2 = 0.0;  ///< the breakpoint this row belongs to
  double k1 = 0.0, k2 = 0.0, k3 = 0.0, k4 = 0.0;
};

/// Inner-to-outer radius ratio r1/r2 for an outer radius r2 (m).
double inner_radius_ratio(double r2_m);

/// The row of shape constants for a ratio r1/r2 (the nearest breakpoint).
const ShapeConstants& shape_constants(double r1_over_r2);

/// Allen's bell shape ws at r / r2, floored at zero (1 at the centre).
double updraft_shape(const ShapeConstants& k, double r_over_r2);

/// Where the shape reaches zero, in units of r2 (about 1.13 for r1/r2 = 0.25).
double shape_cutoff(const ShapeConstants& k);

/// Allen's shape for one row of constants, tabulated on [0, cutoff] and
/// interpolated linearly: within 1e-4 of updraft_shape() (tested), without its
/// pow(). The field samples through it.
class ShapeTable {
 public:
  static constexpr int kPoints = 2048;

  explicit ShapeTable(const ShapeConstants& k);

  /// The shape at r / r2 (0 at and beyond the cutoff).
  double operator()(double r_over_r2) const {
    const double u = r_over_r2 * per_step_;
    if (!(u < static_cast<double>(kPoints - 1))) return 0.0;
    const int i = static_cast<int>(u);
    const double f = u - i;
    return values_[i] + f * (values_[i + 1] - values_[i]);
  }
  double cutoff() const { return cutoff_; }

 private:
  double cutoff_ = 0.0;
  double per_step_ = 0.0;
  double values_[kPoints];
};

/// The table of the row nearest r1/r2 (built once, shared).
const ShapeTable& shape_table(double r1_over_r2);

/// The height-dependent quantities of Allen's model at one altitude.
struct AllenProfile {
  double zzi = 0.0;             ///< z / zi
  double mean_radius_m = 0.0;   ///< rbar
  double r2_m = 0.0;            ///< outer radius, max(rbar, 10 m)
  double r1_m = 0.0;            ///< inner radius
  double mean_updraft_mps = 0.0;  ///< wtbar
  double peak_mps = 0.0;        ///< wc, the centre velocity
  double downdraft_scale = 0.0; ///< swd
  double sink_mps = 0.0;        ///< we, the environmental sink (<= 0); 0 when no area is given
  ShapeConstants shape;
};

/// Inputs of Allen's model at one altitude.
struct AllenInputs {
  double z_m = 0.0;                    ///< height above ground
  double mixing_layer_m = 1400.0;      ///< zi, convective mixing-layer thickness
  double convective_velocity_mps = 2.5;  ///< w*
  double area_m2 = 0.0;                ///< A, the area the updrafts share (0: no sink)
  int updraft_count = 1;               ///< N updrafts in A
};

/// The profile at z (all zero at and above zi). @throws std::invalid_argument when
/// the updrafts cover the area (N pi rbar^2 >= A) or an input is out of range.
AllenProfile allen_profile(const AllenInputs& in);

/// Allen's vertical velocity at distance r_m from the nearest updraft's centre
/// (shape, downdraft ring, environmental sink). 0 at and above zi.
double allen_vertical_velocity(const AllenProfile& profile, double r_m);

/// The paper's reading (models.md §1): peak times Allen's shape with r2 = radius,
/// at distance r_m from the centre. 3.00, 2.84, 2.06, 0.92, 0.19, 0.00 m/s at
/// r = 0, 20, 40, 60, 80, 100 m for R = 80 m and a 3 m/s peak.
double paper_updraft(double peak_mps, double radius_m, double r_m);

/// Mean of the paper-mode updraft over its disc of radius R, per unit of peak:
/// Allen's relation wc = 3 wbar (r2^3 - r2^2 r1) / (r2^3 - r1^3) solved for wbar.
double mean_over_peak(double radius_m);

/// A Gaussian updraft, as ArduPilot's SITL models thermals: peak exp(-(r/R)^2),
/// with R the radius where the lift has fallen to 1/e of the peak.
double gaussian_updraft(double peak_mps, double radius_m, double r_m);

/// Lenschow's model at one altitude (Lenschow and Stephens 1980, the measurements
/// Allen's model is built on): a Gaussian of diameter d = 0.16 (z/zi)^(1/3)
/// (1 - 0.25 z/zi) zi around a centre velocity w* (z/zi)^(1/3) (1 - 1.1 z/zi), so
/// the thermal widens with height up to the top of the mixing layer.
struct LenschowProfile {
  double zzi = 0.0;          ///< z / zi
  double diameter_m = 0.0;   ///< d; the Gaussian's 1/e radius is d / 2
  double peak_mps = 0.0;     ///< the centre velocity (negative just below zi, as measured)
};

/// The profile at height z_m above ground (all zero at and above zi, and at z <= 0).
/// @throws std::invalid_argument unless zi > 0 and w* >= 0.
LenschowProfile lenschow_profile(double z_m, double mixing_layer_m, double convective_velocity_mps);

/// Lenschow's vertical velocity at distance r_m from the centre: peak exp(-(2r/d)^2).
double lenschow_updraft(const LenschowProfile& profile, double r_m);

/// The widest Lenschow thermal, in units of zi: d / 2 peaks at z = zi, where it is 0.06 zi.
inline constexpr double kLenschowWidestRadiusOverZi = 0.06;

/// A thermal bubble (Lawrance and Sukkarieh's toroidal bubble): a blob of rising air
/// of radius rT and half-height k rT whose vertical velocity, at horizontal distance
/// dH from its axis and height dz above its centre, is
///   w = core (rT / (pi dH)) sin(pi dH / rT) (1 + cos(pi dz / (k rT))) / 2
/// for dH <= 2 rT and |dz| <= k rT, else 0: the core at the centre, falling to 0 at
/// dH = rT and a sinking ring out to 2 rT, where the toroid's air comes down again.
struct BubbleShape {
  double core_mps = 0.0;   ///< the velocity at its centre
  double radius_m = 0.0;   ///< rT
  double elongation = 3.0; ///< k: half-height over radius
};

double bubble_updraft(const BubbleShape& bubble, double horizontal_m, double above_centre_m);

/// Where a bubble's centre is at age_s: it forms on the ground (its bottom there,
/// the centre k rT up) and rises at rise_mps.
inline double bubble_centre_altitude_m(const BubbleShape& bubble, double rise_mps, double age_s) {
  return bubble.elongation * bubble.radius_m + rise_mps * age_s;
}

/// How a thermal's strength changes over its life.
enum class DecayProfile : std::uint8_t {
  linear,     ///< w0 (1 - age / lifetime): the authors' simulator
  constant,   ///< w0 until it dies
  half_sine,  ///< w0 sin(pi age / lifetime): grows, matures, fades
};
inline constexpr std::array<std::string_view, 3> kDecayProfileNames = {"linear", "constant",
                                                                       "half_sine"};
constexpr std::span<const std::string_view> enum_names(DecayProfile) { return kDecayProfileNames; }

std::string_view to_string(DecayProfile profile);

/// Strength factor in [0, 1] at age_s of a thermal living lifetime_s; 0 outside [0, lifetime).
inline double decay_factor(DecayProfile profile, double age_s, double lifetime_s) {
  if (!(age_s >= 0.0) || !(age_s < lifetime_s)) return 0.0;
  const double f = age_s / lifetime_s;
  switch (profile) {
    case DecayProfile::linear: return 1.0 - f;
    case DecayProfile::constant: return 1.0;
    case DecayProfile::half_sine: return std::sin(3.14159265358979323846 * f);
  }
  return 0.0;
}

}  // namespace soarsim::thermals
