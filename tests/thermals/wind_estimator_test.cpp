#include "soarsim/thermals/wind_estimator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

#include "soarsim/common/angles.hpp"

namespace soarsim::thermals {
namespace {

constexpr double kAirspeed_mps = 13.89;

/// A glider's own samples every 0.1 s, integrated on 1 ms substeps: its heading
/// turns at turn_rate(t, position, heading); it flies at kAirspeed_mps through air
/// moving at wind(t).
template <class TurnRate, class Wind>
std::vector<OwnSample> fly(double duration_s, TurnRate turn_rate, Wind wind) {
  std::vector<OwnSample> out;
  Vec2 p = Vec2::Zero();
  double h = 0.3, t = 0.0;
  const int sub = 100;
  const double dt = 0.1 / sub;
  out.push_back({t, p, h});
  while (t < duration_s) {
    for (int k = 0; k < sub; ++k) {
      p += dt * (kAirspeed_mps * Vec2(std::cos(h), std::sin(h)) + wind(t));
      h = wrap_pi(h + dt * turn_rate(t, p, h));
      t += dt;
    }
    out.push_back({t, p, h});
  }
  return out;
}

std::optional<WindEstimate> feed(WindEstimator& e, const std::vector<OwnSample>& samples,
                                 int* estimates = nullptr) {
  for (const OwnSample& s : samples) {
    if (e.add(s, true) && estimates != nullptr) ++*estimates;
  }
  return e.estimate();
}

TEST(WindEstimator, ConstantBankCirclesInSteadyWindGiveTheWindAfterThreeCircles) {
  const Vec2 wind(4.0, -3.0);
  const double rate = 0.41;  // about 15 s a circle
  const auto samples = fly(3.0 * kTwoPi / rate + 0.5, [&](double, const Vec2&, double) { return rate; },
                           [&](double) { return wind; });
  WindEstimator e(WindEstimatorParams{}, kAirspeed_mps);
  int estimates = 0;
  const std::optional<WindEstimate> w = feed(e, samples, &estimates);
  ASSERT_TRUE(w.has_value());
  EXPECT_EQ(estimates, 3);
  EXPECT_EQ(w->circles, 3);
  EXPECT_LT((w->wind_mps - wind).norm(), 0.01);  // the target is 0.5 m/s
}

TEST(WindEstimator, AGroundReferencedOrbitThatDoesNotCloseInTheAirStillGivesTheWind) {
  // The autopilot's orbit holds a ground circle around the origin against the wind:
  // its heading rate varies round the circle and the air path does not close, so
  // the circles' plain drift (ground displacement / time) is not the wind.
  const Vec2 wind(5.0, 2.0);
  const double radius = 60.0;
  const auto orbit = [&](double, const Vec2& p, double h) {
    const double phi = std::atan2(p.y() - 0.0, p.x() - 0.0);
    const double d = p.norm();
    const double course = phi + 0.5 * kPi + std::atan(2.0 * (d - radius) / radius);
    const Vec2 ground = kAirspeed_mps * Vec2(std::cos(h), std::sin(h)) + wind;
    return std::clamp(1.5 * wrap_pi(course - std::atan2(ground.y(), ground.x())), -0.41, 0.41);
  };
  const auto samples = fly(200.0, orbit, [&](double) { return wind; });
  WindEstimator e(WindEstimatorParams{}, kAirspeed_mps);
  const std::optional<WindEstimate> w = feed(e, samples);
  ASSERT_TRUE(w.has_value());
  EXPECT_GE(w->circles, 3);
  EXPECT_LT((w->wind_mps - wind).norm(), 0.05);
  // What a computer without airspeed and heading would see: almost no drift.
  const OwnSample& a = samples[samples.size() / 2];
  const OwnSample& b = samples.back();
  EXPECT_GT((((b.position_m - a.position_m) / (b.t_s - a.t_s)) - wind).norm(), 3.0);
}

TEST(WindEstimator, GustsAverageOutOverTheCircles) {
  const Vec2 mean(3.0, 1.0);
  const double rate = 0.41;
  const auto gusty = [&](double t) {  // 1 m/s gusts, periods unrelated to the circle's
    return Vec2(mean.x() + std::sin(0.37 * t) + 0.5 * std::sin(1.9 * t),
                mean.y() + std::cos(0.23 * t) + 0.5 * std::cos(2.7 * t));
  };
  const auto samples = fly(3.0 * kTwoPi / rate + 0.5, [&](double, const Vec2&, double) { return rate; }, gusty);
  WindEstimator e(WindEstimatorParams{}, kAirspeed_mps);
  const std::optional<WindEstimate> w = feed(e, samples);
  ASSERT_TRUE(w.has_value());
  EXPECT_LT((w->wind_mps - mean).norm(), 0.5);
}

TEST(WindEstimator, NoEstimateBeforeAWholeCircleAndALeftCircleIsDropped) {
  const double rate = 0.41;
  const auto samples = fly(2.0 * kTwoPi / rate, [&](double, const Vec2&, double) { return rate; },
                           [](double) { return Vec2(2.0, 0.0); });
  WindEstimator e(WindEstimatorParams{}, kAirspeed_mps);
  // Three quarters of a circle, a break, three quarters again: never a whole one.
  const std::size_t quarter = samples.size() / 8;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const bool circling = (k % (4 * quarter)) < 3 * quarter;
    EXPECT_FALSE(e.add(samples[k], circling).has_value()) << k;
  }
  EXPECT_FALSE(e.estimate().has_value());
  EXPECT_THROW(WindEstimator(WindEstimatorParams{}, 0.0), std::invalid_argument);
}

TEST(WindEstimator, StraightFlightGivesTheWindEveryWindowAndCirclesOnlyWhenAsked) {
  // Gliding with gentle heading changes through 5 m/s: every 30 s window of
  // straight flight gives the wind; with straight_window_s = 0 only circles do.
  const Vec2 wind(-2.0, 4.6);
  const auto weave = [](double t, const Vec2&, double) { return 0.05 * std::sin(0.1 * t); };
  const std::vector<OwnSample> samples = fly(95.0, weave, [&](double) { return wind; });
  WindEstimator windows(WindEstimatorParams{}, kAirspeed_mps);
  int estimates = 0;
  double first_s = -1.0;
  for (const OwnSample& s : samples) {
    if (const auto e = windows.add(s, false)) {
      ++estimates;
      if (first_s < 0.0) first_s = e->t_s;
      EXPECT_LT((e->last_circle_mps - wind).norm(), 1e-3);
    }
  }
  EXPECT_EQ(estimates, 3);  // at 30, 60 and 90 s
  EXPECT_NEAR(first_s, 30.0, 0.11);
  ASSERT_TRUE(windows.estimate());
  EXPECT_LT((windows.estimate()->wind_mps - wind).norm(), 1e-3);
  WindEstimatorParams circles_only;
  circles_only.straight_window_s = 0.0;
  WindEstimator circles(circles_only, kAirspeed_mps);
  for (const OwnSample& s : samples) EXPECT_FALSE(circles.add(s, false));
  EXPECT_FALSE(circles.estimate());
}

}  // namespace
}  // namespace soarsim::thermals
