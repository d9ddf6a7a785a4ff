// Deconfliction as it is flown: every solved trajectory, replayed by the
// autopilot through the glider model (ARKODE), stays on its plan and keeps
// separation; conflicts met in missions are resolved.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "soarsim/common/angles.hpp"
#include "soarsim/planner/deconfliction.hpp"
#include "soarsim/sim/autopilot.hpp"
#include "soarsim/sim/engine.hpp"
#include "soarsim/sim/glider_integrator.hpp"
#include "soarsim/sim/scenario.hpp"
#include "support/air.hpp"
#include "support/paths.hpp"

namespace soarsim::sim {
namespace {

using planner::TimedState;

planner::DeconflictionProblem converging(int n) {
  planner::DeconflictionProblem p;
  for (int k = 0; k < n; ++k) {
    const double a = kTwoPi * k / n + 0.3;
    const Vec2 from = Vec2(1500, 1500) + 900.0 * Vec2(std::cos(a), std::sin(a));
    const Vec2 to = Vec2(1500, 1500) - 900.0 * Vec2(std::cos(a), std::sin(a));
    p.uavs.push_back({UavId{k}, TimedState{0.0, Vec3(from.x(), from.y(), 400 + 3.0 * k),
                                           wrap_pi(a + kPi), ThermalId::none()},
                      to});
  }
  return p;
}

TEST(DeconflictionFlight, ReplayedManeuversStayOnThePlanAndKeepSeparation) {
  // In still air and in 6 m/s: there the maneuvers' arcs are trochoids over the
  // ground, and the glider flies them in the air mass the wind carries.
  for (const Vec2& wind : {Vec2(0.0, 0.0), Vec2(-3.6, 4.8)}) {
    const test::SteadyWindAir air(wind);
    for (const int n : {2, 3, 5}) {
      planner::DeconflictionProblem p = converging(n);
      p.wind_mps = wind;
      planner::DeconflictionParams params;
      params.time_quantum_s = 0.1;
      const planner::DeconflictionResult r = planner::deconflict(p, params, 21);
      ASSERT_EQ(r.status, planner::DeconflictionStatus::solved) << n;
      GliderParams glider;
      std::vector<planner::Trajectory> flown(static_cast<std::size_t>(n));
      for (int k = 0; k < n; ++k) {
        const auto& u = p.uavs[static_cast<std::size_t>(k)];
        GliderState s{u.start.position_m.x(), u.start.position_m.y(), u.start.position_m.z(),
                      u.start.heading_rad};
        Autopilot autopilot(AutopilotParams{}, glider);
        autopilot.set_maneuver(0.0, r.maneuvers[static_cast<std::size_t>(k)]);
        GliderIntegrator integrator(glider, 1, 0.1);
        double t = 0.0;
        flown[static_cast<std::size_t>(k)].push_back(u.start);
        while (autopilot.maneuvering(t)) {
          const GliderCommand c = autopilot.update(t, s).command;
          integrator.step(t, std::span<GliderState>(&s, 1), std::span<const GliderCommand>(&c, 1), air);
          t += 0.1;
          flown[static_cast<std::size_t>(k)].push_back(
              TimedState{t, Vec3(s.x_m, s.y_m, s.z_m), s.heading_rad, ThermalId::none()});
        }
        // Within a metre of the plan all along.
        double worst = 0.0;
        for (const TimedState& planned : r.trajectories[static_cast<std::size_t>(k)]) {
          const TimedState real = planner::state_at(flown[static_cast<std::size_t>(k)], planned.t_s);
          worst = std::max(worst, (real.position_m - planned.position_m).norm());
        }
        EXPECT_LT(worst, 1.0) << n << " UAVs, uav " << k << ", wind " << wind.transpose();
      }
      EXPECT_GE(planner::min_separation(flown, {}, p.separation, 0.1), p.separation.horizontal_m) << n;
    }
  }
}

TEST(DeconflictionFlight, MissionsResolveTheirConflictsWithoutLosingSeparation) {
  const std::string path = test::source_path("scenarios/default.yaml");
  for (const std::uint64_t seed : {1u, 3u}) {
    const RunResult r = Engine(load_scenario(path, {.seed = seed, .uav_count = 5})).run();
    EXPECT_TRUE(r.summary.mission_complete) << seed;
    EXPECT_GT(r.summary.conflicts_detected, 0) << seed;
    EXPECT_GT(r.summary.rrt_calls, 0) << seed;
    EXPECT_EQ(r.summary.separation_losses, 0) << seed;
    EXPECT_EQ(r.log.table("separation_loss").rows(), 0u) << seed;
    EXPECT_GT(r.log.table("rrt_resolution").rows(), 0u) << seed;
  }
}

TEST(DeconflictionFlight, ClimbersAreHeldBelowOneThatStoppedGaining) {
  // Three low UAVs share one thermal whose top is below the exit altitude they
  // believe: the first to arrive stops gaining there, and the ones below would
  // catch it up. They are held level below it instead, and nobody loses separation.
  const Scenario s = parse_scenario_text("stack.yaml", R"(
simulation: {seed: 1, duration_limit_s: 1500}
environment: {width_m: 1400, height_m: 1400}
uavs: {count: 3, z_m: 280, min_spacing_m: 250}
pois: {count: 15, seed: 6}
thermals: {count: 5, seed: 6, radius_m: 80, peak_mps: 3.0, max_altitude_m: [800, 1000]}
)");
  const RunResult r = Engine(resolve_scenario(s, {})).run();
  EXPECT_TRUE(r.summary.mission_complete);
  EXPECT_GE(r.summary.thermal_climbs, 3);
  const EventTable& held = r.log.table("climb_held");
  ASSERT_GT(held.rows(), 0u);
  for (std::size_t k = 0; k < held.rows(); ++k) {
    EXPECT_NE(held.at(k, held.column("uav")), held.at(k, held.column("above_uav")));
    EXPECT_LT(held.at(k, held.column("gap_m")), s.separation.d_safety_m + s.separation.climb_stack_margin_m);
  }
  EXPECT_EQ(r.summary.separation_losses, 0);
}

/// Altitude of a logged track at t_s, linear between its samples.
double altitude_at(const std::vector<TrackSample>& track, double t_s) {
  for (std::size_t k = 1; k < track.size(); ++k) {
    if (track[k].t_s >= t_s) {
      const double f = (t_s - track[k - 1].t_s) / (track[k].t_s - track[k - 1].t_s);
      return track[k - 1].z_m + f * (track[k].z_m - track[k - 1].z_m);
    }
  }
  return track.back().z_m;
}

/// The altitudes at t_s of the UAVs (uav aside) circling in thermal then: entered, not yet left.
std::vector<double> climbers_at(const RunResult& r, double thermal, double t_s, double uav) {
  const EventTable& entered = r.log.table("thermal_entered");
  const EventTable& exited = r.log.table("thermal_exited");
  std::vector<double> out;
  for (std::size_t e = 0; e < entered.rows(); ++e) {
    const double other = entered.at(e, entered.column("uav"));
    const double since_s = entered.at(e, entered.column("t_s"));
    if (other == uav || entered.at(e, entered.column("thermal")) != thermal || since_s > t_s) continue;
    bool left = false;
    for (std::size_t x = 0; x < exited.rows(); ++x) {
      left = left || (exited.at(x, exited.column("uav")) == other && exited.at(x, exited.column("t_s")) <= t_s &&
                      exited.at(x, exited.column("t_s")) >= since_s);
    }
    if (!left) out.push_back(altitude_at(r.log.tracks[static_cast<std::size_t>(other)], t_s));
  }
  return out;
}

/// The gate's rule (sim::Engine::gate_thermal_entry): a UAV at z_m may not
/// enter above a climber at other_z_m by less than the stack's vertical gap,
/// nor come within the vertical minimum of it either way.
bool gate_closes(const Scenario& s, double z_m, double other_z_m) {
  const double minimum_m = std::max(s.separation.minima.vertical_m, s.separation.d_safety_m);
  const double above_m = z_m - other_z_m;
  return std::abs(above_m) < minimum_m || (above_m > 0.0 && above_m < minimum_m + s.separation.climb_stack_margin_m);
}

TEST(DeconflictionFlight, NoUavEntersAThermalWhereAnotherCirclesWithinTheVerticalMinimum) {
  // Stress mission 3947 (seed 1): three UAVs, one strong thermal. UAV 0 reaches
  // its entry at 91 s some 14 m below UAV 2, which has circled in that thermal
  // since 59 s. The Thermal Manager's gate makes it wait outside; it climbs once
  // UAV 2 is far enough above.
  // Slots timed at exactly d_safety behind a climber (the default, no margin:
  // the gate is what keeps them apart here; with a margin the slots alone do).
  const Scenario s = load_scenario(test::source_path("tests/data/stress/mission_3947.yaml"), {});
  const RunResult r = Engine(s).run();
  EXPECT_EQ(r.summary.separation_losses, 0);
  EXPECT_TRUE(r.summary.mission_complete);
  const EventTable& reached = r.log.table("waypoint_reached");
  int refused = 0;
  for (std::size_t k = 0; k < reached.rows(); ++k) {
    if (reached.at(k, reached.column("event")) != static_cast<double>(AutopilotEventKind::entry_refused)) continue;
    ++refused;
    const double t = reached.at(k, reached.column("t_s")), z = reached.at(k, reached.column("z_m"));
    // Another UAV circles in that thermal then, and the gate's rule closes it.
    bool closed = false;
    for (const double other_z : climbers_at(r, reached.at(k, reached.column("thermal")), t,
                                            reached.at(k, reached.column("uav")))) {
      closed = closed || gate_closes(s, z, other_z);
    }
    EXPECT_TRUE(closed) << "refused at " << t;
  }
  EXPECT_GE(refused, 1);
  // With a 10 m slot margin the slots alone keep them apart: the gate refuses
  // nobody, and nobody loses separation.
  Scenario with_margin = s;
  with_margin.separation.slot_margin_m = 10.0;
  const RunResult margin = Engine(with_margin).run();
  EXPECT_EQ(margin.summary.separation_losses, 0);
  const EventTable& events = margin.log.table("waypoint_reached");
  for (std::size_t k = 0; k < events.rows(); ++k) {
    EXPECT_NE(events.at(k, events.column("event")), static_cast<double>(AutopilotEventKind::entry_refused));
  }
}

TEST(DeconflictionFlight, TwoBeliefsOfOneWideThermalBecomeOneAndItsClimbersKeepSeparation) {
  // Stress mission 5058 (seed 2): a thermal 150 m wide, whose first two passes
  // fell 165 m apart, beyond the 150 m association distance: two beliefs. Their
  // centres later came within it; before they were merged, one UAV entered one
  // 14 m below a climber in the other (the gate and the slots compare thermals)
  // and the two lost separation at 177 s.
  const Scenario s = load_scenario(test::source_path("tests/data/stress/mission_5058_seed_2.yaml"), {});
  const RunResult r = Engine(s).run();
  EXPECT_EQ(r.summary.separation_losses, 0);
  EXPECT_TRUE(r.summary.mission_complete);
  const EventTable& merged = r.log.table("thermal_merged");
  ASSERT_GE(merged.rows(), 1u);
  for (std::size_t m = 0; m < merged.rows(); ++m) {
    const double t = merged.at(m, merged.column("t_s")), absorbed = merged.at(m, merged.column("thermal"));
    EXPECT_LT(merged.at(m, merged.column("into")), absorbed) << "the older belief is kept";
    // From the merge on, no UAV enters, waits for, climbs in or leaves the absorbed belief.
    for (const char* name : {"thermal_entered", "thermal_exited", "waypoint_reached", "thermal_wait"}) {
      const EventTable& e = r.log.table(name);
      for (std::size_t k = 0; k < e.rows(); ++k) {
        if (e.at(k, e.column("t_s")) < t) continue;
        EXPECT_NE(e.at(k, e.column("thermal")), absorbed) << name << " at " << e.at(k, e.column("t_s"));
      }
    }
  }
}

TEST(DeconflictionFlight, NoUavEntersAThermalJustAboveAClimberThatItWouldHold) {
  // Stress mission 7030 (seed 3), as it flew once holds kept clear of the
  // climbers' circles but the gate still opened at the vertical minimum: UAV 1
  // entered thermal 1 at 94.8 s 25 m above UAV 6, which was circling off the
  // core, sinking. UAV 1 held it level and, sinking while it found the core,
  // came down onto it: 49.8 m and 22.5 m at 98 s. The gate keeps a UAV out above
  // a climber by less than the stack's vertical gap (40 m), as well as within
  // the vertical minimum either way.
  const Scenario s = load_scenario(test::source_path("tests/data/stress/mission_7030_seed_3.yaml"), {});
  const RunResult r = Engine(s).run();
  EXPECT_EQ(r.summary.separation_losses, 0);
  EXPECT_TRUE(r.summary.mission_complete);
  const EventTable& entered = r.log.table("thermal_entered");
  ASSERT_GE(entered.rows(), 2u);
  for (std::size_t k = 0; k < entered.rows(); ++k) {
    const double t = entered.at(k, entered.column("t_s")), z = entered.at(k, entered.column("z_m"));
    for (const double other_z : climbers_at(r, entered.at(k, entered.column("thermal")), t,
                                            entered.at(k, entered.column("uav")))) {
      EXPECT_FALSE(gate_closes(s, z, other_z)) << "entered at " << t << " at " << z << " m, a climber at " << other_z;
    }
  }
}

TEST(DeconflictionFlight, AUavWaitingOutsideAThermalKeepsClearOfWhereItsClimbersCircle) {
  // Stress mission 3335 (seed 3): UAV 9 held 145 m from the believed centre of
  // thermal 0, just clear on paper of a climber's orbit round it; UAV 1 climbed
  // on a circle its centring had moved nearer, and UAV 9, joining its hold
  // circle, swung a turn's width toward it: 49.98 m and 24.0 m at 52.2 s.
  const Scenario s = load_scenario(test::source_path("tests/data/stress/mission_3335_seed_3.yaml"), {});
  const RunResult r = Engine(s).run();
  EXPECT_EQ(r.summary.separation_losses, 0);
  EXPECT_TRUE(r.summary.mission_complete);
  EXPECT_GE(r.log.table("thermal_wait").rows(), 1u);
}

TEST(DeconflictionFlight, WithoutDeconflictionTheSameMissionLosesSeparation) {
  // Five UAVs starting at one altitude (seed 5): with the deconfliction off one
  // pair loses separation, and it is counted; with it on, none does.
  const std::string path = test::source_path("scenarios/default.yaml");
  Scenario off = load_scenario(path, {.seed = 5, .uav_count = 5});
  off.deconfliction.enabled = false;
  const RunResult r = Engine(off).run();
  EXPECT_EQ(r.summary.rrt_calls, 0);
  EXPECT_GT(r.summary.separation_losses, 0);
  EXPECT_EQ(static_cast<std::int64_t>(r.log.table("separation_loss").rows()),
            r.summary.separation_losses);
  const EventTable& loss = r.log.table("separation_loss");
  EXPECT_LT(loss.at(0, loss.column("horizontal_m")), 50.0);
  EXPECT_LT(loss.at(0, loss.column("vertical_m")), 25.0);
  const RunResult on = Engine(load_scenario(path, {.seed = 5, .uav_count = 5})).run();
  EXPECT_EQ(on.summary.separation_losses, 0);
  EXPECT_GT(on.summary.rrt_calls, 0);
}

}  // namespace
}  // namespace soarsim::sim
