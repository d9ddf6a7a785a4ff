// ArduPilot's thermal EKF (thermals/src/ekf.cpp): one step against a hand
// computation, its noise parameters as standard deviations, convergence.

#include "soarsim/thermals/ekf.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "soarsim/thermals/updraft.hpp"

namespace soarsim::thermals {
namespace {

TEST(Ekf, OnePredictAndUpdateMatchesTheHandComputation) {
  // State x = (W, R, x, y) = (2 m/s, 50 m, 0, 0); initial sigmas 1 m/s, 20 m, 30 m:
  // P0 = diag(1, 400, 900, 900). Process sigmas 0.5 m/s, 3 m, 2 m and a measurement
  // sigma 0.3 m/s, chosen so that a sigma taken for a variance would show.
  EkfParams params;
  params.strength_process_sigma_mps = 0.5;
  params.radius_process_sigma_m = 3.0;
  params.position_process_sigma_m = 2.0;
  params.measurement_sigma_mps = 0.3;
  params.initial_strength_sigma_mps = 1.0;
  params.initial_radius_sigma_m = 20.0;
  params.initial_position_sigma_m = 30.0;
  ThermalEkf ekf(params, EkfState{2.0, 50.0, Vec2(0.0, 0.0)});
  // Measured 1 m/s at (30, 40): d = (30, 40), d^2 = 2500 = R^2.
  ekf.update(Vec2(30.0, 40.0), 1.0);
  // Predict: P- = P0 + diag(0.5^2, 3^2, 2^2, 2^2) = diag(1.25, 409, 904, 904).
  // Measurement model w = W e, e = exp(-d^2 / R^2) = exp(-1) = 0.36787944117144233;
  // predicted w = 0.73575888234288464, innovation 1 - 0.73575888234288464.
  // Jacobian H = (e, 2 W e d^2 / R^3, 2 W e dx / R^2, 2 W e dy / R^2)
  //            = (0.36787944117144233, 0.029430355293715386, 0.017658213176229231, 0.023544284234972309).
  // S = sum H_i^2 P-_ii + 0.3^2 = 1.3964185561396696; K = P- H' / S
  //   = (0.32930620940438779, 8.6199193373692549, 11.431404030780156, 15.241872041040208).
  // x+ = x + K * innovation:
  EXPECT_NEAR(ekf.state().strength_mps, 2.0870162408244435, 1e-12);
  EXPECT_NEAR(ekf.state().gaussian_radius_m, 52.277737119820633, 1e-11);
  EXPECT_NEAR(ekf.state().centre_m.x(), 3.0206469774834020, 1e-12);
  EXPECT_NEAR(ekf.state().centre_m.y(), 4.0275293033112026, 1e-12);
  // P+ = (I - K H) P-: P+_ij = P-_ii [i = j] - K_i H_j P-_jj.
  const double expected[4][4] = {
      {1.0985687696375348, -3.9638638859678886, -5.2567231583104713, -7.0089642110806285},
      {-3.9638638859678886, 305.24189892090455, -137.59998539193490, -183.46664718924653},
      {-5.2567231583104713, -137.59998539193490, 721.52021497167362, -243.30638003776850},
      {-7.0089642110806285, -183.46664718924653, -243.30638003776850, 579.59149328297533}};
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      EXPECT_NEAR(ekf.covariance()(i, j), expected[i][j], 1e-9 * std::max(1.0, std::abs(expected[i][j])))
          << i << "," << j;
    }
  }
}

TEST(Ekf, ProcessNoiseIsAStandardDeviationAsInArduPilot) {
  // ArduPilot's defaults: SOAR_Q1 0.001 m/s, SOAR_Q2 0.03 m, SOAR_R 0.45 m/s.
  const EkfParams defaults;
  EXPECT_EQ(defaults.strength_process_sigma_mps, 0.001);
  EXPECT_EQ(defaults.radius_process_sigma_m, 0.03);
  EXPECT_EQ(defaults.position_process_sigma_m, 0.03);
  EXPECT_EQ(defaults.measurement_sigma_mps, 0.45);
  // A sample 10 km away carries no information (e = 0, K = 0): only the predict
  // step acts, and it adds the sigmas squared: 1e-6 (m/s)^2 on the strength, not 1e-3.
  ThermalEkf ekf(defaults, EkfState{2.0, 50.0, Vec2(0.0, 0.0)});
  const Eigen::Matrix4d before = ekf.covariance();
  ekf.update(Vec2(10000.0, 0.0), 0.0);
  const Eigen::Matrix4d grown = ekf.covariance() - before;
  EXPECT_NEAR(grown(0, 0), 1e-6, 1e-15);
  EXPECT_NEAR(grown(1, 1), 9e-4, 1e-12);
  EXPECT_NEAR(grown(2, 2), 9e-4, 1e-12);
  EXPECT_NEAR(grown(3, 3), 9e-4, 1e-12);
  EXPECT_EQ(grown(0, 1), 0.0);
  EXPECT_EQ(ekf.state().strength_mps, 2.0);
}

TEST(Ekf, ConvergesOnACirclingFlight) {
  // Circling 40 m around the EKF's own estimate (re-centred once an orbit, as
  // ArduPilot flies it), starting 35 m off a Gaussian thermal's centre. A circle
  // about a fixed point would not do: it shows amplitude, modulation and phase,
  // three numbers for four unknowns, and the EKF settles on another exact fit.
  const Vec2 centre(120.0, -60.0);
  const double strength = 3.0, radius = 55.0;
  EkfState start;
  start.centre_m = centre + Vec2(35.0, 0.0);
  start.strength_mps = 2.0;
  start.gaussian_radius_m = 70.0;
  ThermalEkf ekf(EkfParams{}, start);
  Vec2 orbit = start.centre_m;
  for (int k = 0; k < 1500; ++k) {
    if (k % 180 == 0) orbit = ekf.state().centre_m;
    const double a = 13.89 / 40.0 * 0.1 * k;
    const Vec2 p = orbit + 40.0 * Vec2(std::cos(a), std::sin(a));
    ekf.update(p, strength * std::exp(-(p - centre).squaredNorm() / (radius * radius)));
  }
  EXPECT_LT((ekf.state().centre_m - centre).norm(), 1.0);
  // Once the orbits are centred, they show W exp(-40^2 / R^2) only: that is fixed,
  // W and R apart only as closely as the first, off-centre orbits made them
  // (ArduPilot's small process noise lets them move little after: 2.89, 57.0 m).
  const Vec2 on_orbit = centre + Vec2(0.0, 40.0);
  EXPECT_NEAR(ekf.predicted(on_orbit), strength * std::exp(-1600.0 / (radius * radius)), 0.01);
  EXPECT_NEAR(ekf.state().strength_mps, strength, 0.15);
  EXPECT_NEAR(ekf.state().gaussian_radius_m, radius, 3.0);
}

TEST(Ekf, RadiusIsFlooredAt40Metres) {
  EkfState start;
  start.gaussian_radius_m = 10.0;
  EXPECT_DOUBLE_EQ(ThermalEkf(EkfParams{}, start).state().gaussian_radius_m, 40.0);
}

TEST(Ekf, GaussianAndAllenRadiiShareTheirOneOverEWidth) {
  const double r2 = allen_radius_from_gaussian(52.0);
  EXPECT_NEAR(paper_updraft(1.0, r2, 52.0), std::exp(-1.0), 0.01);
  EXPECT_NEAR(gaussian_radius_from_allen(r2), 52.0, 1e-9);
}

TEST(Ekf, APassOfOneClimbingSampleSpansTheStepThatMadeIt) {
  // An altimeter sampled every 4 s, flying north-east: one sample climbs.
  const Vec2 u(std::cos(0.8), std::sin(0.8));
  Pass pass;
  const double z[] = {500.0, 495.6, 503.0, 498.0};
  for (int k = 0; k < 4; ++k) {
    const Vec2 p = 55.56 * k * u;
    pass.samples.push_back({4.0 * k, Vec3(p.x(), p.y(), z[k]), k > 0 ? (z[k] - z[k - 1]) / 4.0 : 0.0});
  }
  pass.climb_begin = 2;
  pass.climb_end = 3;
  EkfState start;
  start.centre_m = pass.samples[2].position_m.head<2>();
  const PassEstimate e = estimate_by_ekf(pass, 1.11, EkfParams{}, start);
  EXPECT_NEAR(e.heading_rad, 0.8, 1e-9);
  EXPECT_NEAR(e.chord_m, 55.56, 1e-9);
  EXPECT_EQ(e.t_s, 6.0);
  EXPECT_TRUE(e.centre_m.allFinite());
}

}  // namespace
}  // namespace soarsim::thermals
