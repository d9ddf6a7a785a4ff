// The test executables' main, in place of GoogleTest's: OMPL seeded with a fixed
// constant and silenced before any test, then every test.

#include <gtest/gtest.h>

#include "soarsim/planner/ompl_seed.hpp"
#include "support/test_main.hpp"

int main(int argc, char** argv) {
  soarsim::planner::silence_ompl_log();
  soarsim::planner::seed_ompl(soarsim::test::kTestOmplSeed);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
