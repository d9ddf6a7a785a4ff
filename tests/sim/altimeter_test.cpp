// The barometric altimeter (sim/altimeter.hpp): rounding, the first-order lag
// against its exact solution, the sample period, and the noise's statistics and
// streams.

#include "soarsim/sim/altimeter.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

namespace soarsim::sim {
namespace {

constexpr double kDt_s = 0.1;

BarometerParams ideal() {
  BarometerParams p;
  p.enabled = true;
  p.noise_sigma_m = 0.0;
  p.quantum_m = 0.0;
  p.lag_s = 0.0;
  p.sample_period_s = kDt_s;
  return p;
}

Barometer barometer(const BarometerParams& p, std::uint64_t uav = 0) {
  return Barometer(p, kDt_s, barometer_stream(7, uav));
}

TEST(Barometer, IdealIsTheTruthAtEveryStep) {
  Barometer b = barometer(ideal());
  for (const double h : {500.0, 501.3, 499.99, 0.0}) {
    const std::optional<double> z = b.step(h);
    ASSERT_TRUE(z);
    EXPECT_EQ(*z, h);
  }
}

TEST(Barometer, QuantisationRoundsToTheNearestQuantum) {
  BarometerParams p = ideal();
  p.quantum_m = 1.0;
  Barometer b = barometer(p);
  const std::vector<std::pair<double, double>> cases = {
      {500.0, 500.0}, {500.49, 500.0}, {500.5, 501.0}, {500.51, 501.0}, {-0.4, 0.0}, {-0.6, -1.0}};
  for (const auto& [h, expected] : cases) EXPECT_EQ(*b.step(h), expected) << h;
  p.quantum_m = 2.5;
  Barometer coarse = barometer(p);
  EXPECT_EQ(*coarse.step(503.7), 502.5);
  EXPECT_EQ(*coarse.step(503.8), 505.0);
}

TEST(Barometer, LagFollowsTheExactFirstOrderStepResponse) {
  BarometerParams p = ideal();
  p.lag_s = 1.5;
  Barometer b = barometer(p);
  EXPECT_EQ(*b.step(500.0), 500.0) << "settled on the first altitude";
  // A 10 m step at tick 1, held: y(t) = 510 - 10 exp(-t / lag), t from tick 0.
  for (int k = 1; k <= 60; ++k) {
    const double t = k * kDt_s;
    EXPECT_NEAR(*b.step(510.0), 510.0 - 10.0 * std::exp(-t / p.lag_s), 1e-9) << "tick " << k;
  }
}

TEST(Barometer, LagOfARampTrailsByTheTimeConstant) {
  // A steady descent at 1 m/s settles lag_s * 1 m above the truth.
  BarometerParams p = ideal();
  p.lag_s = 1.0;
  Barometer b = barometer(p);
  double lagged = 0.0;
  for (int k = 0; k <= 200; ++k) lagged = *b.step(1000.0 - k * kDt_s);
  const double truth = 1000.0 - 200 * kDt_s;
  // Discrete: the offset is dt / (1 - exp(-dt / lag)) - dt per step of dt m.
  EXPECT_NEAR(lagged - truth, kDt_s / -std::expm1(-kDt_s / p.lag_s) - kDt_s, 1e-6);
  EXPECT_NEAR(lagged - truth, 1.0, 0.06);
}

TEST(Barometer, SamplesEverySamplePeriodFromTheFirstTick) {
  BarometerParams p = ideal();
  p.sample_period_s = 4.0;
  Barometer b = barometer(p);
  std::vector<int> sampled;
  for (int k = 0; k < 130; ++k) {
    if (b.step(500.0 - k)) sampled.push_back(k);
  }
  EXPECT_EQ(sampled, (std::vector<int>{0, 40, 80, 120}));
}

TEST(Barometer, APeriodThatIsNotWholeStepsIsRejected) {
  BarometerParams p = ideal();
  p.sample_period_s = 0.25;
  EXPECT_THROW(Barometer(p, kDt_s, barometer_stream(1, 0)), std::invalid_argument);
  EXPECT_THROW(Barometer(ideal(), 0.0, barometer_stream(1, 0)), std::invalid_argument);
}

TEST(Barometer, NoiseHasZeroMeanAndTheGivenDeviation) {
  BarometerParams p = ideal();
  p.noise_sigma_m = 0.5;
  Barometer b = barometer(p);
  constexpr int kSamples = 20000;
  double sum = 0.0, sum2 = 0.0;
  for (int k = 0; k < kSamples; ++k) {
    const double e = *b.step(800.0) - 800.0;
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / kSamples;
  const double sd = std::sqrt(sum2 / kSamples - mean * mean);
  EXPECT_NEAR(mean, 0.0, 4.0 * 0.5 / std::sqrt(double(kSamples)));
  EXPECT_NEAR(sd, 0.5, 0.02);
}

TEST(Barometer, TheSameSeedAndUavGiveTheSameSamplesAndOtherUavsOthers) {
  BarometerParams p;
  p.enabled = true;  // the defaults: a flight recorder
  Barometer a = barometer(p, 0), again = barometer(p, 0), other = barometer(p, 1);
  int differ = 0;
  for (int k = 0; k < 500; ++k) {
    const double h = 900.0 - 0.111 * k;
    const std::optional<double> za = a.step(h), zb = again.step(h), zo = other.step(h);
    ASSERT_EQ(za.has_value(), zb.has_value());
    if (za) {
      EXPECT_EQ(*za, *zb);
      differ += *za != *zo;
    }
  }
  EXPECT_GT(differ, 10) << "each UAV's altimeter has its own stream";
}

}  // namespace
}  // namespace soarsim::sim
