#include "soarsim/sim/glider_integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "soarsim/common/arc.hpp"

namespace soarsim::sim {
namespace {

/// Exact constant-bank arc of the model over t seconds.
GliderState exact_arc(const GliderParams& p, GliderState s, double bank_rad, double t) {
  const double v = p.airspeed_mps;
  const double rate = kGravity_mps2 * std::tan(bank_rad) / v;
  GliderState e = s;
  const ArcStep arc = arc_step(s.heading_rad, rate, v, t);
  e.x_m += arc.displacement_m.x();
  e.y_m += arc.displacement_m.y();
  e.heading_rad = arc.heading_rad;
  e.z_m -= p.sink_rate_mps() * t;
  return e;
}

TEST(GliderIntegrator, CommandsChangingEveryStepFollowTheExactArcs) {
  // Catches any reuse of a right-hand side computed with the previous command.
  const GliderParams p;
  GliderIntegrator integrator(p, 1, 0.1);
  GliderState s{10.0, -5.0, 400.0, 0.2};
  GliderState exact = s;
  for (int k = 0; k < 2000; ++k) {
    const double bank = (k % 7 < 3 ? 1.0 : -0.6) * p.max_bank_rad * ((k % 5) / 4.0);
    const GliderCommand c{bank, VerticalMode::glide};
    integrator.step(k * 0.1, std::span<GliderState>(&s, 1), std::span<const GliderCommand>(&c, 1),
                    StillAir{});
    exact = exact_arc(p, exact, bank, 0.1);
    exact.heading_rad = wrap_pi(exact.heading_rad);
  }
  EXPECT_NEAR(s.x_m, exact.x_m, 1e-6);
  EXPECT_NEAR(s.y_m, exact.y_m, 1e-6);
  EXPECT_NEAR(s.z_m, exact.z_m, 1e-9);
  EXPECT_NEAR(std::remainder(s.heading_rad - exact.heading_rad, kTwoPi), 0.0, 1e-9);
}

/// A wind that changes in time (a t, b t^2), counting the samples it gives.
class CountingWind final : public AirSource {
 public:
  static constexpr double kA = 0.05, kB = 0.002;
  LocalAir at(double, double, double, double t_s) const override {
    ++samples;
    return {0.0, 0.0, kA * t_s, kB * t_s * t_s};
  }
  mutable int samples = 0;
};

TEST(GliderIntegrator, SamplesTheAirOncePerStageAndNeverReadsTheEndOfStepEvaluation) {
  // Zonneveld 5-3-4 has five stages. ARKODE evaluates the right-hand side a sixth
  // time at the end of each step, for the next step and dense output; the next
  // step resets with its own command, so that evaluation is not sampled. The
  // flight stays exact: a fourth-order method integrates a wind quadratic in t
  // exactly, so any use of the unsampled evaluation would show.
  const GliderParams p;
  GliderIntegrator integrator(p, 1, 0.1);
  const GliderState start{0.0, 0.0, 500.0, 0.3};
  GliderState s = start;
  CountingWind wind;
  const GliderCommand c{0.0, VerticalMode::glide};
  const int steps = 1000;
  for (int k = 0; k < steps; ++k) {
    integrator.step(k * 0.1, std::span<GliderState>(&s, 1), std::span<const GliderCommand>(&c, 1), wind);
  }
  EXPECT_EQ(wind.samples, 5 * steps);
  const double t = steps * 0.1;
  EXPECT_NEAR(s.x_m, start.x_m + p.airspeed_mps * t * std::cos(start.heading_rad) + CountingWind::kA * t * t / 2.0,
              1e-8);
  EXPECT_NEAR(s.y_m, start.y_m + p.airspeed_mps * t * std::sin(start.heading_rad) + CountingWind::kB * t * t * t / 3.0,
              1e-8);
}

TEST(GliderIntegrator, IntegratesManyUavsIndependently) {
  const GliderParams p;
  GliderIntegrator together(p, 3, 0.1);
  std::vector<GliderState> states = {{0, 0, 300, 0}, {100, 0, 400, 1}, {0, 100, 500, -2}};
  const std::vector<GliderCommand> commands = {
      {0.0, VerticalMode::glide}, {0.3, VerticalMode::glide}, {-0.5, VerticalMode::frozen}};
  std::vector<GliderState> alone = states;
  for (int k = 0; k < 100; ++k) together.step(k * 0.1, states, commands, StillAir{});
  for (std::size_t i = 0; i < 3; ++i) {
    GliderIntegrator single(p, 1, 0.1);
    for (int k = 0; k < 100; ++k) {
      single.step(k * 0.1, std::span<GliderState>(&alone[i], 1),
                  std::span<const GliderCommand>(&commands[i], 1), StillAir{});
    }
    EXPECT_EQ(states[i].x_m, alone[i].x_m);
    EXPECT_EQ(states[i].y_m, alone[i].y_m);
    EXPECT_EQ(states[i].z_m, alone[i].z_m);
  }
  EXPECT_EQ(states[2].x_m, 0.0);  // frozen
}

TEST(GliderIntegrator, RejectsMismatchedSizes) {
  GliderIntegrator integrator(GliderParams{}, 2, 0.1);
  std::vector<GliderState> one(1);
  std::vector<GliderCommand> two(2);
  EXPECT_THROW(integrator.step(0.0, one, two, StillAir{}), std::invalid_argument);
  EXPECT_THROW(GliderIntegrator(GliderParams{}, 0, 0.1), std::invalid_argument);
  EXPECT_THROW(GliderIntegrator(GliderParams{}, 1, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace soarsim::sim
