#include "soarsim/thermals/detector.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace soarsim::thermals {
namespace {

/// Feeds altitudes sampled every 0.1 s along x at 13.89 m/s; returns the passes.
std::vector<Pass> feed(ThermalDetector& d, const std::vector<double>& altitudes) {
  std::vector<Pass> passes;
  for (std::size_t i = 0; i < altitudes.size(); ++i) {
    const double t = 0.1 * static_cast<double>(i);
    if (auto p = d.step({t, Vec3(13.89 * t, 0.0, altitudes[i]), 0.0})) passes.push_back(*p);
  }
  return passes;
}

std::vector<double> glide_climb_glide(double start, int glide, int climb, double climb_per_step,
                                      int after) {
  std::vector<double> h;
  double z = start;
  for (int i = 0; i < glide; ++i) h.push_back(z -= 0.111);
  for (int i = 0; i < climb; ++i) h.push_back(z += climb_per_step);
  for (int i = 0; i < after; ++i) h.push_back(z -= 0.111);
  return h;
}

TEST(Detector, AClimbAboveTheThresholdIsDetectedWhenTheDescentStarts) {
  ThermalDetector d(DetectorParams{2.0, 15.0});
  // 30 steps of +0.1 m: 3 m gained, then the descent.
  const auto passes = feed(d, glide_climb_glide(500.0, 50, 30, 0.1, 20));
  ASSERT_EQ(passes.size(), 1u);
  const Pass& p = passes[0];
  // Algorithm 1's origin alternates between set and unset while descending, so the
  // first climbing step counts or not: 3.0 or 2.9 m.
  EXPECT_NEAR(p.gain_m, 2.95, 0.051);
  EXPECT_NEAR(p.detected_s, 8.0, 1e-9);  // the first sample after the climb
  EXPECT_NEAR(p.final_altitude_m, p.origin_altitude_m + p.gain_m, 1e-9);
  EXPECT_EQ(p.climb_end - p.climb_begin, 30u);
  EXPECT_GT(p.climb_begin, 0u);  // context before the climb is kept
}

TEST(Detector, AClimbBelowTheThresholdIsNot) {
  ThermalDetector d(DetectorParams{2.0, 15.0});
  EXPECT_TRUE(feed(d, glide_climb_glide(500.0, 50, 19, 0.1, 20)).empty());
}

TEST(Detector, StillAirGivesNothing) {
  ThermalDetector d(DetectorParams{});
  EXPECT_TRUE(feed(d, glide_climb_glide(500.0, 6000, 0, 0.0, 0)).empty());
}

TEST(Detector, ShortDipsSplitAClimb) {
  // Algorithm 1 ends a climb at the first descending sample: two climbs of 1.5 m
  // separated by a dip are two sub-threshold candidates, not one thermal.
  std::vector<double> h = glide_climb_glide(500.0, 10, 15, 0.1, 1);
  const std::vector<double> more = glide_climb_glide(h.back(), 0, 15, 0.1, 10);
  h.insert(h.end(), more.begin(), more.end());
  ThermalDetector d(DetectorParams{2.0, 15.0});
  EXPECT_TRUE(feed(d, h).empty());
}

TEST(Detector, ASustainedClimbIsDetectedWhileItGoesOnAndItsRestIsAClimbOfItsOwn) {
  DetectorParams params{2.0, 15.0};
  params.sustained_climb_s = 2.0;
  ThermalDetector d(params);
  // 50 steps of +0.1 m (5 s): detected after 2 s of climb with the gain so far,
  // again 2 s later from where the first stopped, and the last 0.9 m is below the
  // threshold at the descent.
  const auto passes = feed(d, glide_climb_glide(500.0, 50, 50, 0.1, 20));
  ASSERT_EQ(passes.size(), 2u);
  const Pass& first = passes[0];
  EXPECT_NEAR(first.detected_s, 5.0 + 2.0, 1e-9);  // the first climbing sample is at 5.0 s
  // The origin here is the last gliding sample (Algorithm 1's origin follows a descent): 21 steps.
  EXPECT_NEAR(first.gain_m, 2.1, 1e-6);
  EXPECT_EQ(first.climb_end, first.samples.size());  // no descent yet: the pass ends at the newest sample
  EXPECT_EQ(first.climb_end - first.climb_begin, 21u);
  const Pass& second = passes[1];
  EXPECT_NEAR(second.detected_s, 9.0, 1e-9);
  EXPECT_NEAR(second.origin_altitude_m, first.final_altitude_m, 1e-9);  // where the first stopped
  EXPECT_NEAR(second.gain_m, 2.0, 1e-6);
}

TEST(Detector, AClimbShorterThanTheSustainedTimeIsDetectedAtItsEndAsWritten) {
  DetectorParams params{2.0, 15.0};
  params.sustained_climb_s = 10.0;
  ThermalDetector with(params), without(DetectorParams{2.0, 15.0});
  const auto h = glide_climb_glide(500.0, 50, 30, 0.1, 20);
  const auto a = feed(with, h), b = feed(without, h);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(a[0].detected_s, b[0].detected_s);
  EXPECT_EQ(a[0].gain_m, b[0].gain_m);
  EXPECT_EQ(a[0].climb_end, b[0].climb_end);
}

TEST(Detector, ResetForgetsTheCandidate) {
  ThermalDetector d(DetectorParams{2.0, 15.0});
  const auto h = glide_climb_glide(500.0, 10, 30, 0.1, 20);
  for (std::size_t i = 0; i < 40; ++i) {
    const double t = 0.1 * static_cast<double>(i);
    d.step({t, Vec3(13.89 * t, 0.0, h[i]), 0.0});
  }
  d.reset();
  EXPECT_FALSE(d.climbing());
  for (std::size_t i = 40; i < h.size(); ++i) {
    const double t = 0.1 * static_cast<double>(i);
    EXPECT_FALSE(d.step({t, Vec3(13.89 * t, 0.0, h[i]), 0.0}).has_value());
  }
}

}  // namespace
}  // namespace soarsim::thermals
