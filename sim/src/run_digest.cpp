#include "soarsim/sim/run_digest.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cctype>
#include <exception>
#include <functional>
#include <cstdio>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "hdf5_file.hpp"
#include "soarsim/sim/run_output.hpp"
#include "soarsim/sim/schema.hpp"
#include "soarsim/sim/summary.hpp"

namespace soarsim::sim {
namespace {

using h5::Handle;

/// FNV-1a, 64 bits: small, portable and stable across platforms and versions.
class Fnv1a {
 public:
  void bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
      hash_ ^= p[i];
      hash_ *= 0x100000001b3ULL;
    }
  }
  void text(const std::string& s) {
    const std::uint64_t n = s.size();
    bytes(&n, sizeof n);
    bytes(s.data(), s.size());
  }
  void number(std::uint64_t v) { bytes(&v, sizeof v); }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

/// Left out of a digest: wall-clock values, and where or by which build a run
/// was made (the schema's provenance fields), not what it did.
bool excluded(const std::string& object, const std::string& name) {
  const FieldInfo* f = find_field(run_file_schema(), object, name);
  return f != nullptr && (f->wall_clock || f->provenance);
}

std::string member_name(hid_t type, unsigned i) {
  char* raw = H5Tget_member_name(type, i);
  std::string name = raw != nullptr ? raw : "";
  H5free_memory(raw);
  return name;
}

/// How the values of a dataset or attribute are read: along the first
/// dimension, `rows` rows of `row_points` values, in blocks, so that what a file
/// declares never sets the memory a digest takes. read(memory type, buffer, first
/// row, rows) is H5Dread on that hyperslab, or H5Aread of the whole attribute.
struct Reader {
  hsize_t rows = 1;
  hsize_t row_points = 1;
  std::function<herr_t(hid_t mem, void* buffer, hsize_t first_row, hsize_t rows)> read;
};

constexpr std::size_t kBlockBytes = std::size_t{1} << 22;  ///< 4 MiB per read
constexpr std::size_t kMaxRowBytes = std::size_t{1} << 30;  ///< a row is read whole
/// More values than any run file holds (a 100-UAV, ten-hour run logs some 10^7):
/// a file that declares more is refused, not read for hours.
constexpr double kMaxValues = 1e10;

/// Calls each(first_row, rows) over blocks of about kBlockBytes.
template <typename Each>
void for_blocks(const Reader& r, std::size_t value_bytes, const std::string& path, const Each& each) {
  if (static_cast<double>(r.rows) * static_cast<double>(r.row_points) > kMaxValues) {
    throw std::runtime_error(path + ": declares " + std::to_string(r.rows) + " x " + std::to_string(r.row_points) +
                             " values, more than a run file holds");
  }
  const double row_bytes = static_cast<double>(r.row_points) * static_cast<double>(std::max<std::size_t>(1, value_bytes));
  if (row_bytes > static_cast<double>(kMaxRowBytes)) {
    throw std::runtime_error(path + ": a row of " + std::to_string(r.row_points) + " values is too large to read");
  }
  const hsize_t step = std::max<hsize_t>(1, static_cast<hsize_t>(static_cast<double>(kBlockBytes) / row_bytes));
  for (hsize_t first = 0; first < r.rows; first += step) each(first, std::min(step, r.rows - first));
}

/// Values of a dataset or attribute of `file_type`, read through `reader`, into
/// the hash: the same bytes in the same order whatever the block size.
void hash_values(Fnv1a& h, const std::string& path, hid_t file_type, const Reader& reader) {
  const H5T_class_t cls = H5Tget_class(file_type);
  h.number(static_cast<std::uint64_t>(cls));
  if (cls == H5T_STRING && H5Tis_variable_str(file_type) > 0) {
    const Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "H5Tcopy");
    H5Tset_size(type.id(), H5T_VARIABLE);
    H5Tset_cset(type.id(), H5Tget_cset(file_type));
    for_blocks(reader, sizeof(char*), path, [&](hsize_t first, hsize_t rows) {
      std::vector<char*> text(rows * reader.row_points, nullptr);
      if (reader.read(type.id(), text.data(), first, rows) < 0) throw std::runtime_error("HDF5: reading a string failed");
      for (char* t : text) {
        h.text(t != nullptr ? t : "");
        H5free_memory(t);
      }
    });
    return;
  }
  if (cls == H5T_COMPOUND) {
    // Member by member, by name, so wall-clock columns can be left out.
    const int members = H5Tget_nmembers(file_type);
    for (int i = 0; i < members; ++i) {
      const std::string name = member_name(file_type, static_cast<unsigned>(i));
      if (excluded(path, name)) continue;
      const Handle member(H5Tget_member_type(file_type, static_cast<unsigned>(i)), H5Tclose,
                          "H5Tget_member_type");
      const Handle native(H5Tget_native_type(member.id(), H5T_DIR_ASCEND), H5Tclose,
                          "H5Tget_native_type");
      const std::size_t size = H5Tget_size(native.id());
      const Handle one(H5Tcreate(H5T_COMPOUND, size), H5Tclose, "H5Tcreate");
      if (H5Tinsert(one.id(), name.c_str(), 0, native.id()) < 0) {
        throw std::runtime_error("HDF5: H5Tinsert failed");
      }
      h.text(name);
      for_blocks(reader, size, path, [&](hsize_t first, hsize_t rows) {
        std::vector<unsigned char> buffer(rows * reader.row_points * size);
        if (!buffer.empty() && reader.read(one.id(), buffer.data(), first, rows) < 0) {
          throw std::runtime_error("HDF5: reading column " + name + " failed");
        }
        h.bytes(buffer.data(), buffer.size());
      });
    }
    return;
  }
  const Handle native(H5Tget_native_type(file_type, H5T_DIR_ASCEND), H5Tclose, "H5Tget_native_type");
  const std::size_t size = H5Tget_size(native.id());
  for_blocks(reader, size, path, [&](hsize_t first, hsize_t rows) {
    std::vector<unsigned char> buffer(rows * reader.row_points * size);
    if (!buffer.empty() && reader.read(native.id(), buffer.data(), first, rows) < 0) {
      throw std::runtime_error("HDF5: reading values failed");
    }
    h.bytes(buffer.data(), buffer.size());
  });
}

/// The shape into the hash; its dimensions.
std::vector<hsize_t> hash_shape(Fnv1a& h, hid_t space) {
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  h.number(static_cast<std::uint64_t>(rank));
  for (const hsize_t d : dims) h.number(d);
  return dims;
}

/// Rows along the first dimension, values per row (a scalar: one of one).
Reader rows_of(const std::vector<hsize_t>& dims) {
  Reader r;
  r.rows = dims.empty() ? 1 : dims[0];
  for (std::size_t k = 1; k < dims.size(); ++k) r.row_points *= dims[k];
  return r;
}

struct Visit {
  std::string object;
  std::vector<DigestEntry>* out;
  std::exception_ptr error;  ///< thrown in the callback: never through HDF5's C frames
};

void hash_attribute(Visit& visit, hid_t location, const char* name);

herr_t on_attribute(hid_t location, const char* name, const H5A_info_t*, void* data) {
  auto& visit = *static_cast<Visit*>(data);
  try {
    hash_attribute(visit, location, name);
    return 0;
  } catch (...) {
    visit.error = std::current_exception();
    return -1;  // stops the iteration
  }
}

void hash_attribute(Visit& visit, hid_t location, const char* name) {
  if (excluded(visit.object, name)) return;
  const Handle a(H5Aopen(location, name, H5P_DEFAULT), H5Aclose, "H5Aopen");
  const Handle type(H5Aget_type(a.id()), H5Tclose, "H5Aget_type");
  const Handle space(H5Aget_space(a.id()), H5Sclose, "H5Aget_space");
  const std::string path = visit.object + "@" + name;
  Fnv1a h;
  h.text(path);
  Reader reader = rows_of(hash_shape(h, space.id()));
  reader.row_points *= reader.rows;  // an attribute is read whole
  reader.rows = 1;
  reader.read = [&](hid_t mem, void* buf, hsize_t, hsize_t) { return H5Aread(a.id(), mem, buf); };
  hash_values(h, path, type.id(), reader);
  visit.out->push_back({path, h.value()});
}

void hash_attributes(hid_t object, const std::string& path, std::vector<DigestEntry>& out) {
  Visit visit{path, &out, nullptr};
  hsize_t index = 0;
  const herr_t status = H5Aiterate2(object, H5_INDEX_NAME, H5_ITER_INC, &index, on_attribute, &visit);
  if (visit.error) std::rethrow_exception(visit.error);
  if (status < 0) throw std::runtime_error("HDF5: reading the attributes of " + path + " failed");
}

void hash_dataset(hid_t set, const std::string& path, std::vector<DigestEntry>& out) {
  const Handle type(H5Dget_type(set), H5Tclose, "H5Dget_type");
  const Handle space(H5Dget_space(set), H5Sclose, "H5Dget_space");
  Fnv1a h;
  h.text(path);
  const std::vector<hsize_t> dims = hash_shape(h, space.id());
  Reader reader = rows_of(dims);
  reader.read = [&](hid_t mem, void* buf, hsize_t first, hsize_t rows) -> herr_t {
    if (dims.empty()) return H5Dread(set, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
    std::vector<hsize_t> start(dims.size(), 0), count = dims;
    start[0] = first;
    count[0] = rows;
    const Handle file_space(H5Dget_space(set), H5Sclose, "H5Dget_space");
    if (H5Sselect_hyperslab(file_space.id(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr) < 0) {
      return -1;
    }
    const Handle memory(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), H5Sclose,
                        "H5Screate_simple");
    return H5Dread(set, mem, memory.id(), file_space.id(), H5P_DEFAULT, buf);
  };
  hash_values(h, path, type.id(), reader);
  out.push_back({path, h.value()});
  hash_attributes(set, path, out);
}

void visit_group(hid_t group, const std::string& path, std::vector<DigestEntry>& out) {
  hash_attributes(group, path.empty() ? "/" : path, out);
  H5G_info_t info;
  if (H5Gget_info(group, &info) < 0) throw std::runtime_error("HDF5: H5Gget_info failed");
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t length =
        H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (length < 0) throw std::runtime_error("HDF5: H5Lget_name_by_idx failed");
    std::string name(static_cast<std::size_t>(length) + 1, '\0');
    H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size(),
                       H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(length));
    const std::string child = path + "/" + name;
    if (excluded(path, name)) continue;  // a wall-clock or provenance field stored as its own dataset
    const Handle object(H5Oopen(group, name.c_str(), H5P_DEFAULT), H5Oclose, "H5Oopen");
    switch (H5Iget_type(object.id())) {
      case H5I_GROUP: visit_group(object.id(), child, out); break;
      case H5I_DATASET: hash_dataset(object.id(), child, out); break;
      default: break;  // named datatypes: none in our files
    }
  }
}

}  // namespace

std::vector<std::string> wall_clock_summary_keys() {
  std::vector<std::string> keys;
  for_each_field<RunSummary>([&](const auto& f) {
    if (f.info.wall_clock) keys.emplace_back(f.info.name);
  });
  return keys;
}

std::vector<DigestEntry> digest_run_file(const std::string& path) {
  std::lock_guard<std::mutex> lock(hdf5_mutex());
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t raw = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (raw < 0) throw std::runtime_error(path + ": not a readable HDF5 file");
  const Handle file(raw, H5Fclose, "H5Fopen");
  const Handle root(H5Gopen2(file.id(), "/", H5P_DEFAULT), H5Gclose, "H5Gopen2");
  std::vector<DigestEntry> out;
  visit_group(root.id(), "", out);
  return out;
}

std::string to_text(const std::vector<DigestEntry>& digest) {
  std::string text;
  for (const DigestEntry& e : digest) {
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(e.hash));
    text += e.path + " " + hex + "\n";
  }
  return text;
}

std::vector<DigestEntry> parse_digest(const std::string& text) {
  std::vector<DigestEntry> out;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const std::size_t space = line.rfind(' ');
    const std::string hex = space == std::string::npos ? std::string() : line.substr(space + 1);
    if (space == 0 || hex.size() != 16 ||
        !std::all_of(hex.begin(), hex.end(), [](unsigned char c) { return std::isxdigit(c) != 0; })) {
      throw std::runtime_error("digest line " + std::to_string(number) +
                               ": expected PATH and a hash of 16 hex digits");
    }
    out.push_back({line.substr(0, space), std::stoull(hex, nullptr, 16)});
  }
  return out;
}

}  // namespace soarsim::sim
