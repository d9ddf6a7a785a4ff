// OMPL's seed, set once per process (planner/src/ompl_seed.cpp). The test
// executable's main has already seeded it with kTestOmplSeed.

#include "soarsim/planner/ompl_seed.hpp"

#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <stdexcept>

#include "support/test_main.hpp"

namespace soarsim::planner {
namespace {

TEST(OmplSeed, FoldsA64BitSeedIntoOmplsSeed) {
  EXPECT_EQ(ompl_seed_from(1), 1u);
  EXPECT_EQ(ompl_seed_from(123456789), 123456789u);            // below 2^32: kept
  EXPECT_EQ(ompl_seed_from(0x0000000500000003ULL), 0x6u);      // 5 ^ 3
  EXPECT_EQ(ompl_seed_from(0xdeadbeefdeadbeefULL), 1u);        // folds to 0: OMPL's 1
  EXPECT_EQ(ompl_seed_from(0), 1u);
}

TEST(OmplSeed, TheTestMainSeededOmplOnce) {
  EXPECT_EQ(ompl::RNG::getSeed(), ompl_seed_from(test::kTestOmplSeed));
}

TEST(OmplSeed, TheSameSeedAgainIsANoOpAnotherIsAnError) {
  EXPECT_EQ(seed_ompl(test::kTestOmplSeed), OmplSeedStatus::already_seeded);
  EXPECT_EQ(seed_ompl(test::kTestOmplSeed << 32), OmplSeedStatus::already_seeded);  // folds alike
  EXPECT_THROW(seed_ompl(test::kTestOmplSeed + 1), std::logic_error);
  EXPECT_EQ(ompl::RNG::getSeed(), ompl_seed_from(test::kTestOmplSeed));  // the first seed stays
}

}  // namespace
}  // namespace soarsim::planner
