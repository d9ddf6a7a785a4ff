#include "roundabout.hpp"

#include <algorithm>
#include <cmath>

#include "soarsim/common/tuning.hpp"
#include "rrt_star.hpp"
#include "space_time_check.hpp"

namespace soarsim::planner {
namespace {

Vec2 direction(const DeconflictionUav& u) {
  const Vec2 d = u.goal_m - horizontal(u.start.position_m);
  const double n = d.norm();
  return n > 1e-9 ? Vec2(d / n) : Vec2(std::cos(u.start.heading_rad), std::sin(u.start.heading_rad));
}

/// Whether the centre lies ahead of u along its direct path, short of its goal
/// (else u flies straight to its goal, as the roundabout does not concern it).
bool passes_centre(const DeconflictionUav& u, const Vec2& centre) {
  const Vec2 start = horizontal(u.start.position_m);
  const double along_m = (centre - start).dot(direction(u));
  return along_m > 0.0 && along_m < (u.goal_m - start).norm();
}

/// u's waypoint: on its right of the centre by radius_m, heading along its
/// direct path; none if it does not pass the centre.
std::vector<Pose2> waypoints(const DeconflictionUav& u, const Vec2& centre, double radius_m) {
  if (!passes_centre(u, centre)) return {};
  const Vec2 d = direction(u);
  const Vec2 right(d.y(), -d.x());
  return {Pose2{centre + radius_m * right, std::atan2(d.y(), d.x())}};
}

/// UAV a flown through its waypoints and polished, against the traffic and the other UAVs' paths.
bool polish_one(const DeconflictionProblem& p, const DeconflictionParams& params, std::size_t a,
                const std::vector<Trajectory>& paths, const std::vector<Pose2>& w, RrtStarPlan& plan) {
  std::vector<PredictedPath> obstacles = p.others;
  for (std::size_t b = 0; b < paths.size(); ++b) {
    if (b != a) obstacles.push_back(PredictedPath{p.uavs[b].id, paths[b]});
  }
  const SpaceTimeCheck check(p, params.margin_m, std::move(obstacles), params.recovery_s);
  return plan_through(p, params, a, check, w, true, plan);
}

/// The roundabout at one radius: first every UAV's path alone (checked by
/// alone: the traffic only) and their separation, then each in turn checked and
/// polished against all the others'.
bool plan_at(const DeconflictionProblem& p, const DeconflictionParams& params, const SpaceTimeCheck& alone,
             const Vec2& centre, double radius_m, DeconflictionResult& out) {
  const std::size_t n = p.uavs.size();
  std::vector<std::vector<Pose2>> w(n);
  std::vector<Trajectory> paths(n);
  for (std::size_t a = 0; a < n; ++a) {
    w[a] = waypoints(p.uavs[a], centre, radius_m);
    RrtStarPlan plan;
    if (!plan_through(p, params, a, alone, w[a], false, plan)) return false;
    paths[a] = std::move(plan.trajectory);
  }
  // Most radii too small fail here, before any UAV is checked against the others.
  if (min_separation(paths, p.others, p.separation) < p.separation.horizontal_m) return false;
  for (std::size_t a = 0; a < n; ++a) {
    RrtStarPlan plan;
    if (!polish_one(p, params, a, paths, w[a], plan)) return false;
    paths[a] = std::move(plan.trajectory);
    out.maneuvers[a] = std::move(plan.maneuver);
    out.path_length_m[a] = plan.length_m;
  }
  out.trajectories = std::move(paths);
  return true;
}

/// The radius at which the UAVs' waypoints are a horizontal minimum apart, two
/// by two (UAVs there at once need at least that); pairs that fly within
/// tuning::kRoundaboutParallel_rad of one direction are left out (the roundabout
/// does not part them). Half the minimum if no pair is left.
double smallest_radius_m(const DeconflictionProblem& p, const Vec2& centre) {
  std::vector<Vec2> right;
  for (const DeconflictionUav& u : p.uavs) {
    if (!passes_centre(u, centre)) continue;
    const Vec2 d = direction(u);
    right.emplace_back(d.y(), -d.x());
  }
  const double parallel = 2.0 * std::sin(0.5 * tuning::kRoundaboutParallel_rad);  // |n_a - n_b| at that angle
  double closest = 2.0;  // |n_a - n_b| of two UAVs head on
  for (std::size_t a = 0; a < right.size(); ++a) {
    for (std::size_t b = a + 1; b < right.size(); ++b) {
      const double apart = (right[a] - right[b]).norm();
      if (apart >= parallel) closest = std::min(closest, apart);
    }
  }
  return p.separation.horizontal_m / closest;
}

}  // namespace

std::optional<Vec2> roundabout_centre(const DeconflictionProblem& p) {
  const std::size_t n = p.uavs.size();
  if (n < 2) return std::nullopt;
  const double v = p.glider.airspeed_mps;
  Vec2 mean_start = Vec2::Zero(), mean_d = Vec2::Zero();
  double horizon_s = kInf;
  for (const DeconflictionUav& u : p.uavs) {
    mean_start += horizontal(u.start.position_m);
    mean_d += direction(u);
    horizon_s = std::min(horizon_s, (u.goal_m - horizontal(u.start.position_m)).norm() / v);
  }
  mean_start /= static_cast<double>(n);
  mean_d /= static_cast<double>(n);
  // The spread sum |u_k + v t w_k|^2 (u: start less the mean, w: direction less
  // the mean) is least at t = -sum u.w / (v sum w.w).
  double uw = 0.0, ww = 0.0;
  for (const DeconflictionUav& u : p.uavs) {
    const Vec2 du = horizontal(u.start.position_m) - mean_start, dw = direction(u) - mean_d;
    uw += du.dot(dw);
    ww += dw.squaredNorm();
  }
  if (ww < 1e-9) return std::nullopt;
  const double t_s = -uw / (v * ww);
  if (!(t_s > 0.0)) return std::nullopt;
  return mean_start + std::min(t_s, horizon_s) * v * mean_d;
}

bool plan_roundabout(const DeconflictionProblem& p, const DeconflictionParams& params, DeconflictionResult& out) {
  const std::optional<Vec2> centre = roundabout_centre(p);
  if (!centre) return false;
  const double smallest_m = smallest_radius_m(p, *centre);
  const SpaceTimeCheck alone(p, params.margin_m, p.others, params.recovery_s);
  for (const double k : tuning::kRoundaboutRadii) {
    if (plan_at(p, params, alone, *centre, k * smallest_m, out)) return true;
  }
  return false;
}

}  // namespace soarsim::planner
