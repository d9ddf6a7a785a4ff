#include "soarsim/thermals/pass_estimate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "soarsim/thermals/updraft.hpp"

namespace soarsim::thermals {
namespace {

constexpr double kSink = 13.89 * 0.0799147;  // V sin(0.08)

/// A noise-free straight pass along heading through a paper-mode thermal
/// (peak, R) at the origin, offset metres to its left; Algorithm 1 picks the climb.
Pass straight_pass(double offset, double heading, double peak = 3.0, double radius = 80.0) {
  const Vec2 u(std::cos(heading), std::sin(heading));
  const Vec2 n(-u.y(), u.x());
  ThermalDetector d(DetectorParams{0.5, 15.0});
  double z = 500.0;
  for (int k = 0; k <= 400; ++k) {
    const double s = -280.0 + 1.389 * k;
    const Vec2 p = s * u + offset * n;
    const double w = paper_updraft(peak, radius, p.norm());
    z += 0.1 * (w - kSink);
    if (auto pass = d.step({0.1 * k, Vec3(p.x(), p.y(), z), heading})) return *pass;
  }
  ADD_FAILURE() << "no detection at offset " << offset;
  return {};
}

TEST(CentroidEstimate, CentralPassFindsCentreStrengthAndRadius) {
  const PassEstimate e = estimate_by_centroid(straight_pass(0.0, 0.3), kSink);
  EXPECT_LT(e.centre_m.norm(), 2.0);
  EXPECT_NEAR(e.strength_mps, 3.0, 0.05);
  EXPECT_NEAR(e.radius_m, 80.0, 4.0);
  EXPECT_NEAR(e.heading_rad, 0.3, 1e-6);
}

TEST(CentroidEstimate, OffsetPassFindsTheAlongTrackCentre) {
  // Offset 20 m (0.25 R): the centroid lies on the pass line, 20 m from the centre.
  const double heading = 1.0;
  const PassEstimate e = estimate_by_centroid(straight_pass(20.0, heading), kSink);
  const Vec2 u(std::cos(heading), std::sin(heading));
  EXPECT_NEAR(u.dot(e.centre_m), 0.0, 2.0);  // along the track: on the centre
  EXPECT_NEAR(e.centre_m.norm(), 20.0, 2.0);
  EXPECT_LT(e.centre_m.norm(), 0.3 * 80.0);
  EXPECT_LT(e.strength_mps, 3.0);
  // The covariance says so: tight along the track, loose across it.
  EXPECT_LT(u.dot(e.centre_covariance * u), 30.0);
  const Vec2 n(-u.y(), u.x());
  EXPECT_GT(n.dot(e.centre_covariance * n), 90.0);
}

TEST(CentroidEstimate, RadiusFromChordInvertsThePaperProfile) {
  for (double radius : {50.0, 80.0, 150.0}) {
    const ShapeConstants& k = shape_constants(inner_radius_ratio(radius));
    double lo = 0.0, hi = shape_cutoff(k);  // where 3 m/s x shape = sink
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (updraft_shape(k, mid) * 3.0 > kSink ? lo : hi) = mid;
    }
    EXPECT_NEAR(radius_from_chord(lo * radius, 3.0, kSink), radius, 0.5) << radius;
  }
}

TEST(CentroidEstimate, RejectsAPassWithoutClimb) {
  Pass empty;
  empty.samples.resize(3);
  EXPECT_THROW(estimate_by_centroid(empty, kSink), std::invalid_argument);
}

/// Algorithm 1 on an altimeter sampled every 4 s: the climb is one sample, 7.4 m
/// up from the sample before, then a descent.
Pass one_sample_climb() {
  ThermalDetector d(DetectorParams{2.0, 15.0});
  const double z[] = {500.0, 495.6, 503.0, 498.0};
  for (int k = 0; k < 4; ++k) {
    if (auto pass = d.step({4.0 * k, Vec3(55.56 * k, 0.0, z[k]), 0.0})) return *pass;
  }
  ADD_FAILURE() << "no detection";
  return {};
}

TEST(CentroidEstimate, OneClimbingSampleIsAClimb) {
  const Pass pass = one_sample_climb();
  ASSERT_EQ(pass.climb_end, pass.climb_begin + 1);
  EXPECT_EQ(climb_start(pass), pass.climb_begin - 1) << "from the origin sample before it";
  const PassEstimate e = estimate_by_centroid(pass, kSink);
  EXPECT_EQ(e.centre_m, Vec2(2 * 55.56, 0.0)) << "the only sample that rose";
  EXPECT_EQ(e.t_s, 8.0);
  EXPECT_NEAR(e.strength_mps, 7.4 / 4.0 + kSink, 1e-9);
  EXPECT_NEAR(e.chord_m, 55.56, 1e-9) << "the step that made the climb";
  EXPECT_NEAR(e.heading_rad, 0.0, 1e-12);
  EXPECT_NEAR(e.radius_m, std::clamp(radius_from_chord(55.56, e.strength_mps, kSink),
                                     CentroidParams{}.min_radius_m, CentroidParams{}.max_radius_m),
              1e-9);
}

}  // namespace
}  // namespace soarsim::thermals
