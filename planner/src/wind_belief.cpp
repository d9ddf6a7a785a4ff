#include "soarsim/planner/wind_belief.hpp"

#include <algorithm>

namespace soarsim::planner {
namespace {
Vec2 unless_still(const Vec2& wind_mps) {
  return wind_mps.norm() >= WindBelief::kStillAir_mps ? wind_mps : Vec2::Zero();
}
}  // namespace

void WindBelief::report(UavId uav, double t_s, const Vec2& wind_mps) {
  const auto it = std::lower_bound(latest_.begin(), latest_.end(), uav,
                                   [](const Latest& l, UavId id) { return l.uav < id; });
  if (it != latest_.end() && it->uav == uav) {
    *it = {uav, t_s, wind_mps};
  } else {
    latest_.insert(it, {uav, t_s, wind_mps});
  }
}

std::optional<Vec2> WindBelief::team_mps() const {
  if (latest_.empty()) return std::nullopt;
  Vec2 sum = Vec2::Zero();
  for (const Latest& l : latest_) sum += l.wind_mps;
  return unless_still(sum / static_cast<double>(latest_.size()));
}

Vec2 WindBelief::for_uav(UavId uav) const {
  for (const Latest& l : latest_) {
    if (l.uav == uav) return unless_still(l.wind_mps);
  }
  return team_mps().value_or(Vec2::Zero());
}

}  // namespace soarsim::planner
