#pragma once
/// @file
/// Advances all gliders of a run by one fixed engine step with SUNDIALS ARKODE
/// (explicit Runge-Kutta, ERKStep, order-4 Zonneveld 5-3-4 table; models.md §6
/// explains why not a custom RK4 table on SUNDIALS 6.4.1).
///
/// One integrator holds every UAV in one vector (4 entries a UAV), so the
/// per-step SUNDIALS overhead is paid once a step, not once a UAV. Commands are
/// held constant over the step; the air is sampled at every stage.

#include <cstddef>
#include <memory>
#include <span>

#include "soarsim/sim/glider.hpp"

namespace soarsim::sim {

class GliderIntegrator {
 public:
  /// @throws std::runtime_error if SUNDIALS cannot be set up.
  GliderIntegrator(const GliderParams& params, std::size_t uav_count, double dt_s);
  ~GliderIntegrator();
  GliderIntegrator(const GliderIntegrator&) = delete;
  GliderIntegrator& operator=(const GliderIntegrator&) = delete;

  /// Moves every glider from t_s to t_s + dt_s. Headings come back wrapped to [-pi, pi).
  /// @pre states.size() == commands.size() == uav_count
  /// @throws std::runtime_error if ARKODE reports a failure.
  void step(double t_s, std::span<GliderState> states, std::span<const GliderCommand> commands,
            const AirSource& air);

  double dt_s() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace soarsim::sim
