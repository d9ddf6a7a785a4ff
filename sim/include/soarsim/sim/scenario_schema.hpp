#pragma once
/// @file
/// Every key a scenario file takes, as data built from the params structs'
/// tables (common/param.hpp): what `soarsim schema --scenario` prints and what
/// scenarios/README.md's key tables are checked against. Keys a table cannot
/// describe (lists, nested mappings with required keys) are written here once,
/// beside the sections' notes.

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace soarsim::sim {

/// One key: what the schema prints of it.
struct KeyDoc {
  std::string key;            ///< "uavs.airspeed_mps"
  std::string type;           ///< number, integer, bool, name, list, mapping, ...
  std::string default_value;  ///< as written in a file ("13.89", "`fixed_rate`", "none")
  std::string unit;
  std::string range;          ///< "(0, 100]", ">= 0", the names of an enum's values
  std::string meaning;
};

/// One section of a scenario file.
struct SectionDoc {
  std::string name;
  std::string intro;  ///< markdown, printed before the keys ("" for none)
  std::vector<KeyDoc> keys;
  std::string notes;  ///< markdown, printed after the keys
};

/// Every section of a scenario file, in the order the reader reads them.
const std::vector<SectionDoc>& scenario_schema();

/// The key tables of scenarios/README.md (between its schema markers).
std::string scenario_schema_markdown(const std::vector<SectionDoc>& schema);
/// One line per key: key, type, default, unit, range, meaning.
std::string scenario_schema_text(const std::vector<SectionDoc>& schema);
nlohmann::json scenario_schema_json(const std::vector<SectionDoc>& schema);

}  // namespace soarsim::sim
