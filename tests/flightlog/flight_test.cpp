// Flights in the local frame: the projection, airspeed units, and splitting a
// file at a landing.

#include "soarsim/flightlog/flight.hpp"
#include "support/paths.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace soarsim::flightlog {
namespace {

using test::igc_data;

TEST(LocalFrame, RoundTripsAndMeasuresDistances) {
  const LocalFrame frame(46.2097, 12.8284);
  const Vec2 p = frame.to_local(46.2197, 12.8384);
  // 0.01 deg of latitude is about 1111 m; of longitude, that times cos(46.2 deg).
  EXPECT_NEAR(p.y(), 1111.4, 1.0);
  EXPECT_NEAR(p.x(), 771.5, 1.0);
  const auto [lat, lon] = frame.to_geodetic(p);
  EXPECT_NEAR(lat, 46.2197, 1e-12);
  EXPECT_NEAR(lon, 12.8384, 1e-12);
  EXPECT_TRUE(frame.to_local(46.2097, 12.8284).isZero());
}

TEST(LocalFrame, CrossesTheAntimeridian) {
  const LocalFrame frame(-40.0, 179.999);
  EXPECT_NEAR(frame.to_local(-40.0, -179.999).x(), 0.002 * 3.14159265 / 180.0 * 6378137.0 * std::cos(0.6981), 1.0);
}

TEST(Airspeed, TheUnitIsTheOneThatFitsTheGroundSpeed) {
  EXPECT_DOUBLE_EQ(airspeed_scale({90, 100, 110}, 27.0), 1.0 / 3.6);           // km/h
  EXPECT_DOUBLE_EQ(airspeed_scale({9000, 10000, 11000}, 27.0), 0.01 / 3.6);    // LX: 0.01 km/h
  EXPECT_DOUBLE_EQ(airspeed_scale({900, 1000, 1100}, 27.0), 0.1 / 3.6);
}

std::vector<FlightSample> track(const std::vector<double>& speeds_mps) {
  std::vector<FlightSample> s;
  double x = 0.0;
  for (std::size_t i = 0; i < speeds_mps.size(); ++i) {
    x += speeds_mps[i];
    FlightSample f;
    f.t_s = static_cast<double>(i);
    f.position_m = Vec3(x, 0.0, 500.0);
    s.push_back(f);
  }
  for (std::size_t i = 0; i < s.size(); ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = std::min(i + 1, s.size() - 1);
    s[i].ground_speed_mps = (s[b].position_m.x() - s[a].position_m.x()) / (s[b].t_s - s[a].t_s);
  }
  return s;
}

TEST(SplitFlights, AStopEndsAFlightAndShortMovementsAreNotFlights) {
  std::vector<double> v(30, 0.0);                 // on the ground
  v.insert(v.end(), 300, 20.0);                   // flight 1
  v.insert(v.end(), 30, 0.0);                     // a 30 s slow spell: too short for a stop
  v.insert(v.end(), 200, 20.0);
  v.insert(v.end(), 120, 0.0);                    // landed
  v.insert(v.end(), 20, 10.0);                    // taxiing: too short for a flight
  v.insert(v.end(), 90, 0.0);
  v.insert(v.end(), 400, 15.0);                   // flight 2
  const std::vector<FlightSpan> spans = split_flights(track(v));
  ASSERT_EQ(spans.size(), 2u);
  EXPECT_NEAR(spans[0].start_s, 30.0, 1.0);
  EXPECT_NEAR(spans[0].end_s, 560.0, 1.0);
  EXPECT_NEAR(spans[1].start_s, 790.0, 1.0);
}

TEST(ReadFlight, TheFileWithALandingInTheMiddleHoldsTwoFlights) {
  const IgcFile file = read_igc(igc_data("flight_with_middle_landing.igc"));
  const Flight first = read_flight(file, 0);
  const Flight second = read_flight(file, 1);
  EXPECT_GT(first.duration_s(), 3600.0);
  EXPECT_GT(second.duration_s(), 600.0);
  EXPECT_GT(second.span.start_s, first.span.end_s);
  EXPECT_EQ(first.altitude_source, AltitudeSource::pressure);
  try {
    read_flight(file, 2);
    FAIL() << "a third flight";
  } catch (const IgcError& e) {
    EXPECT_NE(std::string(e.what()).find("no flight 3 (the file holds 2 flights)"), std::string::npos) << e.what();
  }
}

TEST(ReadFlight, UsesTheLoggedAirspeed) {
  const Flight f = read_flight(read_igc(igc_data("olsztyn.igc")), 0);
  double sum = 0.0;
  int n = 0;
  for (const FlightSample& s : f.samples) {
    if (s.airspeed_mps) {
      sum += *s.airspeed_mps;
      ++n;
    }
  }
  ASSERT_GT(n, 1000);
  EXPECT_GT(sum / n, 20.0);  // a sailplane's cruise and thermalling speeds, in m/s
  EXPECT_LT(sum / n, 50.0);
}

}  // namespace
}  // namespace soarsim::flightlog
