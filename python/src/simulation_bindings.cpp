// soarsim.Simulation: the engine stepped from Python, for control and learning,
// with the Gymnasium conventions (reset, step, observation and action
// descriptions) and without Gymnasium. The observation's arrays are NumPy
// arrays that the simulation owns and refreshes in place at every step (read
// only to Python: copy what you keep), so a step allocates nothing but the
// believed-thermal table when the belief changed.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <optional>

#include "bindings.hpp"
#include "records.hpp"
#include "soarsim/sim/engine.hpp"
#include "soarsim/sim/run_output.hpp"

namespace soarsim::python {
namespace {

/// One believed thermal in the observation (the team's shared belief).
struct BeliefRow {
  ThermalId id;
  double x_m = 0.0, y_m = 0.0, strength_mps = 0.0, radius_m = 0.0, drift_x_mps = 0.0, drift_y_mps = 0.0;
  bool identified = false;
  std::int64_t passes = 0;
  bool usable = false;
  static constexpr auto fields() {
    using R = BeliefRow;
    return std::tuple{sim::field("id", &R::id, "", "belief id"),
                      sim::field("x_m", &R::x_m, "m", "believed centre now"), sim::field("y_m", &R::y_m, "m", ""),
                      sim::field("strength_mps", &R::strength_mps, "m/s", "believed updraft"),
                      sim::field("radius_m", &R::radius_m, "m", "believed radius"),
                      sim::field("drift_x_mps", &R::drift_x_mps, "m/s", "believed drift"),
                      sim::field("drift_y_mps", &R::drift_y_mps, "m/s", ""),
                      sim::field("identified", &R::identified, "", "identified (two passes or more)"),
                      sim::field("passes", &R::passes, "", "passes so far"),
                      sim::field("usable", &R::usable, "", "alive and not lost")};
  }
  bool operator==(const BeliefRow&) const = default;
};

/// A per-UAV array of the observation: its name, unit and meaning.
struct UavColumn {
  const char* name;
  const char* unit;
  const char* meaning;
};
constexpr UavColumn kDoubleColumns[] = {
    {"x_m", "m", "east (truth)"},
    {"y_m", "m", "north (truth)"},
    {"z_m", "m", "altitude (truth)"},
    {"heading_rad", "rad", "from x, counter-clockwise (truth)"},
    {"bank_rad", "rad", "the bank flown over the last step"},
    {"climb_rate_mps", "m/s", "true climb rate over the last step"},
    {"sensed_altitude_m", "m", "the altimeter's last reading (the truth without sensors.barometer)"},
    {"sensed_climb_rate_mps", "m/s", "between the altimeter's last two readings"},
};
constexpr std::size_t kDoubleColumnCount = std::size(kDoubleColumns);

planner::WaypointKind kind_of(const std::string& name) {
  const auto k = enum_from_name<planner::WaypointKind>(name);
  if (!k) throw py::value_error("waypoint kind " + name + ": one of poi, thermal_point, thermal_entry, thermal_exit, hold");
  return *k;
}

/// (x, y), (x, y, z) or {kind, x_m, y_m, z_m, thermal, hold_until_s, drift_x_mps, drift_y_mps}.
planner::Waypoint waypoint_of(const py::handle& w, double now_s) {
  planner::Waypoint out;
  out.reference_time_s = now_s;
  if (py::isinstance<py::dict>(w)) {
    const py::dict d = w.cast<py::dict>();
    for (const auto& [k, v] : d) {
      const std::string key = py::str(k).cast<std::string>();
      if (key == "kind") out.kind = kind_of(v.cast<std::string>());
      else if (key == "x_m") out.position_m.x() = v.cast<double>();
      else if (key == "y_m") out.position_m.y() = v.cast<double>();
      else if (key == "z_m") out.position_m.z() = v.cast<double>();
      else if (key == "thermal") out.thermal = ThermalId{v.cast<std::int64_t>()};
      else if (key == "hold_until_s") out.hold_until_s = v.cast<double>();
      else if (key == "drift_x_mps") out.drift_mps.x() = v.cast<double>();
      else if (key == "drift_y_mps") out.drift_mps.y() = v.cast<double>();
      else throw py::value_error("waypoint: unknown key " + key);
    }
    if (!d.contains("x_m") || !d.contains("y_m")) throw py::value_error("waypoint: x_m and y_m are required");
    return out;
  }
  const std::vector<double> xy = w.cast<std::vector<double>>();
  if (xy.size() != 2 && xy.size() != 3) throw py::value_error("waypoint: (x_m, y_m), (x_m, y_m, z_m) or a dict");
  out.position_m = Vec3(xy[0], xy[1], xy.size() == 3 ? xy[2] : 0.0);
  return out;
}

class Simulation {
 public:
  Simulation(const py::handle& scenario, std::optional<std::uint64_t> seed, std::optional<int> uavs)
      : parsed_(scenario_of(scenario)), uavs_(uavs) {
    start(seed);
  }

  py::dict reset(std::optional<std::uint64_t> seed) {
    start(seed ? seed : std::optional<std::uint64_t>(resolved_.simulation.seed));
    return obs_;
  }

  py::tuple step(const py::handle& actions) {
    if (engine_->finished()) throw py::value_error("step: the run has ended (reset() starts another)");
    if (!actions.is_none()) apply(actions);
    engine_->step();
    refresh();
    return py::make_tuple(obs_, engine_->finished(), info_);
  }

  /// n steps with no actions, the GIL released (the engine alone, for benchmarks).
  bool advance(std::int64_t n) {
    {
      const py::gil_scoped_release unlocked;
      for (std::int64_t k = 0; k < n && !engine_->finished(); ++k) engine_->step();
    }
    refresh();
    return engine_->finished();
  }

  py::object result() const {
    return py::module_::import("soarsim").attr("RunResult")(run_dict(sim::run_file_of(resolved_, engine_->result())));
  }
  void write(const std::filesystem::path& path) const {
    sim::write_run_file(path.string(), resolved_, engine_->result());
  }

  const sim::Scenario& scenario() const { return resolved_; }
  std::size_t uav_count() const { return resolved_.uav_starts.size(); }
  bool done() const { return engine_->finished(); }
  double t_s() const { return engine_->time_s(); }
  std::int64_t tick() const { return engine_->tick(); }
  py::dict observation() const { return obs_; }
  py::dict observation_space() const;
  py::dict action_space() const;

 private:
  void start(std::optional<std::uint64_t> seed);
  void apply(const py::handle& actions);
  void apply_one(std::size_t uav, const py::handle& action);
  void refresh();
  void refresh_beliefs();

  sim::Scenario parsed_;
  std::optional<int> uavs_;
  sim::Scenario resolved_;
  std::unique_ptr<sim::Engine> engine_;
  // The observation: arrays NumPy owns, written through these pointers.
  py::dict obs_, info_;
  std::array<double*, kDoubleColumnCount> columns_{};
  std::int8_t* mode_ = nullptr;
  bool* failed_ = nullptr;
  bool* external_ = nullptr;
  bool* visited_ = nullptr;
  double* t_s_ = nullptr;
  py::array t_s_array_;
  std::vector<double> last_z_m_;
  std::vector<std::size_t> poi_index_;  ///< PointId value -> PoI row (thermal points: none)
  std::size_t visits_seen_ = 0;
  std::vector<BeliefRow> beliefs_;
  py::array beliefs_array_;
  /// The dicts' keys, made once.
  struct Keys {
    py::str t_s{"t_s"}, thermals{"thermals"}, pois_visited{"pois_visited"}, separation_losses{"separation_losses"};
  } keys_;
  std::size_t losses_seen_ = 0;
  std::size_t visits_in_info_ = 0;
};

template <class T>
py::array_t<T> owned_array(std::size_t n, T*& data) {
  py::array_t<T> a(static_cast<py::ssize_t>(n));
  data = a.mutable_data();
  std::fill(data, data + n, T{});
  return a;
}

void Simulation::start(std::optional<std::uint64_t> seed) {
  resolved_ = sim::resolve_scenario(parsed_, {seed, uavs_});
  engine_ = std::make_unique<sim::Engine>(resolved_);
  const std::size_t n = uav_count();
  obs_ = py::dict();
  for (std::size_t c = 0; c < kDoubleColumnCount; ++c) obs_[kDoubleColumns[c].name] = owned_array(n, columns_[c]);
  obs_["mode"] = owned_array(n, mode_);
  obs_["failed"] = owned_array(n, failed_);
  obs_["external"] = owned_array(n, external_);
  const std::span<const planner::MissionPoint> points = engine_->points().all();
  std::size_t pois = 0;
  for (const planner::MissionPoint& p : points) pois += p.kind == planner::PointKind::poi;
  double* px = nullptr;
  double* py_ = nullptr;
  obs_["poi_x_m"] = owned_array(pois, px);
  obs_["poi_y_m"] = owned_array(pois, py_);
  obs_["poi_visited"] = owned_array(pois, visited_);
  poi_index_.assign(points.size(), pois);
  for (std::size_t i = 0, row = 0; i < points.size(); ++i) {
    if (points[i].kind != planner::PointKind::poi) continue;
    px[row] = points[i].position_m.x(), py_[row] = points[i].position_m.y();
    poi_index_[static_cast<std::size_t>(points[i].id.value())] = row++;
  }
  last_z_m_.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) last_z_m_[i] = engine_->gliders()[i].z_m;
  visits_seen_ = 0;
  losses_seen_ = 0;
  visits_in_info_ = 0;
  beliefs_.clear();
  beliefs_array_ = structured_array(beliefs_);
  obs_[keys_.thermals] = beliefs_array_;
  obs_[keys_.t_s] = t_s_array_ = owned_array(1, t_s_).reshape(std::vector<py::ssize_t>{});
  for (const auto& item : obs_) item.second.attr("flags").attr("writeable") = false;
  info_ = py::dict();
  info_[keys_.pois_visited] = 0;
  info_[keys_.separation_losses] = 0;
  refresh();
}

void Simulation::refresh() {
  const double dt = resolved_.simulation.dt_s;
  const std::vector<sim::GliderState>& g = engine_->gliders();
  const std::vector<sim::GliderCommand>& commands = engine_->commands();
  for (std::size_t i = 0; i < g.size(); ++i) {
    const sim::SensedAltitude s = engine_->sensed(i);
    const double values[kDoubleColumnCount] = {g[i].x_m, g[i].y_m, g[i].z_m, g[i].heading_rad, commands[i].bank_rad,
                                               engine_->tick() > 0 ? (g[i].z_m - last_z_m_[i]) / dt : 0.0,
                                               s.readings > 0 ? s.altitude_m : g[i].z_m, s.climb_rate_mps};
    for (std::size_t c = 0; c < kDoubleColumnCount; ++c) columns_[c][i] = values[c];
    last_z_m_[i] = g[i].z_m;
    mode_[i] = static_cast<std::int8_t>(engine_->autopilot(i).mode());
    failed_[i] = engine_->uav_failed(i);
    external_[i] = engine_->externally_planned(i);
  }
  const std::vector<sim::PoiVisitedEvent>& visits = engine_->log().events.of<sim::PoiVisitedEvent>();
  for (; visits_seen_ < visits.size(); ++visits_seen_) {
    const std::size_t point = static_cast<std::size_t>(visits[visits_seen_].point.value());
    if (point < poi_index_.size() && poi_index_[point] < poi_index_.size()) visited_[poi_index_[point]] = true;
  }
  refresh_beliefs();
  *t_s_ = engine_->time_s();
  // info changes seldom: only then is it written.
  if (visits_seen_ != visits_in_info_) info_[keys_.pois_visited] = visits_in_info_ = visits_seen_;
  const std::size_t losses = engine_->log().events.of<sim::SeparationLossEvent>().size();
  if (losses != losses_seen_) info_[keys_.separation_losses] = losses_seen_ = losses;
}

void Simulation::refresh_beliefs() {
  const double t = engine_->time_s();
  beliefs_.clear();
  for (const planner::BelievedThermal& b : engine_->thermal_manager().thermals()) {
    if (!b.alive_at(t)) continue;
    const Vec2 c = b.centre_at(t);
    beliefs_.push_back(BeliefRow{b.id, c.x(), c.y(), b.strength_mps, b.radius_m, b.drift_mps.x(), b.drift_mps.y(),
                                 b.identified, b.passes, b.usable_at(t)});
  }
  // As many as before: the same array, refreshed in place; else a new one.
  if (static_cast<std::size_t>(beliefs_array_.size()) != beliefs_.size()) {
    beliefs_array_ = structured_array(beliefs_);
    beliefs_array_.attr("flags").attr("writeable") = false;
    obs_[keys_.thermals] = beliefs_array_;
  } else if (!beliefs_.empty()) {
    fill_structured(beliefs_array_, beliefs_);
  }
}

void Simulation::apply(const py::handle& actions) {
  if (py::isinstance<py::dict>(actions)) {
    for (const auto& [k, v] : actions.cast<py::dict>()) {
      const auto uav = k.cast<std::int64_t>();
      if (uav < 0 || static_cast<std::size_t>(uav) >= uav_count()) {
        throw py::index_error("step: no UAV " + std::to_string(uav));
      }
      apply_one(static_cast<std::size_t>(uav), v);
    }
    return;
  }
  if (!py::isinstance<py::sequence>(actions) || py::isinstance<py::str>(actions)) {
    throw py::type_error("step: actions are None, {uav: action} or a list with one action (or None) per UAV");
  }
  const py::sequence list = actions.cast<py::sequence>();
  if (py::len(list) != uav_count()) {
    throw py::value_error("step: " + std::to_string(py::len(list)) + " actions for " + std::to_string(uav_count()) +
                          " UAVs");
  }
  for (std::size_t i = 0; i < uav_count(); ++i) apply_one(i, list[i]);
}

void Simulation::apply_one(std::size_t uav, const py::handle& action) {
  if (action.is_none()) return;
  if (!py::isinstance<py::dict>(action)) throw py::type_error("step: an action is a dict (bank_rad, climb, waypoints)");
  const py::dict a = action.cast<py::dict>();
  for (const auto& [k, v] : a) {
    const std::string key = py::str(k).cast<std::string>();
    if (key != "bank_rad" && key != "climb" && key != "waypoints") {
      throw py::value_error("step: UAV " + std::to_string(uav) + ": unknown action key " + key);
    }
  }
  if (a.contains("waypoints")) {
    std::vector<planner::Waypoint> waypoints;
    for (const py::handle w : a["waypoints"]) waypoints.push_back(waypoint_of(w, engine_->time_s()));
    engine_->set_external_plan(uav, std::move(waypoints));
  }
  if (a.contains("bank_rad")) {
    const bool climb = a.contains("climb") && a["climb"].cast<bool>();
    engine_->override_command(uav, {a["bank_rad"].cast<double>(), climb ? sim::VerticalMode::thermal_climb
                                                                        : sim::VerticalMode::glide});
  } else if (a.contains("climb")) {
    throw py::value_error("step: UAV " + std::to_string(uav) + ": climb goes with bank_rad (a command for this step)");
  }
}

py::dict space(std::vector<py::ssize_t> shape, const char* dtype, const char* unit, const char* meaning,
               double low, double high) {
  py::dict d;
  d["shape"] = py::tuple(py::cast(shape));
  d["dtype"] = dtype;
  d["unit"] = unit;
  d["meaning"] = meaning;
  d["low"] = low;
  d["high"] = high;
  return d;
}

py::dict Simulation::observation_space() const {
  const auto n = static_cast<py::ssize_t>(uav_count());
  const auto pois = static_cast<py::ssize_t>(py::len(obs_["poi_visited"]));
  const double inf = std::numeric_limits<double>::infinity();
  const double bank = resolved_.glider.max_bank_rad;
  py::dict d;
  for (const UavColumn& c : kDoubleColumns) {
    const bool is_bank = std::string(c.name) == "bank_rad";
    d[c.name] = space({n}, "float64", c.unit, c.meaning, is_bank ? -bank : -inf, is_bank ? bank : inf);
  }
  py::dict mode = space({n}, "int8", "", "the autopilot's mode", 0, sim::kFlightModeCount - 1);
  py::list names;
  for (const std::string_view v : sim::kFlightModeNames) names.append(std::string(v));
  mode["values"] = names;
  d["mode"] = mode;
  d["failed"] = space({n}, "bool", "", "out of the mission (below the minimum altitude)", 0, 1);
  d["external"] = space({n}, "bool", "", "flies waypoints handed to it by step()", 0, 1);
  d["poi_x_m"] = space({pois}, "float64", "m", "PoI positions", 0, resolved_.environment.width_m);
  d["poi_y_m"] = space({pois}, "float64", "m", "", 0, resolved_.environment.height_m);
  d["poi_visited"] = space({pois}, "bool", "", "visited so far", 0, 1);
  py::dict thermals;
  thermals["shape"] = py::make_tuple(-1);
  thermals["dtype"] = dtype_of(sim::field_infos<BeliefRow>());
  thermals["meaning"] = "the team's believed thermals alive now (a new array when the belief changes)";
  thermals["fields"] = fields_description(sim::field_infos<BeliefRow>());
  d["thermals"] = thermals;
  d["t_s"] = space({}, "float64", "s", "simulated time", 0, resolved_.simulation.duration_limit_s);
  return d;
}

py::dict Simulation::action_space() const {
  const double bank = resolved_.glider.max_bank_rad;
  py::dict d;
  d["bank_rad"] = space({}, "float64", "rad", "bank for this step (limited to the glider's), instead of the autopilot's",
                        -bank, bank);
  d["climb"] = space({}, "bool", "", "with bank_rad: climb at the thermal climb rate where there is lift", 0, 1);
  py::dict w;
  w["shape"] = py::make_tuple(-1);
  w["meaning"] =
      "the UAV's next waypoints, flown from now on ((x_m, y_m[, z_m]) or {kind, x_m, y_m, z_m, thermal, "
      "hold_until_s, drift_x_mps, drift_y_mps}); its own planner then leaves it";
  py::list kinds;
  for (const char* k : {"poi", "thermal_point", "thermal_entry", "thermal_exit", "hold"}) kinds.append(k);
  w["kinds"] = kinds;
  d["waypoints"] = w;
  return d;
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<Simulation>(m, "Simulation",
                         "A run stepped from Python: reset() -> obs, step(actions) -> (obs, done, info). The same "
                         "scenario, seed and actions give the same run, byte for byte. obs's arrays are refreshed "
                         "in place at every step: copy what you keep.")
      .def(py::init<const py::handle&, std::optional<std::uint64_t>, std::optional<int>>(), py::arg("scenario"),
           py::arg("seed") = py::none(), py::arg("uavs") = py::none())
      .def("reset", &Simulation::reset, py::arg("seed") = py::none(),
           "Starts the run again (with this seed, else the last one); returns the observation.")
      .def("step", &Simulation::step, py::arg("actions") = py::none(),
           "One engine step. actions: None, {uav: action} or one action (or None) per UAV; an action is a dict "
           "with bank_rad (and climb) for this step, and/or waypoints to fly from now on.")
      .def("advance", &Simulation::advance, py::arg("steps"),
           "Up to `steps` steps without actions, in C++ (no Python per step); returns done.")
      .def("result", &Simulation::result, "The run so far as a soarsim.RunResult.")
      .def("write", &Simulation::write, py::arg("path"), "The run so far as a run file (atomically).")
      .def_property_readonly("observation", &Simulation::observation, "The last observation (as step returned it).")
      .def_property_readonly("observation_space", &Simulation::observation_space,
                             "Each observation array: shape, dtype, unit, meaning, low, high (enum names: values).")
      .def_property_readonly("action_space", &Simulation::action_space,
                             "The keys of an action: bank_rad, climb, waypoints (shape, dtype, unit, bounds).")
      .def_property_readonly("scenario", &Simulation::scenario, "The scenario as resolved for this run.")
      .def_property_readonly("uav_count", &Simulation::uav_count, "How many UAVs fly.")
      .def_property_readonly("done", &Simulation::done, "The run has ended (every PoI visited, all failed, or the limit).")
      .def_property_readonly("t_s", &Simulation::t_s, "Simulated time (s).")
      .def_property_readonly("tick", &Simulation::tick, "Engine steps so far.");
}

}  // namespace soarsim::python
