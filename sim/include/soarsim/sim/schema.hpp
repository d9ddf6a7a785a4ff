#pragma once
/// @file
/// The run file's layout as data, built from the records' field lists
/// (record.hpp): what `soarsim schema` prints, what README's run-file table is
/// checked against, and what the digest reads to leave wall-clock values out.

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "soarsim/sim/record.hpp"

namespace soarsim::sim {

/// How an object of the file holds its fields.
enum class Layout : std::uint8_t {
  table,       ///< a compound dataset, one row per record
  arrays,      ///< a group of 1-D datasets, one per field
  attributes,  ///< attributes of a group, one per field
};
std::string_view to_string(Layout layout);

/// One object of a file: where it is, what it holds.
struct ObjectSchema {
  std::string path;  ///< "/events/poi_visited"; "<id>" stands for a UAV's number
  Layout layout = Layout::table;
  std::string meaning;
  std::vector<FieldInfo> fields;
};

/// Every object of a run file, in the order the README lists them.
const std::vector<ObjectSchema>& run_file_schema();

/// The field called name of the object at path (a file's real path: numbered
/// groups match "<id>"), or nullptr if the schema has none.
const FieldInfo* find_field(const std::vector<ObjectSchema>& schema, const std::string& path,
                            std::string_view name);

/// README's table: one row per object, its fields with units, meanings and enum values.
std::string to_markdown(const std::vector<ObjectSchema>& schema);
/// One block per object, one line per field (name, storage, unit, meaning).
std::string to_text(const std::vector<ObjectSchema>& schema);
/// The schema as JSON: a list of {path, layout, meaning, fields: [{name, unit,
/// meaning, storage, wall_clock, provenance, values}]}.
nlohmann::json to_json(const std::vector<ObjectSchema>& schema);

}  // namespace soarsim::sim
