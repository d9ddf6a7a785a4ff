#pragma once
// Where a test finds the tree's files and the soarsim executable: both are given
// to every test executable by tests/CMakeLists.txt (soarsim_add_test).

#include <string>

namespace soarsim::test {

/// A file of the source tree, by its path from the tree's root.
inline std::string source_path(const std::string& relative) {
  return std::string(SOARSIM_SOURCE_DIR) + "/" + relative;
}

/// A real flight log of tests/data/igc.
inline std::string igc_data(const std::string& name) { return source_path("tests/data/igc/" + name); }

/// The soarsim command line built with the tests.
inline std::string soarsim_exe() { return SOARSIM_EXE; }

}  // namespace soarsim::test
