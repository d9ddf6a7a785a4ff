// soarsim.Scenario and soarsim.ScenarioError: scenarios loaded, built from
// Python dicts and set by key, with the same strict reader as the files.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "bindings.hpp"
#include "records.hpp"
#include "soarsim/sim/scenario_error.hpp"

namespace soarsim::python {
namespace {

std::string quoted(const std::string& text) { return nlohmann::json(text).dump(); }

std::string number_text(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

/// A mapping as block YAML: one line per key, sections indented, other values
/// as flow text on their key's line (so an error's line names the key's line).
void block_yaml(const py::dict& d, int indent, const std::string& where, std::string& out) {
  for (const auto& [k, v] : d) {
    if (!py::isinstance<py::str>(k)) throw py::type_error(where + ": keys must be strings");
    const std::string key = k.cast<std::string>();
    const std::string path = where.empty() ? key : where + "." + key;
    out += std::string(static_cast<std::size_t>(indent), ' ') + key + ":";
    if (py::isinstance<py::dict>(v) && py::len(v) > 0) {
      out += "\n";
      block_yaml(v.cast<py::dict>(), indent + 2, path, out);
    } else {
      out += " " + flow_yaml(v, path) + "\n";
    }
  }
}

std::vector<sim::ScenarioSetting> settings_of(const std::optional<py::dict>& settings) {
  std::vector<sim::ScenarioSetting> out;
  if (!settings) return out;
  for (const auto& [k, v] : *settings) {
    const std::string key = py::str(k).cast<std::string>();
    out.push_back({key, flow_yaml(v, key)});
  }
  return out;
}

sim::Scenario from_dict(const py::dict& d, const std::optional<py::dict>& settings, const std::string& name) {
  std::string text;
  block_yaml(d, 0, "", text);
  return sim::parse_scenario_text(name, text, settings_of(settings));
}

/// A UAV's start and a PoI, as resolved() gives them.
struct StartRow {
  double x_m = 0.0, y_m = 0.0, z_m = 0.0, heading_rad = 0.0;
  static constexpr auto fields() {
    using R = StartRow;
    return std::tuple{sim::field("x_m", &R::x_m, "m", ""), sim::field("y_m", &R::y_m, "m", ""),
                      sim::field("z_m", &R::z_m, "m", ""), sim::field("heading_rad", &R::heading_rad, "rad", "")};
  }
};
struct PoiRow {
  double x_m = 0.0, y_m = 0.0;
  static constexpr auto fields() {
    return std::tuple{sim::field("x_m", &PoiRow::x_m, "m", ""), sim::field("y_m", &PoiRow::y_m, "m", "")};
  }
};

py::dict resolved(const sim::Scenario& s, std::optional<std::uint64_t> seed, std::optional<int> uavs) {
  const sim::Scenario r = sim::resolve_scenario(s, {seed, uavs});
  std::vector<StartRow> starts;
  for (const sim::GliderState& g : r.uav_starts) starts.push_back({g.x_m, g.y_m, g.z_m, g.heading_rad});
  std::vector<PoiRow> pois;
  for (const Vec2& p : r.poi_positions) pois.push_back({p.x(), p.y()});
  py::dict out;
  out["seed"] = r.simulation.seed;
  out["uav_starts"] = structured_array(starts);
  out["pois"] = structured_array(pois);
  out["thermals"] = r.initial_thermals.size();
  out["width_m"] = r.environment.width_m;
  out["height_m"] = r.environment.height_m;
  return out;
}

void register_scenario_error(py::module_& m) {
  static py::exception<sim::ScenarioError> error(m, "ScenarioError", PyExc_ValueError);
  error.doc() =
      "A scenario (or conflict case) the strict reader refuses: str(e) is 'FILE:LINE:COL: KEY: what is "
      "wrong'; e.file, e.line, e.column, e.key and e.message hold its parts (line 0: not from a file).";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const sim::ScenarioError& e) {
      py::object instance = py::reinterpret_borrow<py::object>(error.ptr())(py::str(e.what()));
      instance.attr("file") = e.file();
      instance.attr("line") = e.mark().line;
      instance.attr("column") = e.mark().column;
      instance.attr("key") = e.key();
      instance.attr("message") = e.message();
      PyErr_SetObject(error.ptr(), instance.ptr());
    }
  });
}

}  // namespace

std::string flow_yaml(const py::handle& v, const std::string& what) {
  if (v.is_none()) return "null";
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v)) return py::str(v).cast<std::string>();
  if (py::isinstance<py::float_>(v)) return number_text(v.cast<double>());
  if (py::isinstance<py::str>(v)) return quoted(v.cast<std::string>());
  if (py::isinstance<py::dict>(v)) {
    std::string out = "{";
    for (const auto& [k, x] : v.cast<py::dict>()) {
      const std::string key = py::str(k).cast<std::string>();
      out += (out.size() > 1 ? ", " : "") + key + ": " + flow_yaml(x, what + "." + key);
    }
    return out + "}";
  }
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    std::string out = "[";
    std::size_t i = 0;
    for (const py::handle x : v) {
      if (i > 0) out += ", ";
      out += flow_yaml(x, what + "[" + std::to_string(i) + "]");
      ++i;
    }
    return out + "]";
  }
  if (py::hasattr(v, "item")) return flow_yaml(v.attr("item")(), what);  // a NumPy scalar
  throw py::type_error(what + ": a scenario value is a number, a bool, a string, a list or a dict, not " +
                       py::str(py::type::of(v).attr("__name__")).cast<std::string>());
}

sim::Scenario scenario_of(const py::handle& scenario) {
  if (py::isinstance<sim::Scenario>(scenario)) return scenario.cast<sim::Scenario>();
  if (py::isinstance<py::str>(scenario) || py::hasattr(scenario, "__fspath__")) {
    return sim::parse_scenario_file(py::str(scenario).cast<std::string>());
  }
  throw py::type_error("a scenario is a soarsim.Scenario or the path of a scenario file");
}

void bind_scenario(py::module_& m) {
  register_scenario_error(m);
  py::class_<sim::Scenario>(m, "Scenario",
                            "A scenario as parsed (every key checked), not yet resolved: the seed and the "
                            "UAV count may still be overridden by run(), sweep() or Simulation.")
      .def_static("load", [](const std::filesystem::path& path, std::optional<py::dict> settings) {
            return sim::parse_scenario_file(path.string(), settings_of(settings));
          }, py::arg("path"), py::arg("settings") = py::none(),
          "Reads a scenario file; settings ({'thermals.radius_m': 150}) apply over its values.")
      .def_static("from_dict", &from_dict, py::arg("d"), py::arg("settings") = py::none(),
                  py::arg("name") = "<dict>",
                  "A scenario from a dict shaped like the file (sections of keys); errors name `name`, the "
                  "line of Scenario.text and the key.")
      .def_static("from_text", [](const std::string& text, const std::string& name, std::optional<py::dict> settings) {
            return sim::parse_scenario_text(name, text, settings_of(settings));
          }, py::arg("text"), py::arg("name") = "<text>", py::arg("settings") = py::none())
      .def("with_settings", [](const sim::Scenario& s, const py::dict& settings) {
            std::vector<sim::ScenarioSetting> all = s.settings;
            for (const sim::ScenarioSetting& x : settings_of(settings)) all.push_back(x);
            return sim::parse_scenario_text(s.file, s.source_text, all);
          }, py::arg("settings"), "This scenario with more keys set (dotted paths), checked as the file's own.")
      .def("resolved", &resolved, py::arg("seed") = py::none(), py::arg("uavs") = py::none(),
           "The run's draws for this seed and UAV count: seed, uav_starts (x_m, y_m, z_m, heading_rad), pois "
           "(x_m, y_m), thermals (how many at t = 0), width_m and height_m.")
      .def_property_readonly("file", [](const sim::Scenario& s) { return s.file; },
                             "The path it was read from (or the name given to from_dict, from_text).")
      .def_property_readonly("text", [](const sim::Scenario& s) { return s.source_text; },
                             "Its YAML text (a dict's, as from_dict wrote it: error lines refer to it).")
      .def_property_readonly("settings", [](const sim::Scenario& s) {
            std::map<std::string, std::string> out;
            for (const sim::ScenarioSetting& x : s.settings) out[x.key] = x.value;
            return out;
          }, "The keys set over its text (dotted key -> YAML value text).")
      .def_property_readonly("seed", [](const sim::Scenario& s) { return s.simulation.seed; }, "simulation.seed")
      .def_property_readonly("uav_count", [](const sim::Scenario& s) {
            return s.uavs.list.empty() ? s.uavs.count : static_cast<int>(s.uavs.list.size());
          }, "uavs.count, or the length of uavs.list")
      .def_property_readonly("dt_s", [](const sim::Scenario& s) { return s.simulation.dt_s; }, "simulation.dt_s (s)")
      .def_property_readonly("duration_limit_s", [](const sim::Scenario& s) { return s.simulation.duration_limit_s; },
                             "simulation.duration_limit_s (s)")
      .def("__repr__", [](const sim::Scenario& s) {
        return "soarsim.Scenario('" + s.file + "', seed=" + std::to_string(s.simulation.seed) + ")";
      });
}

}  // namespace soarsim::python
