#include "soarsim/sim/schema.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "soarsim/sim/profile.hpp"
#include "soarsim/sim/run_log.hpp"
#include "soarsim/sim/run_meta.hpp"
#include "soarsim/sim/summary.hpp"

namespace soarsim::sim {
namespace {

template <class R>
ObjectSchema object_of(std::string path, Layout layout, std::string_view meaning = R::info.meaning) {
  return ObjectSchema{std::move(path), layout, std::string(meaning), field_infos<R>()};
}

ObjectSchema meta_schema() {
  ObjectSchema meta = object_of<RunMeta>("/meta", Layout::attributes);
  for (FieldInfo f : field_infos<OriginMeta>()) {
    f.meaning = f.name == "origin_latitude_deg" ? "with environment.origin: where (0, 0) is, WGS-84"
                                                : f.meaning;
    meta.fields.push_back(f);
  }
  for (const FieldInfo& f : field_infos<SettingsMeta>()) meta.fields.push_back(f);
  return meta;
}

ObjectSchema profile_schema() {
  ObjectSchema p = object_of<StageProfile>("/profile", Layout::attributes);
  for (FieldInfo& f : p.fields) f.wall_clock = true;
  for (std::size_t i = 0; i < kStageCount; ++i) {
    p.fields.push_back(FieldInfo{StageProfile::kSecondsNames[i], "s", "wall time in this stage",
                                 Storage::f64, true, false, {}});
  }
  return p;
}

std::vector<ObjectSchema> build_run_file_schema() {
  std::vector<ObjectSchema> s;
  s.push_back(meta_schema());
  s.push_back(object_of<TrackSample>("/uavs/<id>", Layout::arrays));
  s.push_back(object_of<PoiRecord>("/pois", Layout::arrays));
  EventLog{}.for_each([&](const auto& table) {
    using R = typename std::decay_t<decltype(table)>::value_type;
    s.push_back(object_of<R>("/events/" + std::string(R::info.name), Layout::table));
  });
  s.push_back(object_of<ThermalRecord>("/thermals/all", Layout::table));
  s.push_back(object_of<ThermalTrackSample>("/thermals/track", Layout::table));
  s.push_back(object_of<RunSummary>("/summary", Layout::attributes));
  s.push_back(object_of<UavSummary>("/summary/per_uav", Layout::table));
  s.push_back(profile_schema());
  return s;
}

/// "/uavs/3" -> "/uavs/<id>": numbered path segments match the schema's <id>.
std::string schema_path_of(const std::string& path) {
  std::string out;
  std::size_t i = 0;
  while (i < path.size()) {
    const std::size_t next = path.find('/', i + 1);
    const std::string segment = path.substr(i, next == std::string::npos ? std::string::npos : next - i);
    const bool number = segment.size() > 1 &&
                        std::all_of(segment.begin() + 1, segment.end(),
                                    [](unsigned char c) { return std::isdigit(c) != 0; });
    out += number ? "/<id>" : segment;
    if (next == std::string::npos) break;
    i = next;
  }
  return out;
}

std::string field_markdown(const FieldInfo& f) {
  std::string text = "`" + std::string(f.name) + "`";
  if (!f.unit.empty()) text += " (" + std::string(f.unit) + ")";
  if (!f.meaning.empty()) text += " " + std::string(f.meaning);
  if (!f.enum_names.empty()) {
    text += " {";
    for (std::size_t i = 0; i < f.enum_names.size(); ++i) {
      text += (i > 0 ? ", " : "") + std::to_string(i) + " " + std::string(f.enum_names[i]);
    }
    text += "}";
  }
  if (f.wall_clock) text += ", wall clock";
  if (f.provenance) text += ", provenance";
  return text;
}

}  // namespace

std::string_view to_string(Layout layout) {
  switch (layout) {
    case Layout::table: return "table";
    case Layout::arrays: return "arrays";
    case Layout::attributes: return "attributes";
  }
  return "?";
}

const std::vector<ObjectSchema>& run_file_schema() {
  static const std::vector<ObjectSchema> schema = build_run_file_schema();
  return schema;
}

const FieldInfo* find_field(const std::vector<ObjectSchema>& schema, const std::string& path,
                            std::string_view name) {
  const std::string wanted = schema_path_of(path);
  for (const ObjectSchema& o : schema) {
    if (o.path != wanted) continue;
    for (const FieldInfo& f : o.fields) {
      if (f.name == name) return &f;
    }
  }
  return nullptr;
}

std::string to_markdown(const std::vector<ObjectSchema>& schema) {
  std::ostringstream out;
  out << "| path | layout | content |\n|---|---|---|\n";
  for (const ObjectSchema& o : schema) {
    out << "| `" << o.path << "` | " << to_string(o.layout) << " | " << o.meaning << ": ";
    for (std::size_t i = 0; i < o.fields.size(); ++i) {
      out << (i > 0 ? "; " : "") << field_markdown(o.fields[i]);
    }
    out << " |\n";
  }
  return out.str();
}

std::string to_text(const std::vector<ObjectSchema>& schema) {
  std::ostringstream out;
  for (const ObjectSchema& o : schema) {
    out << o.path << "  (" << to_string(o.layout) << ")  " << o.meaning << "\n";
    for (const FieldInfo& f : o.fields) {
      char line[160];
      std::snprintf(line, sizeof line, "  %-22s %-5s %-5s ", std::string(f.name).c_str(),
                    std::string(to_string(f.storage)).c_str(), std::string(f.unit).c_str());
      out << line << f.meaning;
      if (!f.enum_names.empty()) out << " [" << enum_values_text(f.enum_names) << "]";
      if (f.wall_clock) out << " (wall clock)";
      if (f.provenance) out << " (provenance)";
      out << "\n";
    }
  }
  return out.str();
}

nlohmann::json to_json(const std::vector<ObjectSchema>& schema) {
  nlohmann::json out = nlohmann::json::array();
  for (const ObjectSchema& o : schema) {
    nlohmann::json fields = nlohmann::json::array();
    for (const FieldInfo& f : o.fields) {
      nlohmann::json values = nlohmann::json::array();
      for (const std::string_view n : f.enum_names) values.push_back(std::string(n));
      fields.push_back({{"name", std::string(f.name)},
                        {"unit", std::string(f.unit)},
                        {"meaning", std::string(f.meaning)},
                        {"storage", std::string(to_string(f.storage))},
                        {"wall_clock", f.wall_clock},
                        {"provenance", f.provenance},
                        {"values", values}});
    }
    out.push_back({{"path", o.path},
                   {"layout", std::string(to_string(o.layout))},
                   {"meaning", o.meaning},
                   {"fields", fields}});
  }
  return out;
}

}  // namespace soarsim::sim
