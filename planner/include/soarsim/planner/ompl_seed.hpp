#pragma once
/// @file
/// OMPL's process-wide random generator, seeded from the scenario (STYLE.md §6;
/// models.md §6). OMPL gives every ompl::RNG it makes (planners' samplers, the
/// pivot selector of each GNAT nearest-neighbour structure) a seed drawn from one
/// process-wide generator, which is seeded from the clock unless
/// ompl::RNG::setSeed is called before the first ompl::RNG exists; after that,
/// setSeed no longer makes runs repeatable. So every executable that can make an
/// OMPL object calls seed_ompl once, first: the soarsim commands with their
/// scenario's or case's seed, the test and benchmark executables with a constant.
///
/// Which results depend on OMPL's draws: only the paper's planner (paper_rrtstar:
/// OMPL's RRTstar samples from it). Our deconfliction planners draw from their own
/// seeded stream, and the only OMPL object in it that draws is GNAT's pivot
/// selector, which shapes the tree GNAT keeps, never the nearest neighbour it
/// returns (README, "Determinism").

#include <cstdint>

namespace soarsim::planner {

/// What seed_ompl did.
enum class OmplSeedStatus : std::uint8_t {
  seeded,          ///< this call seeded OMPL
  already_seeded,  ///< an earlier call seeded it with the same seed: nothing to do
};

/// OMPL's seed for a 64-bit seed: the two 32-bit halves XORed (so seeds below
/// 2^32 are kept as they are), and 1 for 0 (OMPL's own rule: 0 is not a seed).
std::uint32_t ompl_seed_from(std::uint64_t seed);

/// Seeds OMPL's process-wide generator with ompl_seed_from(seed), once per
/// process; thread-safe. Call it before any OMPL object exists.
/// @returns seeded on the first call, already_seeded on a later call whose seed
///   folds to the same OMPL seed.
/// @throws std::logic_error on a later call with a seed that folds to another
///   OMPL seed (OMPL can be seeded once per process: the first seed stays), and
///   when an OMPL random generator existed before the first call (too late: OMPL
///   was seeded from the clock, and the seed is not applied as asked).
OmplSeedStatus seed_ompl(std::uint64_t seed);

/// Silences OMPL's console log (it logs at debug level by default, on stdout).
void silence_ompl_log();

}  // namespace soarsim::planner
