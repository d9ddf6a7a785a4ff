#include "soarsim/planner/point_assigner.hpp"

#include <algorithm>

namespace soarsim::planner {

bool PointAssigner::would_win(PointId point, UavId uav, double eta_s) const {
  const auto it = held_.find(point);
  if (it == held_.end() || it->second.uav == uav) return true;
  return eta_s < it->second.eta_s - t_visit_s_;
}

std::vector<AssignmentDecision> PointAssigner::offer(std::span<const Proposal> plan) {
  std::vector<AssignmentDecision> decisions;
  if (plan.empty()) return decisions;
  const UavId uav = plan.front().uav;
  std::vector<PointId> accepted;
  for (const Proposal& p : plan) {
    AssignmentDecision d;
    d.proposal = p;
    const auto it = held_.find(p.point);
    if (it == held_.end()) {
      d.kind = AssignmentDecision::Kind::assigned;
    } else if (it->second.uav == uav) {
      d.kind = AssignmentDecision::Kind::kept;
    } else {
      d.previous_holder = it->second.uav;
      d.previous_eta_s = it->second.eta_s;
      d.kind = p.eta_s < it->second.eta_s - t_visit_s_ ? AssignmentDecision::Kind::reassigned
                                                       : AssignmentDecision::Kind::rejected;
    }
    decisions.push_back(d);
    if (d.kind == AssignmentDecision::Kind::rejected) break;
    held_[p.point] = Assignment{uav, p.eta_s};
    accepted.push_back(p.point);
  }
  // Whatever else this UAV held is no longer in its plan.
  for (auto it = held_.begin(); it != held_.end();) {
    if (it->second.uav == uav &&
        std::find(accepted.begin(), accepted.end(), it->first) == accepted.end()) {
      it = held_.erase(it);
    } else {
      ++it;
    }
  }
  return decisions;
}

void PointAssigner::release(UavId uav) {
  std::erase_if(held_, [&](const auto& entry) { return entry.second.uav == uav; });
}

void PointAssigner::remove(PointId point) { held_.erase(point); }

std::optional<Assignment> PointAssigner::holder(PointId point) const {
  const auto it = held_.find(point);
  if (it == held_.end()) return std::nullopt;
  return it->second;
}

}  // namespace soarsim::planner
