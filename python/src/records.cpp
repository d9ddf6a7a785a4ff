#include "records.hpp"

#include <stdexcept>

namespace soarsim::python {

const char* numpy_format(sim::Storage storage) {
  switch (storage) {
    case sim::Storage::f64: return "<f8";
    case sim::Storage::i64: return "<i8";
    case sim::Storage::u64: return "<u8";
    case sim::Storage::i8: return "i1";
    case sim::Storage::text: break;
  }
  throw std::logic_error("a text field has no place in an array");
}

py::dtype dtype_of(const std::vector<sim::FieldInfo>& fields) {
  py::list names, formats;
  for (const sim::FieldInfo& f : fields) {
    names.append(std::string(f.name));
    formats.append(numpy_format(f.storage));
  }
  py::dict spec;
  spec["names"] = names;
  spec["formats"] = formats;
  return py::dtype::from_args(spec);
}

py::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list out;
      for (const auto& v : j) out.append(to_python(v));
      return std::move(out);
    }
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (const auto& [k, v] : j.items()) out[py::str(k)] = to_python(v);
      return std::move(out);
    }
    default: return py::none();
  }
}

py::list fields_description(const std::vector<sim::FieldInfo>& fields) {
  py::list out;
  for (const sim::FieldInfo& f : fields) {
    py::dict d;
    d["name"] = std::string(f.name);
    d["unit"] = std::string(f.unit);
    d["meaning"] = std::string(f.meaning);
    d["storage"] = std::string(sim::to_string(f.storage));
    d["wall_clock"] = f.wall_clock;  // differs between runs of one seed
    d["provenance"] = f.provenance;
    py::list values;
    for (const std::string_view v : f.enum_names) values.append(std::string(v));
    d["values"] = values;
    out.append(d);
  }
  return out;
}

}  // namespace soarsim::python
