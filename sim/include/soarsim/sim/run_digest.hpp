#pragma once
/// @file
/// A run file's content as hashes, for regression tests on scenario outputs: one
/// 64-bit FNV-1a hash per dataset and per attribute, over its path, type class,
/// shape and values. The fields the run-file schema (schema.hpp) marks as wall
/// clock (the /profile group, /summary wall_s and the planner timings, event
/// columns such as rrt_resolution wall_us) or as provenance (/meta
/// scenario_file, the path the scenario was read from, and soarsim_build, the
/// commit that ran it) are left out, so two runs of one scenario and seed have
/// the same digest wherever and whichever build runs them, and a change in
/// behaviour changes it.

#include <cstdint>
#include <string>
#include <vector>

namespace soarsim::sim {

struct DigestEntry {
  std::string path;  ///< "/group/dataset", or "/group@attribute" for an attribute
  std::uint64_t hash = 0;
  bool operator==(const DigestEntry&) const = default;
};

/// Every dataset and attribute of the HDF5 file at path, in name order.
/// @throws std::runtime_error if the file cannot be read.
std::vector<DigestEntry> digest_run_file(const std::string& path);

/// One line per entry, "PATH HASH" with the hash as 16 hex digits.
std::string to_text(const std::vector<DigestEntry>& digest);

/// Parses to_text's format. @throws std::runtime_error on a malformed line.
std::vector<DigestEntry> parse_digest(const std::string& text);

/// Wall-clock keys of a run summary's JSON (they differ between runs), from its field list.
std::vector<std::string> wall_clock_summary_keys();

}  // namespace soarsim::sim
