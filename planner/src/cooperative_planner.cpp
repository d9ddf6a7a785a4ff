#include "soarsim/planner/cooperative_planner.hpp"

#include <algorithm>

namespace soarsim::planner {
namespace {

bool slots_still_safe(const LocalPlan& plan, const ThermalAccess& access, UavId uav,
                      double d_safety_m, double now_s) {
  for (const ClimbSlot& s : plan.slots) {
    for (const ClimbSlot& other : access.others_in(s.thermal, uav)) {
      if (keeps_clear_of(s, other, now_s) && !slots_compatible(s, other, d_safety_m)) return false;
    }
  }
  return true;
}

}  // namespace

Commitment CooperativePlanner::commit(const PlannerView& view, LocalPlan proposal,
                                      PointAssigner& assigner, ThermalAccess& access) const {
  Commitment c;
  std::vector<PointId> refused;
  for (;;) {
    const bool safe = slots_still_safe(proposal, access, view.self.id, view.d_safety_m, view.now_s);
    if (safe) {
      std::vector<AssignmentDecision> d = assigner.offer(proposal.proposals);
      const bool first_refused =
          !d.empty() && d.front().kind == AssignmentDecision::Kind::rejected;
      c.decisions.insert(c.decisions.end(), d.begin(), d.end());
      if (!first_refused || c.replans >= max_replans_) {
        if (first_refused) {
          // Out of tries: hold what is its own, fly nothing it was refused.
          assigner.release(view.self.id);
          proposal.proposals.clear();
        }
        break;
      }
      refused.push_back(d.front().proposal.point);
    } else if (c.replans >= max_replans_) {
      proposal.slots.clear();
      break;
    }
    ++c.replans;
    proposal = planner_.plan(view, refused);
  }
  if (proposal.proposals.empty()) assigner.release(view.self.id);
  access.set(view.self.id, proposal.slots);
  c.plan = std::move(proposal);
  return c;
}

}  // namespace soarsim::planner
