#pragma once
// What the test executables' own main (test_main.cpp) sets up before any test.

#include <cstdint>

namespace soarsim::test {

/// OMPL's seed in every test executable, set before any test runs (and so before
/// any OMPL object exists): tests are repeatable whatever OMPL draws.
inline constexpr std::uint64_t kTestOmplSeed = 1;

}  // namespace soarsim::test
