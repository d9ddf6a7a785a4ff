#include "soarsim/sim/autopilot.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "soarsim/common/random.hpp"
#include "soarsim/planner/conflict.hpp"
#include "soarsim/planner/local_path_planner.hpp"
#include "soarsim/sim/glider_integrator.hpp"
#include "soarsim/thermals/wind_estimator.hpp"
#include "support/air.hpp"

namespace soarsim::sim {
namespace {

using planner::FlightPlan;
using planner::PlanKind;
using planner::Waypoint;
using planner::WaypointKind;

/// Air with lift inside a disc (possibly drifting), still outside (or blowing
/// at wind_mps everywhere).
class DiscThermal final : public AirSource {
 public:
  DiscThermal(Vec2 centre, double radius_m, double w_mps, Vec2 drift = Vec2::Zero(),
              Vec2 wind_mps = Vec2::Zero())
      : centre_(centre), radius_(radius_m), w_(w_mps), drift_(drift), wind_(wind_mps) {}
  LocalAir at(double x, double y, double, double t) const override {
    const Vec2 c = centre_ + drift_ * t;
    const double lift = std::hypot(x - c.x(), y - c.y()) > radius_ ? 0.0 : w_;
    return {lift, lift, wind_.x(), wind_.y()};
  }

 private:
  Vec2 centre_;
  double radius_, w_;
  Vec2 drift_, wind_;
};

/// A disc of lift that ends at a top (as the paper's thermals do) and dies at
/// dies_s, drifting with the wind that blows everywhere.
class ToppedThermal final : public AirSource {
 public:
  ToppedThermal(Vec2 centre, double radius_m, double w_mps, double top_m, double dies_s, Vec2 wind_mps)
      : centre_(centre), radius_(radius_m), w_(w_mps), top_(top_m), dies_(dies_s), wind_(wind_mps) {}
  LocalAir at(double x, double y, double z, double t) const override {
    const Vec2 c = centre_ + wind_ * t;
    const bool in = std::hypot(x - c.x(), y - c.y()) <= radius_ && z < top_ && t < dies_;
    const double lift = in ? w_ : 0.0;
    return {lift, lift, wind_.x(), wind_.y()};
  }

 private:
  Vec2 centre_;
  double radius_, w_, top_, dies_;
  Vec2 wind_;
};

/// Lift strongest at the centre and none at radius_m, in still air, until dies_s
/// (with the fixed climb rate an orbit off the core feels lift on one side only
/// where its circle crosses radius_m).
class ConeThermal final : public AirSource {
 public:
  ConeThermal(Vec2 centre, double radius_m, double w_mps, double dies_s)
      : centre_(centre), radius_(radius_m), w_(w_mps), dies_(dies_s) {}
  LocalAir at(double x, double y, double, double t) const override {
    const double r = std::hypot(x - centre_.x(), y - centre_.y());
    const double lift = t < dies_ ? w_ * std::max(0.0, 1.0 - r / radius_) : 0.0;
    return {lift, lift, 0.0, 0.0};
  }

 private:
  Vec2 centre_;
  double radius_, w_, dies_;
};

/// One UAV flown by its autopilot, step by step.
struct Flight {
  GliderParams glider;
  AutopilotParams params;
  GliderState state;
  Autopilot autopilot{params, glider};
  GliderIntegrator integrator{glider, 1, 0.1};
  std::vector<AutopilotEvent> events;
  double t_s = 0.0;
  double max_orbit_error_m = 0.0;

  explicit Flight(GliderState s) : state(s) {}
  Flight(GliderState s, const AutopilotParams& p) : params(p), state(s) {}

  void fly(double seconds, const AirSource& air) {
    const int steps = static_cast<int>(std::lround(seconds / 0.1));
    for (int k = 0; k < steps; ++k) {
      AutopilotOutput out = autopilot.update(t_s, state);
      events.insert(events.end(), out.events.begin(), out.events.end());
      integrator.step(t_s, std::span<GliderState>(&state, 1),
                      std::span<const GliderCommand>(&out.command, 1), air);
      t_s += 0.1;
    }
  }
  int count(AutopilotEventKind kind) const {
    int n = 0;
    for (const auto& e : events) n += e.kind == kind;
    return n;
  }
};

Waypoint point(double x, double y, int id, WaypointKind kind = WaypointKind::poi) {
  Waypoint w;
  w.kind = kind;
  w.position_m = Vec3(x, y, 0.0);
  w.point = PointId{id};
  return w;
}

Waypoint start_at(const GliderState& s) {
  Waypoint w;
  w.kind = WaypointKind::start;
  w.position_m = Vec3(s.x_m, s.y_m, s.z_m);
  return w;
}

/// A climb's entry and exit: thermal id believed at (x, y), drifting, entered at
/// entry_z_m and left at exit_z_m.
std::pair<Waypoint, Waypoint> climb_waypoints(int id, double x, double y, double entry_z_m, double exit_z_m,
                                              const Vec2& drift = Vec2::Zero()) {
  Waypoint entry;
  entry.kind = WaypointKind::thermal_entry;
  entry.thermal = ThermalId{id};
  entry.position_m = Vec3(x, y, entry_z_m);
  entry.drift_mps = drift;
  Waypoint exit = entry;
  exit.kind = WaypointKind::thermal_exit;
  exit.position_m.z() = exit_z_m;
  return {entry, exit};
}

TEST(Autopilot, ReachesEveryWaypointOfRandomPlans) {
  // Includes waypoints closer than the turn diameter and behind the UAV.
  RandomStream rng(11, "autopilot-test");
  for (int trial = 0; trial < 40; ++trial) {
    Flight f(GliderState{0.0, 0.0, 5000.0, rng.uniform(-kPi, kPi)});
    FlightPlan plan{UavId{0}, 0.0, PlanKind::multi, {start_at(f.state)}};
    Vec2 p(0.0, 0.0);
    for (int i = 0; i < 12; ++i) {
      const double d = rng.uniform(5.0, 600.0);
      const double a = rng.uniform(-kPi, kPi);
      p += d * Vec2(std::cos(a), std::sin(a));
      plan.waypoints.push_back(point(p.x(), p.y(), i));
    }
    f.autopilot.set_plan(plan, f.state);
    f.fly(1500.0, StillAir{});
    ASSERT_EQ(f.count(AutopilotEventKind::waypoint_reached), 12) << "trial " << trial;
    for (int i = 0; i < 12; ++i) EXPECT_EQ(f.events[i].waypoint.point, PointId{i});
    EXPECT_EQ(f.autopilot.active_waypoint(), nullptr);
    EXPECT_EQ(f.autopilot.mode(), FlightMode::hold);
  }
}

TEST(Autopilot, WaypointIsReachedWithinItsRadius) {
  Flight f(GliderState{0.0, 0.0, 500.0, 0.0});
  f.autopilot.set_plan(FlightPlan{UavId{0}, 0.0, PlanKind::to_point,
                                  {start_at(f.state), point(1000.0, 200.0, 0)}},
                       f.state);
  while (f.count(AutopilotEventKind::waypoint_reached) == 0 && f.t_s < 200.0) f.fly(0.1, StillAir{});
  ASSERT_EQ(f.count(AutopilotEventKind::waypoint_reached), 1);
  EXPECT_LE(std::hypot(f.state.x_m - 1000.0, f.state.y_m - 200.0), 30.0 + 13.89 * 0.1);
}

TEST(Autopilot, ClimbsInAThermalToTheExitThenLeaves) {
  Flight f(GliderState{-500.0, 0.0, 300.0, 0.0});
  Waypoint entry;
  entry.kind = WaypointKind::thermal_entry;
  entry.thermal = ThermalId{7};
  entry.position_m = Vec3(0.0, 0.0, 280.0);
  Waypoint exit = entry;
  exit.kind = WaypointKind::thermal_exit;
  exit.position_m.z() = 500.0;
  f.autopilot.set_plan(FlightPlan{UavId{0}, 0.0, PlanKind::thermal_to_point,
                                  {start_at(f.state), entry, exit, point(800.0, 0.0, 3)}},
                       f.state);
  const DiscThermal air(Vec2(0.0, 0.0), 80.0, 3.0);
  double exit_z = 0.0;
  while (f.count(AutopilotEventKind::waypoint_reached) < 3 && f.t_s < 400.0) {
    f.fly(0.1, air);
    if (exit_z == 0.0 && f.count(AutopilotEventKind::waypoint_reached) == 2) exit_z = f.state.z_m;
  }
  EXPECT_EQ(f.count(AutopilotEventKind::climb_started), 1);
  EXPECT_EQ(f.count(AutopilotEventKind::waypoint_reached), 3);  // entry, exit, PoI
  EXPECT_EQ(f.count(AutopilotEventKind::climb_stalled), 0);
  // It left at the exit altitude less the tolerance, having climbed at 1.9 m/s.
  EXPECT_GE(exit_z, 490.0);
  EXPECT_LT(exit_z, 491.0);
  EXPECT_GT(f.state.z_m, 400.0);
}

TEST(Autopilot, AClimbThatMakesWayEndsWhereItIsAndFliesOnAlongItsPlan) {
  Flight f(GliderState{-500.0, 0.0, 300.0, 0.0});
  auto [entry, exit] = climb_waypoints(7, 0.0, 0.0, 280.0, 500.0);
  f.autopilot.make_way();  // no climb in progress: nothing to end, nothing kept for later
  f.autopilot.set_plan(FlightPlan{UavId{0}, 0.0, PlanKind::thermal_to_point,
                                  {start_at(f.state), entry, exit, point(800.0, 0.0, 3)}},
                       f.state);
  const DiscThermal air(Vec2(0.0, 0.0), 80.0, 3.0);
  while (f.count(AutopilotEventKind::climb_started) == 0 && f.t_s < 200.0) f.fly(0.1, air);
  ASSERT_EQ(f.count(AutopilotEventKind::climb_started), 1);
  f.fly(30.0, air);
  ASSERT_TRUE(f.autopilot.climb_state().has_value());  // the request before the climb was dropped
  const double made_way_z = f.state.z_m;
  f.autopilot.make_way();
  f.fly(0.1, air);
  EXPECT_EQ(f.count(AutopilotEventKind::made_way), 1);
  EXPECT_FALSE(f.autopilot.climb_state().has_value());
  EXPECT_EQ(f.autopilot.mode(), FlightMode::glide);
  EXPECT_LT(f.state.z_m, made_way_z + 1.0);  // well short of the exit: it ended where it was
  ASSERT_NE(f.autopilot.active_waypoint(), nullptr);
  EXPECT_EQ(f.autopilot.active_waypoint()->kind, WaypointKind::poi);
  EXPECT_EQ(f.count(AutopilotEventKind::climb_stalled), 0);
}

TEST(Autopilot, OrbitConvergesOnTheRadiusAroundADriftingCentre) {
  Flight f(GliderState{-300.0, 50.0, 300.0, 0.0});
  Waypoint entry;
  entry.kind = WaypointKind::thermal_entry;
  entry.thermal = ThermalId{1};
  entry.position_m = Vec3(0.0, 0.0, 0.0);
  entry.drift_mps = Vec2(0.5, -0.3);
  Waypoint exit = entry;
  exit.kind = WaypointKind::thermal_exit;
  exit.position_m.z() = 100000.0;  // never reached
  f.autopilot.set_plan(FlightPlan{UavId{0}, 0.0, PlanKind::thermal, {start_at(f.state), entry, exit}},
                       f.state);
  const DiscThermal air(Vec2(0.0, 0.0), 100.0, 3.0, Vec2(0.5, -0.3));
  f.fly(120.0, air);
  ASSERT_EQ(f.autopilot.mode(), FlightMode::climb);
  double worst = 0.0;
  for (int k = 0; k < 600; ++k) {
    f.fly(0.1, air);
    const Vec2 c = Vec2(0.5, -0.3) * f.t_s;
    worst = std::max(worst, std::abs(std::hypot(f.state.x_m - c.x(), f.state.y_m - c.y()) -
                                     f.params.orbit_radius_m));
  }
  EXPECT_LT(worst, 2.0);
}

// The fraction of 0.1 s steps climbing over `seconds`, after 60 s to centre,
// in a disc thermal drifting at 0.5 m/s believed still.
double share_in_lift(double drift_gain, double seconds) {
  Flight f(GliderState{-150.0, 0.0, 300.0, 0.0});
  f.params.centring_drift_gain = drift_gain;
  f.autopilot = Autopilot(f.params, f.glider);
  Waypoint entry;
  entry.kind = WaypointKind::thermal_entry;
  entry.thermal = ThermalId{1};
  Waypoint exit = entry;
  exit.kind = WaypointKind::thermal_exit;
  exit.position_m.z() = 1e5;
  f.autopilot.set_plan(FlightPlan{UavId{0}, 0.0, PlanKind::thermal, {start_at(f.state), entry, exit}},
                       f.state);
  const DiscThermal air(Vec2(0.0, 0.0), 80.0, 3.0, Vec2(0.5, 0.0));
  f.fly(60.0, air);
  int climbing = 0;
  const int steps = static_cast<int>(seconds / 0.1);
  for (int k = 0; k < steps; ++k) {
    const double z = f.state.z_m;
    f.fly(0.1, air);
    climbing += f.state.z_m > z;
  }
  EXPECT_EQ(f.autopilot.mode(), FlightMode::climb);
  return static_cast<double>(climbing) / steps;
}

// A UAV enters a thermal at its circle's edge heading for the centre: the autopilot
// takes some seconds at full bank to get onto its circle. Its conflict prediction,
// made at that moment from the circle it reports, must follow that flight, not put
// it on the circle at once (which was off by 50 m where another UAV passed).
TEST(Autopilot, AClimbJustBegunIsPredictedAsTheAutopilotFliesOntoItsCircle) {
  for (const Vec2& drift : {Vec2(0.0, 0.0), Vec2(0.5, 0.0), Vec2(-0.6, 0.8)}) {
    Flight f(GliderState{-600.0, 0.0, 400.0, 0.0});
    const auto [entry, exit] = climb_waypoints(7, 0.0, 0.0, 380.0, 5000.0, drift);
    const FlightPlan plan{UavId{0}, 0.0, PlanKind::thermal_to_point, {start_at(f.state), entry, exit}};
    f.autopilot.set_plan(plan, f.state);
    const DiscThermal air(Vec2(0.0, 0.0), 120.0, 3.0, drift);
    while (f.count(AutopilotEventKind::climb_started) == 0 && f.t_s < 100.0) f.fly(0.1, air);
    ASSERT_EQ(f.autopilot.mode(), FlightMode::climb);
    planner::GlidePerformance g;
    g.airspeed_mps = f.glider.airspeed_mps;
    g.sink_rate_mps = f.glider.sink_rate_mps();
    g.orbit_radius_m = f.params.orbit_radius_m;
    g.max_turn_rate_radps = f.glider.max_turn_rate_radps();
    const planner::UavReport report{UavId{0}, f.t_s, Vec3(f.state.x_m, f.state.y_m, f.state.z_m),
                                    f.state.heading_rad, true};
    const planner::PredictedPath path = planner::predict_path(
        report, f.autopilot.plan(), g, f.params, 20.0, 1.0, f.autopilot.active_index(), f.autopilot.circling(f.t_s));
    double worst_m = 0.0;
    for (std::size_t k = 1; k < path.samples.size(); ++k) {
      f.fly(1.0, air);
      worst_m = std::max(worst_m, std::hypot(f.state.x_m - path.samples[k].position_m.x(),
                                             f.state.y_m - path.samples[k].position_m.y()));
    }
    // Measured: 2.4 m (the roll's own dynamics); put on the circle at once, 22 m.
    EXPECT_LT(worst_m, 8.0) << "drift " << drift.transpose();
  }
}

TEST(Autopilot, AClosedEntryIsWaitedOutsideAndFlownIntoOnceOpen) {
  // The Thermal Manager closes the entry (another UAV circles there within the
  // vertical minimum): the UAV stops where its circle outside begins, starts no
  // climb and circles outside, 50 m clear of the climbers' circle round the
  // thermal all the way (it never flies in over them first). Opened, it flies
  // back in and climbs.
  Flight f(GliderState{-600.0, 0.0, 400.0, 0.0});
  const auto [entry, exit] = climb_waypoints(4, 0.0, 0.0, 380.0, 5000.0);
  f.autopilot.set_plan(FlightPlan{UavId{0}, 0.0, PlanKind::thermal, {start_at(f.state), entry, exit}}, f.state);
  const DiscThermal air(Vec2(0.0, 0.0), 120.0, 3.0, Vec2::Zero());
  f.autopilot.gate_entry(EntryGate{50.0, Vec2(0.0, 0.0), f.params.orbit_radius_m});
  double closest_m = 1e9;
  for (int k = 0; k < 1500; ++k) {  // 150 s: there at about 40 s, then waiting
    f.fly(0.1, air);
    closest_m = std::min(closest_m, std::hypot(f.state.x_m, f.state.y_m));
  }
  EXPECT_EQ(f.count(AutopilotEventKind::climb_started), 0);
  EXPECT_EQ(f.count(AutopilotEventKind::entry_refused), 1);
  EXPECT_EQ(f.autopilot.mode(), FlightMode::hold);
  // It keeps the climbers' 40 m circle 50 m away (less the vector field's
  // overshoot onto its own circle).
  EXPECT_GT(closest_m, f.params.orbit_radius_m + 50.0 - 3.0) << closest_m;
  f.autopilot.gate_entry(std::nullopt);
  f.fly(60.0, air);
  EXPECT_EQ(f.count(AutopilotEventKind::climb_started), 1);
  EXPECT_EQ(f.autopilot.mode(), FlightMode::climb);
}

// The climber that closes an entry may circle far off the believed centre (its
// centring moved it 100 m, toward the UAV arriving, in stress mission 5597 of
// seed 2): a UAV waiting clear of the believed centre's circle would wait beside
// the climber's. It waits clear of where the climber circles.
TEST(Autopilot, AClosedEntryIsWaitedOutsideClearOfWhereItsClimberCircles) {
  Flight f(GliderState{-600.0, 0.0, 400.0, 0.0});
  const auto [entry, exit] = climb_waypoints(4, 0.0, 0.0, 380.0, 5000.0);
  f.autopilot.set_plan(FlightPlan{UavId{0}, 0.0, PlanKind::thermal, {start_at(f.state), entry, exit}}, f.state);
  const DiscThermal air(Vec2(0.0, 0.0), 120.0, 3.0, Vec2::Zero());
  const Vec2 climber(-100.0, 0.0);  // centred 100 m off, on the side the UAV comes from
  const double clearance_m = 65.0;
  f.autopilot.gate_entry(EntryGate{clearance_m, climber, f.params.orbit_radius_m});
  double closest_m = 1e9;
  for (int k = 0; k < 1500; ++k) {
    f.fly(0.1, air);
    closest_m = std::min(closest_m, std::hypot(f.state.x_m - climber.x(), f.state.y_m - climber.y()));
  }
  EXPECT_EQ(f.count(AutopilotEventKind::climb_started), 0);
  EXPECT_EQ(f.count(AutopilotEventKind::entry_refused), 1);
  EXPECT_GT(closest_m, f.params.orbit_radius_m + clearance_m - 3.0) << closest_m;
  f.autopilot.gate_entry(std::nullopt);
  f.fly(60.0, air);
  EXPECT_EQ(f.count(AutopilotEventKind::climb_started), 1);
}

TEST(Autopilot, CentringFollowsADriftTheBeliefGotWrong) {
  // Proportional centring alone trails a drifting core; the drift term catches up.
  const double with_drift = share_in_lift(0.25, 400.0);
  const double without = share_in_lift(0.0, 400.0);
  EXPECT_GT(with_drift, 0.93);  // measured 0.95 (0.69 without)
  EXPECT_LT(without, 0.8);
}

TEST(Autopilot, AbandonsAClimbThatGainsNothing) {
  Flight f(GliderState{-200.0, 0.0, 300.0, 0.0});
  Waypoint entry;
  entry.kind = WaypointKind::thermal_entry;
  entry.thermal = ThermalId{2};
  Waypoint exit = entry;
  exit.kind = WaypointKind::thermal_exit;
  exit.position_m.z() = 600.0;
  f.autopilot.set_plan(FlightPlan{UavId{0}, 0.0, PlanKind::thermal, {start_at(f.state), entry, exit}},
                       f.state);
  f.fly(200.0, StillAir{});  // the believed thermal is not there: search, then give up
  EXPECT_EQ(f.count(AutopilotEventKind::climb_started), 1);
  ASSERT_EQ(f.count(AutopilotEventKind::climb_stalled), 1);
  for (const auto& e : f.events) {
    if (e.kind == AutopilotEventKind::climb_stalled) {
      EXPECT_TRUE(e.lost);
    }
  }
}

// At a thermal's top the glider climbs below it and sinks above it, round and
// round, and the climb stalls there: at its top, not lost, with the centre it
// circled (in a wind, drifting with it) for the Thermal Manager.
TEST(Autopilot, AClimbThatStallsAtTheThermalsTopReportsTheCentreItClimbedRound) {
  const Vec2 wind(4.6, 3.9);
  for (double top_m : {330.0, 352.0, 371.0}) {
    Flight f(GliderState{-150.0, 0.0, 300.0, 0.0});
    const auto [entry, exit] = climb_waypoints(5, 0.0, 0.0, 300.0, 1400.0, wind);
    f.autopilot.set_plan(FlightPlan{UavId{0}, 0.0, PlanKind::thermal, {start_at(f.state), entry, exit}},
                         f.state);
    const ToppedThermal air(Vec2(0.0, 0.0), 140.0, 3.0, top_m, 1e9, wind);
    while (f.count(AutopilotEventKind::climb_stalled) == 0 && f.t_s < 600.0) f.fly(0.1, air);
    ASSERT_EQ(f.count(AutopilotEventKind::climb_stalled), 1) << "top " << top_m;
    const AutopilotEvent& stall = f.events.back();
    ASSERT_EQ(stall.kind, AutopilotEventKind::climb_stalled);
    EXPECT_FALSE(stall.lost) << "top " << top_m;  // at the top, not off the thermal
    EXPECT_NEAR(f.state.z_m, top_m, 5.0);
    ASSERT_TRUE(stall.centred_m.has_value()) << "top " << top_m;
    // The true centre is under the circle: within its radius, with the drift held.
    EXPECT_LT((*stall.centred_m - wind * f.t_s).norm(), 40.0) << "top " << top_m;
    // It stalls within two stall windows of reaching the top, as a climb that gains nothing.
    EXPECT_LT(f.t_s - (top_m - 300.0) / f.glider.climb_rate_mps, 15.0 + 2.0 * f.params.stall_window_s);
  }
}

// With a stall gain of 0 a climb at a top stalls once a window ends lower than
// it began, by centimetres: that is still a top, not a death.
TEST(Autopilot, WithNoStallGainAClimbAtItsTopStillStallsAtTheTop) {
  AutopilotParams params;
  params.stall_min_gain_m = 0.0;
  Flight f(GliderState{-150.0, 0.0, 300.0, 0.0}, params);
  const auto [entry, exit] = climb_waypoints(5, 0.0, 0.0, 300.0, 1400.0);
  f.autopilot.set_plan(FlightPlan{UavId{0}, 0.0, PlanKind::thermal, {start_at(f.state), entry, exit}},
                       f.state);
  const ToppedThermal air(Vec2(0.0, 0.0), 140.0, 3.0, 352.0, 1e9, Vec2::Zero());
  while (f.count(AutopilotEventKind::climb_stalled) == 0 && f.t_s < 900.0) f.fly(0.1, air);
  ASSERT_EQ(f.count(AutopilotEventKind::climb_stalled), 1);
  EXPECT_NEAR(f.state.z_m, 352.0, 5.0);
  EXPECT_FALSE(f.events.back().lost);
}

// A thermal that dies under a circling UAV: the climb stalls with its lift lost,
// and a lost climb knows no centre to report. It used to report the circle's, and
// the Thermal Manager, taking that as the thermal seen again, cleared the "lost"
// the stall had just set: at 6 m/s of wind (stress of paper_table3, run 98) the
// UAV was sent straight back to the dead thermal and searched it for 150 s.
TEST(Autopilot, AClimbWhoseThermalDiesStallsLostAndReportsNoCentre) {
  const Vec2 wind(4.6, 3.9);
  Flight f(GliderState{-150.0, 0.0, 300.0, 0.0});
  const auto [entry, exit] = climb_waypoints(6, 0.0, 0.0, 300.0, 1400.0, wind);
  f.autopilot.set_plan(FlightPlan{UavId{0}, 0.0, PlanKind::thermal, {start_at(f.state), entry, exit}},
                       f.state);
  const ToppedThermal air(Vec2(0.0, 0.0), 140.0, 3.0, 2000.0, 120.0, wind);
  while (f.count(AutopilotEventKind::climb_stalled) == 0 && f.t_s < 600.0) f.fly(0.1, air);
  ASSERT_EQ(f.count(AutopilotEventKind::climb_stalled), 1);
  const AutopilotEvent& stall = f.events.back();
  EXPECT_TRUE(stall.lost);
  EXPECT_FALSE(stall.centred_m.has_value());
}

// The same once the climb has centred (lift felt on one side, then even round
// the core): with the fixed climb rate of the paper's model every orbit after the
// death sinks evenly, and the last centring said the circle was on the core. It
// used to report that as a stall at the top, the believed top came down to where
// it stalled, and a UAV below it was sent back to the dead thermal to search it
// (Table III's lone UAV in 6 m/s lost 186 m so, run 2 of 100).
TEST(Autopilot, AClimbThatCentredThenSankWhenItsThermalDiedStallsLost) {
  Flight f(GliderState{-150.0, 0.0, 300.0, 0.0});
  ASSERT_EQ(f.glider.climb_model, ClimbModel::fixed_rate);
  const auto [entry, exit] = climb_waypoints(7, 0.0, 0.0, 300.0, 1400.0);
  f.autopilot.set_plan(FlightPlan{UavId{0}, 0.0, PlanKind::thermal, {start_at(f.state), entry, exit}},
                       f.state);
  const ConeThermal air(Vec2(25.0, 0.0), 160.0, 4.0, 150.0);
  while (f.count(AutopilotEventKind::climb_stalled) == 0 && f.t_s < 600.0) f.fly(0.1, air);
  ASSERT_EQ(f.count(AutopilotEventKind::climb_stalled), 1);
  EXPECT_GT(f.state.z_m, 400.0);  // it climbed before the death
  const AutopilotEvent& stall = f.events.back();
  EXPECT_TRUE(stall.lost);
  EXPECT_FALSE(stall.centred_m.has_value());
}

TEST(Autopilot, SearchFindsAThermalAwayFromItsBeliefAndCentresOnIt) {
  // The thermal is 160 m east of where it is believed: no lift on the first
  // circle (40 m round the belief), so the search circle grows
  // until it feels lift, then circles there and centres.
  Flight f(GliderState{-300.0, 0.0, 300.0, 0.0});
  Waypoint entry;
  entry.kind = WaypointKind::thermal_entry;
  entry.thermal = ThermalId{3};
  Waypoint exit = entry;
  exit.kind = WaypointKind::thermal_exit;
  exit.position_m.z() = 5000.0;
  f.autopilot.set_plan(FlightPlan{UavId{0}, 0.0, PlanKind::thermal, {start_at(f.state), entry, exit}},
                       f.state);
  const DiscThermal air(Vec2(160.0, 0.0), 80.0, 3.0);
  f.fly(400.0, air);
  EXPECT_EQ(f.count(AutopilotEventKind::climb_stalled), 0);
  EXPECT_EQ(f.autopilot.mode(), FlightMode::climb);
  EXPECT_GT(f.state.z_m, 500.0);
  EXPECT_LT(std::hypot(f.state.x_m - 160.0, f.state.y_m), 80.0);  // circling in the lift
}

TEST(Autopilot, AClimbWhoseBeliefIsMergedIntoAnotherKeepsCirclingInTheLiftItFound) {
  // Centred on lift 160 m east of belief 3; belief 3 becomes part of belief 1,
  // whose centre is 100 m east of belief 3's.
  Flight f(GliderState{-300.0, 0.0, 300.0, 0.0});
  const auto [entry, exit] = climb_waypoints(3, 0.0, 0.0, 0.0, 5000.0);
  f.autopilot.set_plan(FlightPlan{UavId{0}, 0.0, PlanKind::thermal, {start_at(f.state), entry, exit}}, f.state);
  const DiscThermal air(Vec2(160.0, 0.0), 80.0, 3.0);
  f.fly(400.0, air);
  ASSERT_EQ(f.autopilot.mode(), FlightMode::climb);
  const Vec2 circle = f.autopilot.circling(f.t_s)->centre_m;
  ASSERT_LT((circle - Vec2(160.0, 0.0)).norm(), 40.0);

  f.autopilot.rename_thermal(ThermalId{2}, ThermalId{0});  // other beliefs: nothing
  EXPECT_EQ(f.autopilot.climb_state()->thermal, ThermalId{3});
  f.autopilot.rename_thermal(ThermalId{3}, ThermalId{1});
  EXPECT_EQ(f.autopilot.climb_state()->thermal, ThermalId{1});
  for (const Waypoint& w : f.autopilot.plan().waypoints) {
    if (w.kind != WaypointKind::start) EXPECT_EQ(w.thermal, ThermalId{1});
  }
  const auto [merged_entry, merged_exit] = climb_waypoints(1, 100.0, 0.0, 0.0, 5000.0);
  f.autopilot.set_plan(
      FlightPlan{UavId{0}, f.t_s, PlanKind::thermal, {start_at(f.state), merged_entry, merged_exit}}, f.state);
  EXPECT_EQ(f.autopilot.mode(), FlightMode::climb);
  EXPECT_LT((f.autopilot.circling(f.t_s)->centre_m - circle).norm(), 1e-9) << "the circle stays on the lift";
  const double z0 = f.state.z_m;
  f.fly(60.0, air);
  EXPECT_EQ(f.count(AutopilotEventKind::climb_stalled), 0);
  EXPECT_GT(f.state.z_m, z0 + 60.0);
  EXPECT_LT(std::hypot(f.state.x_m - 160.0, f.state.y_m), 80.0);
}

TEST(Autopilot, ReplanningTheSameThermalKeepsClimbing) {
  Flight f(GliderState{-100.0, 0.0, 300.0, 0.0});
  Waypoint entry;
  entry.kind = WaypointKind::thermal_entry;
  entry.thermal = ThermalId{4};
  Waypoint exit = entry;
  exit.kind = WaypointKind::thermal_exit;
  exit.position_m.z() = 2000.0;
  const DiscThermal air(Vec2(0.0, 0.0), 80.0, 3.0);
  f.autopilot.set_plan(FlightPlan{UavId{0}, 0.0, PlanKind::thermal, {start_at(f.state), entry, exit}},
                       f.state);
  f.fly(30.0, air);
  ASSERT_EQ(f.autopilot.mode(), FlightMode::climb);
  f.autopilot.set_plan(FlightPlan{UavId{0}, f.t_s, PlanKind::thermal, {start_at(f.state), entry, exit}},
                       f.state);
  EXPECT_EQ(f.autopilot.mode(), FlightMode::climb);
  EXPECT_EQ(f.autopilot.active_waypoint()->kind, WaypointKind::thermal_exit);
}

TEST(Autopilot, HoldsUntilItsTimeThenGoesOn) {
  Flight f(GliderState{0.0, 0.0, 500.0, 0.0});
  Waypoint hold;
  hold.kind = WaypointKind::hold;
  hold.position_m = Vec3(0.0, 0.0, 0.0);
  hold.hold_until_s = 60.0;
  f.autopilot.set_plan(FlightPlan{UavId{0}, 0.0, PlanKind::multi,
                                  {start_at(f.state), hold, point(700.0, 0.0, 5)}},
                       f.state);
  f.fly(59.0, StillAir{});
  EXPECT_EQ(f.autopilot.mode(), FlightMode::hold);
  EXPECT_LT(std::hypot(f.state.x_m, f.state.y_m), f.params.orbit_radius_m + 10.0);
  f.fly(120.0, StillAir{});
  EXPECT_EQ(f.count(AutopilotEventKind::waypoint_reached), 2);
}

TEST(Autopilot, AHoldReplannedEverySecondIsStillFlownAsACircle) {
  // The planners replan every second; each new plan's hold is a metre or so
  // from the last (the believed thermal moved). From 250 m out, in every
  // heading, the UAV keeps the direction it joined the circle in, reaches the
  // circle and stays on it, instead of choosing afresh at every replan (which
  // reversed it again and again and flew it straight through its hold).
  for (int h = 0; h < 16; ++h) {
    const double heading = -kPi + h * kPi / 8.0;
    Flight f(GliderState{250.0, 0.0, 500.0, heading});
    std::optional<double> joined;
    int reversals = 0;
    double worst_m = 0.0;
    for (int k = 0; k < 180; ++k) {
      const Vec2 centre(-1.0 * k, k % 2 == 0 ? 0.5 : -0.5);
      Waypoint hold;
      hold.kind = WaypointKind::hold;
      hold.position_m = Vec3(centre.x(), centre.y(), 0.0);
      hold.hold_until_s = 1e6;
      f.autopilot.set_plan(FlightPlan{UavId{0}, f.t_s, PlanKind::multi, {start_at(f.state), hold}}, f.state);
      f.fly(1.0, StillAir{});
      ASSERT_EQ(f.autopilot.mode(), FlightMode::hold);
      const double direction = f.autopilot.circling(f.t_s)->direction;
      reversals += joined && direction != *joined;
      joined = direction;
      if (f.t_s > 90.0) {
        worst_m = std::max(worst_m, std::abs(std::hypot(f.state.x_m - centre.x(), f.state.y_m - centre.y()) -
                                             f.params.orbit_radius_m));
      }
    }
    EXPECT_EQ(reversals, 0) << "heading " << heading;
    EXPECT_LT(worst_m, 10.0) << "heading " << heading;
  }
}

/// A plan that holds over the origin for good.
void hold_over_origin(Flight& f) {
  Waypoint hold;
  hold.kind = WaypointKind::hold;
  hold.position_m = Vec3(0.0, 0.0, 0.0);
  hold.hold_until_s = 1e6;
  f.autopilot.set_plan(FlightPlan{UavId{0}, 0.0, PlanKind::multi, {start_at(f.state), hold}}, f.state);
}

TEST(Autopilot, ItsHoldingCirclesInASteadyWindGiveTheWindWithinHalfAMetrePerSecondAfterThree) {
  // Issue 14's target, with the autopilot's own orbit (a ground-referenced vector
  // field, whose circles do not close in the air) and the glider model.
  for (const Vec2& wind : {Vec2(3.0, 0.0), Vec2(-4.0, 4.0), Vec2(0.0, -6.0)}) {
    Flight f(GliderState{0.0, 0.0, 900.0, 0.0});
    hold_over_origin(f);
    const test::SteadyWindAir air(wind);
    thermals::WindEstimator estimator(thermals::WindEstimatorParams{}, f.glider.airspeed_mps);
    std::optional<thermals::WindEstimate> third;
    for (int k = 0; k < 3000 && !third; ++k) {
      const bool circling = f.autopilot.mode() == FlightMode::hold;
      const auto w = estimator.add({f.t_s, Vec2(f.state.x_m, f.state.y_m), f.state.heading_rad}, circling);
      if (w && w->circles == 3) third = w;
      f.fly(0.1, air);
    }
    ASSERT_TRUE(third.has_value()) << wind.transpose();
    EXPECT_LT((third->wind_mps - wind).norm(), 0.5) << wind.transpose();
    EXPECT_LT((third->wind_mps - wind).norm(), 0.05) << wind.transpose();  // measured: far inside
  }
}

TEST(Autopilot, TheWindItMeasuresAtTheStartIsFlownUntilAnEstimate) {
  // Told the wind where it starts (as the engine does, from the navigation's
  // ground and air velocities), a UAV crabbing along a leg from t = 0 stays on
  // it, and flies (and is predicted) with that wind until its first estimate,
  // which then wins.
  Flight f(GliderState{0.0, 0.0, 900.0, -std::asin(6.0 / 13.89)});
  f.autopilot.set_plan(FlightPlan{UavId{0}, 0.0, PlanKind::multi, {start_at(f.state), point(2000.0, 0.0, 1)}},
                       f.state);
  f.autopilot.measured_wind_at_start(Vec2(0.0, 6.0));
  EXPECT_EQ(f.autopilot.wind_estimate(), Vec2(0.0, 6.0));
  const test::SteadyWindAir air(Vec2(0.0, 6.0));
  double worst = 0.0;
  for (int k = 0; k < 300; ++k) {
    f.fly(0.1, air);
    worst = std::max(worst, std::abs(f.state.y_m));
  }
  EXPECT_LT(worst, 0.5);
  EXPECT_NEAR((f.autopilot.wind_estimate() - Vec2(0.0, 6.0)).norm(), 0.0, 1e-6);  // the triangle agrees
  f.autopilot.set_wind_estimate(Vec2(1.0, 0.0));
  f.autopilot.measured_wind_at_start(Vec2(0.0, 6.0));  // too late: the estimate stands
  EXPECT_EQ(f.autopilot.wind_estimate(), Vec2(1.0, 0.0));
}

TEST(Autopilot, WithAWindEstimateItFliesTheGroundTrackAcrossTheWind) {
  // A 2 km leg along x in a 6 m/s wind from the south: crabbing at its wind
  // correction angle it stays on the line; believing still air it is blown off it
  // until the line-following field has turned it enough; with no estimate at all
  // it flies with the wind it measures (the wind triangle) and stays on it too.
  enum class Wind { estimated, still_air, measured };
  const auto worst_offset = [](Wind wind) {
    Flight f(GliderState{0.0, 0.0, 900.0, 0.0});
    f.autopilot.set_plan(FlightPlan{UavId{0}, 0.0, PlanKind::multi, {start_at(f.state), point(2000.0, 0.0, 1)}},
                         f.state);
    if (wind == Wind::estimated) f.autopilot.set_wind_estimate(Vec2(0.0, 6.0));
    if (wind == Wind::still_air) f.autopilot.set_wind_estimate(Vec2::Zero());
    const test::SteadyWindAir air(Vec2(0.0, 6.0));
    double worst = 0.0;
    for (int k = 0; k < 2000 && f.count(AutopilotEventKind::waypoint_reached) == 0; ++k) {
      f.fly(0.1, air);
      if (k >= 300) worst = std::max(worst, std::abs(f.state.y_m));  // after the first 30 s
    }
    EXPECT_EQ(f.count(AutopilotEventKind::waypoint_reached), 1);
    return worst;
  };
  EXPECT_LT(worst_offset(Wind::estimated), 1.0);
  EXPECT_GT(worst_offset(Wind::still_air), 5.0);
  EXPECT_LT(worst_offset(Wind::measured), 1.0);
  // A small estimate is still air: the guidance is exactly the still-air one.
  Flight a(GliderState{0.0, 0.0, 900.0, 0.2}), b(GliderState{0.0, 0.0, 900.0, 0.2});
  for (Flight* f : {&a, &b}) {
    f->autopilot.set_plan(FlightPlan{UavId{0}, 0.0, PlanKind::multi, {start_at(f->state), point(800.0, 300.0, 1)}},
                          f->state);
  }
  b.autopilot.set_wind_estimate(Vec2(0.1, -0.2));
  a.fly(60.0, StillAir{});
  b.fly(60.0, StillAir{});
  EXPECT_EQ(a.state.x_m, b.state.x_m);
  EXPECT_EQ(a.state.y_m, b.state.y_m);
}

/// A disc thermal carried by a steady wind, which blows everywhere.
class WindyDisc final : public AirSource {
 public:
  WindyDisc(double radius_m, double w_mps, Vec2 wind_mps) : radius_(radius_m), w_(w_mps), wind_(wind_mps) {}
  LocalAir at(double x, double y, double, double t) const override {
    const Vec2 c = wind_ * t;
    const double lift = std::hypot(x - c.x(), y - c.y()) > radius_ ? 0.0 : w_;
    return {lift, lift, wind_.x(), wind_.y()};
  }

 private:
  double radius_, w_;
  Vec2 wind_;
};

TEST(Autopilot, InAWindItCirclesAThermalDriftingWithItInTheAirMass) {
  // The thermal and its belief drift with the 5 m/s wind the UAV believes: the
  // wind relative to the circle's centre is nil, so it flies the circle at the
  // orbit radius round the moving centre, as in still air.
  const Vec2 wind(4.0, 3.0);
  Flight f(GliderState{-300.0, 50.0, 300.0, 0.0});
  f.autopilot.set_wind_estimate(wind);
  Waypoint entry;
  entry.kind = WaypointKind::thermal_entry;
  entry.thermal = ThermalId{1};
  entry.drift_mps = wind;
  Waypoint exit = entry;
  exit.kind = WaypointKind::thermal_exit;
  exit.position_m.z() = 100000.0;
  f.autopilot.set_plan(FlightPlan{UavId{0}, 0.0, PlanKind::thermal, {start_at(f.state), entry, exit}},
                       f.state);
  const WindyDisc air(100.0, 3.0, wind);
  f.fly(120.0, air);
  ASSERT_EQ(f.autopilot.mode(), FlightMode::climb);
  double worst = 0.0;
  const double z0 = f.state.z_m;
  for (int k = 0; k < 600; ++k) {
    f.fly(0.1, air);
    const Vec2 c = wind * f.t_s;
    worst = std::max(worst, std::abs(std::hypot(f.state.x_m - c.x(), f.state.y_m - c.y()) -
                                     f.params.orbit_radius_m));
  }
  EXPECT_LT(worst, 2.0);
  EXPECT_GT(f.state.z_m - z0, 60.0 * (3.0 - f.glider.sink_rate_mps()) - 1.0);  // in the lift throughout
}

/// How far predict_path's path for a flight is from it: the largest horizontal
/// distance while gliding, and how far the predicted circles stray from the
/// true thermal's centre (`centre_at`) once both climb (on a circle the phase
/// is the autopilot's centring's, not a prediction's).
struct PredictionError {
  double glide_m = 0.0;
  double climb_from_centre_m = 0.0;
};

template <class Centre>
PredictionError prediction_error(Flight& f, const FlightPlan& plan, const Vec2& believed_wind,
                                 const AirSource& air, double horizon_s, bool predict_in_wind,
                                 const Centre& centre_at) {
  f.autopilot.set_plan(plan, f.state);
  f.autopilot.set_wind_estimate(believed_wind);
  planner::GlidePerformance g;
  g.airspeed_mps = f.glider.airspeed_mps;
  g.sink_rate_mps = f.glider.sink_rate_mps();
  g.orbit_radius_m = f.params.orbit_radius_m;
  const planner::UavReport report{UavId{0}, f.t_s, Vec3(f.state.x_m, f.state.y_m, f.state.z_m),
                                  f.state.heading_rad, true};
  const Vec2 predicted_wind = predict_in_wind ? f.autopilot.wind_estimate() : Vec2::Zero();
  const planner::PredictedPath path =
      planner::predict_path(report, plan, g, f.params, horizon_s, 1.0, 1, std::nullopt, predicted_wind);
  PredictionError e;
  for (std::size_t k = 1; k < path.samples.size(); ++k) {
    f.fly(1.0, air);
    const planner::TimedState& p = path.samples[k];
    const bool climbing = f.autopilot.mode() == FlightMode::climb;
    if (!climbing && !p.climbing_in.valid()) {
      e.glide_m = std::max(e.glide_m, std::hypot(f.state.x_m - p.position_m.x(), f.state.y_m - p.position_m.y()));
    } else if (climbing && p.climbing_in.valid()) {
      e.climb_from_centre_m =
          std::max(e.climb_from_centre_m, (p.position_m.head<2>() - centre_at(p.t_s)).norm());
    }
  }
  return e;
}

TEST(Autopilot, InAWindItFliesThePathItsConflictPredictionPredicts) {
  // A leg, a turn and a leg across a 6 m/s wind, then a climb in a thermal
  // drifting with it (a trochoid over the ground): the prediction with the wind
  // the autopilot flies with follows the glide as closely as a prediction in
  // still air follows a flight in still air (the prediction turns straight for
  // each waypoint where the autopilot follows its line field: some metres at
  // each turn), and its circles drift with the thermal; one made in still air
  // for the windy flight is far off.
  const auto error = [](const Vec2& wind, bool predict_in_wind) {
    Waypoint entry;
    entry.kind = WaypointKind::thermal_entry;
    entry.thermal = ThermalId{1};
    entry.position_m = Vec3(900.0, 900.0, 0.0) - Vec3(wind.x(), wind.y(), 0.0) * 190.0;
    entry.drift_mps = wind;
    Waypoint exit = entry;
    exit.kind = WaypointKind::thermal_exit;
    exit.position_m.z() = 100000.0;
    const DiscThermal air(entry.position_m.head<2>(), 120.0, 3.0, wind, wind);
    Flight f(GliderState{0.0, 0.0, 900.0, 0.0});
    const FlightPlan plan{UavId{0}, 0.0, PlanKind::multi,
                          {start_at(f.state), point(1500.0, 300.0, 1), entry, exit}};
    const PredictionError e = prediction_error(f, plan, wind, air, 400.0, predict_in_wind,
                                               [&](double t) { return entry.horizontal_at(t); });
    EXPECT_EQ(f.count(AutopilotEventKind::waypoint_reached), 2);  // the PoI and the entry
    EXPECT_EQ(f.autopilot.mode(), FlightMode::climb);
    return e;
  };
  const Vec2 wind(4.8, 3.6);
  const PredictionError calm = error(Vec2::Zero(), true);
  const PredictionError windy = error(wind, true);
  const PredictionError blind = error(wind, false);
  // Measured: 11 m calm, 30 m in the wind (its turns), 330 m predicted in still air.
  EXPECT_LT(calm.glide_m, 20.0);
  EXPECT_LT(windy.glide_m, 40.0);
  EXPECT_GT(blind.glide_m, 200.0);
  // The predicted circles start where the entry is reached (up to an orbit radius
  // from the centre) and stay with the thermal while it moves 1.2 km.
  const double orbit_m = AutopilotParams{}.orbit_radius_m;
  EXPECT_LT(calm.climb_from_centre_m, 3.0 * orbit_m);
  EXPECT_LT(windy.climb_from_centre_m, 3.0 * orbit_m);
}

TEST(Autopilot, InAWindItsHoldIsACircleTheBankLimitCanFlyOverTheGround) {
  // 6 m/s: the orbit radius (40 m) would need more than 30 degrees of bank
  // downwind; the hold widens to 1.2 (V + W)^2 / (g tan 30) and stays on it.
  const Vec2 wind(0.0, -6.0);
  Flight f(GliderState{0.0, 0.0, 900.0, 0.0});
  f.autopilot.set_wind_estimate(wind);
  hold_over_origin(f);
  const test::SteadyWindAir air(wind);
  f.fly(120.0, air);
  ASSERT_EQ(f.autopilot.mode(), FlightMode::hold);
  const double v = f.glider.airspeed_mps + 6.0;
  const double expected = 1.2 * v * v / (kGravity_mps2 * std::tan(f.glider.max_bank_rad));
  ASSERT_TRUE(f.autopilot.circling(f.t_s).has_value());
  EXPECT_NEAR(f.autopilot.circling(f.t_s)->radius_m, expected, 1e-9);
  double lo = 1e9, hi = 0.0;
  for (int k = 0; k < 1200; ++k) {
    f.fly(0.1, air);
    const double r = std::hypot(f.state.x_m, f.state.y_m);
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  EXPECT_GT(lo, expected - 10.0);
  EXPECT_LT(hi, expected + 10.0);
}

// The fence (the mission area, 1 km a side): what the autopilot does near it.
const planner::PlanarBounds kFence{Vec2::Zero(), Vec2(1000.0, 1000.0)};

/// The farthest a flight went west of x = 0 (the fence's edge), over seconds.
double farthest_west_m(Flight& f, double seconds, const AirSource& air) {
  double west = 0.0;
  for (int k = 0; k < static_cast<int>(std::lround(seconds / 0.1)); ++k) {
    f.fly(0.1, air);
    west = std::max(west, -f.state.x_m);
  }
  return west;
}

TEST(Autopilot, AHoldBegunAtTheFenceCirclesInsideIt) {
  for (const bool fenced : {false, true}) {
    Flight f(GliderState{60.0, 500.0, 500.0, kPi});  // near the fence, flying at it
    if (fenced) f.autopilot = Autopilot(f.params, f.glider, kFence);
    Waypoint hold;
    hold.kind = WaypointKind::hold;
    hold.position_m = Vec3(60.0, 500.0, 0.0);
    hold.hold_until_s = 1e6;
    f.autopilot.set_plan(FlightPlan{UavId{0}, 0.0, PlanKind::hold, {start_at(f.state), hold}}, f.state);
    const double west = farthest_west_m(f, 180.0, StillAir{});
    if (fenced) {
      EXPECT_EQ(west, 0.0);
      EXPECT_EQ(f.autopilot.mode(), FlightMode::hold);
    } else {
      EXPECT_GT(west, 20.0);  // the circle round where it was crosses the edge
    }
  }
}

/// Flies from start to target (fenced or not) until it is reached: how far west
/// of the fence's edge it went.
double west_on_the_way_m(const GliderState& start, const Vec2& target, bool fenced) {
  Flight f(start);
  if (fenced) f.autopilot = Autopilot(f.params, f.glider, kFence);
  f.autopilot.set_plan(
      FlightPlan{UavId{0}, 0.0, PlanKind::to_point, {start_at(f.state), point(target.x(), target.y(), 0)}}, f.state);
  double west = 0.0;
  while (f.count(AutopilotEventKind::waypoint_reached) == 0 && f.t_s < 200.0) {
    west = std::max(west, farthest_west_m(f, 0.1, StillAir{}));
  }
  EXPECT_EQ(f.count(AutopilotEventKind::waypoint_reached), 1) << fenced;
  return west;
}

TEST(Autopilot, ATargetTooCloseToTurnOntoIsReachedWithoutFlyingThroughTheFence) {
  // Heading at the fence 40 m away (a full-bank turn reaches 34 m on); the PoI
  // inside its right-hand turn circle.
  const GliderState start{40.0, 500.0, 500.0, kPi};
  EXPECT_EQ(west_on_the_way_m(start, Vec2(45.0, 530.0), true), 0.0);  // it turned at once
  EXPECT_GT(west_on_the_way_m(start, Vec2(45.0, 530.0), false), 10.0);  // straight on, then round
}

TEST(Autopilot, NearTheFenceItTurnsTheLongWayWhenTheShortWaySwingsThroughIt) {
  // 50 m from the west edge heading south-west; the target 650 m north. The
  // shorter turn (right, through west) reaches 7 m beyond the edge.
  const GliderState start{50.0, 300.0, 500.0, -2.4};
  EXPECT_EQ(west_on_the_way_m(start, Vec2(50.0, 950.0), true), 0.0);
  EXPECT_GT(west_on_the_way_m(start, Vec2(50.0, 950.0), false), 3.0);
}

/// The farthest a fenced autopilot's flight from start to target strays, over
/// the 6 s of an escape turn, from its conflict prediction made at the start with
/// (or without) its fence guard.
double prediction_error_near_the_fence_m(const GliderState& start, const Vec2& target, bool guard_in_prediction) {
  Flight f(start);
  f.autopilot = Autopilot(f.params, f.glider, kFence);
  const FlightPlan plan{UavId{0}, 0.0, PlanKind::to_point, {start_at(f.state), point(target.x(), target.y(), 0)}};
  f.autopilot.set_plan(plan, f.state);
  planner::GlidePerformance g;
  g.airspeed_mps = f.glider.airspeed_mps;
  g.sink_rate_mps = f.glider.sink_rate_mps();
  g.orbit_radius_m = f.params.orbit_radius_m;
  g.max_turn_rate_radps = f.glider.max_turn_rate_radps();
  const planner::UavReport report{UavId{0}, 0.0, Vec3(f.state.x_m, f.state.y_m, f.state.z_m), f.state.heading_rad,
                                  true};
  const std::optional<planner::FenceGuard> guard =
      guard_in_prediction ? f.autopilot.fence_guard() : std::optional<planner::FenceGuard>{};
  const planner::PredictedPath path =
      planner::predict_path(report, plan, g, f.params, 6.0, 1.0, 1, std::nullopt, Vec2::Zero(), {}, guard);
  double worst_m = 0.0;
  for (std::size_t k = 1; k < path.samples.size(); ++k) {
    f.fly(1.0, StillAir{});
    worst_m = std::max(worst_m, std::hypot(f.state.x_m - path.samples[k].position_m.x(),
                                           f.state.y_m - path.samples[k].position_m.y()));
  }
  return worst_m;
}

TEST(Autopilot, ItsPredictionNearTheFenceTurnsTheLongWayAsTheGuardMakesItTurn) {
  // The long-way turn above (the shorter one swings through the fence): predicted
  // without the guard, the path turns right, through the edge, and within 6 s is
  // 80 m from where the UAV flies; with it, within 3.2 m (measured). In stress
  // mission 966 such a prediction hid a UAV turning back toward another.
  const GliderState start{50.0, 300.0, 500.0, -2.4};
  EXPECT_LT(prediction_error_near_the_fence_m(start, Vec2(50.0, 950.0), true), 5.0);
  EXPECT_GT(prediction_error_near_the_fence_m(start, Vec2(50.0, 950.0), false), 50.0);
}

TEST(Autopilot, ASearchForLiftNearTheFenceGrowsNoFurtherThanIt) {
  for (const bool fenced : {false, true}) {
    // Believed 100 m from the west edge, and not there: the search circle grows
    // toward 300 m round the belief, and with the fence stops at 100 m.
    Flight f(GliderState{400.0, 500.0, 600.0, kPi});
    if (fenced) f.autopilot = Autopilot(f.params, f.glider, kFence);
    const auto [entry, exit] = climb_waypoints(3, 100.0, 500.0, 550.0, 5000.0);
    f.autopilot.set_plan(FlightPlan{UavId{0}, 0.0, PlanKind::thermal, {start_at(f.state), entry, exit}}, f.state);
    const double west = farthest_west_m(f, 200.0, StillAir{});
    EXPECT_EQ(f.count(AutopilotEventKind::climb_started), 1);
    if (fenced) {
      EXPECT_LT(west, 5.0);  // the vector field's overshoot onto its circle
    } else {
      EXPECT_GT(west, 100.0);
    }
  }
}

/// A climb in a thermal 200 m from the fence's east edge, drifting east: when the
/// climb ended and how far east the UAV went, in 200 s of flight.
struct FenceClimb {
  double ended_s = -1.0;
  double east_m = 0.0;
  int climbs = 0;
  int waypoints = 0;
  Flight flight{GliderState{700.0, 500.0, 300.0, 0.0}};
};

void climb_toward_the_fence(FenceClimb& c, const Vec2& drift, const Vec2& wind) {
  Flight& f = c.flight;
  f.autopilot = Autopilot(f.params, f.glider, kFence);
  // The exit far above what it can reach before.
  const auto [entry, exit] = climb_waypoints(3, 800.0, 500.0, 290.0, 3000.0, drift);
  f.autopilot.set_plan(FlightPlan{UavId{0}, 0.0, PlanKind::thermal_to_point,
                                  {start_at(f.state), entry, exit, point(300.0, 500.0, 1)}},
                       f.state);
  const DiscThermal air(Vec2(800.0, 500.0), 100.0, 3.0, drift, wind);
  while (f.t_s < 200.0) {
    f.fly(0.1, air);
    c.east_m = std::max(c.east_m, f.state.x_m);
    if (c.ended_s < 0.0 && f.count(AutopilotEventKind::waypoint_reached) == 2) c.ended_s = f.t_s;
  }
  c.climbs = f.count(AutopilotEventKind::climb_started);
  c.waypoints = f.count(AutopilotEventKind::waypoint_reached);
}

TEST(Autopilot, AClimbTheThermalCarriesOutOfTheAreaEndsAtTheFence) {
  // The thermal drifts east at 2 m/s in still air, out of the area at t = 100 s.
  FenceClimb c;
  climb_toward_the_fence(c, Vec2(2.0, 0.0), Vec2::Zero());
  EXPECT_EQ(c.climbs, 1);
  // When the believed centre came within a circle and a tightest turn of the edge.
  const double margin_m = c.flight.params.orbit_radius_m + c.flight.glider.min_turn_radius_m();
  EXPECT_NEAR(c.ended_s, (200.0 - margin_m) / 2.0, 0.2);
  EXPECT_LE(c.east_m, 1000.0);  // it never crossed the fence
  EXPECT_EQ(c.waypoints, 3);    // then on to the PoI
}

TEST(Autopilot, InAWindAClimbEndsAsFarInsideAsTheTurnAwayDrifts) {
  // The air moves east at 4 m/s and the thermal with it: the turn away from the
  // edge when the climb ends drifts on, so the climb ends that much earlier.
  const Vec2 wind(4.0, 0.0);
  FenceClimb c;
  climb_toward_the_fence(c, wind, wind);
  EXPECT_EQ(c.climbs, 1);
  const Flight& f = c.flight;
  const double margin_m = planner::GlidePerformance::climb_margin_m(
      f.params.orbit_radius_m, f.glider.min_turn_radius_m(), wind.norm(), f.glider.airspeed_mps);
  EXPECT_NEAR(margin_m - f.params.orbit_radius_m - f.glider.min_turn_radius_m(),
              4.0 * kPi * f.glider.min_turn_radius_m() / f.glider.airspeed_mps, 1e-12);
  EXPECT_NEAR(c.ended_s, (200.0 - margin_m) / 4.0, 0.5);
  EXPECT_LE(c.east_m, 1000.0);  // it never crossed the fence
}

TEST(Autopilot, FailedAutopilotFreezesTheGlider) {
  Flight f(GliderState{0.0, 0.0, 500.0, 0.0});
  f.autopilot.fail();
  const AutopilotOutput out = f.autopilot.update(0.0, f.state);
  EXPECT_EQ(out.command.vertical, VerticalMode::frozen);
  EXPECT_EQ(f.autopilot.mode(), FlightMode::failed);
}

}  // namespace
}  // namespace soarsim::sim
