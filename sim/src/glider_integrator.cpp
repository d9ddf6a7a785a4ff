#include "soarsim/sim/glider_integrator.hpp"

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace soarsim::sim {
namespace {

constexpr std::size_t kStatesPerUav = 4;

void check(int flag, const char* call) {
  if (flag < 0) {
    throw std::runtime_error(std::string("ARKODE ") + call + " failed with flag " +
                             std::to_string(flag));
  }
}

}  // namespace

struct GliderIntegrator::Impl {
  GliderParams params;
  std::size_t uav_count = 0;
  double dt_s = 0.0;
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  void* arkode = nullptr;

  // Held for the duration of one step(); read by the right-hand side.
  std::span<const GliderCommand> commands;
  std::vector<double> turn_rates;  ///< from the commands, constant over the step
  const AirSource* air = nullptr;
  /// Set once the step's solution is complete (ARKODE's step post-processing
  /// hook). ARKODE then evaluates the right-hand side once more, at the end of
  /// the step, only to start the next step or a dense-output interpolant from it;
  /// the next step() resets with its own command and recomputes it, and no dense
  /// output is read, so that evaluation is left as zeros instead of sampling the
  /// air a sixth time per step (a sixth of the integrator's air samples).
  bool step_complete = false;

  // The SUNDIALS right-hand side: a thin adapter over glider_rates().
  static int rhs(sunrealtype t, N_Vector y_vec, N_Vector ydot_vec, void* user_data) {
    const auto& self = *static_cast<const Impl*>(user_data);
    double* ydot = N_VGetArrayPointer(ydot_vec);
    if (self.step_complete) {
      std::fill_n(ydot, kStatesPerUav * self.uav_count, 0.0);
      return 0;
    }
    const double* y = N_VGetArrayPointer(y_vec);
    for (std::size_t i = 0; i < self.uav_count; ++i) {
      const double* s = y + kStatesPerUav * i;
      const GliderState state{s[0], s[1], s[2], s[3]};
      const VerticalMode vertical = self.commands[i].vertical;
      const LocalAir air = vertical == VerticalMode::frozen
                                  ? LocalAir{}
                                  : self.air->at(state.x_m, state.y_m, state.z_m, t);
      const GliderRates r = glider_rates(self.params, state, self.turn_rates[i], vertical, air);
      double* d = ydot + kStatesPerUav * i;
      d[0] = r.x_mps;
      d[1] = r.y_mps;
      d[2] = r.z_mps;
      d[3] = r.heading_radps;
    }
    return 0;
  }

  static int step_done(sunrealtype /*t*/, N_Vector /*y*/, void* user_data) {
    static_cast<Impl*>(user_data)->step_complete = true;
    return 0;
  }

  ~Impl() {
    if (arkode != nullptr) ERKStepFree(&arkode);
    if (y != nullptr) N_VDestroy(y);
    if (context != nullptr) SUNContext_Free(&context);
  }
};

GliderIntegrator::GliderIntegrator(const GliderParams& params, std::size_t uav_count, double dt_s)
    : impl_(std::make_unique<Impl>()) {
  if (uav_count == 0) throw std::invalid_argument("GliderIntegrator: no UAVs");
  if (!(dt_s > 0.0)) throw std::invalid_argument("GliderIntegrator: dt_s must be positive");
  Impl& m = *impl_;
  m.params = params;
  m.uav_count = uav_count;
  m.dt_s = dt_s;
  check(SUNContext_Create(nullptr, &m.context), "SUNContext_Create");
  m.y = N_VNew_Serial(static_cast<sunindextype>(kStatesPerUav * uav_count), m.context);
  if (m.y == nullptr) throw std::runtime_error("ARKODE N_VNew_Serial failed");
  // Fused vector kernels: one loop for each Runge-Kutta linear combination instead
  // of a chain of pairwise sums (a quarter of the step's cost otherwise).
  check(N_VEnableFusedOps_Serial(m.y, SUNTRUE), "N_VEnableFusedOps_Serial");
  N_VConst(0.0, m.y);
  m.arkode = ERKStepCreate(&Impl::rhs, 0.0, m.y, m.context);
  if (m.arkode == nullptr) throw std::runtime_error("ARKODE ERKStepCreate failed");
  check(ERKStepSetUserData(m.arkode, &m), "ERKStepSetUserData");
  check(ERKStepSetPostprocessStepFn(m.arkode, &Impl::step_done), "ERKStepSetPostprocessStepFn");
  check(ERKStepSetTableNum(m.arkode, ARKODE_ZONNEVELD_5_3_4), "ERKStepSetTableNum");
  check(ERKStepSetFixedStep(m.arkode, dt_s), "ERKStepSetFixedStep");
}

GliderIntegrator::~GliderIntegrator() = default;

double GliderIntegrator::dt_s() const { return impl_->dt_s; }

void GliderIntegrator::step(double t_s, std::span<GliderState> states,
                            std::span<const GliderCommand> commands, const AirSource& air) {
  Impl& m = *impl_;
  if (states.size() != m.uav_count || commands.size() != m.uav_count) {
    throw std::invalid_argument("GliderIntegrator::step: wrong number of UAVs");
  }
  double* y = N_VGetArrayPointer(m.y);
  m.commands = commands;
  m.turn_rates.resize(m.uav_count);
  for (std::size_t i = 0; i < m.uav_count; ++i) {
    m.turn_rates[i] = turn_rate_radps(m.params, commands[i].bank_rad);
  }
  m.air = &air;
  for (std::size_t i = 0; i < m.uav_count; ++i) {
    double* s = y + kStatesPerUav * i;
    s[0] = states[i].x_m;
    s[1] = states[i].y_m;
    s[2] = states[i].z_m;
    s[3] = states[i].heading_rad;
  }
  // Commands change from one step to the next, and ERKStep would otherwise reuse
  // the right-hand side it computed at the end of the last step, with the old
  // command, as this step's first stage (GliderIntegrator tests catch it).
  check(ERKStepReset(m.arkode, t_s, m.y), "ERKStepReset");
  m.step_complete = false;
  // One internal step of the fixed size dt_s from t_s is exactly the engine step.
  sunrealtype t_reached = t_s;
  check(ERKStepEvolve(m.arkode, t_s + m.dt_s, m.y, &t_reached, ARK_ONE_STEP), "ERKStepEvolve");
  if (std::abs(t_reached - (t_s + m.dt_s)) > 1e-9 * std::max(1.0, std::abs(t_s))) {
    throw std::runtime_error("ARKODE stepped to t = " + std::to_string(t_reached) +
                             " instead of " + std::to_string(t_s + m.dt_s));
  }
  for (std::size_t i = 0; i < m.uav_count; ++i) {
    const double* s = y + kStatesPerUav * i;
    states[i] = GliderState{s[0], s[1], s[2], wrap_pi(s[3])};
  }
  m.commands = {};
  m.air = nullptr;
}

}  // namespace soarsim::sim
