// soarsim digest's reading of HDF5 files (sim/src/run_digest.cpp): values are
// read in blocks, so what a file declares never sets the memory or time taken.

#include "soarsim/sim/run_digest.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "support/temp_dir.hpp"

namespace soarsim::sim {
namespace {

/// A file with one double dataset of `rows` x 3 values: chunked (chunk_rows), with only the
/// first `written` rows written (the rest is HDF5's fill value, never stored).
void write_rows(const std::string& path, hsize_t rows, hsize_t written, hsize_t chunk_rows = 1024) {
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hsize_t dims[2] = {rows, 3}, chunk[2] = {chunk_rows, 3};
  const hid_t space = H5Screate_simple(2, dims, nullptr);
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl, 2, chunk);
  const hid_t set = H5Dcreate2(f, "values", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  std::vector<double> v(written * 3);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = 0.5 * static_cast<double>(i);
  if (written > 0) {
    const hsize_t start[2] = {0, 0}, count[2] = {written, 3};
    const hid_t file_space = H5Dget_space(set);
    H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, count, nullptr);
    const hid_t memory = H5Screate_simple(2, count, nullptr);
    H5Dwrite(set, H5T_NATIVE_DOUBLE, memory, file_space, H5P_DEFAULT, v.data());
    H5Sclose(memory);
    H5Sclose(file_space);
  }
  H5Dclose(set);
  H5Pclose(dcpl);
  H5Sclose(space);
  H5Fclose(f);
}

TEST(RunDigest, ADatasetLargerThanABlockHashesItsValuesInOrder) {
  // 400,000 x 3 doubles is 9.6 MB, three blocks of reading; the same values in a
  // file of another chunking give the same digest, and one value changed does not.
  test::TempDir dir;
  write_rows(dir.file("a.h5"), 400000, 400000);
  write_rows(dir.file("b.h5"), 400000, 400000, 77777);
  const std::vector<DigestEntry> a = digest_run_file(dir.file("a.h5"));
  const std::vector<DigestEntry> b = digest_run_file(dir.file("b.h5"));
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].path, "/values");
  EXPECT_EQ(a[0].hash, b[0].hash);
  write_rows(dir.file("c.h5"), 400000, 399999);  // the last row left at the fill value
  EXPECT_NE(digest_run_file(dir.file("c.h5"))[0].hash, a[0].hash);
}

TEST(RunDigest, AFileThatDeclaresMoreThanARunHoldsIsRefused) {
  // 10^12 rows declared, a few hundred bytes on disk: refused at once.
  test::TempDir dir;
  write_rows(dir.file("huge.h5"), 1000000000000ULL, 0);
  try {
    digest_run_file(dir.file("huge.h5"));
    FAIL() << "read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/values: declares 1000000000000 x 3 values"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace soarsim::sim
