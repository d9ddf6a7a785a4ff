#include "soarsim/planner/ompl_seed.hpp"

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

namespace soarsim::planner {

std::uint32_t ompl_seed_from(std::uint64_t seed) {
  const auto folded = static_cast<std::uint32_t>(seed ^ (seed >> 32));
  return folded == 0 ? 1u : folded;
}

OmplSeedStatus seed_ompl(std::uint64_t seed) {
  // The one piece of process-wide state: it mirrors OMPL's own, which it guards.
  static std::mutex mutex;
  static std::optional<std::uint32_t> applied;
  const std::lock_guard<std::mutex> lock(mutex);
  const std::uint32_t wanted = ompl_seed_from(seed);
  if (applied) {
    if (*applied == wanted) return OmplSeedStatus::already_seeded;
    throw std::logic_error("seed_ompl: OMPL was seeded with " + std::to_string(*applied) +
                           " in this process and cannot be seeded again with " +
                           std::to_string(wanted) + " (from seed " + std::to_string(seed) + ")");
  }
  ompl::RNG::setSeed(wanted);
  // OMPL keeps the first seed only while no ompl::RNG has drawn one from it.
  if (ompl::RNG::getSeed() != wanted) {
    throw std::logic_error("seed_ompl: called too late: an OMPL random generator already existed, "
                           "seeded from the clock (call seed_ompl before any OMPL object)");
  }
  applied = wanted;
  return OmplSeedStatus::seeded;
}

void silence_ompl_log() { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); }

}  // namespace soarsim::planner
