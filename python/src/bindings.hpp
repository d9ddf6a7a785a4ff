#pragma once
// The Python module's parts (one file each) and what they share.

#include <pybind11/pybind11.h>

#include <string>

#include "soarsim/sim/run_file.hpp"
#include "soarsim/sim/scenario.hpp"

namespace soarsim::python {

namespace py = pybind11;

void bind_scenario(py::module_& m);
void bind_runs(py::module_& m);
void bind_simulation(py::module_& m);

/// A scenario argument: a soarsim.Scenario, or the path of a scenario file.
/// @throws sim::ScenarioError
sim::Scenario scenario_of(const py::handle& scenario);

/// A run (or a run file) as the dict soarsim.RunResult is made from: summary,
/// tracks, events, pois, thermals, thermal_track, meta.
py::dict run_dict(const sim::RunFile& run);

/// Python data as YAML flow text ({a: 1, b: [2, 3]}, "text"); what = where it is,
/// for a TypeError on a value YAML cannot hold.
std::string flow_yaml(const py::handle& value, const std::string& what);

}  // namespace soarsim::python
