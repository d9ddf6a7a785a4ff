#pragma once
/// @file
/// Scoring belief against truth: each belief update (a detection, an
/// identification, a refinement) is matched to the true thermal nearest its
/// estimate and logged with its errors; the distinct true thermals detected and
/// identified, and the false detections, are counted. Only sim/ sees the truth,
/// so this lives here, not in the planners.

#include <cstdint>
#include <optional>
#include <vector>

#include "soarsim/planner/thermal_manager.hpp"
#include "soarsim/sim/events.hpp"
#include "soarsim/thermals/truth/field.hpp"

namespace soarsim::sim {

/// A believed centre matches a true thermal within this many of its radii ...
inline constexpr double kTruthMatchRadii = 1.5;
/// ... plus this many metres (a pass's centre estimate may be that far off).
inline constexpr double kTruthMatchMargin_m = 20.0;

class BeliefScorer {
 public:
  explicit BeliefScorer(const thermals::truth::ThermalField& field) : field_(&field) {}

  /// What an update logs: the pass, and the belief after it unless it was a first detection.
  struct Scored {
    ThermalDetectedEvent detected;
    std::optional<ThermalIdentifiedEvent> identified;
  };
  Scored score(const planner::ThermalUpdate& update);

  std::int64_t detections() const { return detections_; }
  std::int64_t false_detections() const { return false_detections_; }
  std::int64_t thermals_detected() const { return static_cast<std::int64_t>(detected_.size()); }
  std::int64_t thermals_identified() const { return static_cast<std::int64_t>(identified_.size()); }

 private:
  /// The true thermal nearest a believed centre at t_s (within the match radius), or none.
  const thermals::truth::Thermal* truth_near(const Vec2& centre_m, double t_s) const;
  ThermalIdentifiedEvent identification(const planner::ThermalUpdate& u);

  const thermals::truth::ThermalField* field_;
  std::vector<std::int64_t> detected_;    ///< true thermals detected (distinct)
  std::vector<std::int64_t> identified_;  ///< true thermals identified (distinct)
  std::int64_t detections_ = 0;
  std::int64_t false_detections_ = 0;
};

}  // namespace soarsim::sim
