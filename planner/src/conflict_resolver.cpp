#include "soarsim/planner/conflict_resolver.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "soarsim/common/random.hpp"

namespace soarsim::planner {
namespace {

bool contains(std::span<const UavId> ids, UavId id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

/// One attempt: who may be replanned, against which minima.
struct Attempt {
  bool everyone;  ///< holding and maneuvering UAVs too, not only those in transit
  bool buffered;  ///< the buffered minima, or the bare ones
};
constexpr Attempt kAttempts[] = {{false, true}, {true, true}, {false, false}, {true, false}};

/// The group's UAVs this attempt may replan, ascending.
std::vector<UavId> replannable(const ConflictGroup& group, std::span<const TrafficUav> traffic,
                               bool everyone) {
  std::vector<UavId> chosen;
  for (const UavId id : group.uavs) {
    const auto it = std::find_if(traffic.begin(), traffic.end(),
                                 [&](const TrafficUav& u) { return u.id == id; });
    if (it == traffic.end()) continue;
    const bool transit = it->activity == TrafficActivity::transit;
    if (transit || (everyone && it->activity != TrafficActivity::climbing)) chosen.push_back(id);
  }
  return chosen;
}

}  // namespace

bool GroupResolution::flies(std::size_t k) const {
  if (result.status == DeconflictionStatus::solved) return true;
  return result.status == DeconflictionStatus::fallback_hold && k < replanned.size() &&
         replanned[k] == result.holding;
}

ConflictResolver::ConflictResolver(const ConflictResolutionParams& params,
                                   const SeparationMinima& minima, double d_safety_m,
                                   const GlidePerformance& glider, double max_turn_rate_radps,
                                   double goal_radius_m, std::optional<PlanarBounds> area)
    : params_(params),
      minima_(minima),
      d_safety_m_(d_safety_m),
      glider_(glider),
      max_turn_rate_radps_(max_turn_rate_radps),
      goal_radius_m_(goal_radius_m),
      area_(area) {}

SeparationMinima ConflictResolver::buffered_minima() const {
  return {minima_.horizontal_m + params_.horizontal_buffer_m,
          minima_.vertical_m + params_.vertical_buffer_m};
}

std::vector<ConflictGroup> ConflictResolver::groups(double now_s,
                                                    std::span<const TrafficUav> traffic) const {
  std::vector<PredictedPath> paths;
  for (const TrafficUav& u : traffic) paths.push_back(u.path);
  std::vector<Conflict> conflicts = find_conflicts(paths, buffered_minima(), d_safety_m_);
  // Conflicts further ahead than the act horizon are watched, not yet resolved.
  std::erase_if(conflicts, [&](const Conflict& c) { return c.t_s - now_s > params_.act_horizon_s; });
  std::vector<ConflictGroup> out;
  for (std::vector<UavId>& uavs : conflict_groups(conflicts)) {
    ConflictGroup g{std::move(uavs), 0};
    for (const Conflict& c : conflicts) g.conflicts += contains(g.uavs, c.a);
    out.push_back(std::move(g));
  }
  return out;
}

// A goal at least min_goal_distance_m along the predicted path (the furthest
// such point within half the horizon), or where it begins to climb, or that
// far straight ahead; inside the area.
Vec2 ConflictResolver::goal_along(const TrafficUav& uav, double now_s) const {
  const Vec2 start = horizontal(uav.now.position_m);
  const double turn_m = glider_.airspeed_mps / max_turn_rate_radps_;  // full-bank radius
  Vec2 goal = horizontal(uav.path.samples.back().position_m);
  std::optional<Vec2> entry;  // where the path begins to climb, if it does
  for (const TimedState& p : uav.path.samples) {
    if (!entry && p.climbing_in.valid()) entry = horizontal(p.position_m);
    if (horizontal(p.position_m - uav.now.position_m).norm() >= params_.min_goal_distance_m) {
      goal = horizontal(p.position_m);
      if (p.t_s >= now_s + 0.5 * params_.horizon_s) break;
    }
  }
  if ((goal - start).norm() < params_.min_goal_distance_m) {
    // A path that climbs in a thermal within that distance: the climb's entry, if
    // a maneuver can turn onto it (two turn diameters away); straight ahead would
    // lead the UAV away from the thermal it is going to.
    const double h = uav.now.heading_rad;
    goal = entry && (*entry - start).norm() >= 4.0 * turn_m
               ? *entry
               : Vec2(start + params_.min_goal_distance_m * Vec2(std::cos(h), std::sin(h)));
  }
  if (!area_) return goal;
  // A goal a turn's diameter inside the area's edges: a maneuver must stay in (or,
  // for a UAV already out, lead back in), and the UAV must still be able to turn
  // onto its plan where the maneuver ends.
  const Vec2 size = area_->max_m - area_->min_m;
  const double inset_m = std::min(2.0 * turn_m, 0.25 * size.minCoeff());
  const auto inside = [&](const Vec2& p) {
    return p.cwiseMax(area_->min_m + Vec2::Constant(inset_m)).cwiseMin(area_->max_m - Vec2::Constant(inset_m));
  };
  const Vec2 kept = inside(goal);
  if ((kept - start).norm() >= 4.0 * turn_m) return kept;
  // Kept in, the goal is next to the UAV (its path heads out near an edge or a
  // corner): the maneuver would reach it at once, and could end heading out,
  // where no turn keeps the UAV in. Toward the area's middle instead.
  const Vec2 middle = 0.5 * (area_->min_m + area_->max_m);
  const Vec2 to_middle = middle - start;
  if (to_middle.norm() < 1e-9) return kept;
  return inside(start + std::min(params_.min_goal_distance_m, to_middle.norm()) * to_middle.normalized());
}

DeconflictionProblem ConflictResolver::problem_for(double now_s, std::span<const UavId> members,
                                                   std::span<const TrafficUav> traffic,
                                                   std::span<const BelievedThermal> thermals,
                                                   const SeparationMinima& separation) const {
  DeconflictionProblem problem;
  problem.glider = glider_;
  problem.max_turn_rate_radps = max_turn_rate_radps_;
  problem.separation = separation;
  problem.goal_radius_m = goal_radius_m_;
  problem.area = area_;
  problem.thermals.assign(thermals.begin(), thermals.end());
  for (const TrafficUav& u : traffic) {
    if (!contains(members, u.id)) {
      problem.others.push_back(u.path);
      continue;
    }
    DeconflictionUav d;
    d.id = u.id;
    d.start = TimedState{now_s, u.now.position_m, u.now.heading_rad, ThermalId::none()};
    d.goal_m = goal_along(u, now_s);
    d.vertical_doubt_mps = u.vertical_doubt_mps;
    d.vertical_doubt_s = params_.vertical_doubt_s;
    problem.uavs.push_back(d);
    problem.wind_mps += u.wind_mps;
  }
  // One air mass for the problem: the mean of the wind its UAVs fly with.
  if (!problem.uavs.empty()) problem.wind_mps /= static_cast<double>(problem.uavs.size());
  return problem;
}

GroupResolution ConflictResolver::resolve(double now_s, const ConflictGroup& group,
                                          std::span<const TrafficUav> traffic,
                                          std::span<const BelievedThermal> thermals,
                                          std::uint64_t round_seed) const {
  GroupResolution out;
  out.group = group;
  std::vector<UavId> tried;  // the members of the last attempt with these minima
  for (std::size_t a = 0; a < std::size(kAttempts); ++a) {
    if (a == 2) tried.clear();
    std::vector<UavId> chosen = replannable(group, traffic, kAttempts[a].everyone);
    if (chosen.empty() || chosen == tried) continue;  // nobody new to replan
    tried = chosen;
    out.replanned = std::move(chosen);
    const SeparationMinima separation = kAttempts[a].buffered ? buffered_minima() : minima_;
    const DeconflictionProblem problem = problem_for(now_s, out.replanned, traffic, thermals, separation);
    const std::uint64_t seed = mix64(round_seed ^ static_cast<std::uint64_t>(out.replanned.front().value()));
    out.result = deconflict(problem, params_.planner, seed);
    ++out.planner_calls;
    if (out.result.status != DeconflictionStatus::failed) break;
  }
  return out;
}

bool ConflictResolver::turns_into_traffic(const PredictedPath& next, const PredictedPath& current,
                                          std::span<const PredictedPath> others) const {
  // Only conflicts this UAV is part of count: the others' among themselves are in both.
  return conflicts_with_any(next, others, buffered_minima(), d_safety_m_) &&
         !conflicts_with_any(current, others, buffered_minima(), d_safety_m_);
}

}  // namespace soarsim::planner
