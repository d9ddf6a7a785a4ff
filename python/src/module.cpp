// soarsim._core: the bindings (soarsim/__init__.py re-exports them).

#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "soarsim/planner/ompl_seed.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "soarsim's C++ core: scenarios, runs, sweeps, wind maps, conflict resolution and step-wise simulation.";
  // One OMPL seed for the process, before any OMPL object: no result of run(),
  // sweep() or Simulation depends on OMPL's draws (README, Determinism).
  soarsim::planner::seed_ompl(1);
  soarsim::planner::silence_ompl_log();
  soarsim::python::bind_scenario(m);
  soarsim::python::bind_runs(m);
  soarsim::python::bind_simulation(m);
}
