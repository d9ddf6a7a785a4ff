#pragma once
// Typed records (record.hpp) to and from HDF5, by their field lists (private
// to sim/). Tables are compound datasets (one row per record; numbers as f64 or
// i64, enums as i64 with a "<field>_values" attribute); arrays are one 1-D
// dataset per field; attributes are one attribute per field (enums by name).

#include <hdf5.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "hdf5_file.hpp"
#include "soarsim/common/enum_names.hpp"
#include "soarsim/sim/record.hpp"

namespace soarsim::sim {

/// Writes records as the compound dataset `name` of group.
template <class R>
void write_record_table(const h5::Group& group, const std::string& name, const std::vector<R>& records) {
  std::vector<h5::Group::Field> columns;
  for_each_field<R>([&](const auto& f) {
    columns.push_back({std::string(f.info.name), f.info.storage != Storage::f64});
  });
  std::vector<double> values;
  values.reserve(records.size() * columns.size());
  for (const R& r : records) {
    for_each_value(r, [&](const FieldInfo&, const auto& v) { values.push_back(cell_value(v)); });
  }
  group.write_table(name, columns, values);
  for_each_field<R>([&](const auto& f) {
    if (!f.info.enum_names.empty()) {
      group.dataset_attribute(name, std::string(f.info.name) + "_values",
                              enum_values_text(f.info.enum_names));
    }
  });
}

/// Writes records as one 1-D dataset per field in group.
template <class R>
void write_record_arrays(const h5::Group& group, const std::vector<R>& records) {
  for_each_field<R>([&](const auto& f) {
    const std::string name(f.info.name);
    if (f.info.storage == Storage::f64) {
      std::vector<double> column;
      for (const R& r : records) column.push_back(cell_value(f.of(r)));
      group.write(name, column);
    } else if (f.info.storage == Storage::i8) {
      std::vector<std::int8_t> column;
      for (const R& r : records) column.push_back(static_cast<std::int8_t>(cell_value(f.of(r))));
      group.write(name, column);
    } else {
      std::vector<std::int64_t> column;
      for (const R& r : records) column.push_back(static_cast<std::int64_t>(cell_value(f.of(r))));
      group.write(name, column);
    }
    if (!f.info.enum_names.empty()) group.attribute(name + "_values", enum_values_text(f.info.enum_names));
  });
}

/// Writes one record as attributes of group.
template <class R>
void write_record_attributes(const h5::Group& group, const R& record) {
  for_each_value(record, [&](const FieldInfo& f, const auto& v) {
    using M = std::decay_t<decltype(v)>;
    const std::string name(f.name);
    if constexpr (std::is_same_v<M, std::string>) {
      group.attribute(name, v);
    } else if constexpr (std::is_enum_v<M>) {
      group.attribute(name, std::string(name_of(v)));
    } else if constexpr (std::is_same_v<M, std::uint64_t>) {
      group.attribute(name, v);
    } else if constexpr (std::is_same_v<M, double>) {
      group.attribute(name, v);
    } else {
      group.attribute(name, static_cast<std::int64_t>(cell_value(v)));
    }
  });
}

namespace detail {

std::optional<std::string> read_string_attribute(hid_t file, const char* object, const char* name);
std::optional<double> read_double_attribute(hid_t file, const char* object, const char* name);
std::optional<std::uint64_t> read_u64_attribute(hid_t file, const char* object, const char* name);

}  // namespace detail

/// Reads the attributes of object (a path in file) into a record; none if any
/// field is missing or unreadable (an enum by a name it does not know).
template <class R>
std::optional<R> read_record_attributes(hid_t file, const char* object) {
  R record;
  bool ok = true;
  for_each_field<R>([&](const auto& f) {
    auto& v = f.of(record);
    using M = std::decay_t<decltype(v)>;
    const std::string name(f.info.name);
    if constexpr (std::is_same_v<M, std::string>) {
      const auto s = detail::read_string_attribute(file, object, name.c_str());
      ok = ok && s.has_value();
      if (s) v = *s;
    } else if constexpr (std::is_enum_v<M>) {
      const auto s = detail::read_string_attribute(file, object, name.c_str());
      const std::optional<M> e = s ? enum_from_name<M>(*s) : std::nullopt;
      ok = ok && e.has_value();
      if (e) v = *e;
    } else if constexpr (std::is_same_v<M, std::uint64_t>) {
      const auto u = detail::read_u64_attribute(file, object, name.c_str());  // all 64 bits
      ok = ok && u.has_value();
      if (u) v = *u;
    } else {
      const auto d = detail::read_double_attribute(file, object, name.c_str());
      ok = ok && d.has_value();
      if (d) {
        if constexpr (std::is_same_v<M, bool>) {
          v = *d != 0.0;
        } else if constexpr (StrongId<M>) {
          v = M{static_cast<std::int64_t>(*d)};
        } else {
          v = static_cast<M>(*d);
        }
      }
    }
  });
  if (!ok) return std::nullopt;
  return record;
}

/// A member set from the number a table cell or array holds (cell_value's inverse).
template <class M>
void assign_cell(M& member, double value) {
  if constexpr (StrongId<M>) {
    member = M{static_cast<std::int64_t>(value)};
  } else if constexpr (std::is_same_v<M, bool>) {
    member = value != 0.0;
  } else if constexpr (std::is_enum_v<M>) {
    member = static_cast<M>(static_cast<std::underlying_type_t<M>>(value));
  } else {
    static_assert(std::is_arithmetic_v<M>, "a table cell is numeric");
    member = static_cast<M>(value);
  }
}

/// Reads the compound dataset at path (written by write_record_table) into records.
/// @throws std::runtime_error naming path if it is missing or lacks a field
template <class R>
std::vector<R> read_record_table(hid_t file, const std::string& path) {
  std::vector<std::string> names;
  for_each_field<R>([&](const auto& f) { names.emplace_back(f.info.name); });
  const std::vector<double> values = h5::read_table(file, path, names);
  std::vector<R> records(names.empty() ? 0 : values.size() / names.size());
  for (std::size_t r = 0; r < records.size(); ++r) {
    std::size_t column = 0;
    for_each_field<R>([&](const auto& f) { assign_cell(f.of(records[r]), values[r * names.size() + column++]); });
  }
  return records;
}

/// Reads a group of 1-D datasets (written by write_record_arrays) into records.
/// @throws std::runtime_error naming the dataset if one is missing or the lengths differ
template <class R>
std::vector<R> read_record_arrays(hid_t file, const std::string& group) {
  std::vector<R> records;
  bool first = true;
  for_each_field<R>([&](const auto& f) {
    const std::string path = group + "/" + std::string(f.info.name);
    const std::vector<double> column = h5::read_column(file, path);
    if (first) records.resize(column.size());
    first = false;
    if (column.size() != records.size()) throw std::runtime_error(path + ": not as long as the group's other datasets");
    for (std::size_t r = 0; r < records.size(); ++r) assign_cell(f.of(records[r]), column[r]);
  });
  return records;
}

}  // namespace soarsim::sim
