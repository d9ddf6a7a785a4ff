// A process that makes an OMPL random generator before seeding OMPL: seed_ompl
// must refuse (OMPL is then seeded from the clock). Exit 0 when it throws.
// Run as the CTest OmplSeed.TooLateIsAnError; it has its own main on purpose.

#include <ompl/util/RandomNumbers.h>

#include <cstdio>
#include <stdexcept>

#include "soarsim/planner/ompl_seed.hpp"

int main() {
  soarsim::planner::silence_ompl_log();
  const ompl::RNG early;  // draws its seed from OMPL's clock-seeded generator
  try {
    soarsim::planner::seed_ompl(7);
  } catch (const std::logic_error& e) {
    std::printf("refused as expected: %s\n", e.what());
    return 0;
  }
  std::printf("seed_ompl accepted a seed after an OMPL generator existed\n");
  return 1;
}
