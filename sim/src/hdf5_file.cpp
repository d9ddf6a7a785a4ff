#include "hdf5_file.hpp"

#include "soarsim/sim/run_output.hpp"

#include <cstring>
#include <stdexcept>

namespace soarsim::sim::h5 {
namespace {

void check(herr_t status, const char* what) {
  if (status < 0) throw std::runtime_error(std::string("HDF5: ") + what + " failed");
}

Handle creation_properties(hid_t cls) {
  Handle plist(H5Pcreate(cls), H5Pclose, "H5Pcreate");
  check(H5Pset_obj_track_times(plist.id(), 0), "H5Pset_obj_track_times");
  return plist;
}

Handle simple_space(std::span<const hsize_t> dims) {
  return Handle(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose,
                "H5Screate_simple");
}

void write_array(hid_t parent, const std::string& name, hid_t type, const void* data,
                 std::span<const hsize_t> dims) {
  const Handle space = simple_space(dims);
  const Handle dcpl = creation_properties(H5P_DATASET_CREATE);
  const Handle set(H5Dcreate2(parent, name.c_str(), type, space.id(), H5P_DEFAULT, dcpl.id(),
                              H5P_DEFAULT),
                   H5Dclose, "H5Dcreate2");
  hsize_t total = 1;
  for (hsize_t d : dims) total *= d;
  if (total > 0) check(H5Dwrite(set.id(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "H5Dwrite");
}

void write_scalar_attribute(hid_t parent, const std::string& name, hid_t type, const void* value) {
  const Handle space(H5Screate(H5S_SCALAR), H5Sclose, "H5Screate");
  if (H5Aexists(parent, name.c_str()) > 0) check(H5Adelete(parent, name.c_str()), "H5Adelete");
  const Handle attr(H5Acreate2(parent, name.c_str(), type, space.id(), H5P_DEFAULT, H5P_DEFAULT),
                    H5Aclose, "H5Acreate2");
  check(H5Awrite(attr.id(), type, value), "H5Awrite");
}

}  // namespace

Handle::Handle(hid_t id, Closer closer, const char* what) : id_(id), closer_(closer) {
  if (id < 0) throw std::runtime_error(std::string("HDF5: ") + what + " failed");
}

Handle::~Handle() {
  if (id_ >= 0 && closer_ != nullptr) closer_(id_);
}

Handle::Handle(Handle&& other) noexcept : id_(other.id_), closer_(other.closer_) {
  other.id_ = H5I_INVALID_HID;
}

Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    if (id_ >= 0 && closer_ != nullptr) closer_(id_);
    id_ = other.id_;
    closer_ = other.closer_;
    other.id_ = H5I_INVALID_HID;
  }
  return *this;
}

Group Group::group(const std::string& name) const {
  if (H5Lexists(id(), name.c_str(), H5P_DEFAULT) > 0) {
    return Group(Handle(H5Gopen2(id(), name.c_str(), H5P_DEFAULT), H5Gclose, "H5Gopen2"));
  }
  const Handle gcpl = creation_properties(H5P_GROUP_CREATE);
  return Group(Handle(H5Gcreate2(id(), name.c_str(), H5P_DEFAULT, gcpl.id(), H5P_DEFAULT),
                      H5Gclose, "H5Gcreate2"));
}

void Group::write(const std::string& name, std::span<const double> values) const {
  const hsize_t dims[] = {values.size()};
  write_array(id(), name, H5T_NATIVE_DOUBLE, values.data(), dims);
}

void Group::write(const std::string& name, std::span<const std::int64_t> values) const {
  const hsize_t dims[] = {values.size()};
  write_array(id(), name, H5T_NATIVE_INT64, values.data(), dims);
}

void Group::write(const std::string& name, std::span<const std::int8_t> values) const {
  const hsize_t dims[] = {values.size()};
  write_array(id(), name, H5T_NATIVE_INT8, values.data(), dims);
}

void Group::write_matrix(const std::string& name, std::span<const double> values,
                         std::size_t rows, std::size_t cols) const {
  if (values.size() != rows * cols) throw std::invalid_argument("write_matrix: size mismatch");
  const hsize_t dims[] = {rows, cols};
  write_array(id(), name, H5T_NATIVE_DOUBLE, values.data(), dims);
}

void Group::write_table(const std::string& name, const std::vector<Field>& fields,
                        std::span<const double> values) const {
  const std::size_t row_size = 8 * fields.size();
  if (fields.empty() || values.size() % fields.size() != 0) {
    throw std::invalid_argument("write_table: values do not fill whole rows");
  }
  const std::size_t rows = values.size() / fields.size();
  const Handle type(H5Tcreate(H5T_COMPOUND, row_size), H5Tclose, "H5Tcreate");
  for (std::size_t f = 0; f < fields.size(); ++f) {
    check(H5Tinsert(type.id(), fields[f].name.c_str(), 8 * f,
                    fields[f].is_integer ? H5T_NATIVE_INT64 : H5T_NATIVE_DOUBLE),
          "H5Tinsert");
  }
  std::vector<unsigned char> buffer(rows * row_size);
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t f = 0; f < fields.size(); ++f) {
      const double v = values[r * fields.size() + f];
      unsigned char* cell = buffer.data() + r * row_size + 8 * f;
      if (fields[f].is_integer) {
        const auto i = static_cast<std::int64_t>(v);
        std::memcpy(cell, &i, 8);
      } else {
        std::memcpy(cell, &v, 8);
      }
    }
  }
  const hsize_t dims[] = {rows};
  write_array(id(), name, type.id(), buffer.data(), dims);
}

void Group::attribute(const std::string& name, double value) const {
  write_scalar_attribute(id(), name, H5T_NATIVE_DOUBLE, &value);
}

void Group::attribute(const std::string& name, std::int64_t value) const {
  write_scalar_attribute(id(), name, H5T_NATIVE_INT64, &value);
}

void Group::attribute(const std::string& name, std::uint64_t value) const {
  write_scalar_attribute(id(), name, H5T_NATIVE_UINT64, &value);
}

namespace {

void write_string_attribute(hid_t object, const std::string& name, const std::string& value) {
  const Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "H5Tcopy");
  check(H5Tset_size(type.id(), H5T_VARIABLE), "H5Tset_size");
  check(H5Tset_cset(type.id(), H5T_CSET_UTF8), "H5Tset_cset");
  const char* text = value.c_str();
  write_scalar_attribute(object, name, type.id(), &text);
}

}  // namespace

void Group::attribute(const std::string& name, const std::string& value) const {
  write_string_attribute(id(), name, value);
}

void Group::dataset_attribute(const std::string& dataset, const std::string& name,
                              const std::string& value) const {
  const Handle set(H5Dopen2(id(), dataset.c_str(), H5P_DEFAULT), H5Dclose, "H5Dopen2");
  write_string_attribute(set.id(), name, value);
}

namespace {

[[noreturn]] void unreadable(const std::string& path, const std::string& why) {
  throw std::runtime_error(path + ": " + why);
}

/// Elements of a 1-D dataset.
std::size_t length_of(hid_t set, const std::string& path) {
  const Handle space(H5Dget_space(set), H5Sclose, "H5Dget_space");
  if (H5Sget_simple_extent_ndims(space.id()) != 1) unreadable(path, "not a 1-D dataset");
  hsize_t n = 0;
  H5Sget_simple_extent_dims(space.id(), &n, nullptr);
  return static_cast<std::size_t>(n);
}

Handle open_dataset(hid_t file, const std::string& path) {
  if (H5Lexists(file, path.c_str(), H5P_DEFAULT) <= 0) unreadable(path, "missing");
  const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  if (set < 0) unreadable(path, "not a dataset");
  return Handle(set, H5Dclose, "H5Dopen2");
}

}  // namespace

std::vector<double> read_table(hid_t file, const std::string& path, const std::vector<std::string>& fields) {
  const Handle set = open_dataset(file, path);
  const Handle stored(H5Dget_type(set.id()), H5Tclose, "H5Dget_type");
  if (H5Tget_class(stored.id()) != H5T_COMPOUND) unreadable(path, "not a table");
  for (const std::string& f : fields) {
    if (H5Tget_member_index(stored.id(), f.c_str()) < 0) unreadable(path, "no field " + f);
  }
  const std::size_t rows = length_of(set.id(), path);
  std::vector<double> values(rows * fields.size());
  if (fields.empty() || rows == 0) return values;
  // The fields by name, each converted to a double by HDF5 as it reads.
  const Handle type(H5Tcreate(H5T_COMPOUND, 8 * fields.size()), H5Tclose, "H5Tcreate");
  for (std::size_t f = 0; f < fields.size(); ++f) {
    check(H5Tinsert(type.id(), fields[f].c_str(), 8 * f, H5T_NATIVE_DOUBLE), "H5Tinsert");
  }
  if (H5Dread(set.id(), type.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
    unreadable(path, "unreadable");
  }
  return values;
}

std::vector<double> read_column(hid_t file, const std::string& path) {
  const Handle set = open_dataset(file, path);
  std::vector<double> values(length_of(set.id(), path));
  if (!values.empty() && H5Dread(set.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
    unreadable(path, "unreadable");
  }
  return values;
}

File::File(const std::string& path)
    : path_(path),
      file_([&] {
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are reported by exceptions
        const Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "H5Pcreate");
        check(H5Pset_fapl_core(access.id(), 1 << 20, 0), "H5Pset_fapl_core");  // memory only
        return Handle(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.id()), H5Fclose,
                      "H5Fcreate");
      }()),
      root_(Handle(H5Gopen2(file_.id(), "/", H5P_DEFAULT), H5Gclose, "H5Gopen2")) {}

void File::close() {
  root_ = Group(Handle());
  if (file_.id() < 0) return;
  check(H5Fflush(file_.id(), H5F_SCOPE_GLOBAL), "H5Fflush");
  const ssize_t size = H5Fget_file_image(file_.id(), nullptr, 0);
  if (size < 0) throw std::runtime_error("HDF5: H5Fget_file_image failed");
  std::string image(static_cast<std::size_t>(size), '\0');
  if (H5Fget_file_image(file_.id(), image.data(), image.size()) != size) {
    throw std::runtime_error("HDF5: H5Fget_file_image failed");
  }
  file_ = Handle();
  write_whole_file(path_, image);
}

}  // namespace soarsim::sim::h5
