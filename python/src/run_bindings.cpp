// soarsim.run, read_run, sweep, field_map, resolve, schema, digest: what the
// command line does, with Python values in and out. The GIL is released while
// the engine runs.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <thread>

#include <nlohmann/json.hpp>

#include "bindings.hpp"
#include "records.hpp"
#include "soarsim/common/enum_names.hpp"
#include "soarsim/sim/conflict_case.hpp"
#include "soarsim/sim/engine.hpp"
#include "soarsim/sim/run_digest.hpp"
#include "soarsim/sim/run_output.hpp"
#include "soarsim/sim/schema.hpp"
#include "soarsim/sim/sweep.hpp"

namespace soarsim::python {
namespace {

/// One state of a resolved trajectory (soarsim.resolve's arrays).
struct TrajectoryPoint {
  double t_s = 0.0, x_m = 0.0, y_m = 0.0, z_m = 0.0, heading_rad = 0.0;
  static constexpr auto fields() {
    using R = TrajectoryPoint;
    return std::tuple{sim::field("t_s", &R::t_s, "s", ""), sim::field("x_m", &R::x_m, "m", ""),
                      sim::field("y_m", &R::y_m, "m", ""), sim::field("z_m", &R::z_m, "m", ""),
                      sim::field("heading_rad", &R::heading_rad, "rad", "")};
  }
};

py::object result_of(const sim::RunFile& run) {
  return py::module_::import("soarsim").attr("RunResult")(run_dict(run));
}

/// An output file's folder exists (else the run would be lost at its end).
void check_output_folder(const std::filesystem::path& out) {
  const std::filesystem::path folder = std::filesystem::absolute(out).parent_path();
  if (!std::filesystem::is_directory(folder)) {
    PyErr_SetString(PyExc_FileNotFoundError, (out.string() + ": no folder " + folder.string()).c_str());
    throw py::error_already_set();
  }
}

py::object run(const py::handle& scenario, std::optional<std::uint64_t> seed, std::optional<int> uavs,
               std::optional<std::filesystem::path> out) {
  const sim::Scenario s = sim::resolve_scenario(scenario_of(scenario), {seed, uavs});
  if (out) check_output_folder(*out);
  sim::RunFile file;
  {
    const py::gil_scoped_release unlocked;
    sim::Engine engine(s);
    const sim::RunResult result = engine.run();
    if (out) sim::write_run_file(out->string(), s, result);
    file = sim::run_file_of(s, result);
  }
  return result_of(file);
}

std::vector<sim::SweepAxis> axes_of(const std::optional<py::dict>& set) {
  std::vector<sim::SweepAxis> axes;
  if (!set) return axes;
  for (const auto& [k, v] : *set) {
    sim::SweepAxis axis{py::str(k).cast<std::string>(), {}};
    if (!py::isinstance<py::list>(v) && !py::isinstance<py::tuple>(v)) {
      throw py::type_error("sweep: set[" + axis.key + "] is a list of the values to sweep");
    }
    for (const py::handle x : v) axis.values.push_back(flow_yaml(x, axis.key));
    if (axis.values.empty()) throw py::value_error("sweep: set[" + axis.key + "] has no values");
    axes.push_back(std::move(axis));
  }
  return axes;
}

py::list sweep(const py::handle& scenario, const std::filesystem::path& out_path, std::optional<int> runs,
               std::optional<std::vector<int>> uavs, std::optional<py::dict> set, int jobs) {
  const std::string out = out_path.string();
  const sim::Scenario parsed = scenario_of(scenario);
  const std::vector<int> counts = uavs ? *uavs : parsed.sweep.uav_counts;
  const std::vector<sim::SweepAxis> axes = set ? axes_of(set) : parsed.sweep.grid;
  const std::vector<sim::Scenario> points = sim::parse_sweep_points(parsed, axes, counts);
  const std::vector<sim::SweepRun> plan = sim::plan_sweep(parsed, counts, runs.value_or(parsed.sweep.runs), out,
                                                          points.size());
  std::vector<sim::SweepRecord> records;
  {
    const py::gil_scoped_release unlocked;
    sim::remove_stale_temporaries(out);
    const int threads = jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    sim::execute_sweep(points, plan, threads, 0, 1, [](int, int, const sim::SweepRecord&) {});
    records = sim::write_sweep_summary(plan, out, axes);
  }
  const std::vector<std::vector<sim::ScenarioSetting>> grid = sim::grid_points(axes);
  py::list rows;
  for (const sim::SweepRecord& r : records) {
    py::dict row;
    row["index"] = r.run.index;
    row["uavs"] = r.run.uavs;
    row["run"] = r.run.run;
    row["seed"] = r.run.seed;
    row["file"] = r.run.file;
    py::dict settings;
    for (const sim::ScenarioSetting& x : grid[static_cast<std::size_t>(r.run.point)]) settings[py::str(x.key)] = x.value;
    row["settings"] = settings;
    row["summary"] = to_python(sim::to_json(r.summary));
    rows.append(row);
  }
  return rows;
}

py::dict field_map(const py::handle& scenario, double t_s, std::optional<double> altitude_m,
                   std::optional<std::uint64_t> seed) {
  if (!std::isfinite(t_s) || t_s < 0.0) throw py::value_error("field_map: t_s must be finite and at least 0");
  const sim::Scenario s = sim::resolve_scenario(scenario_of(scenario), {seed, std::nullopt});
  if (sim::wind_map_cells(s.environment) > sim::kMaxWindMapCells) {
    throw py::value_error(s.file + ": environment.cell_size_m: the wind map would have more than 1e7 cells");
  }
  const double z = altitude_m.value_or(s.uavs.z_m);
  thermals::truth::ThermalField field(s.thermals.field, s.initial_thermals, s.field_seed());
  field.advance_to(t_s);
  const thermals::truth::WindMap map = field.wind_map(t_s, z);
  py::array_t<double> w({static_cast<py::ssize_t>(map.ny), static_cast<py::ssize_t>(map.nx)});
  std::copy(map.w_mps.begin(), map.w_mps.end(), w.mutable_data());
  py::dict out;
  out["t_s"] = t_s;
  out["z_m"] = z;
  out["x_m"] = py::array_t<double>(static_cast<py::ssize_t>(map.x_m.size()), map.x_m.data());
  out["y_m"] = py::array_t<double>(static_cast<py::ssize_t>(map.y_m.size()), map.y_m.data());
  out["w_mps"] = w;  // w_mps[j, i] at (x_m[i], y_m[j]): cell centres
  out["thermals"] = structured_array(sim::alive_records(field, t_s));
  return out;
}

py::dict resolve(const std::filesystem::path& path, std::optional<std::string> strategy, std::optional<std::string> algorithm,
                 std::optional<std::uint64_t> seed) {
  sim::ConflictCase c = sim::load_conflict_case(path.string());
  if (strategy) {
    const auto s = enum_from_name<planner::DeconflictionStrategy>(*strategy);
    if (!s) throw py::value_error("resolve: strategy is sequential or joint, not " + *strategy);
    c.params.strategy = *s;
  }
  if (algorithm) {
    const auto a = enum_from_name<planner::DeconflictionAlgorithm>(*algorithm);
    if (!a) throw py::value_error("resolve: algorithm is rrt_star or rrt_shortcut, not " + *algorithm);
    c.params.algorithm = *a;
  }
  if (seed) c.seed = *seed;
  planner::DeconflictionResult r;
  {
    const py::gil_scoped_release unlocked;
    r = planner::deconflict(c.problem, c.params, c.seed);
  }
  py::list trajectories;
  for (std::size_t k = 0; k < c.problem.uavs.size(); ++k) {
    std::vector<TrajectoryPoint> points;
    for (const planner::TimedState& s : r.trajectories[k]) {
      points.push_back({s.t_s, s.position_m.x(), s.position_m.y(), s.position_m.z(), s.heading_rad});
    }
    py::dict t;
    t["id"] = c.problem.uavs[k].id.value();
    t["points"] = structured_array(points);
    t["path_length_m"] = r.path_length_m[k];
    t["direct_length_m"] = r.direct_length_m[k];
    trajectories.append(t);
  }
  py::dict out;
  out["solved"] = r.status == planner::DeconflictionStatus::solved;
  out["status"] = std::string(name_of(r.status));
  out["method"] = std::string(name_of(r.method));
  out["iterations"] = r.iterations;
  out["trajectories"] = trajectories;
  out["min_separation_m"] = std::isfinite(r.min_separation_m) ? py::object(py::float_(r.min_separation_m)) : py::none();
  return out;
}

py::dict schema() {
  py::dict out;
  for (const sim::ObjectSchema& o : sim::run_file_schema()) {
    py::dict d;
    d["layout"] = std::string(sim::to_string(o.layout));
    d["meaning"] = o.meaning;
    d["fields"] = fields_description(o.fields);
    out[py::str(o.path)] = d;
  }
  return out;
}

}  // namespace

py::dict run_dict(const sim::RunFile& run) {
  py::dict meta = record_dict(run.meta);
  if (run.origin) meta.attr("update")(record_dict(*run.origin));
  meta["settings"] = run.settings;
  py::list tracks;
  for (const std::vector<sim::TrackSample>& t : run.log.tracks) tracks.append(structured_array(t));
  py::dict events;
  run.log.events.for_each([&](const auto& table) {
    using R = typename std::decay_t<decltype(table)>::value_type;
    events[py::str(std::string(R::info.name))] = structured_array(table);
  });
  py::dict out;
  out["meta"] = meta;
  out["summary"] = to_python(sim::to_json(run.summary));
  out["per_uav"] = structured_array(run.summary.per_uav);
  out["tracks"] = tracks;
  out["events"] = events;
  out["pois"] = structured_array(run.pois);
  out["thermals"] = structured_array(run.thermals);
  out["thermal_track"] = structured_array(run.log.thermal_track);
  return out;
}

constexpr const char* kRunDoc = R"(Runs a scenario to its end.

Parameters
----------
scenario : soarsim.Scenario or path
    As parsed; a path is read with Scenario.load.
seed : int, optional
    Overrides simulation.seed (every random stream of the run).
uavs : int, optional
    Overrides the UAV count (uavs.count; placed at random).
out : path, optional
    Also writes the HDF5 run file, the bytes `soarsim run --out` writes
    (atomically: nothing half written). Its folder must exist.

Returns
-------
soarsim.RunResult
    summary (dict), tracks (one structured array per UAV), events (kind ->
    structured array), pois, thermals, thermal_track, per_uav, meta.

Raises
------
soarsim.ScenarioError
    The scenario or an override is refused (file, line, key).
FileNotFoundError
    out's folder does not exist (before the run).)";

constexpr const char* kSweepDoc = R"(Runs a sweep, as `soarsim sweep`.

Every grid point (the product of `set`'s values; default the scenario's own
sweep.set) and UAV count (default sweep's, else the scenario's), `runs` runs each,
on `jobs` threads (0: one per core), into the folder `out`; runs whose file is
complete are skipped (resumable). Run r's seed is the same at every point and
count (paired comparisons). Writes out/summary.csv and out/summary.h5.

Parameters
----------
scenario : soarsim.Scenario or path
out : path
set : dict, optional
    {dotted key: [values]}, such as {"thermals.radius_m": [80, 150]}; every
    point is checked before any run (soarsim.ScenarioError).

Returns
-------
list of dict
    One per run: index, uavs, run, seed, file, settings (the point's), summary.)";

constexpr const char* kFieldMapDoc = R"(The true wind map at t_s, as `soarsim field` writes it.

Returns a dict: x_m and y_m (cell centres), w_mps[j, i] at (x_m[i], y_m[j]) in
m/s (thermals and sink noise), thermals (the thermals alive at t_s: where they
are then and their peak), t_s and z_m (default: the scenario's uavs.z_m).)";

constexpr const char* kResolveDoc = R"(Resolves one conflict case, as `soarsim resolve CASE.yaml --json`.

strategy: sequential or joint; algorithm: rrt_star or rrt_shortcut (default: the
case's). Returns a dict: solved, status, method, iterations, min_separation_m
(None if the UAVs never came within the vertical minimum), and trajectories:
per UAV its id, points (a structured array t_s, x_m, y_m, z_m, heading_rad),
path_length_m and direct_length_m.)";

void bind_runs(py::module_& m) {
  m.def("run", &run, py::arg("scenario"), py::arg("seed") = py::none(), py::arg("uavs") = py::none(),
        py::arg("out") = py::none(),
        kRunDoc);
  m.def("read_run", [](const std::filesystem::path& path) {
        sim::RunFile file;
        try {
          file = sim::read_run_file(path.string());
        } catch (const std::runtime_error& e) {
          PyErr_SetString(PyExc_OSError, e.what());
          throw py::error_already_set();
        }
        return result_of(file);
      }, py::arg("path"),
        "A run file as a soarsim.RunResult (no h5py needed). Raises OSError naming the file and what is missing.");
  m.def("sweep", &sweep, py::arg("scenario"), py::arg("out"), py::arg("runs") = py::none(),
        py::arg("uavs") = py::none(), py::arg("set") = py::none(), py::arg("jobs") = 0,
        kSweepDoc);
  m.def("field_map", &field_map, py::arg("scenario"), py::arg("t_s"), py::arg("altitude_m") = py::none(),
        py::arg("seed") = py::none(),
        kFieldMapDoc);
  m.def("resolve", &resolve, py::arg("case"), py::arg("strategy") = py::none(), py::arg("algorithm") = py::none(),
        py::arg("seed") = py::none(), kResolveDoc);
  m.def("schema", &schema, "The run file's objects and their fields (units, meanings, enum values).");
  m.def("digest", [](const std::filesystem::path& path) { return sim::to_text(sim::digest_run_file(path.string())); },
        py::arg("path"),
        "A run file's digest (`soarsim digest`): wall-clock and provenance values left out.");
  m.attr("__version__") = sim::version();
}

}  // namespace soarsim::python
