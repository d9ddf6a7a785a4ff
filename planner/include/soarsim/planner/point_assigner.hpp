#pragma once
/// @file
/// The Point Assigner block (paper §III, after its ref. [4]): the remaining PoIs
/// and TPs, each held by the UAV that proposed the lowest ETA. To prevent
/// oscillation, a UAV takes a point another holds only when its ETA is lower by
/// more than t_visit_s; otherwise the point stays with its holder. Updated on
/// every proposal, visit and detection.

#include <array>
#include <optional>
#include <span>
#include <unordered_map>
#include <string_view>
#include <vector>

#include "soarsim/common/enum_names.hpp"
#include "soarsim/common/ids.hpp"

namespace soarsim::planner {

/// A UAV's offer to visit a point at eta_s.
struct Proposal {
  UavId uav;
  PointId point;
  double eta_s = 0.0;
};

struct Assignment {
  UavId uav;
  double eta_s = 0.0;
};

/// What the assigner did with one proposal.
struct AssignmentDecision {
  enum class Kind : std::uint8_t { assigned, kept, reassigned, rejected };
  Kind kind = Kind::assigned;
  Proposal proposal;
  UavId previous_holder;  ///< reassigned or rejected: who holds it (held)
  double previous_eta_s = 0.0;
};

inline constexpr std::array<std::string_view, 4> kAssignmentDecisionNames = {
    "assigned", "kept", "reassigned", "rejected"};
constexpr std::span<const std::string_view> enum_names(AssignmentDecision::Kind) {
  return kAssignmentDecisionNames;
}

class PointAssigner {
 public:
  explicit PointAssigner(double t_visit_s) : t_visit_s_(t_visit_s) {}

  /// Offers the points of one UAV's plan, in order. A point is assigned when free,
  /// kept (ETA refreshed) when already the proposer's, reassigned when the
  /// proposer's ETA beats the holder's by more than t_visit_s, else rejected; the
  /// offer stops at the first rejection. The UAV's other points are released.
  std::vector<AssignmentDecision> offer(std::span<const Proposal> plan);

  /// Releases everything a UAV holds.
  void release(UavId uav);
  /// A visited (or dropped) point leaves the list.
  void remove(PointId point);

  std::optional<Assignment> holder(PointId point) const;
  /// Would a proposal at eta_s take (or keep) the point?
  bool would_win(PointId point, UavId uav, double eta_s) const;
  double t_visit_s() const { return t_visit_s_; }

 private:
  double t_visit_s_;
  std::unordered_map<PointId, Assignment> held_;
};

}  // namespace soarsim::planner
