// soarsim.run, read_run, sweep, field_map, resolve, schema, digest: what the
// command line does, with Python values in and out. The GIL is released while
// the engine runs.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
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

py::object run(const py::handle& scenario, std::optional<std::uint64_t> seed, std::optional<int> uavs,
               std::optional<std::string> out) {
  const sim::Scenario s = sim::resolve_scenario(scenario_of(scenario), {seed, uavs});
  sim::RunFile file;
  {
    const py::gil_scoped_release unlocked;
    sim::Engine engine(s);
    const sim::RunResult result = engine.run();
    if (out) sim::write_run_file(*out, s, result);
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

py::list sweep(const py::handle& scenario, const std::string& out, std::optional<int> runs,
               std::optional<std::vector<int>> uavs, std::optional<py::dict> set, int jobs) {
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

/// The most cells a wind map may have (as `soarsim field`).
constexpr double kMaxWindMapCells = 1e7;

py::dict field_map(const py::handle& scenario, double t_s, std::optional<double> altitude_m,
                   std::optional<std::uint64_t> seed) {
  if (!std::isfinite(t_s) || t_s < 0.0) throw py::value_error("field_map: t_s must be finite and at least 0");
  const sim::Scenario s = sim::resolve_scenario(scenario_of(scenario), {seed, std::nullopt});
  const sim::EnvironmentParams& env = s.environment;
  if (std::ceil(env.width_m / env.cell_size_m) * std::ceil(env.height_m / env.cell_size_m) > kMaxWindMapCells) {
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

py::dict resolve(const std::string& path, std::optional<std::string> strategy, std::optional<std::string> algorithm,
                 std::optional<std::uint64_t> seed) {
  sim::ConflictCase c = sim::load_conflict_case(path);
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

void bind_runs(py::module_& m) {
  m.def("run", &run, py::arg("scenario"), py::arg("seed") = py::none(), py::arg("uavs") = py::none(),
        py::arg("out") = py::none(),
        "Runs a scenario (a soarsim.Scenario or a path) to its end: a soarsim.RunResult; with out, its HDF5 run "
        "file too (the bytes `soarsim run` writes).");
  m.def("read_run", [](const std::string& path) {
        sim::RunFile file;
        try {
          file = sim::read_run_file(path);
        } catch (const std::runtime_error& e) {
          PyErr_SetString(PyExc_OSError, e.what());
          throw py::error_already_set();
        }
        return result_of(file);
      }, py::arg("path"),
        "A run file as a soarsim.RunResult (no h5py needed). Raises OSError naming the file and what is missing.");
  m.def("sweep", &sweep, py::arg("scenario"), py::arg("out"), py::arg("runs") = py::none(),
        py::arg("uavs") = py::none(), py::arg("set") = py::none(), py::arg("jobs") = 0,
        "As `soarsim sweep`: runs every grid point (set: {key: [values]}) and UAV count, runs times each, into "
        "the folder out (resumable), writes summary.csv and summary.h5; returns one dict per run.");
  m.def("field_map", &field_map, py::arg("scenario"), py::arg("t_s"), py::arg("altitude_m") = py::none(),
        py::arg("seed") = py::none(),
        "The true wind map at t_s (as `soarsim field`): x_m, y_m, w_mps[j, i], and the thermals alive.");
  m.def("resolve", &resolve, py::arg("case"), py::arg("strategy") = py::none(), py::arg("algorithm") = py::none(),
        py::arg("seed") = py::none(), "As `soarsim resolve CASE.yaml`: one conflict case resolved.");
  m.def("schema", &schema, "The run file's objects and their fields (units, meanings, enum values).");
  m.def("digest", [](const std::string& path) { return sim::to_text(sim::digest_run_file(path)); }, py::arg("path"),
        "A run file's digest (`soarsim digest`): wall-clock and provenance values left out.");
  m.attr("__version__") = sim::version();
}

}  // namespace soarsim::python
