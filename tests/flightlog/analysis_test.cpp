// Algorithm 1 on real flights: the total-energy signal against pull-ups, the
// scores on exact cases, and the targets on the real sailplane flights.

#include "soarsim/flightlog/analysis.hpp"

#include <gtest/gtest.h>

#include "soarsim/common/angles.hpp"
#include "support/paths.hpp"

namespace soarsim::flightlog {
namespace {

using test::igc_data;

/// A straight glide at 30 m/s with one pull-up: 25 m gained by slowing to 20 m/s
/// (energy conserved), then back down to speed.
Flight pull_up_flight() {
  Flight f;
  double z = 1000.0, v = 30.0, x = 0.0;
  for (int i = 0; i < 200; ++i) {
    const double t = i;
    double target = 30.0;
    if (i >= 100 && i < 105) target = 30.0 - 2.0 * (i - 99);   // pull up
    if (i >= 105 && i < 110) target = 20.0 + 2.0 * (i - 104);  // push over
    const double dz = (v * v - target * target) / (2.0 * kGravity_mps2);
    v = target;
    z += dz - 1.0;
    x += v;
    FlightSample s;
    s.t_s = t;
    s.position_m = Vec3(x, 0.0, z);
    s.airspeed_mps = v;
    s.ground_speed_mps = v;
    f.samples.push_back(s);
  }
  return f;
}

TEST(Analysis, TheTotalEnergySignalIgnoresAPullUp) {
  const Flight f = pull_up_flight();
  EXPECT_EQ(detect_thermals(f, AltitudeSignal::plain, {}).size(), 1u);
  EXPECT_TRUE(detect_thermals(f, AltitudeSignal::total_energy, {}).empty());
}

TEST(Analysis, ResamplingKeepsGapsAsGaps) {
  Flight f = pull_up_flight();
  f.samples.erase(f.samples.begin() + 50, f.samples.begin() + 80);  // a 31 s gap
  AnalysisParams p;
  p.resample_step_s = 0.5;
  const auto input = detector_input(f, AltitudeSignal::plain, p);
  for (std::size_t i = 1; i < input.size(); ++i) {
    const double dt = input[i].t_s - input[i - 1].t_s;
    EXPECT_TRUE(std::abs(dt - 0.5) < 1e-9 || dt > 10.0) << dt;
  }
}

TEST(Analysis, ScoresOnExactCases) {
  Climb strong;
  strong.start_s = 1000.0;
  strong.end_s = 1200.0;
  strong.climb_mps = 1.0;
  strong.entry_m = Vec2(0.0, 0.0);
  Climb weak = strong;  // too weak to be scored, but it confirms detections
  weak.start_s = 3000.0;
  weak.end_s = 3100.0;
  weak.climb_mps = 0.3;
  const auto at = [](double t, double x) {
    Detection d;
    d.t_s = t;
    d.position_m = Vec3(x, 0.0, 1000.0);
    return d;
  };
  const ScoreParams p;
  // In time but 400 m away; in place but 31 s late; then one just in: 60 s early, 299 m.
  EXPECT_EQ(score({strong}, {at(1000.0, 400.0)}, 3600.0, p).climbs_detected, 0);
  EXPECT_EQ(score({strong}, {at(1031.0, 0.0)}, 3600.0, p).climbs_detected, 0);
  const Scores s = score({strong, weak}, {at(940.0, 299.0), at(2950.0, 0.0), at(2000.0, 0.0), at(5000.0, 0.0)},
                         7200.0, p);
  EXPECT_EQ(s.climbs, 1);
  EXPECT_EQ(s.climbs_detected, 1);
  EXPECT_DOUBLE_EQ(s.recall, 1.0);
  EXPECT_EQ(s.detections, 4);
  EXPECT_EQ(s.unconfirmed, 2);  // at 2000 s and 5000 s: no climb starts within 120 s
  EXPECT_DOUBLE_EQ(s.unconfirmed_per_hour, 1.0);
}

TEST(Analysis, EveryDetectionIsEstimatedBothWays) {
  const FlightAnalysis a = analyse_flight(read_flight(read_igc(igc_data("napret.igc")), 0));
  ASSERT_FALSE(a.total_energy.empty());
  for (const Detection& d : a.total_energy) {
    EXPECT_TRUE(d.centroid.centre_m.allFinite());
    EXPECT_TRUE(d.ekf.centre_m.allFinite());
    EXPECT_GT(d.centroid.radius_m, 0.0);
  }
}

// The target on the real sailplane flights: the total-energy Algorithm 1
// detects at least 80 % of the scored climbs, Olsztyn's 8 s log included.
TEST(Analysis, TotalEnergyDetectsFourInFiveClimbsOnEverySailplaneFlight) {
  for (const char* name : {"new_zealand.igc", "napret.igc", "flight_with_middle_landing.igc", "olsztyn.igc"}) {
    const FlightAnalysis a = analyse_flight(read_flight(read_igc(igc_data(name)), 0));
    EXPECT_GE(a.total_energy_scores.recall, 0.8) << name;
    EXPECT_GT(a.total_energy_scores.climbs, 5) << name;
  }
}

// Why the analysis detects climbs that go on: at Olsztyn's 8 s cadence the total
// energy rises through a whole climb, so Algorithm 1 as written detects it only
// when it ends, minutes after the glider began to circle.
TEST(Analysis, AtEightSecondsTheTotalEnergyOfAClimbFallsOnlyAtItsEnd) {
  const Flight f = read_flight(read_igc(igc_data("olsztyn.igc")), 0);
  AnalysisParams at_end;
  at_end.detector.sustained_climb_s.reset();
  const FlightAnalysis written = analyse_flight(f, at_end);
  const FlightAnalysis sustained = analyse_flight(f);
  EXPECT_LT(written.total_energy_scores.recall, 0.5);
  EXPECT_GE(sustained.total_energy_scores.recall, written.total_energy_scores.recall + 0.4);
  // Each climb is still one thermal: no more unconfirmed detections than 1.5 times.
  EXPECT_LT(sustained.total_energy_scores.unconfirmed_per_hour, 1.5 * written.total_energy_scores.unconfirmed_per_hour);
}

}  // namespace
}  // namespace soarsim::flightlog
