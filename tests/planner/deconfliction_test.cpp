#include "soarsim/planner/deconfliction.hpp"

#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <limits>
#include <vector>

#include "soarsim/common/angles.hpp"
#include "soarsim/common/arc.hpp"

namespace soarsim::planner {
namespace {

DeconflictionProblem head_on() {
  DeconflictionProblem p;
  p.uavs = {{UavId{0}, TimedState{0.0, Vec3(0, 0, 300), 0.0, ThermalId::none()}, Vec2(2000, 0)},
            {UavId{1}, TimedState{0.0, Vec3(2000, 0, 300), wrap_pi(-3.14159), ThermalId::none()},
             Vec2(0, 0)}};
  return p;
}

DeconflictionProblem converging(int n) {
  DeconflictionProblem p;
  for (int k = 0; k < n; ++k) {
    const double a = kTwoPi * k / n;
    const Vec2 from = Vec2(1500, 1500) + 900.0 * Vec2(std::cos(a), std::sin(a));
    const Vec2 to = Vec2(1500, 1500) - 900.0 * Vec2(std::cos(a), std::sin(a));
    p.uavs.push_back({UavId{k}, TimedState{0.0, Vec3(from.x(), from.y(), 400), wrap_pi(a + kPi),
                                           ThermalId::none()},
                      to});
  }
  return p;
}

void expect_good(const DeconflictionProblem& p, const DeconflictionResult& r) {
  ASSERT_EQ(r.status, DeconflictionStatus::solved) << name_of(r.method);
  for (std::size_t k = 0; k < p.uavs.size(); ++k) {
    const Trajectory& t = r.trajectories[k];
    ASSERT_GE(t.size(), 2u);
    EXPECT_EQ(t.front().position_m, p.uavs[k].start.position_m);  // starts at the given state
    EXPECT_LE((horizontal(t.back().position_m) - p.uavs[k].goal_m).norm(), p.goal_radius_m + 1e-6);
    const Flyability f = check_flyable(t, p);
    EXPECT_TRUE(f.flyable) << "uav " << k << ": speed " << f.worst_speed_error << " turn "
                           << f.worst_turn_rate_radps << " sink " << f.worst_sink_error_mps;
    // No shorter than the steered direct path, to within where the goal circle is met.
    EXPECT_GE(r.path_length_m[k], r.direct_length_m[k] - 2.0 * p.goal_radius_m);
  }
  EXPECT_GE(r.min_separation_m, p.separation.horizontal_m);
  EXPECT_GE(min_separation(r.trajectories, p.others, p.separation), p.separation.horizontal_m);
}

TEST(Deconfliction, HeadOnIsSolvedFlyablyAndSeparatedBothWays) {
  for (const auto strategy : {DeconflictionStrategy::sequential, DeconflictionStrategy::joint}) {
    DeconflictionParams params;
    params.strategy = strategy;
    expect_good(head_on(), deconflict(head_on(), params, 7));
  }
}

TEST(Deconfliction, FiveUavsConvergingOnAPoint) {
  const DeconflictionProblem p = converging(5);
  expect_good(p, deconflict(p, DeconflictionParams{}, 3));
}

TEST(Deconfliction, SameCaseAndSeedSameTrajectoriesAnotherSeedAnother) {
  const DeconflictionProblem p = converging(3);
  const DeconflictionResult a = deconflict(p, DeconflictionParams{}, 11);
  const DeconflictionResult b = deconflict(p, DeconflictionParams{}, 11);
  ASSERT_EQ(a.trajectories.size(), b.trajectories.size());
  for (std::size_t k = 0; k < a.trajectories.size(); ++k) {
    ASSERT_EQ(a.trajectories[k].size(), b.trajectories[k].size());
    for (std::size_t i = 0; i < a.trajectories[k].size(); ++i) {
      ASSERT_EQ(a.trajectories[k][i].position_m, b.trajectories[k][i].position_m);
    }
  }
  EXPECT_EQ(a.iterations, b.iterations);
}

TEST(Deconfliction, TrajectoriesDoNotDependOnOmplsRandomDraws) {
  // Each GNAT the planner makes takes the next seed of OMPL's process-wide
  // generator for its pivot selector. Generators made in between (as another
  // thread of a sweep would make them) change those seeds: the result must not
  // change, since GNAT's nearest neighbour is exact and the planner draws from
  // its own stream. Five UAVs and a few hundred iterations: trees large enough
  // for GNAT to split its leaves (more than 50 nodes), so its pivots are drawn.
  const DeconflictionProblem p = converging(5);
  DeconflictionParams params;
  params.strategy = DeconflictionStrategy::joint;
  const DeconflictionResult a = deconflict(p, params, 3);
  const std::vector<ompl::RNG> interleaved(7);
  const DeconflictionResult b = deconflict(p, params, 3);
  ASSERT_EQ(a.status, DeconflictionStatus::solved);
  ASSERT_GT(a.iterations, 200);
  EXPECT_EQ(a.iterations, b.iterations);
  ASSERT_EQ(a.trajectories.size(), b.trajectories.size());
  for (std::size_t k = 0; k < a.trajectories.size(); ++k) {
    ASSERT_EQ(a.trajectories[k].size(), b.trajectories[k].size());
    for (std::size_t i = 0; i < a.trajectories[k].size(); ++i) {
      ASSERT_EQ(a.trajectories[k][i].position_m, b.trajectories[k][i].position_m) << k << " " << i;
    }
  }
}

TEST(Deconfliction, ManeuversAreQuantisedToTheEngineStep) {
  DeconflictionParams params;
  params.time_quantum_s = 0.1;
  const DeconflictionResult r = deconflict(head_on(), params, 5);
  ASSERT_EQ(r.status, DeconflictionStatus::solved);
  for (const auto& m : r.maneuvers) {
    for (const ManeuverSegment& s : m) {
      EXPECT_NEAR(std::remainder(s.duration_s, 0.1), 0.0, 1e-9);
      EXPECT_LE(std::abs(s.turn_rate_radps), head_on().max_turn_rate_radps + 1e-12);
    }
  }
}

TEST(Deconfliction, AnUnsolvableConflictGetsASafeFallbackOrNothingThatCollides) {
  // Two UAVs already 40 m apart at one altitude: every plan starts in conflict,
  // and with no recovery time (recovery_s 0) none is valid.
  DeconflictionProblem p;
  p.uavs = {{UavId{0}, TimedState{0.0, Vec3(0, 0, 300), 0.0, ThermalId::none()}, Vec2(1500, 0)},
            {UavId{1}, TimedState{0.0, Vec3(0, 40, 300), 0.0, ThermalId::none()}, Vec2(1500, 40)}};
  DeconflictionParams params;
  params.max_iterations = 3000;
  params.recovery_s = 0.0;
  const DeconflictionResult r = deconflict(p, params, 1);
  EXPECT_EQ(r.status, DeconflictionStatus::failed);
  EXPECT_EQ(r.method, DeconflictionMethod::none);
  params.recovery_s = DeconflictionParams{}.recovery_s;
  // Head-on, 700 m apart and closing at 28 m/s, with no budget to plan: the
  // fallback. UAV 1 circling where it is would be met within the minute, so it
  // escapes: a full-bank reverse turn (7.7 s), then straight, away from UAV 0.
  params.max_iterations = 1;
  params.improve_iterations = 0;
  params.algorithm = DeconflictionAlgorithm::rrt_shortcut;  // RRT* solves this one in one iteration
  DeconflictionProblem q = head_on();
  q.uavs[1].start.position_m.x() = 700.0;
  const DeconflictionResult h = deconflict(q, params, 1);
  ASSERT_EQ(h.status, DeconflictionStatus::fallback_hold) << name_of(h.method);
  EXPECT_EQ(h.method, DeconflictionMethod::escape);
  EXPECT_EQ(h.holding, UavId{1});
  ASSERT_EQ(h.maneuvers[1].size(), 2u);
  EXPECT_NEAR(h.maneuvers[1][0].turn_rate_radps * h.maneuvers[1][0].duration_s, kPi, 1e-9);
  EXPECT_TRUE(h.maneuvers[0].empty());  // UAV 0 flies its plan on
  EXPECT_GE(h.min_separation_m, q.separation.horizontal_m);
  EXPECT_GE(min_separation(h.trajectories, q.others, q.separation), q.separation.horizontal_m);
  EXPECT_TRUE(check_flyable(h.trajectories[1], q).flyable);
  // Abreast, 200 m apart, with crossing goals: UAV 1 holds in a full-bank circle
  // for the 60 s hold while UAV 0 flies on, never closer than at the start.
  DeconflictionProblem abreast;
  abreast.uavs = {{UavId{0}, TimedState{0.0, Vec3(0, 0, 300), 0.0, ThermalId::none()}, Vec2(900, 200)},
                  {UavId{1}, TimedState{0.0, Vec3(0, 200, 300), 0.0, ThermalId::none()}, Vec2(900, 0)}};
  const DeconflictionResult a = deconflict(abreast, params, 1);
  ASSERT_EQ(a.status, DeconflictionStatus::fallback_hold) << name_of(a.method);
  EXPECT_EQ(a.method, DeconflictionMethod::hold);
  EXPECT_EQ(a.holding, UavId{1});
  ASSERT_EQ(a.maneuvers[1].size(), 1u);
  EXPECT_EQ(a.maneuvers[1][0].duration_s, params.fallback_hold_s);
  EXPECT_EQ(a.maneuvers[1][0].turn_rate_radps, abreast.max_turn_rate_radps);
  EXPECT_NEAR(a.min_separation_m, 200.0, 1e-9);
  EXPECT_TRUE(check_flyable(a.trajectories[1], abreast).flyable);
}

TEST(Deconfliction, UavsThatStartWithinTheMinimaTurnApartAndNeverCloser) {
  // 40 m apart across, 26 m in height (inside 50 + 4 and 25 + 4 m), side by side
  // with goals ahead: lift nobody knew of can put two gliders there. They open
  // the gap back up: never closer across than at the start while within the
  // checked vertical minimum, the full horizontal minimum from recovery_s on.
  DeconflictionProblem p;
  p.uavs = {{UavId{0}, TimedState{0.0, Vec3(0, 0, 300), 0.0, ThermalId::none()}, Vec2(1500, 0)},
            {UavId{1}, TimedState{0.0, Vec3(0, 40, 326), 0.0, ThermalId::none()}, Vec2(1500, 40)}};
  for (const auto algorithm : {DeconflictionAlgorithm::rrt_star, DeconflictionAlgorithm::rrt_shortcut}) {
    DeconflictionParams params;
    params.algorithm = algorithm;
    const DeconflictionResult r = deconflict(p, params, 1);
    ASSERT_EQ(r.status, DeconflictionStatus::solved) << name_of(r.method);
    const double margin_m = params.margin_m;
    for (double t = 0.0; t <= 60.0; t += 0.25) {
      const TimedState a = state_at(r.trajectories[0], t);
      const TimedState b = state_at(r.trajectories[1], t);
      if (std::abs(a.position_m.z() - b.position_m.z()) >= p.separation.vertical_m + margin_m) continue;
      const double across = horizontal(a.position_m - b.position_m).norm();
      EXPECT_GE(across, 40.0 - 0.5) << "at " << t << " s";
      if (t >= params.recovery_s) EXPECT_GE(across, p.separation.horizontal_m) << "at " << t << " s";
    }
    for (std::size_t k = 0; k < 2; ++k) EXPECT_TRUE(check_flyable(r.trajectories[k], p).flyable);
  }
}

TEST(Deconfliction, WhenNoHoldIsClearTheFallbackEscapesOntoAnotherHeading) {
  // Another UAV (not replanned) comes head-on along our line at our altitude:
  // holding in a circle here or flying on meets it; turning back and gliding
  // away keeps clear. The planner gets no budget, so only the fallback can answer.
  DeconflictionProblem p;
  p.uavs = {{UavId{0}, TimedState{0.0, Vec3(0, 0, 400), 0.0, ThermalId::none()}, Vec2(1500, 0)}};
  PredictedPath other{UavId{1}, {}};
  for (double t = 0.0; t <= 80.0; t += 0.5) {
    other.samples.push_back(TimedState{t, Vec3(450.0 - 13.89 * t, 0.0, 400.0 - 1.11 * t), kPi,
                                       ThermalId::none()});
  }
  p.others = {other};
  DeconflictionParams params;
  params.max_iterations = 1;
  params.improve_iterations = 0;
  const DeconflictionResult r = deconflict(p, params, 1);
  ASSERT_EQ(r.status, DeconflictionStatus::fallback_hold) << name_of(r.method);
  EXPECT_EQ(r.method, DeconflictionMethod::escape);
  EXPECT_EQ(r.holding, UavId{0});
  ASSERT_EQ(r.maneuvers[0].size(), 2u);
  EXPECT_NEAR(std::abs(r.maneuvers[0][0].turn_rate_radps) * r.maneuvers[0][0].duration_s, kPi, 1e-9);
  EXPECT_EQ(r.maneuvers[0][1].turn_rate_radps, 0.0);
  EXPECT_GE(min_separation(r.trajectories, p.others, p.separation), p.separation.horizontal_m);
  EXPECT_TRUE(check_flyable(r.trajectories[0], p, 0.5).flyable);
}

TEST(Deconfliction, ALowUavsFallbackIsCheckedForWhatItCanGlide) {
  // 40 m above the minimum a 60 s hold would end 27 m below it: the fallback is
  // checked (and flown) for the 35 s it can glide.
  DeconflictionProblem p = head_on();
  p.uavs[0].start.position_m.z() = p.glider.min_altitude_m + 40.0;
  p.uavs[1].start.position_m.x() = 700.0;
  p.uavs[1].start.position_m.z() = p.glider.min_altitude_m + 40.0;
  DeconflictionParams params;
  params.max_iterations = 1;
  params.improve_iterations = 0;
  const DeconflictionResult r = deconflict(p, params, 1);
  ASSERT_EQ(r.status, DeconflictionStatus::fallback_hold) << name_of(r.method);
  double total_s = 0.0;
  for (const ManeuverSegment& m : r.maneuvers[static_cast<std::size_t>(r.holding.value())]) total_s += m.duration_s;
  EXPECT_LT(total_s, 40.0 / p.glider.sink_rate_mps);
  EXPECT_GE(total_s, 10.0);
  for (const Trajectory& t : r.trajectories) {
    for (const TimedState& s : t) EXPECT_GE(s.position_m.z(), p.glider.min_altitude_m);
  }
}

/// A crossing: UAV 0 flies east through (300, 0), UAV 1 north through it, both
/// arriving there at 21.6 s.
DeconflictionProblem crossing() {
  DeconflictionProblem p;
  p.uavs = {{UavId{0}, TimedState{0.0, Vec3(0, 0, 300), 0.0, ThermalId::none()}, Vec2(600, 0)},
            {UavId{1}, TimedState{0.0, Vec3(300, -300, 300), kPi / 2, ThermalId::none()},
             Vec2(300, 300)}};
  return p;
}

/// A straight leg from s to `to` at the airspeed and the glide slope, arriving
/// with heading_rad (the baseline's states carry a heading of their own).
TimedState straight_to(const DeconflictionProblem& p, const TimedState& s, Vec2 to, double heading_rad) {
  const double length_m = (to - horizontal(s.position_m)).norm();
  const double dt_s = length_m / p.glider.airspeed_mps;
  return TimedState{s.t_s + dt_s, Vec3(to.x(), to.y(), s.position_m.z() - p.glider.sink_rate_mps * dt_s),
                    heading_rad, ThermalId::none()};
}

/// The glider model flown exactly: each segment a turn rate held, sampled every 0.25 s.
Trajectory fly_segments(const DeconflictionProblem& p, TimedState s,
                        const std::vector<ManeuverSegment>& segments) {
  const double v = p.glider.airspeed_mps;
  Trajectory out = {s};
  for (const ManeuverSegment& m : segments) {
    for (double t = 0.0; t < m.duration_s - 1e-9; t += 0.25) {
      const double dt = std::min(0.25, m.duration_s - t);
      const double h0 = s.heading_rad, h1 = h0 + m.turn_rate_radps * dt;
      const Vec2 step = m.turn_rate_radps == 0.0
                            ? Vec2(v * dt * std::cos(h0), v * dt * std::sin(h0))
                            : Vec2(v / m.turn_rate_radps * (std::sin(h1) - std::sin(h0)),
                                   -v / m.turn_rate_radps * (std::cos(h1) - std::cos(h0)));
      s = TimedState{s.t_s + dt, s.position_m + Vec3(step.x(), step.y(), -p.glider.sink_rate_mps * dt),
                     wrap_pi(h1), ThermalId::none()};
      out.push_back(s);
    }
  }
  return out;
}

TEST(Deconfliction, TheBaselinesStraightLinesAreNotFlyable) {
  // The baseline's (the paper's) formulation joins joint states (x, y, z, heading,
  // t per UAV) by straight lines. Its solution of the crossing: UAV 0 straight on,
  // UAV 1 dog-legs west behind it through a corner at (150, -150), each state
  // keeping a heading of its own (here: the next leg's direction).
  const DeconflictionProblem p = crossing();
  const Vec2 corner(150.0, -150.0), goal1 = p.uavs[1].goal_m;
  const double leg2_rad = std::atan2(goal1.y() - corner.y(), goal1.x() - corner.x());
  Trajectory uav1 = {p.uavs[1].start};
  uav1.push_back(straight_to(p, uav1.back(), corner, leg2_rad));
  uav1.push_back(straight_to(p, uav1.back(), goal1, leg2_rad));
  Trajectory uav0 = {p.uavs[0].start};
  uav0.push_back(straight_to(p, uav0.back(), p.uavs[0].goal_m, 0.0));
  // A valid solution in the baseline's terms: separated, at the airspeed and glide slope,
  // headings that turn slowly (0.02 rad/s)...
  EXPECT_GE(min_separation({uav0, uav1}, {}, p.separation), 100.0);
  EXPECT_TRUE(check_flyable(uav0, p).flyable);  // a straight line without corners is flyable
  const Flyability f = check_flyable(uav1, p);
  EXPECT_LT(f.worst_speed_error, 0.05);  // only the chord across the corner is short
  EXPECT_LE(f.worst_sink_error_mps, 1e-9);
  EXPECT_LE(f.worst_turn_rate_radps, 0.1 * p.max_turn_rate_radps);
  // ... but not flyable: the first leg points 3 pi / 4 while the headings say
  // pi / 2 to 1.25 rad, and the track turns 1.1 rad at the corner at once.
  EXPECT_FALSE(f.flyable);
  EXPECT_GT(f.worst_track_error_rad, 0.75);

  // The same dog-leg flown by the glider model (turns at 90 % of the limit): flyable.
  const double rate = 0.9 * p.max_turn_rate_radps;
  const double first_turn_rad = kPi / 4, second_turn_rad = 3 * kPi / 4 - leg2_rad;
  const Trajectory flown = fly_segments(
      p, p.uavs[1].start,
      {{first_turn_rad / rate, rate}, {14.0, 0.0}, {second_turn_rad / rate, -rate}, {30.0, 0.0}});
  const Flyability g = check_flyable(flown, p);
  EXPECT_TRUE(g.flyable) << "speed " << g.worst_speed_error << " turn " << g.worst_turn_rate_radps
                         << " sink " << g.worst_sink_error_mps << " track " << g.worst_track_error_rad;
  EXPECT_NEAR(g.worst_turn_rate_radps, rate, 1e-9);
  EXPECT_GE(min_separation({uav0, flown}, {}, p.separation), p.separation.horizontal_m);
  EXPECT_LE((horizontal(flown.back().position_m) - goal1).norm(), 40.0);
}

TEST(Deconfliction, InAWindHeadOnAndConvergingAreSolvedOverTheGround) {
  // 6 m/s across the head-on pair and through the converging five: the maneuvers
  // are flown in the air mass (flyable at the airspeed once the wind is taken out),
  // they reach the goals over the ground, and separation holds over the ground.
  for (const auto algorithm : {DeconflictionAlgorithm::rrt_shortcut, DeconflictionAlgorithm::rrt_star}) {
    for (DeconflictionProblem p : {head_on(), converging(5)}) {
      p.wind_mps = Vec2(1.5, 5.8);
      DeconflictionParams params;
      params.algorithm = algorithm;
      const DeconflictionResult r = deconflict(p, params, 11);
      expect_good(p, r);
      // The same ground trajectory read in still air is not flyable: the wind is in it.
      DeconflictionProblem still = p;
      still.wind_mps = Vec2::Zero();
      EXPECT_FALSE(check_flyable(r.trajectories[0], still).flyable);
    }
  }
}

TEST(Deconfliction, FlyabilityCheckRejectsTeleportsAndBackwardTime) {
  const DeconflictionProblem p = head_on();
  Trajectory t = {TimedState{0.0, Vec3(0, 0, 300), 0.0, ThermalId::none()},
                  TimedState{1.0, Vec3(13.89, 0, 300 - 1.11), 0.0, ThermalId::none()}};
  EXPECT_TRUE(check_flyable(t, p).flyable);
  t.push_back(TimedState{2.0, Vec3(27.78, 0, 297.78), 1.5, ThermalId::none()});  // a 1.5 rad/s turn
  EXPECT_FALSE(check_flyable(t, p).flyable);
  t.back() = TimedState{0.5, Vec3(27.78, 0, 297.78), 0.0, ThermalId::none()};
  EXPECT_FALSE(check_flyable(t, p).flyable);
}

}  // namespace
}  // namespace soarsim::planner

namespace soarsim::planner {
namespace {

TEST(DeconflictionRrtStar, RewiresAndImprovesAndStaysFlyableAndSeparated) {
  DeconflictionParams params;
  params.algorithm = DeconflictionAlgorithm::rrt_star;
  params.roundabout = false;  // the tree itself
  params.rrt_star_improve_iterations = 1500;
  params.rrt_star_stall_iterations = 0;
  const DeconflictionProblem p = converging(5);
  const DeconflictionResult r = deconflict(p, params, 3);
  expect_good(p, r);
  EXPECT_EQ(r.method, DeconflictionMethod::sequential);
  EXPECT_GT(r.rewires, 0);  // RRT* proper: nodes found shorter parents
  // The anytime curve only falls, and ends at the plan's length.
  ASSERT_FALSE(r.progress.empty());
  for (std::size_t i = 1; i < r.progress.size(); ++i) {
    EXPECT_GT(r.progress[i].iterations, r.progress[i - 1].iterations);
    EXPECT_LT(r.progress[i].length_m, r.progress[i - 1].length_m);
  }
  double total_m = 0.0;
  for (const double l : r.path_length_m) total_m += l;
  EXPECT_NEAR(r.progress.back().length_m, total_m, 1e-6 * total_m);
}

TEST(DeconflictionRrtStar, MoreImprovementNeverLengthensThePlan) {
  DeconflictionParams params;
  params.algorithm = DeconflictionAlgorithm::rrt_star;
  params.roundabout = false;  // the tree itself
  params.rrt_star_stall_iterations = 0;  // the whole budget each time
  const DeconflictionProblem p = converging(4);
  double previous_m = std::numeric_limits<double>::infinity();
  for (const int improve : {0, 200, 1600}) {
    params.rrt_star_improve_iterations = improve;
    const DeconflictionResult r = deconflict(p, params, 5);
    expect_good(p, r);
    double total_m = 0.0;
    for (const double l : r.path_length_m) total_m += l;
    EXPECT_LE(total_m, previous_m + 1e-6) << improve;  // same seed: the same tree, grown further
    previous_m = total_m;
  }
}

TEST(Deconfliction, MinSeparationIsTheClosestApproachAtEveryStep) {
  // Walked forward instead of searched per step: the same doubles as state_at
  // gives, here on trajectories of uneven steps that start and end at other times.
  std::vector<Trajectory> planned(2);
  std::vector<PredictedPath> others(1);
  for (int i = 0; i <= 60; ++i) {
    const double t = 0.37 * i + 0.001 * (i % 7);
    planned[0].push_back(TimedState{t, Vec3(14.0 * t, 3.0 * std::sin(t), 300.0 - 0.8 * t), 0.0, ThermalId::none()});
    planned[1].push_back(TimedState{t + 1.3, Vec3(300.0 - 13.0 * t, 40.0 - t, 290.0), kPi, ThermalId::none()});
    others[0].samples.push_back(TimedState{2.0 * t - 5.0, Vec3(150.0 + t, 8.0 * t - 60.0, 295.0), 1.5, ThermalId::none()});
  }
  const SeparationMinima minima;
  for (const double step_s : {0.25, 0.1, 1.0}) {
    double expected = std::numeric_limits<double>::infinity();
    std::vector<const Trajectory*> all{&planned[0], &planned[1], &others[0].samples};
    const double t1 = others[0].samples.back().t_s;
    for (double t = planned[0].front().t_s; t <= t1 + 1e-9; t += step_s) {
      for (std::size_t i = 0; i < 2; ++i) {
        if (t > all[i]->back().t_s) continue;
        for (std::size_t j = i + 1; j < all.size(); ++j) {
          if (t > all[j]->back().t_s || t < all[j]->front().t_s) continue;
          const Vec3 a = state_at(*all[i], t).position_m, b = state_at(*all[j], t).position_m;
          if (std::abs(a.z() - b.z()) < minima.vertical_m) expected = std::min(expected, horizontal(a - b).norm());
        }
      }
    }
    ASSERT_TRUE(std::isfinite(expected));
    EXPECT_EQ(min_separation(planned, others, minima, step_s), expected) << step_s;
  }
}

TEST(DeconflictionRrtStar, PlansStayInsideTheArea) {
  // Head-on in a corridor 240 m wide: the detour must stay in it.
  DeconflictionProblem p = head_on();
  p.area = PlanarBounds{Vec2(-200.0, -120.0), Vec2(2200.0, 120.0)};
  for (const auto algorithm : {DeconflictionAlgorithm::rrt_star, DeconflictionAlgorithm::rrt_shortcut}) {
    DeconflictionParams params;
    params.algorithm = algorithm;
    const DeconflictionResult r = deconflict(p, params, 2);
    expect_good(p, r);
    for (const Trajectory& t : r.trajectories) {
      for (const TimedState& s : t) ASSERT_TRUE(p.area->contains(horizontal(s.position_m))) << name_of(algorithm);
    }
  }
}

// A UAV that starts just outside the area (the fence guard lets it graze the
// edge) used to be free of the area altogether: in stress a maneuver planned for
// one 4 cm out took it 99 m out. Now it may be no farther out than its start and
// one full-bank turn's radius (34 m here), the most a turn back in swings out.
TEST(Deconfliction, AUavStartingOutsideTheAreaGoesNoFartherOutThanATurnBackIn) {
  DeconflictionProblem p;
  // Head-on in a corridor 30 m wide, one UAV 5 m south of it: they can pass only
  // with that one outside, and not much more than 39 m out.
  p.uavs = {{UavId{0}, TimedState{0.0, Vec3(0, -125, 300), 0.0, ThermalId::none()}, Vec2(2000, -125)},
            {UavId{1}, TimedState{0.0, Vec3(2000, -105, 300), wrap_pi(-3.14159), ThermalId::none()},
             Vec2(0, -105)}};
  p.area = PlanarBounds{Vec2(-200.0, -120.0), Vec2(2200.0, -90.0)};
  const double turn_radius_m = p.glider.airspeed_mps / p.max_turn_rate_radps;
  for (const auto algorithm : {DeconflictionAlgorithm::rrt_star, DeconflictionAlgorithm::rrt_shortcut}) {
    DeconflictionParams params;
    params.algorithm = algorithm;
    const DeconflictionResult r = deconflict(p, params, 4);
    ASSERT_NE(r.status, DeconflictionStatus::failed) << name_of(algorithm);
    double farthest_m = 0.0;
    for (const TimedState& s : r.trajectories[0]) {
      farthest_m = std::max(farthest_m, p.area->distance_outside_m(horizontal(s.position_m)));
    }
    EXPECT_LE(farthest_m, 5.0 + turn_radius_m + 1e-9) << name_of(algorithm);
    for (const TimedState& s : r.trajectories[1]) {
      ASSERT_TRUE(p.area->contains(horizontal(s.position_m))) << name_of(algorithm);
    }
  }
}

TEST(DeconflictionRrtStar, ItsManeuversReplayToItsTrajectories) {
  // What the autopilot flies (the maneuver, from the start) is what was checked.
  DeconflictionParams params;
  params.algorithm = DeconflictionAlgorithm::rrt_star;
  const DeconflictionProblem p = converging(3);
  const DeconflictionResult r = deconflict(p, params, 9);
  expect_good(p, r);
  for (std::size_t k = 0; k < p.uavs.size(); ++k) {
    TimedState s = p.uavs[k].start;
    for (const ManeuverSegment& seg : r.maneuvers[k]) {
      for (double t = 0.0; t < seg.duration_s - 1e-9; t += 0.05) {
        const double h = std::min(0.05, seg.duration_s - t);
        const ArcStep a = arc_step(s.heading_rad, seg.turn_rate_radps, p.glider.airspeed_mps, h);
        s.position_m += Vec3(a.displacement_m.x(), a.displacement_m.y(), 0.0);
        s.heading_rad = a.heading_rad;
      }
    }
    EXPECT_LT((horizontal(s.position_m) - horizontal(r.trajectories[k].back().position_m)).norm(), 1e-6);
  }
}

}  // namespace
}  // namespace soarsim::planner
