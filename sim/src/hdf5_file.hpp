#pragma once
// A thin RAII layer over the HDF5 C API (private to sim/). Objects are created
// without modification times, so the same run writes the same bytes.

#include <hdf5.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace soarsim::sim::h5 {

/// Owns one HDF5 identifier.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer, const char* what);
  ~Handle();
  Handle(Handle&& other) noexcept;
  Handle& operator=(Handle&& other) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t id() const { return id_; }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

/// A group (or the file's root) that datasets, attributes and subgroups go in.
class Group {
 public:
  explicit Group(Handle handle) : handle_(std::move(handle)) {}
  hid_t id() const { return handle_.id(); }

  Group group(const std::string& name) const;

  void write(const std::string& name, std::span<const double> values) const;
  void write(const std::string& name, std::span<const std::int64_t> values) const;
  void write(const std::string& name, std::span<const std::int8_t> values) const;
  /// A 2-D row-major array of rows x cols doubles.
  void write_matrix(const std::string& name, std::span<const double> values, std::size_t rows,
                    std::size_t cols) const;
  /// A table: one compound row per entry; each field either f64 or i64.
  struct Field {
    std::string name;
    bool is_integer = false;
  };
  void write_table(const std::string& name, const std::vector<Field>& fields,
                   std::span<const double> row_major_values) const;

  void attribute(const std::string& name, double value) const;
  void attribute(const std::string& name, std::int64_t value) const;
  void attribute(const std::string& name, std::uint64_t value) const;
  void attribute(const std::string& name, const std::string& value) const;
  /// A string attribute on the dataset `dataset` of this group.
  void dataset_attribute(const std::string& dataset, const std::string& name,
                         const std::string& value) const;

 private:
  Handle handle_;
};

/// Reads the named fields of every row of the compound dataset at path (in an
/// open file), as doubles, row-major. @throws std::runtime_error naming path if
/// it is missing, not a table or lacks a field
std::vector<double> read_table(hid_t file, const std::string& path, const std::vector<std::string>& fields);
/// Reads the 1-D dataset at path as doubles. @throws std::runtime_error naming path
std::vector<double> read_column(hid_t file, const std::string& path);

/// A new file (replacing any file at path), written on close. It is built in
/// memory (HDF5's core driver) and its image is written to path in one go by
/// close(): a full disk or a folder that cannot be written is an error there,
/// with the system's reason, and never a half-closed HDF5 file (whose clean-up
/// at exit crashes the HDF5 1.10 library).
class File {
 public:
  explicit File(const std::string& path);
  Group& root() { return root_; }
  /// @throws std::runtime_error saying why the file cannot be written
  void close();

 private:
  std::string path_;
  Handle file_;
  Group root_;
};

}  // namespace soarsim::sim::h5
