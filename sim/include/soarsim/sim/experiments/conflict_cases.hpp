#pragma once
/// @file
/// make-rrt-cases: the deconfliction benchmark's conflict cases, generated from
/// a seed and kept under scenarios/rrt_cases/ (schema in scenarios/README.md,
/// "Conflict cases"). Each case's direct paths lose separation.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "soarsim/common/geometry.hpp"
#include "soarsim/sim/conflict_case.hpp"

namespace soarsim::sim::experiments {

/// The kinds of conflict generated; a case file's `class` is the kind's name.
enum class ConflictKind : std::uint8_t {
  // The classic kinds: the first ConflictCaseDesign::classic_count cases cycle through them.
  head_on,          ///< opposite headings, a lateral offset of up to 15 m
  crossing,         ///< crossing tracks at 15 to 165 degrees
  near_miss,        ///< crossing, the second UAV 20 to 45 m behind the first at the crossing
  altitude_offset,  ///< crossing, 8 to 22 m apart vertically
  converging,       ///< 3 to 5 UAVs from a circle towards its centre
  near_thermal,     ///< crossing beside a believed thermal
  // The harder kinds: the cases after the classic ones cycle through them.
  converging_many,    ///< 5 to 8 UAVs from a circle towards its centre
  shared_thermal,     ///< 3 to 5 UAVs from a circle, goals 50 to 100 m from the thermal at its centre
  low_altitude,       ///< head-on or crossing, 10 to 40 m above the minimum altitude at the conflict
  area_edge,          ///< a crossing 50 to 150 m inside the edge of the case's area
  committed_traffic,  ///< a crossing, and 1 to 3 committed UAVs through the crossing at about that time
};
inline constexpr int kClassicConflictKinds = 6;
inline constexpr int kConflictKinds = 11;

/// "head-on", "crossing", ..., "committed-traffic": the case files' `class`.
std::string_view to_string(ConflictKind kind);

/// make-rrt-cases' design: where and how the UAVs meet.
struct ConflictCaseDesign {
  int count = 180;
  /// The first this many cases cycle through the six classic kinds (the 120
  /// checked-in cases drawn before the harder kinds existed, which draw the same);
  /// the rest cycle through the five harder kinds.
  int classic_count = 120;
  std::uint64_t seed = 1;  ///< one stream (seed, "rrt.cases") for all the cases
  Vec2 conflict_point_m = Vec2(1500.0, 1500.0);  ///< every conflict is around it
  double leg_m = 1000.0;        ///< a UAV starts this far before the point and its goal is as far past
  double min_altitude_m = 250.0;  ///< the case's altitude is drawn in [min, max)
  double max_altitude_m = 600.0;
};

/// One generated case: a conflict case file's text, whose direct paths lose separation.
struct GeneratedCase {
  int index = 0;
  ConflictKind kind = ConflictKind::head_on;
  std::string file_name;  ///< case_<index, 3 digits>.yaml
  std::string text;
};

/// The kind of case `index`: index % 6 among the classic ones, then the harder ones in turn.
ConflictKind conflict_kind(const ConflictCaseDesign& design, int index);

/// design.count cases; a draw without a conflict (or, for committed-traffic,
/// whose traffic meets none of the UAVs) is drawn again.
std::vector<GeneratedCase> generate_conflict_cases(const ConflictCaseDesign& design);

/// Writes each case into folder (created if needed), each file atomically.
void write_conflict_cases(std::span<const GeneratedCase> cases, const std::string& folder);

/// The losses of separation among a case's UAVs flying straight to their goals
/// and its traffic (predict_direct_path), traffic against traffic left out.
std::vector<planner::Conflict> direct_conflicts(const ConflictCase& conflict);

/// Whether the UAVs of a case, each flying straight to its goal, lose
/// separation with one another or with the traffic.
bool direct_paths_conflict(const ConflictCase& conflict);

}  // namespace soarsim::sim::experiments
