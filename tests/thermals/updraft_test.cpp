#include "soarsim/thermals/updraft.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "soarsim/common/angles.hpp"

namespace soarsim::thermals {
namespace {

AllenInputs check_case() {
  // Allen (2006): w* = 2.56 m/s, zi = 1401 m, z = 280 m, A = 1 km x 1 km, N = 5.
  AllenInputs in;
  in.z_m = 280.0;
  in.mixing_layer_m = 1401.0;
  in.convective_velocity_mps = 2.56;
  in.area_m2 = 1000.0 * 1000.0;
  in.updraft_count = 5;
  return in;
}

TEST(Allen, PublishedCheckCase) {
  const AllenProfile p = allen_profile(check_case());
  EXPECT_NEAR(p.r2_m, 79.375, 1e-3);
  EXPECT_NEAR(p.r1_m, 18.04, 1e-2);
  EXPECT_NEAR(p.mean_updraft_mps, 1.1677, 1e-3);
  EXPECT_NEAR(p.peak_mps, 2.7390, 1e-3);
  EXPECT_NEAR(p.sink_mps, -0.1283, 1e-3);
  EXPECT_NEAR(allen_vertical_velocity(p, 0.0), 2.7390, 1e-3);
  EXPECT_NEAR(allen_vertical_velocity(p, 40.0), 1.8261, 1e-3);
  EXPECT_NEAR(allen_vertical_velocity(p, 120.0), -0.1283, 1e-3);
}

TEST(Allen, NoConvectionAtAndAboveTheMixingLayer) {
  AllenInputs in = check_case();
  in.z_m = in.mixing_layer_m;
  const AllenProfile p = allen_profile(in);
  EXPECT_EQ(allen_vertical_velocity(p, 0.0), 0.0);
  in.z_m = 2000.0;
  EXPECT_EQ(allen_vertical_velocity(allen_profile(in), 30.0), 0.0);
}

TEST(Allen, DowndraftRingHighInTheMixingLayer) {
  AllenInputs in = check_case();
  in.area_m2 = 0.0;  // no environmental sink: what is negative is the ring
  in.z_m = 0.8 * in.mixing_layer_m;
  const AllenProfile p = allen_profile(in);
  EXPECT_GT(p.downdraft_scale, 0.0);
  EXPECT_LT(allen_vertical_velocity(p, 1.3 * p.r2_m), 0.0);
  EXPECT_GT(allen_vertical_velocity(p, 0.0), 0.0);
  in.z_m = 0.3 * in.mixing_layer_m;  // below half the layer: no ring
  const AllenProfile low = allen_profile(in);
  EXPECT_EQ(low.downdraft_scale, 0.0);
  EXPECT_GE(allen_vertical_velocity(low, 1.3 * low.r2_m), 0.0);
}

TEST(Allen, RejectsUpdraftsThatCoverTheArea) {
  AllenInputs in = check_case();
  in.updraft_count = 100;
  EXPECT_THROW(allen_profile(in), std::invalid_argument);
  in = check_case();
  in.z_m = -1.0;
  EXPECT_THROW(allen_profile(in), std::invalid_argument);
}

TEST(Allen, ShapeRowIsTheNearestBreakpoint) {
  EXPECT_EQ(shape_constants(0.14).r1_over_r2, 0.14);
  EXPECT_EQ(shape_constants(0.19).r1_over_r2, 0.14);
  EXPECT_EQ(shape_constants(0.20).r1_over_r2, 0.25);
  EXPECT_EQ(shape_constants(0.2273).r1_over_r2, 0.25);
  EXPECT_EQ(shape_constants(0.9).r1_over_r2, 0.80);
  EXPECT_NEAR(inner_radius_ratio(80.0), 0.228, 1e-12);
  EXPECT_EQ(inner_radius_ratio(700.0), 0.8);
}

TEST(PaperMode, ProfileOfAn80MetreThreeMetrePerSecondThermal) {
  const double expected[] = {3.00, 2.84, 2.06, 0.92, 0.19, 0.00};
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(paper_updraft(3.0, 80.0, 20.0 * i), expected[i], 0.005) << "r = " << 20 * i;
  }
  EXPECT_EQ(paper_updraft(3.0, 80.0, 500.0), 0.0);
}

TEST(PaperMode, ShapeCutoffIsWhereTheShapeVanishes) {
  const ShapeConstants& k = shape_constants(inner_radius_ratio(80.0));
  const double cut = shape_cutoff(k);
  EXPECT_GT(cut, 1.0);
  EXPECT_LT(cut, 1.25);
  EXPECT_GT(updraft_shape(k, cut * 0.999), 0.0);
  EXPECT_EQ(updraft_shape(k, cut * 1.001), 0.0);
}

TEST(ShapeTable, AgreesWithTheClosedFormWithin1e4) {
  for (double ratio : {0.14, 0.25, 0.36, 0.47, 0.58, 0.69, 0.80}) {
    const ShapeConstants& k = shape_constants(ratio);
    const ShapeTable& table = shape_table(ratio);
    double worst = 0.0;
    for (double rr = 0.0; rr < 2.5; rr += 1.0 / 7919.0) {
      worst = std::max(worst, std::abs(table(rr) - updraft_shape(k, rr)));
    }
    EXPECT_LT(worst, 1e-4) << "row " << ratio;
    EXPECT_EQ(table(table.cutoff()), 0.0);
  }
}

TEST(PaperMode, MeanOverPeakInvertsAllensRelation) {
  for (double r2 : {30.0, 80.0, 200.0}) {
    const double r1 = inner_radius_ratio(r2) * r2;
    const double wc_over_wbar =
        3.0 * (r2 * r2 * r2 - r2 * r2 * r1) / (r2 * r2 * r2 - r1 * r1 * r1);
    EXPECT_NEAR(mean_over_peak(r2) * wc_over_wbar, 1.0, 1e-12);
  }
}

TEST(Decay, ProfilesOverALifetime) {
  EXPECT_DOUBLE_EQ(decay_factor(DecayProfile::linear, 0.0, 1500.0), 1.0);
  EXPECT_DOUBLE_EQ(decay_factor(DecayProfile::linear, 750.0, 1500.0), 0.5);
  EXPECT_DOUBLE_EQ(decay_factor(DecayProfile::linear, 1500.0, 1500.0), 0.0);
  EXPECT_DOUBLE_EQ(decay_factor(DecayProfile::constant, 1499.0, 1500.0), 1.0);
  EXPECT_DOUBLE_EQ(decay_factor(DecayProfile::constant, 1500.0, 1500.0), 0.0);
  EXPECT_NEAR(decay_factor(DecayProfile::half_sine, 750.0, 1500.0), 1.0, 1e-12);
  EXPECT_NEAR(decay_factor(DecayProfile::half_sine, 250.0, 1500.0), 0.5, 1e-12);
  EXPECT_EQ(decay_factor(DecayProfile::linear, -1.0, 1500.0), 0.0);  // not born yet
}

// ArduPilot SITL's thermal: w = W exp(-r^2 / R^2).
TEST(Gaussian, ArduPilotsFormula) {
  EXPECT_DOUBLE_EQ(gaussian_updraft(2.0, 80.0, 0.0), 2.0);
  EXPECT_NEAR(gaussian_updraft(2.0, 80.0, 80.0), 2.0 / std::exp(1.0), 1e-15);
  EXPECT_NEAR(gaussian_updraft(2.0, 80.0, 160.0), 2.0 * std::exp(-4.0), 1e-15);
  EXPECT_NEAR(gaussian_updraft(4.0, 30.0, 15.0), 4.0 * std::exp(-0.25), 1e-15);
}

// Lenschow and Stephens' profile worked by hand for zi = 1000 m, w* = 3 m/s, z = 500 m:
// (z/zi)^(1/3) = 0.7937005, d = 0.16 x 0.7937005 x 0.875 x 1000 = 111.1181 m and
// w_peak = 3 x 0.7937005 x 0.45 = 1.0714957 m/s.
TEST(Lenschow, PublishedProfileByHand) {
  const LenschowProfile p = lenschow_profile(500.0, 1000.0, 3.0);
  EXPECT_NEAR(p.diameter_m, 111.1181, 1e-4);
  EXPECT_NEAR(p.peak_mps, 1.0714957, 1e-7);
  EXPECT_DOUBLE_EQ(lenschow_updraft(p, 0.0), p.peak_mps);
  EXPECT_NEAR(lenschow_updraft(p, p.diameter_m / 2.0), p.peak_mps / std::exp(1.0), 1e-12);
  EXPECT_NEAR(lenschow_updraft(p, p.diameter_m), p.peak_mps * std::exp(-4.0), 1e-12);
}

TEST(Lenschow, WidensWithHeightAndStopsAtTheMixingLayer) {
  double last_m = 0.0;
  for (double z = 50.0; z < 1000.0; z += 50.0) {
    const double d = lenschow_profile(z, 1000.0, 3.0).diameter_m;
    EXPECT_GT(d, last_m) << z;
    last_m = d;
  }
  EXPECT_NEAR(last_m / 2.0, kLenschowWidestRadiusOverZi * 1000.0, 1.0);  // the widest, near zi
  EXPECT_EQ(lenschow_updraft(lenschow_profile(1000.0, 1000.0, 3.0), 0.0), 0.0);
  EXPECT_EQ(lenschow_updraft(lenschow_profile(1500.0, 1000.0, 3.0), 0.0), 0.0);
  EXPECT_EQ(lenschow_updraft(lenschow_profile(0.0, 1000.0, 3.0), 0.0), 0.0);
  // Measured: the mean updraft turns to sinking air just below zi (1 - 1.1 z/zi < 0).
  EXPECT_LT(lenschow_profile(950.0, 1000.0, 3.0).peak_mps, 0.0);
  EXPECT_THROW(lenschow_profile(500.0, 0.0, 3.0), std::invalid_argument);
}

// Lawrance and Sukkarieh's bubble: w = core (rT / (pi dH)) sin(pi dH / rT) (1 + cos(pi dz / (k rT))) / 2.
TEST(Bubble, LawranceAndSukkariehsToroid) {
  const BubbleShape b{3.0, 100.0, 3.0};
  EXPECT_DOUBLE_EQ(bubble_updraft(b, 0.0, 0.0), 3.0);                                // the core
  EXPECT_NEAR(bubble_updraft(b, 50.0, 0.0), 3.0 * 2.0 / kPi, 1e-12);                 // sin(pi/2) / (pi/2)
  EXPECT_NEAR(bubble_updraft(b, 0.0, 150.0), 1.5, 1e-12);                            // (1 + cos(pi/2)) / 2
  EXPECT_NEAR(bubble_updraft(b, 0.0, -150.0), 1.5, 1e-12);                           // symmetric
  EXPECT_NEAR(bubble_updraft(b, 100.0, 0.0), 0.0, 1e-12);                            // the edge of the lift
  EXPECT_NEAR(bubble_updraft(b, 150.0, 0.0), -3.0 / (1.5 * kPi), 1e-12);             // the sinking ring
  EXPECT_NEAR(bubble_updraft(b, 50.0, 150.0), 3.0 * 2.0 / kPi * 0.5, 1e-12);         // separable
  EXPECT_EQ(bubble_updraft(b, 201.0, 0.0), 0.0);                                     // beyond the ring
  EXPECT_EQ(bubble_updraft(b, 0.0, 301.0), 0.0);                                     // above the bubble
  EXPECT_NEAR(bubble_updraft(b, 0.0, 300.0), 0.0, 1e-12);                            // its top
}

TEST(Bubble, FormsOnTheGroundAndRises) {
  const BubbleShape b{3.0, 100.0, 3.0};
  EXPECT_DOUBLE_EQ(bubble_centre_altitude_m(b, 1.5, 0.0), 300.0);  // its bottom on the ground
  EXPECT_DOUBLE_EQ(bubble_centre_altitude_m(b, 1.5, 200.0), 600.0);
}

}  // namespace
}  // namespace soarsim::thermals
