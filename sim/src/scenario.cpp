#include "soarsim/sim/scenario.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "soarsim/common/angles.hpp"
#include "soarsim/common/random.hpp"
#include "param_checks.hpp"
#include "yaml_reader.hpp"

namespace soarsim::sim {
namespace {

using yaml::Bounds;
using yaml::Map;

constexpr int kMaxUavs = 1000;
constexpr int kMaxPois = 100000;
/// The most engine steps a scenario may ask for (duration_limit_s / dt_s): the
/// largest limit at the default step. It bounds a run's time and memory, and
/// keeps step counts far inside an int64.
constexpr double kMaxSteps = 1e8;
constexpr int kPlacementAttempts = 10000;

/// The number of whole steps in period_s, or 0 when it is not a whole number.
std::int64_t whole_steps(double period_s, double dt_s) {
  const double n = std::round(period_s / dt_s);
  if (n < 1.0 || std::abs(n * dt_s - period_s) > 1e-9 * std::max(1.0, period_s)) return 0;
  return static_cast<std::int64_t>(n);
}

void require_multiple_of_dt(Map& map, std::string_view key, double value_s, double dt_s,
                            bool zero_allowed) {
  if (zero_allowed && value_s == 0.0) return;
  if (whole_steps(value_s, dt_s) == 0) {
    map.fail(key, "must be a whole number of simulation.dt_s steps (dt_s = " +
                      std::to_string(dt_s) + ")");
  }
}

void read_simulation(Map m, SimulationParams& p) {
  yaml::read_params(m, p);
  if (p.duration_limit_s < p.dt_s) {
    m.fail(m.has("duration_limit_s") ? "duration_limit_s" : "dt_s",
           "the duration limit (" + yaml::format_number(p.duration_limit_s) + " s) is shorter than one step (dt_s = " +
               yaml::format_number(p.dt_s) + " s)");
  }
  if (p.duration_limit_s / p.dt_s > kMaxSteps) {
    m.fail(m.has("dt_s") ? "dt_s" : "duration_limit_s",
           "asks for " + yaml::format_number(p.duration_limit_s / p.dt_s) + " steps (duration_limit_s / dt_s); at most " +
               yaml::format_number(kMaxSteps));
  }
  m.finish();
}

void read_environment(Map m, EnvironmentParams& p) {
  yaml::read_params(m, p);
  if (m.has("cell_size_m")) {
    m.check("cell_size_m", p.cell_size_m, Bounds::open_closed(0.0, std::min(p.width_m, p.height_m)));
  }
  Map origin = m.map("origin");
  if (m.has("origin")) {
    GeodeticOrigin o;
    origin.require("latitude_deg", o.latitude_deg, Bounds::closed(-90.0, 90.0));
    origin.require("longitude_deg", o.longitude_deg, Bounds::closed(-180.0, 180.0));
    origin.read("altitude_m", o.altitude_m, Bounds::closed(-500.0, 9000.0));
    p.origin = o;
  }
  origin.finish();
  m.finish();
}

void require_inside(Map& m, std::string_view key, double v, double extent_m, const char* axis) {
  if (v < 0.0 || v > extent_m) {
    m.fail(key, "is outside the environment (" + std::string(axis) + " in [0, " +
                    std::to_string(extent_m) + "] m)");
  }
}

/// Above the minimum altitude (a bound that is another parameter).
Bounds start_altitude(const GliderParams& glider) {
  return Bounds::open_closed(glider.min_altitude_m, 20000.0);
}

GliderState read_uav_start(const Map& uavs, const YAML::Node& node, const std::string& path,
                           SourceMark where, const EnvironmentParams& env, const GliderParams& glider,
                           double default_z_m) {
  Map item(uavs.document(), node, path, where);
  GliderState s;
  s.z_m = default_z_m;
  item.require("x_m", s.x_m);
  item.require("y_m", s.y_m);
  item.read("z_m", s.z_m, start_altitude(glider));
  item.read("heading_rad", s.heading_rad);
  require_inside(item, "x_m", s.x_m, env.width_m, "x");
  require_inside(item, "y_m", s.y_m, env.height_m, "y");
  s.heading_rad = wrap_pi(s.heading_rad);
  item.finish();
  return s;
}

void read_uavs(Map m, const EnvironmentParams& env, UavSpec& spec, GliderParams& glider) {
  yaml::read_params(m, glider);
  yaml::read_params(m, spec);
  if (m.has("z_m")) m.check("z_m", spec.z_m, start_altitude(glider));
  const bool has_count = m.has("count");
  const bool has_list = m.sequence("list", [&](const YAML::Node& node, const std::string& path,
                                               SourceMark where) {
    if (spec.list.size() == static_cast<std::size_t>(kMaxUavs)) {
      throw ScenarioError(m.document().file, where, path, "more than " + std::to_string(kMaxUavs) + " UAVs");
    }
    spec.list.push_back(read_uav_start(m, node, path, where, env, glider, spec.z_m));
  });
  if (has_count && has_list) m.fail("list", "give either uavs.count or uavs.list, not both");
  if (has_list && spec.list.empty()) m.fail("list", "the list is empty: give at least one UAV");
  if (has_list) spec.count = static_cast<int>(spec.list.size());
  if (!has_list && 2.0 * spec.margin_m >= std::min(env.width_m, env.height_m)) {
    m.fail("margin_m", "leaves no room in the environment for the UAVs");
  }
  m.finish();
}

void read_autopilot(Map m, const GliderParams& glider, AutopilotParams& p) {
  yaml::read_params(m, p);
  // Bounds that are other parameters: the turn radius, the orbit.
  const double r_min = glider.min_turn_radius_m();
  if (m.has("orbit_radius_m")) m.check("orbit_radius_m", p.orbit_radius_m, Bounds::closed(r_min, 10000.0));
  if (p.orbit_radius_m < r_min) {
    m.fail("orbit_radius_m", "is tighter than the turn radius at max_bank_rad (" +
                                 std::to_string(r_min) + " m)");
  }
  if (m.has("search_radius_m")) {
    m.check("search_radius_m", p.search_radius_m, Bounds::closed(p.orbit_radius_m, 1e4));
  }
  m.finish();
}

void read_pois(Map m, const EnvironmentParams& env, PoiSpec& p) {
  yaml::read_params(m, p);
  const bool has_count = m.has("count");
  const bool has_list = m.sequence("list", [&](const YAML::Node& node, const std::string& path,
                                               SourceMark where) {
    if (p.list.size() == static_cast<std::size_t>(kMaxPois)) {
      throw ScenarioError(m.document().file, where, path, "more than " + std::to_string(kMaxPois) + " PoIs");
    }
    Map item(m.document(), node, path, where);
    Vec2 poi;
    item.require("x_m", poi.x());
    item.require("y_m", poi.y());
    require_inside(item, "x_m", poi.x(), env.width_m, "x");
    require_inside(item, "y_m", poi.y(), env.height_m, "y");
    item.finish();
    p.list.push_back(poi);
  });
  if (has_count && has_list) m.fail("list", "give either pois.count or pois.list, not both");
  if (has_list && p.list.empty()) m.fail("list", "the list is empty: give at least one PoI");
  if (has_list) p.count = static_cast<int>(p.list.size());
  if (!has_list && 2.0 * p.margin_m >= std::min(env.width_m, env.height_m)) {
    m.fail("margin_m", "leaves no room in the environment for the PoIs");
  }
  m.finish();
}

void read_separation(Map m, SeparationParams& p) {
  yaml::read_params(m, p);
  m.finish();
}

void read_planner(Map m, double dt_s, PlannerConfig& p) {
  yaml::read_params(m, p);
  if (m.has("period_s")) require_multiple_of_dt(m, "period_s", p.period_s, dt_s, false);
  if (m.has("offset_s")) require_multiple_of_dt(m, "offset_s", p.offset_s, dt_s, true);
  m.finish();
}

/// still_air: true turns generated thermals, noise and births off (keys may turn them back on).
void apply_still_air(Map& m, ThermalsSpec& spec) {
  bool still_air = false;
  m.read("still_air", still_air);
  if (still_air) {
    spec.generator.count = 0;
    spec.field.noise_std_mps = 0.0;
    spec.field.birth_probability = 0.0;
  }
}

thermals::truth::Thermal read_explicit_thermal(const Map& thermals, const YAML::Node& node,
                                               const std::string& path, SourceMark where,
                                               ThermalId id) {
  Map item(thermals.document(), node, path, where);
  thermals::truth::Thermal t;
  t.id = id;
  item.require("x_m", t.centre_at_birth_m.x());
  item.require("y_m", t.centre_at_birth_m.y());
  item.require("peak_mps", t.peak_mps, Bounds::closed(0.0, 50.0));
  item.require("radius_m", t.radius_m, Bounds::open_closed(0.0, 1e4));
  item.require("max_altitude_m", t.max_altitude_m, Bounds::open_closed(0.0, 2e4));
  item.require("lifetime_s", t.lifetime_s, Bounds::open_closed(0.0, 1e7));
  item.read("drift_x_mps", t.drift_mps.x(), Bounds::closed(-50.0, 50.0));
  item.read("drift_y_mps", t.drift_mps.y(), Bounds::closed(-50.0, 50.0));
  item.read("birth_s", t.birth_s, Bounds::closed(-1e7, 1e7));
  if (t.death_s() <= 0.0) item.fail("lifetime_s", "the thermal is dead before the start");
  item.finish();
  return t;
}

void read_thermals(Map m, const EnvironmentParams& env, ThermalsSpec& spec) {
  thermals::truth::FieldParams& f = spec.field;
  f.area.width_m = env.width_m;
  f.area.height_m = env.height_m;
  f.area.cell_size_m = env.cell_size_m;
  apply_still_air(m, spec);
  yaml::read_params(m, spec);
  if (spec.generator.initial_age_s.max >= f.draw.lifetime_s) {
    m.fail("initial_age_s", "must be below lifetime_s (" + std::to_string(f.draw.lifetime_s) +
                                ") or the thermals are dead at the start");
  }
  using thermals::truth::UpdraftModel;
  if (f.sink == thermals::truth::EnvironmentalSink::mass_balance && f.model != UpdraftModel::paper &&
      f.model != UpdraftModel::allen) {
    m.fail("environmental_sink", "mass_balance is for the paper and allen models (model is " +
                                     std::string(to_string(f.model)) + ")");
  }
  if (2.0 * f.area.margin_m >= std::min(env.width_m, env.height_m)) {
    m.fail("margin_m", "leaves no room in the environment for the thermals");
  }
  m.sequence("list", [&](const YAML::Node& node, const std::string& path, SourceMark where) {
    const ThermalId id{static_cast<std::int64_t>(spec.list.size())};
    spec.list.push_back(read_explicit_thermal(m, node, path, where, id));
  });
  m.finish();
}

void read_atmosphere(Map m, thermals::truth::AtmosphereParams& a) {
  Map wind = m.map("wind");
  yaml::read_params(wind, a.wind);
  if (a.wind.profile == thermals::truth::WindProfile::logarithmic &&
      !(a.wind.reference_height_m > a.wind.roughness_length_m)) {
    wind.fail("reference_height_m", "must be above roughness_length_m (" +
                                        yaml::format_number(a.wind.roughness_length_m) + ")");
  }
  wind.finish();
  m.finish();
}

void read_detection(Map m, double lifetime_s, DetectionConfig& d) {
  d.manager.belief_lifetime_s = lifetime_s;  // belief ages like the thermals do
  yaml::read_params(m, d);
  m.finish();
}

void read_sensors(Map m, double dt_s, SensorParams& p) {
  // The table's one group, read here so that the period can be checked against dt_s.
  Map barometer = m.map("barometer");
  BarometerParams& b = p.barometer;
  yaml::read_params(barometer, b);
  // Only an enabled altimeter samples: its period (the default too) must fit dt_s then.
  if (b.enabled && whole_steps(b.sample_period_s, dt_s) == 0) {
    const bool given = barometer.has("sample_period_s");
    barometer.fail(given ? "sample_period_s" : "enabled",
                   std::string(given ? "" : "the default sample_period_s (" +
                                                yaml::format_number(b.sample_period_s) + ") ") +
                       "must be a whole number of simulation.dt_s steps (dt_s = " +
                       yaml::format_number(dt_s) + ")");
  }
  barometer.finish();
  m.finish();
}

void read_deconfliction(Map m, double dt_s, DeconflictionConfig& d) {
  d.planner.time_quantum_s = dt_s;
  yaml::read_params(m, d);
  check_deconfliction(m, d.planner);
  m.finish();
}

void read_sweep(Map m, SweepSpec& sweep) {
  m.sequence("uavs", [&](const YAML::Node& node, const std::string& path, SourceMark where) {
    int n = 0;
    const std::string text = node.IsScalar() ? node.Scalar() : std::string();
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
    if (!node.IsScalar() || ec != std::errc() || ptr != text.data() + text.size() || n < 1 || n > 1000) {
      throw ScenarioError(m.document().file, where, path, "expected a UAV count from 1 to 1000");
    }
    sweep.uav_counts.push_back(n);
  });
  yaml::read_params(m, sweep);
  // set: {dotted.key: [v1, v2, ...]}: each value as YAML text, checked when a
  // grid point is parsed (plan_grid).
  m.map("set").each_entry([&](const std::string& key, const YAML::Node& node, SourceMark where) {
    SweepAxis axis{key, {}};
    const auto text = [](const YAML::Node& v) {
      YAML::Emitter e;
      e << YAML::Flow << v;
      return std::string(e.c_str());
    };
    if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size(); ++i) axis.values.push_back(text(node[i]));
    } else {
      axis.values.push_back(text(node));
    }
    if (axis.values.empty()) throw ScenarioError(m.document().file, where, "sweep.set." + key, "no values to sweep");
    sweep.grid.push_back(std::move(axis));
  });
  m.finish();
}

void read_output(Map m, double dt_s, OutputParams& p) {
  yaml::read_params(m, p);
  if (m.has("log_period_s")) require_multiple_of_dt(m, "log_period_s", p.log_period_s, dt_s, false);
  m.finish();
}

void check_defaults_fit_dt(const Scenario& s, Map& root) {
  // Defaults too must be whole numbers of steps once dt_s is changed.
  if (whole_steps(s.planner.period_s, s.simulation.dt_s) == 0) {
    root.fail("planner", "planner.period_s (" + std::to_string(s.planner.period_s) +
                             ") is not a whole number of simulation.dt_s steps");
  }
  if (whole_steps(s.output.log_period_s, s.simulation.dt_s) == 0) {
    root.fail("output", "output.log_period_s (" + std::to_string(s.output.log_period_s) +
                            ") is not a whole number of simulation.dt_s steps");
  }
}

std::vector<GliderState> place_uavs(const Scenario& s) {
  const UavSpec& spec = s.uavs;
  const EnvironmentParams& env = s.environment;
  RandomStream rng(s.simulation.seed, "uavs.placement");
  std::vector<GliderState> placed;
  for (int i = 0; i < spec.count; ++i) {
    bool ok = false;
    for (int attempt = 0; attempt < kPlacementAttempts && !ok; ++attempt) {
      GliderState u;
      u.x_m = rng.uniform(spec.margin_m, env.width_m - spec.margin_m);
      u.y_m = rng.uniform(spec.margin_m, env.height_m - spec.margin_m);
      u.z_m = spec.z_m;
      u.heading_rad = rng.uniform(-kPi, kPi);
      ok = true;
      for (const GliderState& other : placed) {
        ok = ok && std::hypot(u.x_m - other.x_m, u.y_m - other.y_m) >= spec.min_spacing_m;
      }
      if (ok) placed.push_back(u);
    }
    if (!ok) {
      s.fail("uavs.min_spacing_m",
             "cannot place " + std::to_string(spec.count) + " UAVs " +
                 std::to_string(spec.min_spacing_m) + " m apart in the area (placed " +
                 std::to_string(placed.size()) + ")");
    }
  }
  return placed;
}

std::vector<Vec2> place_pois(const Scenario& s) {
  const EnvironmentParams& env = s.environment;
  RandomStream rng(s.poi_seed(), "pois");
  std::vector<Vec2> pois;
  pois.reserve(static_cast<std::size_t>(s.pois.count));
  for (int i = 0; i < s.pois.count; ++i) {
    const double x = rng.uniform(s.pois.margin_m, env.width_m - s.pois.margin_m);
    const double y = rng.uniform(s.pois.margin_m, env.height_m - s.pois.margin_m);
    pois.emplace_back(x, y);
  }
  return pois;
}

std::vector<thermals::truth::Thermal> generate_field_thermals(const Scenario& s) {
  using namespace thermals::truth;
  std::vector<Thermal> all = s.thermals.list;
  IdSource<ThermalId> ids;
  for (std::size_t i = 0; i < all.size(); ++i) ids.next();
  RandomStream rng(s.field_seed(), "thermals.generator");
  try {
    const std::vector<Thermal> made =
        generate_thermals(s.thermals.field, s.thermals.generator, all, rng, ids);
    all.insert(all.end(), made.begin(), made.end());
  } catch (const GenerationError& e) {
    s.fail(s.marks.count("thermals.min_separation_m") ? "thermals.min_separation_m"
                                                       : "thermals.count",
           e.what());
  }
  return all;
}

}  // namespace

SourceMark Scenario::mark_of(const std::string& key) const {
  for (std::string k = key;;) {
    if (const auto it = marks.find(k); it != marks.end()) return it->second;
    const auto dot = k.rfind('.');
    if (dot == std::string::npos) return SourceMark{};
    k.resize(dot);
  }
}

void Scenario::fail(const std::string& key, const std::string& message) const {
  throw ScenarioError(file, mark_of(key), key, message);
}

std::string settings_text(const std::vector<ScenarioSetting>& settings) {
  std::string out;
  for (const ScenarioSetting& k : settings) out += (out.empty() ? "" : ";") + k.key + "=" + k.value;
  return out;
}

std::vector<ScenarioSetting> parse_settings_text(const std::string& text) {
  std::vector<ScenarioSetting> out;
  std::vector<std::string> parts(1);
  int depth = 0;
  for (const char c : text) {
    depth += (c == '[' || c == '{') - (c == ']' || c == '}');
    if (c == ';' && depth == 0) {
      parts.emplace_back();
    } else {
      parts.back() += c;
    }
  }
  for (const std::string& part : parts) {
    if (part.empty() && parts.size() == 1) break;  // no settings
    const std::size_t eq = part.find('=');
    if (eq == std::string::npos || eq == 0) throw std::invalid_argument("settings: not key=value: " + part);
    out.push_back({part.substr(0, eq), part.substr(eq + 1)});
  }
  return out;
}

namespace {

[[noreturn]] void fail_setting(const ScenarioSetting& k, const std::string& key, const std::string& message) {
  throw ScenarioError("--set " + k.key + "=" + k.value, SourceMark{0, 0}, key, message);
}

/// Puts each setting's value at its key in the parsed tree (maps made as needed).
void apply_settings(YAML::Node& root, const std::vector<ScenarioSetting>& settings) {
  if (!settings.empty() && (!root.IsDefined() || root.IsNull())) root = YAML::Node(YAML::NodeType::Map);
  for (const ScenarioSetting& k : settings) {
    YAML::Node value;
    try {
      value = YAML::Load(k.value);
    } catch (const YAML::Exception& e) {
      fail_setting(k, k.key, "the value is not YAML: " + e.msg);
    }
    std::vector<std::string> parts;
    for (std::size_t from = 0;;) {
      const std::size_t dot = k.key.find('.', from);
      parts.push_back(k.key.substr(from, dot - from));
      if (dot == std::string::npos) break;
      from = dot + 1;
    }
    YAML::Node at = root;
    std::string path;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      if (parts[i].empty()) fail_setting(k, k.key, "an empty part in the key");
      path += (path.empty() ? "" : ".") + parts[i];
      YAML::Node next = at[parts[i]];
      if (!next.IsDefined() || next.IsNull()) next = YAML::Node(YAML::NodeType::Map);
      if (!next.IsMap()) fail_setting(k, path, "is not a mapping: no key can be set inside it");
      at[parts[i]] = next;
      at.reset(next);
    }
    if (parts.back().empty()) fail_setting(k, k.key, "an empty part in the key");
    at[parts.back()] = value;
  }
}

/// The setting an error about key is about, if any.
const ScenarioSetting* setting_of(const std::vector<ScenarioSetting>& settings, const std::string& key) {
  for (const ScenarioSetting& k : settings) {
    if (key == k.key || key.rfind(k.key + ".", 0) == 0 || key.rfind(k.key + "[", 0) == 0) return &k;
  }
  return nullptr;
}

Scenario parse_applied(const std::string& file, const std::string& text, const std::vector<ScenarioSetting>& settings);

}  // namespace

Scenario parse_scenario_text(const std::string& file, const std::string& text,
                             const std::vector<ScenarioSetting>& settings) {
  try {
    return parse_applied(file, text, settings);
  } catch (const ScenarioError& e) {
    if (const ScenarioSetting* k = setting_of(settings, e.key())) fail_setting(*k, e.key(), e.message());
    throw;
  }
}

namespace {

Scenario parse_applied(const std::string& file, const std::string& text, const std::vector<ScenarioSetting>& settings) {
  Scenario s;
  s.file = file;
  s.source_text = text;
  s.settings = settings;
  yaml::Document doc = yaml::parse(file, text);
  apply_settings(doc.root, settings);
  doc.marks = &s.marks;
  if (!doc.root.IsDefined() || doc.root.IsNull()) {
    throw ScenarioError(file, SourceMark{}, "(document)",
                        "the scenario is empty: expected a mapping with sections such as "
                        "simulation, uavs and pois");
  }
  Map root(doc, doc.root, "", SourceMark{});
  read_simulation(root.map("simulation"), s.simulation);
  read_environment(root.map("environment"), s.environment);
  read_uavs(root.map("uavs"), s.environment, s.uavs, s.glider);
  read_autopilot(root.map("autopilot"), s.glider, s.autopilot);
  read_pois(root.map("pois"), s.environment, s.pois);
  read_separation(root.map("separation"), s.separation);
  read_planner(root.map("planner"), s.simulation.dt_s, s.planner);
  s.planner.local.exit_tolerance_m = s.autopilot.exit_altitude_tolerance_m;
  read_thermals(root.map("thermals"), s.environment, s.thermals);
  read_atmosphere(root.map("atmosphere"), s.atmosphere);
  s.thermals.field.wind = s.atmosphere.wind;
  read_detection(root.map("detection"), s.thermals.field.draw.lifetime_s, s.detection);
  s.planner.local.drift_sigma_mps = s.detection.manager.drift_sigma_mps;
  read_sensors(root.map("sensors"), s.simulation.dt_s, s.sensors);
  read_deconfliction(root.map("deconfliction"), s.simulation.dt_s, s.deconfliction);
  read_output(root.map("output"), s.simulation.dt_s, s.output);
  read_sweep(root.map("sweep"), s.sweep);
  check_defaults_fit_dt(s, root);
  root.finish();
  return s;
}

}  // namespace

Scenario parse_scenario_file(const std::string& path, const std::vector<ScenarioSetting>& settings) {
  std::string text;
  yaml::load(path, &text);  // reports unreadable files and syntax errors
  return parse_scenario_text(path, text, settings);
}

Scenario resolve_scenario(Scenario s, const ScenarioOverrides& overrides) {
  if (overrides.seed) s.simulation.seed = *overrides.seed;
  if (overrides.uav_count) {
    const int n = *overrides.uav_count;
    if (n < 1 || n > kMaxUavs) {
      throw ScenarioError(s.file, s.mark_of("uavs"), "--uavs",
                          "must be between 1 and " + std::to_string(kMaxUavs) + " (got " +
                              std::to_string(n) + ")");
    }
    if (!s.uavs.list.empty() && static_cast<std::size_t>(n) > s.uavs.list.size()) {
      throw ScenarioError(s.file, s.mark_of("uavs.list"), "--uavs",
                          "asks for " + std::to_string(n) + " UAVs but uavs.list has " +
                              std::to_string(s.uavs.list.size()));
    }
    if (!s.uavs.list.empty()) s.uavs.list.resize(static_cast<std::size_t>(n));
    s.uavs.count = n;
  }
  s.uav_starts = s.uavs.list.empty() ? place_uavs(s) : s.uavs.list;
  s.poi_positions = s.pois.list.empty() ? place_pois(s) : s.pois.list;
  s.initial_thermals = generate_field_thermals(s);
  return s;
}

Scenario load_scenario(const std::string& path, const ScenarioOverrides& overrides) {
  return resolve_scenario(parse_scenario_file(path), overrides);
}

}  // namespace soarsim::sim
