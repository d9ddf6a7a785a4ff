#include "soarsim/sim/scenario_schema.hpp"

#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <tuple>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "soarsim/common/enum_names.hpp"
#include "soarsim/common/param.hpp"
#include "soarsim/sim/scenario.hpp"

namespace soarsim::sim {
namespace {

// ---- Describing a params table ----

/// 6 significant digits, exponents without padding ("1e7", "0.0035").
std::string number_text(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  std::string t = s.str();
  if (const auto e = t.find('e'); e != std::string::npos) {
    std::size_t i = e + 1;
    if (i < t.size() && t[i] == '+') t.erase(i, 1);
    if (i < t.size() && t[i] == '-') ++i;
    while (i + 1 < t.size() && t[i] == '0') t.erase(i, 1);
  }
  return t;
}

std::string range_text(const ParamRange& r) {
  if (r.min && r.max) {
    return std::string(r.min_inclusive ? "[" : "(") + number_text(*r.min) + ", " +
           number_text(*r.max) + (r.max_inclusive ? "]" : ")");
  }
  if (r.min) return std::string(r.min_inclusive ? ">= " : "> ") + number_text(*r.min);
  if (r.max) return std::string(r.max_inclusive ? "<= " : "< ") + number_text(*r.max);
  return "any";
}

template <class M>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};

template <class E>
std::string names_text() {
  std::string out;
  for (const std::string_view n : enum_names(E{})) out += (out.empty() ? "`" : ", `") + std::string(n) + "`";
  return out;
}

/// Type, default and range of a member of type M holding value.
template <class M>
void describe_value(const M& value, const ParamRange& range, KeyDoc& doc) {
  if constexpr (std::is_same_v<M, double>) {
    doc.type = "number";
    doc.default_value = number_text(value);
    doc.range = range_text(range);
  } else if constexpr (std::is_same_v<M, int> || std::is_same_v<M, std::uint64_t>) {
    doc.type = "integer";
    doc.default_value = std::to_string(value);
    doc.range = range_text(range);
  } else if constexpr (std::is_same_v<M, bool>) {
    doc.type = "bool";
    doc.default_value = value ? "true" : "false";
  } else if constexpr (std::is_enum_v<M>) {
    doc.type = "name";
    doc.default_value = "`" + std::string(name_of(value)) + "`";
    doc.range = names_text<M>();
  } else if constexpr (IsOptional<M>::value) {
    describe_value(value.value_or(typename M::value_type{}), range, doc);
    doc.default_value = value ? doc.default_value : "none";
  } else {
    doc.type = "number or [min, max]";
    doc.default_value = value.min == value.max ? number_text(value.min)
                                               : "[" + number_text(value.min) + ", " +
                                                     number_text(value.max) + "]";
    doc.range = range_text(range);
  }
}

template <class S>
void describe(const S& params, const std::string& prefix, std::vector<KeyDoc>& out);

template <class S, class M>
void describe_entry(const S& params, const std::string& prefix, const Param<S, M>& p,
                    std::vector<KeyDoc>& out) {
  KeyDoc doc;
  doc.key = prefix + std::string(p.info.key);
  doc.unit = std::string(p.info.unit);
  doc.meaning = std::string(p.info.meaning);
  describe_value(params.*p.member, p.info.range, doc);
  out.push_back(doc);
}
template <class S, class M>
void describe_entry(const S& params, const std::string& prefix, const Flatten<S, M>& f,
                    std::vector<KeyDoc>& out) {
  describe(params.*f.member, prefix, out);
}
template <class S, class M>
void describe_entry(const S& params, const std::string& prefix, const Group<S, M>& g,
                    std::vector<KeyDoc>& out) {
  describe(params.*g.member, prefix + std::string(g.key) + ".", out);
}

template <class S>
void describe(const S& params, const std::string& prefix, std::vector<KeyDoc>& out) {
  std::apply([&](const auto&... entry) { (describe_entry(params, prefix, entry, out), ...); },
             S::params());
}

/// A section's tabled keys (from the default scenario's values), then hand-written ones.
template <class... S>
std::vector<KeyDoc> keys(const std::string& section, std::vector<KeyDoc> before,
                         std::vector<KeyDoc> after, const S&... params) {
  std::vector<KeyDoc> out;
  for (KeyDoc& k : before) out.push_back(std::move(k));
  (describe(params, section + ".", out), ...);
  for (KeyDoc& k : after) out.push_back(std::move(k));
  return out;
}

// ---- The sections ----

/// The run, the area, the UAVs and their tasks.
void add_mission_sections(const Scenario& s, std::vector<SectionDoc>& out) {
  out.push_back({"simulation", "",
                 keys("simulation", {}, {}, s.simulation),
                 "Periods elsewhere (`planner.period_s`, `planner.offset_s`, `output.log_period_s`)\n"
                 "must be whole numbers of `dt_s` steps.\n"});
  out.push_back({"environment", "",
                 keys("environment", {},
                      {{"environment.origin", "mapping", "none", "", "",
                        "`{latitude_deg, longitude_deg, altitude_m}` of the local origin, for "
                        "geodetic exports (the first two required)"}},
                      s.environment),
                 ""});
  out.push_back({"uavs",
                 "Either `count` (UAVs placed at random) or `list` (explicit starts), not both.\n",
                 keys("uavs", {},
                      {{"uavs.list", "list", "", "", "",
                        "`[{x_m, y_m, z_m, heading_rad}, ...]`; `x_m` and `y_m` required and "
                        "inside the area, `z_m` defaults to `uavs.z_m`, `heading_rad` to 0"}},
                      s.glider, s.uavs),
                 "Placement that cannot succeed (say 200 UAVs 400 m apart in 2 km x 2 km) is an\n"
                 "error naming `uavs.min_spacing_m`, found after a bounded number of attempts.\n"});
  out.push_back({"autopilot", "", keys("autopilot", {}, {}, s.autopilot), ""});
  out.push_back({"pois",
                 "Either `count` (drawn uniformly, at least `margin_m` from the edges, stream `pois`)\n"
                 "or `list`, not both.\n",
                 keys("pois", {},
                      {{"pois.list", "list", "", "", "",
                        "`[{x_m, y_m}, ...]`, both required, inside the area"}},
                      s.pois),
                 ""});
  out.push_back({"separation", "", keys("separation", {}, {}, s.separation), ""});
}

/// What the detectors read (sim/altimeter.hpp).
void add_sensors_section(const Scenario& s, std::vector<SectionDoc>& out) {
  out.push_back(
      {"sensors",
       "What the Thermal Detectors read (`sim/altimeter.hpp`). Off by default, as in the paper,\n"
       "where Algorithm 1 reads the true altitude at every step.\n",
       keys("sensors", {}, {}, s.sensors),
       "With `barometer.enabled`, each UAV's detector gets one sample every `sample_period_s`:\n"
       "its true altitude through a first-order lag (`lag_s`), plus white noise\n"
       "(`noise_sigma_m`), rounded to `quantum_m`, with its true position at that time. The\n"
       "autopilots, planners and logs keep the true altitude. A flight recorder's values are\n"
       "about `{noise_sigma_m: 0.5, quantum_m: 1, lag_s: 1, sample_period_s: 1}` (to 4 s).\n"});
}

/// Planning, the air, detection, deconfliction and what is written.
SectionDoc sweep_section(const Scenario& s) {
  return SectionDoc{"sweep", "What `soarsim sweep FILE` runs without options (`--uavs`, `--runs`, `--set` override it).\n",
       keys("sweep",
            {{"sweep.uavs", "list", "the scenario's UAV count", "", "",
              "UAV counts, each from 1 to 1000"},
             {"sweep.set", "mapping", "none", "", "",
              "a grid: `{dotted.key: [v1, v2, ...]}`, every value read as that key of the file would be; "
              "the Cartesian product of all keys is swept (a list value, such as a range, is one element: "
              "`[[80, 100], 150]`)"}},
            {}, s.sweep),
       "Run r of every UAV count and every grid point gets the seed\n"
       "`stream_key(simulation.seed, \"sweep.run\", r)` (common random numbers: with\n"
       "`pois.seed` and `thermals.seed` fixed, run r puts the UAVs at the same draw whatever\n"
       "their number, so grid points and UAV counts are paired comparisons), and its file is\n"
       "`uavs<N>_run<rrrr>.h5` in the output folder (`p<ppp>_uavs<N>_run<rrrr>.h5` for grid\n"
       "point p, in the order of the product, the last key fastest).\n"};
}

void add_model_sections(const Scenario& s, std::vector<SectionDoc>& out) {
  out.push_back({"planner",
                 "The cooperative planning blocks (paper §III; `planner/local_path_planner.hpp`,\n"
                 "`point_assigner.hpp`, `thermal_access.hpp`, `cooperative_planner.hpp`).\n",
                 keys("planner", {}, {}, s.planner), ""});
  out.push_back(
      {"thermals",
       "The true thermal field (paper §IV-A; `thermals/truth/field.hpp`). Defaults are the\n"
       "paper's generated wind map. `radius_m`, `peak_mps`, `max_altitude_m` and\n"
       "`initial_age_s` take a number or `[min, max]`, drawn uniformly.\n",
       keys("thermals",
            {{"thermals.still_air", "bool", "false", "", "",
              "turns thermals, noise and births off (the section's other keys may turn parts "
              "back on)"}},
            {{"thermals.list", "list", "", "", "",
              "explicit thermals: `[{x_m, y_m, peak_mps, radius_m, max_altitude_m, lifetime_s, "
              "drift_x_mps, drift_y_mps, birth_s}]`; the first six required; drift 0 and "
              "`birth_s` 0 by default; a later `birth_s` is a birth during the mission"}},
            s.thermals),
       "Explicit thermals take ids 0, 1, ...; generated ones follow, then births: an id is\n"
       "never reused. Generated thermals keep `min_separation_m` from each other and from\n"
       "the explicit ones alive at the start; more than fit (the hexagonal packing bound)\n"
       "or more than random placement manages in a bounded number of attempts is an error\n"
       "naming `thermals.min_separation_m` (or `thermals.count`), never an endless loop. A\n"
       "birth with no room is skipped (logged as `thermal_birth_skipped`).\n"});
  out.push_back(
      {"atmosphere",
       "The horizontal wind (`thermals/truth/wind.hpp`), beyond the paper, which has none: a\n"
       "mean wind that may vary with height and an optional seeded gust field. Calm by default.\n",
       keys("atmosphere", {}, {}, s.atmosphere),
       "The glider flies in the air mass: its ground velocity is its air velocity plus the\n"
       "wind at its position. Gusts are value noise on a lattice of `length_scale_m` and\n"
       "`time_scale_s`, carried with the mean wind at `reference_height_m`, exactly\n"
       "N(0, `std_mps`^2) per component everywhere, from the stream\n"
       "\"atmosphere.turbulence\" of the field's seed (`thermals.seed`, else the run's).\n"});
  out.push_back(
      {"detection",
       "Thermal detection and identification (paper §IV-B, C; `thermals/detector.hpp`,\n"
       "`planner/thermal_manager.hpp`).\n",
       keys("detection", {}, {}, s.detection),
       "`h_threshold_m`, measured (3 h of flight per value, no thermals): at Table I noise\n"
       "(0.3 m/s) even 0.05 m gives no false detection, because the UAV's own 1.11 m/s sink\n"
       "is 3.7 noise deviations; at 0.6 m/s noise 0.5 m gives 19, 1 m none; at 0.9 m/s 1 m\n"
       "gives 31, 2 m gives 1. 2 m keeps that margin and still detects every pass within\n"
       "0.4 R of a Table I thermal's centre (`results/detection_quality.md`).\n"});
  add_sensors_section(s, out);
  out.push_back(
      {"deconfliction",
       "Conflict detection and resolution (paper §V; `planner/conflict.hpp`,\n"
       "`planner/deconfliction.hpp`). The RRT's keys (from `strategy` on) are the same in a\n"
       "conflict case's `planner` section.\n",
       keys("deconfliction", {}, {}, s.deconfliction),
       "UAVs circling in a thermal, holding or already flying a maneuver are obstacles;\n"
       "those in transit are replanned (if that fails, the holders and maneuvering ones\n"
       "too). Control durations are whole engine steps, so the autopilot flies the plan\n"
       "exactly.\n"});
  out.push_back({"output", "", keys("output", {}, {}, s.output), ""});
  out.push_back(sweep_section(s));
}

std::vector<SectionDoc> build_schema() {
  const Scenario defaults;
  std::vector<SectionDoc> out;
  add_mission_sections(defaults, out);
  add_model_sections(defaults, out);
  return out;
}

}  // namespace

const std::vector<SectionDoc>& scenario_schema() {
  static const std::vector<SectionDoc> schema = build_schema();
  return schema;
}

std::string scenario_schema_markdown(const std::vector<SectionDoc>& schema) {
  std::ostringstream out;
  for (std::size_t i = 0; i < schema.size(); ++i) {
    const SectionDoc& section = schema[i];
    out << (i > 0 ? "\n" : "") << "## " << section.name << "\n";
    if (!section.intro.empty()) out << section.intro << "\n";
    out << "| key | type | default | unit | range | meaning |\n|---|---|---|---|---|---|\n";
    for (const KeyDoc& k : section.keys) {
      out << "| `" << k.key << "` | " << k.type << " | " << k.default_value << " | "
          << k.unit << " | " << k.range << " | " << k.meaning << " |\n";
    }
    if (!section.notes.empty()) out << "\n" << section.notes;
  }
  return out.str();
}

std::string scenario_schema_text(const std::vector<SectionDoc>& schema) {
  std::ostringstream out;
  for (const SectionDoc& section : schema) {
    for (const KeyDoc& k : section.keys) {
      char line[256];
      std::snprintf(line, sizeof line, "%-44s %-8s %-12s %-5s %-18s ", k.key.c_str(),
                    k.type.c_str(), k.default_value.c_str(), k.unit.c_str(), k.range.c_str());
      out << line << k.meaning << "\n";
    }
  }
  return out.str();
}

nlohmann::json scenario_schema_json(const std::vector<SectionDoc>& schema) {
  nlohmann::json out = nlohmann::json::array();
  for (const SectionDoc& section : schema) {
    nlohmann::json keys = nlohmann::json::array();
    for (const KeyDoc& k : section.keys) {
      keys.push_back({{"key", k.key}, {"type", k.type}, {"default", k.default_value},
                      {"unit", k.unit}, {"range", k.range}, {"meaning", k.meaning}});
    }
    out.push_back({{"section", section.name}, {"keys", keys}});
  }
  return out;
}

}  // namespace soarsim::sim
