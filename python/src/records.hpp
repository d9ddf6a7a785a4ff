#pragma once
// Typed records (sim/record.hpp) as NumPy structured arrays: one field per
// record field, in the field list's order and with its name, so that Python
// sees the run file's own schema and not a second one. Each array is filled
// once, from the records, and then owned by Python.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "soarsim/sim/record.hpp"

namespace soarsim::python {

namespace py = pybind11;

/// The NumPy type code of a storage ("<f8", "<i8", "<u8", "i1").
const char* numpy_format(sim::Storage storage);
/// The structured dtype of a field list (packed, in order).
py::dtype dtype_of(const std::vector<sim::FieldInfo>& fields);

/// The bytes of one field's value as its storage holds it.
template <class M>
void put_cell(unsigned char* at, sim::Storage storage, const M& value) {
  const double v = sim::cell_value(value);
  switch (storage) {
    case sim::Storage::f64: std::memcpy(at, &v, 8); break;
    case sim::Storage::u64: {
      std::uint64_t u = 0;
      if constexpr (std::is_same_v<M, std::uint64_t>) u = value; else u = static_cast<std::uint64_t>(v);
      std::memcpy(at, &u, 8);
      break;
    }
    case sim::Storage::i8: *reinterpret_cast<std::int8_t*>(at) = static_cast<std::int8_t>(v); break;
    default: {
      const auto i = static_cast<std::int64_t>(v);
      std::memcpy(at, &i, 8);
    }
  }
}

/// Writes records into out, a structured array of dtype_of(R's fields) with
/// as many rows. @pre out.size() == records.size()
template <class R>
void fill_structured(py::array& out, const std::vector<R>& records) {
  // data(), not mutable_data(): arrays handed to Python read-only are refreshed too.
  auto* base = static_cast<unsigned char*>(const_cast<void*>(out.data()));
  const auto item = static_cast<std::size_t>(out.itemsize());
  for (std::size_t r = 0; r < records.size(); ++r) {
    unsigned char* at = base + r * item;
    sim::for_each_field<R>([&](const auto& f) {
      put_cell(at, f.info.storage, f.of(records[r]));
      at += f.info.storage == sim::Storage::i8 ? 1 : 8;
    });
  }
}

/// records as a structured array (one copy).
template <class R>
py::array structured_array(const std::vector<R>& records) {
  py::array out(dtype_of(sim::field_infos<R>()), std::vector<py::ssize_t>{static_cast<py::ssize_t>(records.size())});
  fill_structured(out, records);
  return out;
}

/// A record's fields as a dict (enums by name, strings as str).
template <class R>
py::dict record_dict(const R& record) {
  py::dict out;
  sim::for_each_value(record, [&](const sim::FieldInfo& f, const auto& v) {
    using M = std::decay_t<decltype(v)>;
    const py::str key(std::string(f.name));
    if constexpr (std::is_same_v<M, std::string>) {
      out[key] = v;
    } else if constexpr (std::is_enum_v<M>) {
      out[key] = std::string(name_of(v));
    } else if constexpr (std::is_same_v<M, bool>) {
      out[key] = v;
    } else if constexpr (std::is_same_v<M, double>) {
      out[key] = v;
    } else if constexpr (std::is_same_v<M, std::uint64_t>) {
      out[key] = v;
    } else {
      out[key] = static_cast<std::int64_t>(sim::cell_value(v));
    }
  });
  return out;
}

/// JSON as Python objects (null as None).
py::object to_python(const nlohmann::json& j);

/// A field list as Python: [{name, unit, meaning, storage, values}].
py::list fields_description(const std::vector<sim::FieldInfo>& fields);

}  // namespace soarsim::python
